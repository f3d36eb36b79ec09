#include "lf/log/envi_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace lf {
namespace {

// The raw file is the samples' in-memory bytes; ENVI "byte order = 0" promises little-endian.
static_assert(std::endian::native == std::endian::little,
              "EnviWriter writes memory order as byte order 0 (little-endian); add a byte swap");

// Wide enough for any int64 line count.
constexpr int kCountFieldWidth = 19;

// Shortest text that parses back to the same double, so wavelengths round-trip exactly.
std::string exact_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Braces delimit the value in ENVI; a stray one would end the description early. A field is one
// line: a line break would start another.
std::string header_safe(std::string text) {
  for (char& c : text) {
    if (c == '{') c = '(';
    if (c == '}') c = ')';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

std::string number_list(const std::vector<double>& values) {
  std::string text = "{";
  for (std::size_t b = 0; b < values.size(); ++b) {
    text += (b == 0 ? "" : ", ") + exact_text(values[b]);
  }
  return text + "}";
}

}  // namespace

EnviWriter::EnviWriter(const std::string& path_without_ext, int pixels, int bands,
                       std::vector<double> wavelengths_nm, std::string description,
                       EnviMetadata metadata)
    : raw_path_(path_without_ext + ".raw"),
      header_path_(path_without_ext + ".hdr"),
      pixels_(pixels),
      bands_(bands),
      wavelengths_nm_(std::move(wavelengths_nm)),
      description_(header_safe(std::move(description))),
      metadata_(std::move(metadata)) {
  if (pixels_ <= 0 || bands_ <= 0) {
    throw std::invalid_argument("EnviWriter " + raw_path_ + ": pixels and bands must be > 0");
  }
  if (wavelengths_nm_.size() != static_cast<std::size_t>(bands_)) {
    throw std::invalid_argument("EnviWriter " + raw_path_ + ": " +
                                std::to_string(wavelengths_nm_.size()) + " wavelengths for " +
                                std::to_string(bands_) + " bands");
  }
  check(metadata_);
  raw_.open(raw_path_, std::ios::binary | std::ios::trunc);
  if (!raw_) throw std::runtime_error("cannot create " + raw_path_);
  write_header(true);
}

EnviWriter::~EnviWriter() {
  try {
    finish();
  } catch (...) {
    // Nothing sensible to do during unwinding; the header still describes a prefix.
  }
  if (header_fd_ >= 0) ::close(header_fd_);
}

void EnviWriter::check(const EnviMetadata& metadata) const {
  if (!metadata.fwhm_nm.empty() && metadata.fwhm_nm.size() != static_cast<std::size_t>(bands_)) {
    throw std::invalid_argument("EnviWriter " + raw_path_ + ": " +
                                std::to_string(metadata.fwhm_nm.size()) + " fwhm values for " +
                                std::to_string(bands_) + " bands");
  }
  if (metadata.default_bands) {
    for (const int b : *metadata.default_bands) {
      if (b < 0 || b >= bands_) {
        throw std::invalid_argument("EnviWriter " + raw_path_ + ": default band " +
                                    std::to_string(b) + " outside 0.." +
                                    std::to_string(bands_ - 1));
      }
    }
  }
  for (const auto& [key, value] : metadata.fields) {
    if (key.empty() || key.find_first_of("={}\n\r") != std::string::npos) {
      throw std::invalid_argument("EnviWriter " + raw_path_ + ": bad header key '" + key + "'");
    }
  }
}

void EnviWriter::set_metadata(EnviMetadata metadata) {
  if (finished_) throw std::logic_error("EnviWriter " + raw_path_ + ": metadata after finish()");
  check(metadata);
  metadata_ = std::move(metadata);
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
  // Data first: the header must never claim lines the raw file does not hold yet. The flush hands
  // the bytes to the system, where a killed process no longer loses them.
  raw_.flush();
  if (!raw_) throw std::runtime_error("write failed: " + raw_path_);
  update_line_count();
}

void EnviWriter::update_line_count() {
  char field[kCountFieldWidth + 1];
  std::snprintf(field, sizeof field, "%-*lld", kCountFieldWidth, static_cast<long long>(lines_));
  if (::pwrite(header_fd_, field, kCountFieldWidth, static_cast<off_t>(count_offset_bytes_)) !=
      kCountFieldWidth) {
    throw std::runtime_error("write failed: " + header_path_ + ": " + std::strerror(errno));
  }
}

void EnviWriter::finish() {
  if (finished_) return;
  finished_ = true;
  raw_.flush();
  raw_.close();
  if (raw_.fail()) throw std::runtime_error("write failed: " + raw_path_);
  write_header(false);
}

void EnviWriter::write_header(bool padded) {
  // Written beside the header and renamed over it: a crash mid-write leaves the previous header,
  // never a truncated one (rename is atomic on POSIX file systems).
  const std::string tmp_path = header_path_ + ".tmp";
  // The count comes right after "ENVI" and the width, so its field lies in the first disk sector
  // (a sector is written whole or not at all), whatever the description's length.
  std::string text = "ENVI\nsamples = " + std::to_string(pixels_) + "\nlines = ";
  const std::size_t count_offset = text.size();
  char count[kCountFieldWidth + 1];
  if (padded) {
    std::snprintf(count, sizeof count, "%-*lld", kCountFieldWidth, static_cast<long long>(lines_));
  } else {
    std::snprintf(count, sizeof count, "%lld", static_cast<long long>(lines_));
  }
  text += count;
  text += "\nbands = " + std::to_string(bands_) + "\n";
  text +=
      "header offset = 0\n"
      "file type = ENVI Standard\n"
      "data type = 12\n"
      "interleave = bil\n"
      "byte order = 0\n";
  text += "description = {" + description_ + "}\n";
  text += "wavelength units = Nanometers\nwavelength = " + number_list(wavelengths_nm_) + "\n";
  if (!metadata_.fwhm_nm.empty()) text += "fwhm = " + number_list(metadata_.fwhm_nm) + "\n";
  if (metadata_.default_bands) {
    // ENVI numbers bands from 1 in this field.
    const auto& b = *metadata_.default_bands;
    text += "default bands = {" + std::to_string(b[0] + 1) + ", " + std::to_string(b[1] + 1) +
            ", " + std::to_string(b[2] + 1) + "}\n";
  }
  if (metadata_.pixel_size_m) {
    text += "pixel size = {" + exact_text(metadata_.pixel_size_m->first) + ", " +
            exact_text(metadata_.pixel_size_m->second) + ", units=Meters}\n";
  }
  for (const auto& [key, value] : metadata_.fields) {
    text += key + " = " + header_safe(value) + "\n";
  }
  {
    std::ofstream out(tmp_path, std::ios::trunc | std::ios::binary);
    if (!out) throw std::runtime_error("cannot create " + tmp_path);
    out << text;
    out.close();
    if (out.fail()) throw std::runtime_error("write failed: " + tmp_path);
  }
  if (header_fd_ >= 0) {
    ::close(header_fd_);
    header_fd_ = -1;
  }
  std::error_code error;
  std::filesystem::rename(tmp_path, header_path_, error);
  if (error) {
    throw std::runtime_error("cannot write " + header_path_ + ": " + error.message());
  }
  if (padded) {
    count_offset_bytes_ = static_cast<long long>(count_offset);
    header_fd_ = ::open(header_path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (header_fd_ < 0) {
      throw std::runtime_error("cannot open " + header_path_ + ": " + std::strerror(errno));
    }
  }
}

}  // namespace lf
