#pragma once
// A GenICam camera (GigE Vision, USB3 Vision) through Aravis 0.8, as a LineSource. Built only
// with LF_WITH_ARAVIS (CMake finds aravis-0.8 through pkg-config).
//
// Convention (push-broom hyperspectral, one frame = one scan line): Width = spatial pixels,
// Height = spectral bands (the region keeps the camera's offsets, which on hyperspectral cameras
// select the calibrated spectral window); Mono16 is copied as is, Mono8 is widened to uint16 without scaling. A line-scan camera that delivers several lines per
// frame is not this layout and is not supported.
//
// "Fake_<serial>" opens Aravis's in-process simulated camera (the Fake interface is enabled for
// it); any other id is passed to arv_camera_new, an empty id opens the first camera found.
#include <memory>
#include <optional>
#include <string>

#include "lf/hw/line_source.h"

namespace lf::hw {

enum class CameraPixelFormat : std::uint8_t { kMono8 = 0, kMono16 = 1 };

struct AravisCameraConfig {
  std::string device_id;  ///< e.g. "Fake_1", "Specim-FX10e-123456"; empty: the first camera
  int pixels = 0;         ///< frame width; 0 keeps the camera's
  int bands = 0;          ///< frame height; 0 keeps the camera's
  CameraPixelFormat pixel_format = CameraPixelFormat::kMono16;
  std::optional<double> line_rate_hz;  ///< AcquisitionFrameRate (one frame per line)
  std::optional<double> exposure_us;
  int buffers = 32;  ///< frames the stream can hold before the camera must drop one
};

class AravisLineCamera final : public LineSource {
 public:
  /// Opens and configures the camera. Throws std::runtime_error naming the device and Aravis's
  /// reason when it cannot be opened or refuses a setting.
  explicit AravisLineCamera(const AravisCameraConfig& config);
  ~AravisLineCamera() override;
  AravisLineCamera(const AravisLineCamera&) = delete;
  AravisLineCamera& operator=(const AravisLineCamera&) = delete;

  int pixels() const override;
  int bands() const override;
  void start() override;
  void stop() override;
  GrabStatus grab(Duration timeout, CameraLine& out) override;

  /// The camera's vendor and model as it reports them, for the run record.
  std::string description() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace lf::hw
