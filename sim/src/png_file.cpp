#include "lf/sim/png_file.h"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "lf/log/atomic_file.h"

namespace lf::sim {

void write_png_file(const cv::Mat& image, const std::string& path) {
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, bytes);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot encode PNG: " + e.what());
  }
  if (!ok) throw std::runtime_error(path + ": cannot encode PNG");
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace lf::sim
