#include "lf/hw/aravis_line_camera.h"

#include <arv.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace lf::hw {
namespace {

// GenICam PFNC Mono16 is little-endian; the copy below is a plain memcpy.
static_assert(std::endian::native == std::endian::little,
              "AravisLineCamera copies Mono16 in memory order; add a byte swap");

[[noreturn]] void fail(const std::string& device, const std::string& what, GError* error) {
  const std::string reason = error ? error->message : "no reason given";
  if (error) g_error_free(error);
  throw std::runtime_error("camera " + device + ": " + what + ": " + reason);
}

void check(GError* error, const std::string& device, const std::string& what) {
  if (error) fail(device, what, error);
}

ArvPixelFormat to_arv(CameraPixelFormat format) {
  return format == CameraPixelFormat::kMono8 ? ARV_PIXEL_FORMAT_MONO_8 : ARV_PIXEL_FORMAT_MONO_16;
}

// Gives a popped buffer back to the stream whatever happens to its frame.
struct Requeue {
  ArvStream* stream;
  ArvBuffer* buffer;
  ~Requeue() { arv_stream_push_buffer(stream, buffer); }
};

}  // namespace

struct AravisLineCamera::State {
  std::string name;
  ArvCamera* camera = nullptr;
  ArvStream* stream = nullptr;
  int pixels = 0;
  int bands = 0;
  CameraPixelFormat format = CameraPixelFormat::kMono16;
  bool acquiring = false;

  ~State() {
    if (acquiring) arv_camera_stop_acquisition(camera, nullptr);
    if (stream) g_object_unref(stream);  // frees the buffers it holds
    if (camera) g_object_unref(camera);
  }
};

AravisLineCamera::AravisLineCamera(const AravisCameraConfig& config)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.name = config.device_id.empty() ? "(first camera found)" : config.device_id;
  s.format = config.pixel_format;
  if (config.buffers < 2) throw std::invalid_argument("camera " + s.name + ": buffers must be >= 2");
  // Aravis keeps its simulated camera behind an interface that is off by default.
  if (config.device_id.rfind("Fake", 0) == 0) arv_enable_interface("Fake");

  GError* error = nullptr;
  s.camera = arv_camera_new(config.device_id.empty() ? nullptr : config.device_id.c_str(), &error);
  if (!s.camera) fail(s.name, "cannot open", error);

  gint x = 0, y = 0, width = 0, height = 0;
  arv_camera_get_region(s.camera, &x, &y, &width, &height, &error);
  check(error, s.name, "reading the region");
  if (config.pixels > 0 || config.bands > 0) {
    // The offsets stay as the camera has them: on hyperspectral cameras they select the
    // calibrated spectral window, set with the vendor's tool.
    const gint want_w = config.pixels > 0 ? config.pixels : width;
    const gint want_h = config.bands > 0 ? config.bands : height;
    arv_camera_set_region(s.camera, x, y, want_w, want_h, &error);
    check(error, s.name, "setting the region to " + std::to_string(want_w) + " x " +
                             std::to_string(want_h));
    arv_camera_get_region(s.camera, &x, &y, &width, &height, &error);
    check(error, s.name, "reading the region");
    if (width != want_w || height != want_h) {
      // Cameras round the region to their increments; a silently different cube is worse.
      throw std::runtime_error("camera " + s.name + ": asked for " + std::to_string(want_w) +
                               " pixels x " + std::to_string(want_h) + " bands, it gives " +
                               std::to_string(width) + " x " + std::to_string(height));
    }
  }
  s.pixels = width;
  s.bands = height;

  arv_camera_set_pixel_format(s.camera, to_arv(config.pixel_format), &error);
  check(error, s.name, config.pixel_format == CameraPixelFormat::kMono8 ? "setting Mono8"
                                                                        : "setting Mono16");
  if (config.line_rate_hz) {
    arv_camera_set_frame_rate(s.camera, *config.line_rate_hz, &error);
    check(error, s.name, "setting the line rate (AcquisitionFrameRate)");
  }
  if (config.exposure_us) {
    arv_camera_set_exposure_time(s.camera, *config.exposure_us, &error);
    check(error, s.name, "setting the exposure time");
  }
  arv_camera_set_acquisition_mode(s.camera, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
  check(error, s.name, "setting continuous acquisition");

  const guint payload = arv_camera_get_payload(s.camera, &error);
  check(error, s.name, "reading the payload size");
  s.stream = arv_camera_create_stream(s.camera, nullptr, nullptr, &error);
  if (!s.stream) fail(s.name, "cannot create a stream", error);
  for (int i = 0; i < config.buffers; ++i) {
    arv_stream_push_buffer(s.stream, arv_buffer_new(payload, nullptr));
  }
}

AravisLineCamera::~AravisLineCamera() = default;

int AravisLineCamera::pixels() const { return state_->pixels; }
int AravisLineCamera::bands() const { return state_->bands; }

void AravisLineCamera::start() {
  State& s = *state_;
  if (s.acquiring) return;
  GError* error = nullptr;
  arv_camera_start_acquisition(s.camera, &error);
  check(error, s.name, "starting acquisition");
  s.acquiring = true;
}

void AravisLineCamera::stop() {
  State& s = *state_;
  if (!s.acquiring) return;
  s.acquiring = false;
  GError* error = nullptr;
  arv_camera_stop_acquisition(s.camera, &error);
  check(error, s.name, "stopping acquisition");
}

GrabStatus AravisLineCamera::grab(Duration timeout, CameraLine& out) {
  State& s = *state_;
  const auto timeout_us = std::chrono::duration_cast<std::chrono::microseconds>(timeout).count();
  ArvBuffer* buffer = timeout_us > 0
                          ? arv_stream_timeout_pop_buffer(s.stream, static_cast<guint64>(timeout_us))
                          : arv_stream_try_pop_buffer(s.stream);
  if (!buffer) return GrabStatus::kTimeout;
  const Requeue requeue{s.stream, buffer};
  if (arv_buffer_get_status(buffer) != ARV_BUFFER_STATUS_SUCCESS) return GrabStatus::kBadFrame;

  const gint width = arv_buffer_get_image_width(buffer);
  const gint height = arv_buffer_get_image_height(buffer);
  const ArvPixelFormat format = arv_buffer_get_image_pixel_format(buffer);
  if (width != s.pixels || height != s.bands || format != to_arv(s.format)) {
    // Someone changed the camera behind our back (another program, a vendor tool).
    throw std::runtime_error("camera " + s.name + ": frame is " + std::to_string(width) + " x " +
                             std::to_string(height) + " pixel format 0x" +
                             std::to_string(static_cast<unsigned>(format)) + ", configured " +
                             std::to_string(s.pixels) + " x " + std::to_string(s.bands));
  }
  gint x_padding = 0, y_padding = 0;
  arv_buffer_get_image_padding(buffer, &x_padding, &y_padding);
  const std::size_t bytes_per_sample = s.format == CameraPixelFormat::kMono8 ? 1 : 2;
  const std::size_t row_bytes = static_cast<std::size_t>(s.pixels) * bytes_per_sample;
  const std::size_t stride = row_bytes + static_cast<std::size_t>(std::max(x_padding, 0));
  std::size_t size = 0;
  const auto* data = static_cast<const std::uint8_t*>(arv_buffer_get_image_data(buffer, &size));
  if (!data || size < stride * static_cast<std::size_t>(s.bands - 1) + row_bytes) {
    return GrabStatus::kBadFrame;
  }

  out.frame_id = arv_buffer_get_frame_id(buffer);
  out.camera_time_ns = arv_buffer_get_timestamp(buffer);
  out.bil.resize(static_cast<std::size_t>(s.pixels) * static_cast<std::size_t>(s.bands));
  for (int band = 0; band < s.bands; ++band) {
    const std::uint8_t* row = data + stride * static_cast<std::size_t>(band);
    std::uint16_t* dst = out.bil.data() + static_cast<std::size_t>(band) * s.pixels;
    if (bytes_per_sample == 2) {
      std::memcpy(dst, row, row_bytes);
    } else {
      std::copy(row, row + s.pixels, dst);  // Mono8 widened, not scaled
    }
  }
  return GrabStatus::kLine;
}

std::string AravisLineCamera::description() const {
  GError* error = nullptr;
  const char* vendor = arv_camera_get_vendor_name(state_->camera, &error);
  if (error) g_clear_error(&error);
  const char* model = arv_camera_get_model_name(state_->camera, &error);
  if (error) g_clear_error(&error);
  return std::string(vendor ? vendor : "?") + " " + (model ? model : "?");
}

}  // namespace lf::hw
