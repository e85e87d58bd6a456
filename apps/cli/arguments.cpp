#include "cli/arguments.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <sstream>

#include "cli/command.hpp"

namespace capkit::cli {

std::vector<double> parse_numbers(const std::string& option, const std::string& text) {
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    std::size_t used = 0;
    try {
      values.push_back(std::stod(token, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size()) throw UsageError(option + ": '" + token + "' is not a number");
  }
  return values;
}

Eigen::VectorXd parse_vector(const std::string& option, const std::string& text, Eigen::Index count) {
  std::vector<double> v = parse_numbers(option, text);
  if (count >= 0 && static_cast<Eigen::Index>(v.size()) != count)
    throw UsageError(option + " takes " + std::to_string(count) + " numbers, got " + std::to_string(v.size()));
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::Matrix3d parse_rotation(const std::string& option, const std::string& text) {
  const Eigen::VectorXd v = parse_vector(option, text, 9);
  Eigen::Matrix3d R;
  R << v(0), v(1), v(2), v(3), v(4), v(5), v(6), v(7), v(8);
  if (!(R.transpose() * R).isIdentity(1e-6) || R.determinant() < 0)
    throw UsageError(option + ": is not a rotation matrix (9 numbers row by row, orthonormal, determinant +1)");
  return R;
}

std::vector<int> parse_task_axes(const std::string& text) {
  const std::string expected = "expected ground axis names x, y, z separated by commas (e.g. x,y)";
  if (text.find_first_not_of(" \t") == std::string::npos) throw UsageError("--task-axes: is empty; " + expected);
  std::vector<int> axes;
  for (std::size_t begin = 0, end = 0; end != std::string::npos; begin = end + 1) {
    end = text.find(',', begin);
    std::string item = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty()) throw UsageError("--task-axes: '" + text + "' has an empty axis name; " + expected);
    if (item != "x" && item != "y" && item != "z")
      throw UsageError("--task-axes: unknown axis '" + item + "'; " + expected);
    const int axis = item[0] - 'x';
    if (std::find(axes.begin(), axes.end(), axis) != axes.end())
      throw UsageError("--task-axes: axis '" + item + "' is given twice");
    axes.push_back(axis);
  }
  return axes;
}

void model_option(CommandLine& line, std::filesystem::path& model, const std::string& value_name,
                  const std::string& help) {
  line.path("--model", value_name, help, model).required();
}

CommandLine::Declared out_option(CommandLine& line, std::filesystem::path& out, const std::string& value_name,
                                 const std::string& help, bool required) {
  CommandLine::Declared declared = line.path("--out", value_name, help, out);
  if (required) declared.required();
  return declared;
}

void posture_options(CommandLine& line, std::string& posture, std::optional<Eigen::VectorXd>& q,
                     const std::string& whose) {
  const std::string the = whose.empty() ? "the" : whose;
  line.text("--posture", "NAME", "a named posture of " + the + " model (default: the coordinates' defaults)", posture);
  line.option("--q", "\"v1 v2 ...\"",
              the + " independent coordinates, rad (rotational) or m (translational), in model order; outside a "
              "coordinate's range it is refused (or clamped with a warning where the model marks the coordinate "
              "clamped)",
              [&q](const std::string& value) { q = parse_vector("--q", value); })
      .excludes("--posture", "give --posture or --q, not both");
}

void frame_option(CommandLine& line, std::string& frame, const std::string& whose) {
  line.text("--frame", "NAME", whose + (whose.empty() ? "end-effector" : " end-effector") +
                                   " body, frame or marker (default: the model's end_effector)", frame);
}

void task_axes_option(CommandLine& line, std::optional<std::vector<int>>& task_axes, const std::string& help) {
  line.option("--task-axes", "x,y,z", help,
              [&task_axes](const std::string& value) { task_axes = parse_task_axes(value); });
}

void gravity_option(CommandLine& line, bool& gravity, const std::string& help) {
  line.option("--gravity", "on|off", help, [&gravity](const std::string& value) {
    if (value != "on" && value != "off") throw UsageError("--gravity takes on or off, got '" + value + "'");
    gravity = value == "on";
  });
}

void robot_chain_options(CommandLine& line, std::string& base_link, std::string& tip_link,
                         Eigen::Vector3d& tool_offset) {
  line.text("--base", "LINK", "the robot's base link (default: the URDF's root)", base_link);
  line.text("--tip", "LINK", "the robot's tip link (default: the only leaf below the base)", tip_link);
  line.option("--tool", "\"x y z\"", "the robot's tool point in the tip link frame, m (default 0 0 0)",
              [&tool_offset](const std::string& value) { tool_offset = parse_vector("--tool", value, 3); });
}

void lowpass_option(CommandLine& line, std::optional<double>& lowpass, const std::string& help) {
  line.option("--lowpass", "HZ", help, [&lowpass](const std::string& value) {
    lowpass = parse_vector("--lowpass", value, 1)(0);
    if (!(*lowpass > 0.0)) throw UsageError("--lowpass: expected a cut-off frequency > 0 Hz");
  });
}

}  // namespace capkit::cli
