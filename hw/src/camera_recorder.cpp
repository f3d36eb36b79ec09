#include "lf/hw/camera_recorder.h"

#include <chrono>
#include <stdexcept>
#include <utility>

#include "lf/hw/cube_line_times.h"

namespace lf::hw {
namespace {

// How long one grab may block: bounds how late a stop command is noticed.
constexpr Duration kGrabSlice = std::chrono::milliseconds(50);

}  // namespace

CameraRecorder::CameraRecorder(LineSource& source, EnviWriter& cube, CubeLineTimesJournal& journal,
                               std::function<Time()> now)
    : source_(source), cube_(cube), journal_(journal), now_(std::move(now)) {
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

void CameraRecorder::append(const CameraLine& line) {
  const RecordedLine recorded{line.frame_id, line.camera_time_ns, now_()};
  // The journal's row first, flushed, then the line and the header's count: the journal covers
  // every line the cube says it has at any moment (a row beyond the count is dropped on reading).
  journal_.append(recorded);
  journal_.flush();
  cube_.append_line(line.bil);
  std::lock_guard lock(mutex_);
  ++stats_.lines;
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
    journal_.flush();
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(mutex_);
      stats_.error = e.what();
    }
    // The first error is the one worth reporting; the camera or the disk is already unusable.
    try {
      source_.stop();
    } catch (const std::exception&) {
    }
    try {
      journal_.flush();  // the stamps of what the cube holds, if the disk still takes them
    } catch (const std::exception&) {
    }
  }
}

}  // namespace lf::hw
