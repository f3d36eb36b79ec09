#pragma once
// The scanning phase of a focus policy: store laser samples as Z targets, decide when and where
// to move Z. The pre-run and the scan's start and end belong to ScanController.
#include "lf/core/scan_observation.h"
#include "lf/io/events.h"

namespace lf {

class RefocusPolicy {
 public:
  virtual ~RefocusPolicy() = default;
  /// A laser sample taken while the spot is over not-yet-scanned ground (the blind area in the
  /// pre-run, or any tick in the scan). Positions are those reported at the same tick.
  virtual void add_sample(const ScanObservation& obs) = 0;
  /// Called every scanning tick before add_sample; may append commands and diagnostics.
  virtual void refocus(const ScanObservation& obs, Output& out) = 0;
};

}  // namespace lf
