#include "lf/hw/camera_recorder.h"

#include <chrono>
#include <stdexcept>
#include <utility>

namespace lf::hw {
namespace {

// How long one grab may block: bounds how late a stop command is noticed.
constexpr Duration kGrabSlice = std::chrono::milliseconds(50);

}  // namespace

CameraRecorder::CameraRecorder(LineSource& source, EnviWriter& cube, std::function<Time()> now)
    : source_(source), cube_(cube), now_(std::move(now)) {
  if (source.pixels() != cube.pixels() || source.bands() != cube.bands()) {
    throw std::invalid_argument("camera recorder: the camera gives " +
                                std::to_string(source.pixels()) + " pixels x " +
                                std::to_string(source.bands()) + " bands, the cube " +
                                cube.raw_path() + " expects " + std::to_string(cube.pixels()) +
                                " x " + std::to_string(cube.bands()));
  }
}

CameraRecorder::~CameraRecorder() { stop_thread(); }

void CameraRecorder::command(const CameraCommand& command, Time /*now*/) {
  if (command.kind == CameraCommand::Kind::kStop) {
    stop_thread();
    return;
  }
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

CameraRecorderStats CameraRecorder::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

std::vector<RecordedLine> CameraRecorder::recorded_lines() const {
  std::lock_guard lock(mutex_);
  return recorded_;
}

void CameraRecorder::append(const CameraLine& line) {
  const Time received = now_();
  cube_.append_line(line.bil);
  std::lock_guard lock(mutex_);
  ++stats_.lines;
  recorded_.push_back({line.frame_id, line.camera_time_ns, received});
}

void CameraRecorder::stop_thread() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void CameraRecorder::run() {
  CameraLine line;
  try {
    source_.start();
    while (!stop_) {
      const GrabStatus status = source_.grab(kGrabSlice, line);
      if (status == GrabStatus::kLine) {
        append(line);
      } else if (status == GrabStatus::kBadFrame) {
        std::lock_guard lock(mutex_);
        ++stats_.bad_frames;
      }
    }
    source_.stop();
    // Frames that arrived before the stop are part of the scan: drain them without waiting.
    while (source_.grab(Duration::zero(), line) == GrabStatus::kLine) append(line);
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(mutex_);
      stats_.error = e.what();
    }
    try {
      source_.stop();
    } catch (const std::exception&) {
      // The first error is the one worth reporting; the camera is already unusable.
    }
  }
}

}  // namespace lf::hw
