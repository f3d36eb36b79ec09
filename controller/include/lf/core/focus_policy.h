#pragma once
#include <span>
#include <string>
#include <string_view>

namespace lf {

/// How the controller refocuses during the scan. All policies run the same pre-run.
enum class FocusPolicy {
  kNone,            ///< never moves Z during the scan (the thesis's "no focusing" run)
  kThesis,          ///< the thesis method with correct arithmetic
  kThesisCompat,    ///< bit-faithful to the thesis code (section 7.8.1), defects included
  kPlanned,         ///< plans the Z trajectory over the surface mapped ahead (planned_refocus.h)
  kPauseAndAdjust,  ///< planned, and stops X before a change Z cannot follow while scanning
  /// Z moves only as asked by ZRequest inputs (lf/io/samples.h): the oracles' runs in sim, whose
  /// driver reads the true surface. Not a policy a user picks, so not in all_focus_policies().
  kOracleDriven,
};

/// Every policy, in the order help texts and error messages list them.
std::span<const FocusPolicy> all_focus_policies();
std::string_view to_string(FocusPolicy policy);
/// Throws lf::InputError naming the known policies for an unknown name.
FocusPolicy parse_focus_policy(std::string_view name);
/// parse_focus_policy, and also kOracleDriven: for a run's recorded configuration.
FocusPolicy parse_recorded_focus_policy(std::string_view name);

}  // namespace lf
