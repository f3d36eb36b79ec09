#pragma once
// Streams a hypercube to disk as ENVI (uint16, BIL, little-endian) one camera line at a time.
// Lives beside the event log because both sim runs and hardware runs write cubes, and log/ is
// the part of lf_controller allowed to touch files (docs/architecture.md, "The split").
#include <array>
#include <cstdint>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lf {

/// Header fields beyond the layout and the wavelengths, each left out when empty.
struct EnviMetadata {
  /// `fwhm`: one width per band, in the wavelengths' unit (nanometres).
  std::vector<double> fwhm_nm;
  /// `default bands`: the bands a viewer shows as red, green, blue, given here 0-based and
  /// written 1-based, as the ENVI header format numbers bands.
  std::optional<std::array<int, 3>> default_bands;
  /// `pixel size = {x, y, units=Meters}`: x across the line (a sample), y along the scan (a line).
  std::optional<std::pair<double, double>> pixel_size_m;
  /// Further `key = value` lines, in order (ENVI keeps fields it does not know; keys are
  /// lower-case words, values single-line; braces become parentheses).
  std::vector<std::pair<std::string, std::string>> fields;
};

/// Writes <path>.raw and <path>.hdr. After every line the raw data is handed to the system and the
/// header's line count updated in place: the header is written once with the count second, in a
/// field of fixed width padded with spaces (which ENVI readers skip), and each update overwrites
/// only that field, one small write inside the file's first disk sector. A run killed at any
/// moment so leaves a header that names N lines over a raw file holding N whole lines, or N and
/// part or all of the next one: the header is never behind by more than one line, and never
/// ahead. finish() writes the header anew without the padding. Throws std::runtime_error naming
/// the file on any I/O failure.
class EnviWriter {
 public:
  /// Creates (truncates) both files and writes a header with 0 lines. wavelengths_nm must have
  /// one entry per band (std::invalid_argument otherwise).
  /// metadata.fwhm_nm, when given, has one entry per band and default_bands lie in 0..bands-1
  /// (std::invalid_argument otherwise).
  EnviWriter(const std::string& path_without_ext, int pixels, int bands,
             std::vector<double> wavelengths_nm, std::string description,
             EnviMetadata metadata = {});
  /// Finishes if finish() was not called; errors are swallowed here (a destructor must not
  /// throw), call finish() to see them.
  ~EnviWriter();
  EnviWriter(const EnviWriter&) = delete;
  EnviWriter& operator=(const EnviWriter&) = delete;

  /// Appends one BIL line: pixels * bands samples, band-major (line[b * pixels + p]).
  void append_line(std::span<const std::uint16_t> bil_line);
  /// Replaces the metadata the final header will carry (e.g. a pixel size along the scan known
  /// only once the lines are in); checked as in the constructor. Before finish() only.
  void set_metadata(EnviMetadata metadata);
  /// Flushes the data and writes the header with the final line count. Idempotent.
  void finish();

  std::int64_t lines() const { return lines_; }
  int pixels() const { return pixels_; }
  int bands() const { return bands_; }
  const std::string& raw_path() const { return raw_path_; }
  const std::string& header_path() const { return header_path_; }

 private:
  /// The whole header through a temporary file and a rename; padded: the count's field at fixed
  /// width, kept open for update_line_count().
  void write_header(bool padded);
  void update_line_count();
  void check(const EnviMetadata& metadata) const;

  std::string raw_path_;
  std::string header_path_;
  int pixels_;
  int bands_;
  std::vector<double> wavelengths_nm_;
  std::string description_;
  EnviMetadata metadata_;
  std::ofstream raw_;
  std::int64_t lines_ = 0;
  bool finished_ = false;
  int header_fd_ = -1;                ///< the padded header, open for the count's updates
  long long count_offset_bytes_ = 0;  ///< where the count's field starts in it
};

}  // namespace lf
