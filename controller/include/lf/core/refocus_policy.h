#pragma once
// The scanning phase of a focus policy: store laser samples as Z targets, decide when and where
// to move Z. The pre-run and the scan's start and end belong to ScanController.
#include <cstdint>

#include "lf/core/scan_observation.h"
#include "lf/io/events.h"

namespace lf {

class RefocusPolicy {
 public:
  /// prerun: as it stands when the reference is taken; what the pre-run measures after that
  /// arrives through scan_started().
  explicit RefocusPolicy(const PreRunResult& prerun) : prerun_(prerun) {}
  virtual ~RefocusPolicy() = default;
  /// The pre-run is over and the scan move starts: the X speed it measured on the way to the
  /// start, and where the scan move goes.
  void scan_started(double x_counts_per_s, std::int64_t x_scan_target_counts) {
    prerun_.x_counts_per_s = x_counts_per_s;
    prerun_.x_scan_target_counts = x_scan_target_counts;
  }
  /// A laser sample taken while the spot is over not-yet-scanned ground (the blind area in the
  /// pre-run, or any tick in the scan). Positions are those reported at the same tick.
  virtual void add_sample(const ScanObservation& obs) = 0;
  /// Called every scanning tick before add_sample; may append commands and diagnostics.
  virtual void refocus(const ScanObservation& obs, Output& out) = 0;

 protected:
  PreRunResult prerun_;
};

}  // namespace lf
