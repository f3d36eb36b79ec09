#include "lf/log/result_diagnostics.h"

#include <bit>
#include <cstdint>
#include <string_view>
#include <utility>

namespace lf {
namespace {

constexpr std::string_view kPreRunName = "prerun";
constexpr std::string_view kDoneName = "done";
constexpr std::string_view kFaultName = "fault";

Diagnostic prerun_diagnostic(const PreRunSummary& p) {
  Diagnostic d = make_diagnostic(std::string(kPreRunName), p.t,
                                 {{"z_steps_per_mm", p.z_counts_per_laser_mm},
                                  {"z_steps_per_mm_stderr", p.z_counts_per_laser_mm_stderr},
                                  {"x_counts_per_s", p.x_counts_per_s},
                                  {"reference_distance_mm", p.reference_distance_mm}});
  if (p.reference_footprint_bias_mm) {
    d.values.emplace_back("reference_footprint_bias_mm", *p.reference_footprint_bias_mm);
  }
  return d;
}

Diagnostic end_diagnostic(const RunEnd& end) {
  Diagnostic d;
  d.name = end.kind == RunEnd::Kind::kFault ? kFaultName : kDoneName;
  d.text = end.reason;
  return d;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

std::optional<RunEnd> as_end(const Diagnostic& logged) {
  if (!logged.values.empty()) return std::nullopt;
  static constexpr std::pair<std::string_view, RunEnd::Kind> kEnds[] = {
      {kDoneName, RunEnd::Kind::kDone}, {kFaultName, RunEnd::Kind::kFault}};
  for (const auto& [name, kind] : kEnds) {
    if (name == logged.name) return RunEnd{kind, logged.text};
  }
  return std::nullopt;
}

/// The summary logged was written from, if writing it gives logged back bit for bit.
std::optional<PreRunSummary> as_prerun(const Diagnostic& logged, Time input_t) {
  const auto& v = logged.values;
  if (logged.name != kPreRunName || !logged.text.empty() || v.size() < 5 || v.size() > 6) {
    return std::nullopt;
  }
  PreRunSummary p{input_t, v[1].second, v[2].second, v[3].second, v[4].second, std::nullopt};
  if (v.size() == 6) p.reference_footprint_bias_mm = v[5].second;
  // The values are copied, so the keys and the time are all that can differ.
  const Diagnostic written = prerun_diagnostic(p);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (written.values[i].first != v[i].first) return std::nullopt;
  }
  if (!same_bits(written.values[0].second, v[0].second)) return std::nullopt;
  return p;
}

}  // namespace

std::vector<Diagnostic> result_diagnostics(const Output& output) {
  std::vector<Diagnostic> out;
  if (output.prerun) out.push_back(prerun_diagnostic(*output.prerun));
  if (output.end) out.push_back(end_diagnostic(*output.end));
  return out;
}

void take_result_diagnostics(Output& output, Time input_t) {
  auto& ds = output.diagnostics;
  if (!ds.empty()) {
    if (auto end = as_end(ds.back())) {
      output.end = std::move(end);
      ds.pop_back();
    }
  }
  if (!ds.empty()) {
    if (auto prerun = as_prerun(ds.back(), input_t)) {
      output.prerun = prerun;
      ds.pop_back();
    }
  }
}

}  // namespace lf
