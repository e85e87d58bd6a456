#pragma once
/// The values of command-line options (lists of numbers, rotations, task axes) and the options
/// several commands share (--model, --out, --posture, --q, --frame, --task-axes, --gravity,
/// --lowpass), each declared here once on a command's CommandLine.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_line.hpp"

namespace capkit::cli {

/// The whitespace-separated numbers of `text`. @throws UsageError "<option>: '<token>' is not a number".
[[nodiscard]] std::vector<double> parse_numbers(const std::string& option, const std::string& text);

/// The same, as a vector of exactly `count` values (any count when count < 0).
/// @throws UsageError naming the option and the count it takes.
[[nodiscard]] Eigen::VectorXd parse_vector(const std::string& option, const std::string& text,
                                           Eigen::Index count = -1);

/// A rotation matrix from 9 numbers, row by row. @throws UsageError when it is not orthonormal with
/// determinant +1 (within 1e-6).
[[nodiscard]] Eigen::Matrix3d parse_rotation(const std::string& option, const std::string& text);

/// --task-axes: "x,y" -> {0, 1}: ground axis names x, y, z separated by commas (spaces allowed), each
/// at most once. @throws UsageError naming --task-axes for an empty list, an unknown or repeated axis.
[[nodiscard]] std::vector<int> parse_task_axes(const std::string& text);

/// --model FILE (`value_name` says which kinds, e.g. FILE.yaml|.osim), required.
void model_option(CommandLine& line, std::filesystem::path& model, const std::string& value_name,
                  const std::string& help);

/// --out DIR or FILE (`value_name`), required unless `required` is false; `help` says what is
/// written there.
CommandLine::Declared out_option(CommandLine& line, std::filesystem::path& out, const std::string& value_name,
                                 const std::string& help, bool required = true);

/// --posture NAME and --q "v1 v2 ...": a named posture, or the independent coordinates
/// (parse_vector, rad or m), of a musculoskeletal model (human_posture.hpp); one or neither. `whose`
/// names the model where a command has two ("the human's"). The robot branch of `capkit analyse`
/// takes --q for its joints. @throws UsageError "give --posture or --q, not both".
void posture_options(CommandLine& line, std::string& posture, std::optional<Eigen::VectorXd>& q,
                     const std::string& whose = "");

/// --frame NAME: the end effector (default: the model's, multibody::default_end_effector).
void frame_option(CommandLine& line, std::string& frame, const std::string& whose = "");

/// --task-axes x,y,z: the ground axes of the task space (parse_task_axes; default automatic).
void task_axes_option(CommandLine& line, std::optional<std::vector<int>>& task_axes, const std::string& help);

/// --gravity on|off: bias the sets by the gravity torques (default on; `help` says which sets).
/// @throws UsageError "--gravity takes on or off, got '<value>'".
void gravity_option(CommandLine& line, bool& gravity, const std::string& help);

/// --base LINK, --tip LINK, --tool "x y z": a robot's chain in its URDF (robots::UrdfChainOptions:
/// default the root, the only leaf below it, the tip link's origin).
/// @throws UsageError "--tool takes 3 numbers, got <n>".
void robot_chain_options(CommandLine& line, std::string& base_link, std::string& tip_link,
                         Eigen::Vector3d& tool_offset);

/// --lowpass HZ: OpenSim's low-pass filter of a motion, cut-off > 0 Hz (default none).
/// @throws UsageError "--lowpass: expected a cut-off frequency > 0 Hz".
void lowpass_option(CommandLine& line, std::optional<double>& lowpass, const std::string& help);

}  // namespace capkit::cli
