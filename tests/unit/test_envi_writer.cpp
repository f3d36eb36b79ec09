// ENVI cube writer: the raw bytes and the header are parsed here by hand, not by our code.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lf/log/envi_writer.h"
#include "scratch_dir.h"

namespace lf {
namespace {

namespace fs = std::filesystem;

std::vector<unsigned char> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

// key -> value for "key = value" lines; braces are kept in the value.
std::map<std::string, std::string> parse_header(const fs::path& path, std::string* first_line) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  *first_line = line;
  std::map<std::string, std::string> out;
  while (std::getline(in, line)) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}

std::vector<double> parse_list(std::string braced) {
  EXPECT_EQ(braced.front(), '{');
  EXPECT_EQ(braced.back(), '}');
  std::replace(braced.begin(), braced.end(), ',', ' ');
  std::istringstream in(braced.substr(1, braced.size() - 2));
  std::vector<double> out;
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

constexpr int kPixels = 5;
constexpr int kBands = 3;

// Sample value that encodes where it sits: line, band, pixel.
std::vector<std::uint16_t> coded_line(int line) {
  std::vector<std::uint16_t> out(kPixels * kBands);
  for (int b = 0; b < kBands; ++b) {
    for (int p = 0; p < kPixels; ++p) {
      // Above 255 so both bytes carry information and a byte swap would show.
      out[b * kPixels + p] = static_cast<std::uint16_t>(1000 * line + 300 + 10 * b + p);
    }
  }
  return out;
}

TEST(EnviWriter, ThreeLinesRoundTripByHand) {
  const test::ScratchDir dir("envi_three");
  const std::vector<double> wavelengths = {450.5, 550.25, 1000.0 / 3.0};
  {
    EnviWriter writer((dir / "cube").string(), kPixels, kBands, wavelengths, "test {cube}");
    for (int l = 0; l < 3; ++l) writer.append_line(coded_line(l));
    writer.finish();
  }
  const auto raw = read_bytes(dir / "cube.raw");
  ASSERT_EQ(raw.size(), 3u * kPixels * kBands * 2);
  std::size_t i = 0;
  for (int l = 0; l < 3; ++l) {
    for (int b = 0; b < kBands; ++b) {
      for (int p = 0; p < kPixels; ++p, i += 2) {
        const unsigned value = raw[i] | (raw[i + 1] << 8);  // little-endian
        EXPECT_EQ(value, 1000u * l + 300u + 10u * b + p) << l << " " << b << " " << p;
      }
    }
  }
  std::string first;
  auto header = parse_header(dir / "cube.hdr", &first);
  EXPECT_EQ(first, "ENVI");
  EXPECT_EQ(header["samples"], "5");
  EXPECT_EQ(header["lines"], "3");
  EXPECT_EQ(header["bands"], "3");
  EXPECT_EQ(header["header offset"], "0");
  EXPECT_EQ(header["file type"], "ENVI Standard");
  EXPECT_EQ(header["data type"], "12");
  EXPECT_EQ(header["interleave"], "bil");
  EXPECT_EQ(header["byte order"], "0");
  EXPECT_EQ(header["wavelength units"], "Nanometers");
  EXPECT_EQ(header["description"], "{test (cube)}");
  // Exact round trip, 1000/3 included.
  EXPECT_EQ(parse_list(header["wavelength"]), wavelengths);
  EXPECT_FALSE(fs::exists(dir / "cube.hdr.tmp"));
}

std::int64_t header_lines(const fs::path& hdr) {
  std::string first;
  return std::stoll(parse_header(hdr, &first)["lines"]);
}

TEST(EnviWriter, DestroyedMidwayLeavesAConsistentCube) {
  const test::ScratchDir dir("envi_destroyed");
  {
    EnviWriter writer((dir / "cube").string(), kPixels, kBands, {1, 2, 3}, "");
    for (int l = 0; l < 70; ++l) writer.append_line(coded_line(l));
    // No finish(): the destructor must do it.
  }
  EXPECT_EQ(header_lines(dir / "cube.hdr"), 70);
  EXPECT_EQ(fs::file_size(dir / "cube.raw"), 70u * kPixels * kBands * 2);
}

TEST(EnviWriterDeathTest, CrashLeavesAReadablePrefix) {
  const test::ScratchDir dir("envi_crash");
  const std::string base = (dir / "cube").string();
  // The child dies without unwinding (no destructor, no buffer flush), like a crash.
  EXPECT_EXIT(
      {
        EnviWriter writer(base, kPixels, kBands, {1, 2, 3}, "");
        for (int l = 0; l < 70; ++l) writer.append_line(coded_line(l));
        std::_Exit(3);
      },
      ::testing::ExitedWithCode(3), "");
  // The header's count is updated after every line: it names all 70, and the raw file holds
  // exactly them (each line reached the system before its count).
  EXPECT_EQ(header_lines(dir / "cube.hdr"), 70);
  EXPECT_EQ(fs::file_size(dir / "cube.raw"), 70u * kPixels * kBands * 2);
  // ...and the prefix is the right data: first sample of line 69.
  const auto raw = read_bytes(dir / "cube.raw");
  const std::size_t at = 69u * kPixels * kBands * 2;
  EXPECT_EQ(raw[at] | (raw[at + 1] << 8), (69 * 1000 + 300) % 65536);  // as coded, in 16 bits
}

TEST(EnviWriter, ErrorsNameThePath) {
  const test::ScratchDir dir("envi_errors");
  const std::string missing = (dir / "no_such_dir" / "cube").string();
  try {
    EnviWriter writer(missing, kPixels, kBands, {1, 2, 3}, "");
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EnviWriter writer((dir / "cube").string(), kPixels, kBands, {1, 2, 3}, "");
  std::vector<std::uint16_t> wrong(kPixels * kBands - 1);
  EXPECT_THROW(writer.append_line(wrong), std::invalid_argument);
  EXPECT_THROW(
      {
        EnviWriter bad((dir / "x").string(), kPixels, kBands, {1, 2}, "");
      },
      std::invalid_argument);
  writer.finish();
  EXPECT_THROW(writer.append_line(coded_line(0)), std::logic_error);
}

TEST(EnviWriter, MetadataFieldsAsTheEnviFormatSpellsThem) {
  const test::ScratchDir dir("envi_metadata");
  EnviMetadata m;
  m.fwhm_nm = {100.0, 99.75, 0.5};
  m.default_bands = std::array<int, 3>{2, 1, 0};  // 0-based here
  m.pixel_size_m = std::pair{5.5e-05, 6.25e-05};
  m.fields = {{"linefocus scene", "lego"}, {"linefocus note", "a {braced}\nvalue"}};
  {
    EnviWriter writer((dir / "cube").string(), kPixels, kBands, {450, 550, 650}, "d", m);
    writer.append_line(coded_line(0));
    // Set before finish: the final header carries the new along-track size.
    m.pixel_size_m->second = 7.5e-05;
    writer.set_metadata(m);
    writer.finish();
    EXPECT_THROW(writer.set_metadata(m), std::logic_error);
  }
  std::string first;
  const auto h = parse_header(dir / "cube.hdr", &first);
  EXPECT_EQ(parse_list(h.at("fwhm")), (std::vector<double>{100.0, 99.75, 0.5}));
  // ENVI numbers bands from 1 in `default bands`.
  EXPECT_EQ(h.at("default bands"), "{3, 2, 1}");
  EXPECT_EQ(h.at("pixel size"), "{5.5e-05, 7.5e-05, units=Meters}");
  EXPECT_EQ(h.at("linefocus scene"), "lego");
  // A value stays on its line and inside the ENVI braces it does not own.
  EXPECT_EQ(h.at("linefocus note"), "a (braced) value");
  EXPECT_EQ(h.at("lines"), "1");
}

TEST(EnviWriter, MetadataThatDoesNotFitTheCubeIsRefused) {
  const test::ScratchDir dir("envi_metadata_bad");
  const std::string path = (dir / "cube").string();
  EnviMetadata two_widths;
  two_widths.fwhm_nm = {1.0, 2.0};
  EXPECT_THROW(EnviWriter(path, kPixels, kBands, {1, 2, 3}, "", two_widths),
               std::invalid_argument);
  EnviMetadata band_three;
  band_three.default_bands = std::array<int, 3>{3, 1, 0};  // 0-based: 3 is past the last band
  EXPECT_THROW(EnviWriter(path, kPixels, kBands, {1, 2, 3}, "", band_three),
               std::invalid_argument);
  EnviMetadata bad_key;
  bad_key.fields = {{"a = b", "c"}};
  EXPECT_THROW(EnviWriter(path, kPixels, kBands, {1, 2, 3}, "", bad_key), std::invalid_argument);
}

}  // namespace
}  // namespace lf
