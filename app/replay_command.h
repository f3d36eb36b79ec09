#pragma once
#include "cli_app.h"

namespace lf::app {

/// `linefocus replay`: a run folder or a thesis log, open loop.
/// Adds it to root; its run returns the exit code, throws lf::InputError on bad usage or input.
Command add_replay_command(CLI::App& root);

}  // namespace lf::app
