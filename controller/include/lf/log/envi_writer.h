#pragma once
// Streams a hypercube to disk as ENVI (uint16, BIL, little-endian) one camera line at a time.
// Lives beside the event log because both sim runs and hardware runs write cubes, and log/ is
// the part of lf_controller allowed to touch files (DESIGN.md, Layout).
#include <cstdint>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace lf {

/// Writes <path>.raw and <path>.hdr. The header is rewritten every kHeaderEveryLines lines with
/// the lines written so far (and the raw data flushed first), so a run that crashes leaves a cube
/// whose header describes a readable prefix. Throws std::runtime_error naming the file on any
/// I/O failure.
class EnviWriter {
 public:
  static constexpr std::int64_t kHeaderEveryLines = 64;

  /// Creates (truncates) both files and writes a header with 0 lines. wavelengths_nm must have
  /// one entry per band (std::invalid_argument otherwise).
  EnviWriter(const std::string& path_without_ext, int pixels, int bands,
             std::vector<double> wavelengths_nm, std::string description);
  /// Finishes if finish() was not called; errors are swallowed here (a destructor must not
  /// throw), call finish() to see them.
  ~EnviWriter();
  EnviWriter(const EnviWriter&) = delete;
  EnviWriter& operator=(const EnviWriter&) = delete;

  /// Appends one BIL line: pixels * bands samples, band-major (line[b * pixels + p]).
  void append_line(std::span<const std::uint16_t> bil_line);
  /// Flushes the data and writes the header with the final line count. Idempotent.
  void finish();

  std::int64_t lines() const { return lines_; }
  int pixels() const { return pixels_; }
  int bands() const { return bands_; }
  const std::string& raw_path() const { return raw_path_; }
  const std::string& header_path() const { return header_path_; }

 private:
  void write_header();

  std::string raw_path_;
  std::string header_path_;
  int pixels_;
  int bands_;
  std::vector<double> wavelengths_nm_;
  std::string description_;
  std::ofstream raw_;
  std::int64_t lines_ = 0;
  bool finished_ = false;
};

}  // namespace lf
