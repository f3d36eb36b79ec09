#pragma once
// The pre-run as the thesis code computes it (section 7.8.1, docs/thesis-method.md), defects
// included: Z counts per mm from the readings on the way down only, an invalid reading taken as
// 0 mm (steps_per_mm.h), the blind area and laser offset in whole mm and counts per mm (defect
// 8), the X speed from the nominal tick period times the ticks counted (defect 3), and the scan
// move sent 400000 counts away.
#include "lf/core/prerun.h"
#include "lf/core/steps_per_mm.h"

namespace lf {

class ThesisCompatPreRun final : public PreRun {
 public:
  using PreRun::PreRun;

 private:
  std::int64_t blind_area_counts() const override;
  void add_z_reading(const ScanObservation& obs, bool down) override;
  std::size_t fit_z_counts_per_laser_mm() override;
  std::optional<double> reference_reading(const ScanObservation& obs) const override;
  double x_counts_per_s(const ScanObservation& obs) const override;
  std::int64_t scan_target_counts(const ScanObservation& obs) const override;

  ThesisCompatCalibrationList pairs_;
};

}  // namespace lf
