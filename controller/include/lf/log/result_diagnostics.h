#pragma once
// How an Output's typed results (lf/io/run_results.h) appear in the event log: as diagnostics
// after the output's own, the pre-run's "prerun" record first, then "done" or "fault" with the
// reason as its text. These are the records a log has always held, so logs read the same; the
// reader turns them back into the typed results, and only the ones written this way.
#include <vector>

#include "lf/io/events.h"

namespace lf {

/// The diagnostics the log writes for output's typed results, in the order it writes them.
std::vector<Diagnostic> result_diagnostics(const Output& output);

/// For an output read back from a log: moves the trailing diagnostics result_diagnostics would
/// have written into output.prerun and output.end. input_t: the time of the record's input, the
/// time the pre-run's record refers to. Anything else stays a diagnostic.
void take_result_diagnostics(Output& output, Time input_t);

}  // namespace lf
