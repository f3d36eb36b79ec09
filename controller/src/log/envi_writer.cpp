#include "lf/log/envi_writer.h"

#include <bit>
#include <charconv>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace lf {
namespace {

// The raw file is the samples' in-memory bytes; ENVI "byte order = 0" promises little-endian.
static_assert(std::endian::native == std::endian::little,
              "EnviWriter writes memory order as byte order 0 (little-endian); add a byte swap");

// Shortest text that parses back to the same double, so wavelengths round-trip exactly.
std::string exact_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Braces delimit the value in ENVI; a stray one would end the description early.
std::string header_safe(std::string text) {
  for (char& c : text) {
    if (c == '{') c = '(';
    if (c == '}') c = ')';
  }
  return text;
}

}  // namespace

EnviWriter::EnviWriter(const std::string& path_without_ext, int pixels, int bands,
                       std::vector<double> wavelengths_nm, std::string description)
    : raw_path_(path_without_ext + ".raw"),
      header_path_(path_without_ext + ".hdr"),
      pixels_(pixels),
      bands_(bands),
      wavelengths_nm_(std::move(wavelengths_nm)),
      description_(header_safe(std::move(description))) {
  if (pixels_ <= 0 || bands_ <= 0) {
    throw std::invalid_argument("EnviWriter " + raw_path_ + ": pixels and bands must be > 0");
  }
  if (wavelengths_nm_.size() != static_cast<std::size_t>(bands_)) {
    throw std::invalid_argument("EnviWriter " + raw_path_ + ": " +
                                std::to_string(wavelengths_nm_.size()) + " wavelengths for " +
                                std::to_string(bands_) + " bands");
  }
  raw_.open(raw_path_, std::ios::binary | std::ios::trunc);
  if (!raw_) throw std::runtime_error("cannot create " + raw_path_);
  write_header();
}

EnviWriter::~EnviWriter() {
  try {
    finish();
  } catch (...) {
    // Nothing sensible to do during unwinding; the last periodic header still describes a prefix.
  }
}

void EnviWriter::append_line(std::span<const std::uint16_t> bil_line) {
  if (finished_) throw std::logic_error("EnviWriter " + raw_path_ + ": append after finish()");
  const std::size_t samples = static_cast<std::size_t>(pixels_) * static_cast<std::size_t>(bands_);
  if (bil_line.size() != samples) {
    throw std::invalid_argument("EnviWriter " + raw_path_ + ": line has " +
                                std::to_string(bil_line.size()) + " samples, expected " +
                                std::to_string(samples));
  }
  raw_.write(reinterpret_cast<const char*>(bil_line.data()),
             static_cast<std::streamsize>(bil_line.size_bytes()));
  if (!raw_) throw std::runtime_error("write failed: " + raw_path_);
  ++lines_;
  if (lines_ % kHeaderEveryLines == 0) {
    // Data first: the header must never claim lines the raw file does not hold yet.
    raw_.flush();
    if (!raw_) throw std::runtime_error("write failed: " + raw_path_);
    write_header();
  }
}

void EnviWriter::finish() {
  if (finished_) return;
  finished_ = true;
  raw_.flush();
  raw_.close();
  if (raw_.fail()) throw std::runtime_error("write failed: " + raw_path_);
  write_header();
}

void EnviWriter::write_header() {
  // Written beside the header and renamed over it: a crash mid-write leaves the previous header,
  // never a truncated one (rename is atomic on POSIX file systems).
  const std::string tmp_path = header_path_ + ".tmp";
  {
    std::ofstream out(tmp_path, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + tmp_path);
    out << "ENVI\n"
        << "description = {" << description_ << "}\n"
        << "samples = " << pixels_ << "\n"
        << "lines = " << lines_ << "\n"
        << "bands = " << bands_ << "\n"
        << "header offset = 0\n"
        << "file type = ENVI Standard\n"
        << "data type = 12\n"
        << "interleave = bil\n"
        << "byte order = 0\n"
        << "wavelength units = Nanometers\n"
        << "wavelength = {";
    for (std::size_t b = 0; b < wavelengths_nm_.size(); ++b) {
      out << (b == 0 ? "" : ", ") << exact_text(wavelengths_nm_[b]);
    }
    out << "}\n";
    out.close();
    if (out.fail()) throw std::runtime_error("write failed: " + tmp_path);
  }
  std::error_code error;
  std::filesystem::rename(tmp_path, header_path_, error);
  if (error) {
    throw std::runtime_error("cannot write " + header_path_ + ": " + error.message());
  }
}

}  // namespace lf
