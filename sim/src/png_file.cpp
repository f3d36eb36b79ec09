#include "lf/sim/png_file.h"

#include <spng.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string_view>

#include "lf/log/atomic_file.h"

namespace lf::sim {
namespace {

struct ContextFree {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using Context = std::unique_ptr<spng_ctx, ContextFree>;

[[noreturn]] void fail(const std::string& path, const std::string& what, int spng_error) {
  throw std::runtime_error(path + ": " + what + " (" + spng_strerror(spng_error) + ")");
}

/// The image's samples as libspng takes them (SPNG_FMT_PNG): RGB order, 16-bit samples in the
/// host's byte order (libspng writes them big-endian, as PNG stores them).
std::vector<unsigned char> png_samples(const cv::Mat& image) {
  const int channels = image.channels();
  const bool wide = image.depth() == CV_16U;
  const std::size_t bytes = wide ? 2 : 1;
  std::vector<unsigned char> out(static_cast<std::size_t>(image.rows) *
                                 static_cast<std::size_t>(image.cols) *
                                 static_cast<std::size_t>(channels) * bytes);
  std::size_t at = 0;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      for (int k = 0; k < channels; ++k) {
        const int from = channels == 3 ? 2 - k : k;  // BGR -> RGB
        if (wide) {
          const std::uint16_t v = image.ptr<std::uint16_t>(r)[c * channels + from];
          std::memcpy(&out[at], &v, 2);
          at += 2;
        } else {
          out[at++] = image.ptr<unsigned char>(r)[c * channels + from];
        }
      }
    }
  }
  return out;
}

}  // namespace

void write_png_file(const cv::Mat& image, const std::string& path) {
  const int channels = image.channels();
  if (image.empty() || (image.depth() != CV_8U && image.depth() != CV_16U) ||
      (channels != 1 && channels != 3)) {
    throw std::runtime_error(path + ": cannot encode PNG: expected an 8- or 16-bit image of 1 or "
                             "3 channels");
  }
  const std::vector<unsigned char> samples = png_samples(image);
  Context ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) throw std::runtime_error(path + ": cannot encode PNG: out of memory");
  int err = spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  spng_ihdr ihdr{};
  ihdr.width = static_cast<std::uint32_t>(image.cols);
  ihdr.height = static_cast<std::uint32_t>(image.rows);
  ihdr.bit_depth = image.depth() == CV_16U ? 16 : 8;
  ihdr.color_type = channels == 3 ? SPNG_COLOR_TYPE_TRUECOLOR : SPNG_COLOR_TYPE_GRAYSCALE;
  if (!err) err = spng_set_ihdr(ctx.get(), &ihdr);
  if (!err) {
    err = spng_encode_image(ctx.get(), samples.data(), samples.size(), SPNG_FMT_PNG,
                            SPNG_ENCODE_FINALIZE);
  }
  if (err) fail(path, "cannot encode PNG", err);
  std::size_t size = 0;
  void* png = spng_get_png_buffer(ctx.get(), &size, &err);
  if (!png) fail(path, "cannot encode PNG", err);
  const std::unique_ptr<void, decltype(&std::free)> owned(png, &std::free);
  write_file_atomically(path, std::string_view(static_cast<const char*>(png), size));
}

GrayPng read_gray_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  Context ctx(spng_ctx_new(0));
  if (!ctx) throw std::runtime_error(path + ": cannot decode PNG: out of memory");
  int err = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size());
  spng_ihdr ihdr{};
  if (!err) err = spng_get_ihdr(ctx.get(), &ihdr);
  if (err) fail(path, "not a readable PNG", err);
  if (ihdr.color_type != SPNG_COLOR_TYPE_GRAYSCALE || (ihdr.bit_depth != 8 && ihdr.bit_depth != 16)) {
    throw std::runtime_error(path + ": a PNG of colour type " + std::to_string(ihdr.color_type) +
                             " and " + std::to_string(ihdr.bit_depth) +
                             " bits per sample: expected a single-channel 8- or 16-bit image");
  }
  std::size_t size = 0;
  err = spng_decoded_image_size(ctx.get(), SPNG_FMT_PNG, &size);
  std::vector<unsigned char> raw(size);
  if (!err) err = spng_decode_image(ctx.get(), raw.data(), raw.size(), SPNG_FMT_PNG, 0);
  if (err) fail(path, "cannot decode PNG", err);
  GrayPng out{ihdr.width, ihdr.height, ihdr.bit_depth, {}};
  const std::size_t n = static_cast<std::size_t>(ihdr.width) * ihdr.height;
  out.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // SPNG_FMT_PNG gives 16-bit samples in the host's byte order.
    if (ihdr.bit_depth == 16) {
      std::memcpy(&out.samples[i], &raw[2 * i], 2);
    } else {
      out.samples[i] = raw[i];
    }
  }
  return out;
}

}  // namespace lf::sim
