#pragma once
// A push-broom camera seen as a source of scan lines. One frame is one line: the frame's width is
// the spatial pixels and its height the spectral bands (the layout of area-sensor hyperspectral
// cameras such as Specim FX or Resonon Pika, docs/protocols.md §5.1), so a frame in
// row-major order is already one BIL line: bil[band * pixels + pixel].
#include <cstdint>
#include <vector>

#include "lf/io/time.h"

namespace lf::hw {

/// One received frame.
struct CameraLine {
  std::uint64_t frame_id = 0;      ///< the camera's counter (GigE Vision: 16 bit, 0 skipped)
  std::uint64_t camera_time_ns = 0;  ///< the camera's own timestamp (its clock, not ours)
  std::vector<std::uint16_t> bil;  ///< pixels * bands samples, band-major
};

enum class GrabStatus : std::uint8_t {
  kLine = 0,      ///< `out` holds a new line
  kTimeout = 1,   ///< nothing arrived in time
  kBadFrame = 2,  ///< a frame arrived incomplete or damaged and was dropped
};

class LineSource {
 public:
  virtual ~LineSource() = default;
  virtual int pixels() const = 0;
  virtual int bands() const = 0;
  virtual void start() = 0;
  virtual void stop() = 0;
  /// Waits at most `timeout` for the next frame. Throws std::runtime_error when the camera is
  /// gone or sends frames of another size than configured.
  virtual GrabStatus grab(Duration timeout, CameraLine& out) = 0;
};

}  // namespace lf::hw
