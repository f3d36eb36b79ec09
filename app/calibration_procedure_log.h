#pragma once
// What the log folder of a calibration or of the initial focus sweep records of the procedure that
// ran, so that `linefocus replay` can build the same procedure again: its name and every value of
// its configuration, as the `procedure` section of the folder's config.yaml (after the run config,
// which describes the twin it ran on).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "lf/core/controller.h"
#include "lf/core/focus_sweep_procedure.h"
#include "lf/core/laser_offset_calibration.h"
#include "lf/core/tilt_calibration.h"
#include "lf/core/x_counts_calibration.h"
#include "lf/core/z_velocity_calibration.h"
#include "run_config.h"

namespace lf::app {

using ProcedureConfig =
    std::variant<XCountsCalibrationConfig, LaserOffsetCalibrationConfig, TiltCalibrationConfig,
                 ZVelocityCalibrationConfig, FocusSweepProcedureConfig>;

/// x-steps, laser-offset, tilt or z-velocity (the names `linefocus calibrate` knows them by), or
/// focus (the initial focus sweep of `linefocus focus`).
std::string_view procedure_name(const ProcedureConfig& config);

/// The `procedure` section appended to the log's config.yaml.
std::string procedure_config_yaml(const ProcedureConfig& config);

/// A procedure's config.yaml at path: the run config it ran with (the twin or the rig), then the
/// procedure's own section.
void write_procedure_run_config(const std::filesystem::path& path, const RunConfig& run,
                                const ProcedureConfig& config);

/// The procedure recorded in a run's config.yaml; nullopt for a scan's. Throws lf::InputError
/// "<file>:<line>: procedure.<key>: <problem>" for an unknown procedure, a missing, unknown or
/// malformed value.
std::optional<ProcedureConfig> recorded_procedure(const std::string& config_yaml_path);

/// A fresh procedure as configured.
std::unique_ptr<Controller> make_procedure(const ProcedureConfig& config);

}  // namespace lf::app
