#include "lf/core/focus_policy.h"

#include "lf/core/input_error.h"

namespace lf {

std::string_view to_string(FocusPolicy policy) {
  switch (policy) {
    case FocusPolicy::kNone: return "none";
    case FocusPolicy::kThesis: return "thesis";
    case FocusPolicy::kThesisCompat: return "thesis-compat";
    case FocusPolicy::kPlanned: return "planned";
    case FocusPolicy::kPauseAndAdjust: return "pause-and-adjust";
    case FocusPolicy::kOracleDriven: return "oracle-driven";
  }
  return "none";
}

std::span<const FocusPolicy> all_focus_policies() {
  static constexpr FocusPolicy kAll[] = {FocusPolicy::kNone, FocusPolicy::kThesis,
                                         FocusPolicy::kThesisCompat, FocusPolicy::kPlanned,
                                         FocusPolicy::kPauseAndAdjust};
  return kAll;
}

FocusPolicy parse_focus_policy(std::string_view name) {
  std::string known;
  for (auto p : all_focus_policies()) {
    if (to_string(p) == name) return p;
    known += (known.empty() ? "" : ", ") + std::string(to_string(p));
  }
  throw InputError("unknown controller '" + std::string(name) + "' (known: " + known + ")");
}

FocusPolicy parse_recorded_focus_policy(std::string_view name) {
  if (name == to_string(FocusPolicy::kOracleDriven)) return FocusPolicy::kOracleDriven;
  return parse_focus_policy(name);
}

}  // namespace lf
