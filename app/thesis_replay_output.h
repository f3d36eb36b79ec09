#pragma once
// The thesis-log replay as people read it (a table on stdout) and as programs read it
// (replay.yaml).
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "thesis_replay.h"

namespace lf::app {

void print_thesis_replay(std::ostream& out, const std::string& source,
                         const std::vector<ThesisRunReplay>& runs, const ThesisReplayParams& params,
                         const std::optional<JointFit>& joint);

std::string thesis_replay_yaml(const std::string& source, const std::vector<ThesisRunReplay>& runs,
                               const ThesisReplayParams& params,
                               const std::optional<JointFit>& joint);

}  // namespace lf::app
