#pragma once
// Reads an ENVI cube back for the hw tests, by hand (the header's key = value lines, the raw
// file as uint16 little-endian), so the checks do not go through the writer's own code.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace lf::hw::test {

inline std::map<std::string, std::string> read_envi_header(const std::filesystem::path& hdr) {
  std::map<std::string, std::string> keys;
  std::ifstream in(hdr);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) keys[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return keys;
}

inline std::vector<std::uint16_t> read_envi_raw(const std::filesystem::path& raw) {
  std::ifstream in(raw, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  std::vector<std::uint16_t> samples(bytes.size() / 2);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i] = static_cast<std::uint16_t>(bytes[2 * i] | (bytes[2 * i + 1] << 8));
  }
  return samples;
}

}  // namespace lf::hw::test
