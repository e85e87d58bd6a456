#pragma once
/// `capkit analyse --model ROBOT.urdf …`: the URDF branch of `capkit analyse` (docs/robots.md).
///
///   capkit analyse --model ROBOT.urdf [--q "v1 v2 ..."] [--base LINK] [--tip LINK]
///                  [--tool "x y z"] [--horizon T] --out DIR
///
/// Prints a short summary and writes DIR/result.json, the capkit-analysis/1 result of a human model's
/// analysis (analysis_result.hpp, docs/analysis.schema.json) for model kind "robot": the posture
/// (`posture`: name, coordinates, q; without --q the robot's default posture), the model quantities
/// at q (`frame` the tip link, `position`, `J`, `J6`, `M`, `gravity`), the limits (`q_min`, `q_max`,
/// `dq_min`, `dq_max`, `t_min`, `t_max`; ±∞ as null), `tool_offset`, and the metrics of
/// robots::robot_capacity under the human metrics' names, plus `reachable_space` (linearised, ICHM)
/// and `nonlinear_reachable_space` (sampled).

#include <string>
#include <vector>

#include "cli/commands/analyse_arguments.hpp"

namespace capkit::cli {

/// Whether a --model argument names a URDF file (extension .urdf, any case).
[[nodiscard]] bool is_urdf_model(const std::string& path);

/// Runs the URDF branch with its parsed arguments; returns the exit code. Throws UsageError for a
/// bad --q, capkit's exceptions for bad files and postures.
int robot_analysis(const AnalyseArguments& a);

/// The same from the arguments after `analyse` (parse_analyse_arguments); @throws UsageError for a
/// bad command line.
int analyse_robot(const std::vector<std::string>& args);

}  // namespace capkit::cli
