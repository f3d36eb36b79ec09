#pragma once
// The observations of the thesis the twin must reproduce (docs/fidelity.md, F1-F10 without F3,
// which replay checks on the real logs, and F11, which the passive tests check). Each check runs
// the matching scene in thesis-compat mode (and the other modes the observation names), measures
// the simulated figure the way the thesis measured its own, and says whether it lies within the
// tolerance. Shared by tests/fidelity and `linefocus fidelity`.
#include <functional>
#include <string>
#include <vector>

namespace lf::sim {

struct FidelityRow {
  std::string id;           ///< "F1"
  std::string observation;  ///< what the thesis saw
  std::string thesis;       ///< the thesis's figure and the tolerance
  std::string simulated;    ///< what the twin gives
  bool within = false;
};

using FidelityCheck = FidelityRow (*)(const std::string& scenes_dir);

FidelityRow check_f1_prerun_steps_per_mm(const std::string& scenes_dir);
FidelityRow check_f2_refocus_spacing(const std::string& scenes_dir);
FidelityRow check_f4_prerun_x_speed(const std::string& scenes_dir);
FidelityRow check_f5_laser_offset(const std::string& scenes_dir);
FidelityRow check_f6_stripes_ripple(const std::string& scenes_dir);
FidelityRow check_f7_glare(const std::string& scenes_dir);
FidelityRow check_f8_vibration(const std::string& scenes_dir);
FidelityRow check_f9_arm_tracking(const std::string& scenes_dir);
FidelityRow check_f10_stone(const std::string& scenes_dir);

/// Every check in order.
const std::vector<FidelityCheck>& fidelity_checks();

}  // namespace lf::sim
