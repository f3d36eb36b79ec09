#include "lf/core/focus_policy.h"

#include "lf/core/input_error.h"

namespace lf {

std::string_view to_string(FocusPolicy policy) {
  switch (policy) {
    case FocusPolicy::kNone: return "none";
    case FocusPolicy::kThesis: return "thesis";
    case FocusPolicy::kThesisCompat: return "thesis-compat";
  }
  return "none";
}

FocusPolicy parse_focus_policy(std::string_view name) {
  for (auto p : {FocusPolicy::kNone, FocusPolicy::kThesis, FocusPolicy::kThesisCompat}) {
    if (to_string(p) == name) return p;
  }
  throw InputError("unknown controller '" + std::string(name) +
                   "' (known: none, thesis, thesis-compat)");
}

}  // namespace lf
