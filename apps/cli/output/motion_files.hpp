#pragma once
/// What the motion commands (muscle-analysis, inverse-dynamics, static-optimization) share: their
/// options, the model and motion they read (the motion's warnings on stderr), and the OpenSim
/// Storage files they write as DIR/<model>_<what>.sto (OpenSim's names).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "capkit/multibody/motion_kinematics.hpp"
#include "capkit/multibody/storage.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "cli/command_line.hpp"

namespace capkit::cli {

struct MotionArguments {
  std::filesystem::path model, motion, out;
  std::optional<double> lowpass;  ///< --lowpass HZ
  double exponent = 2.0;          ///< --exponent P (static-optimization)
  bool passive_forces = true;     ///< --passive-forces include|exclude (static-optimization)
};

/// The motion commands' options.
enum class MotionCommand {
  muscle_analysis,      ///< --model FILE --motion FILE --out DIR
  inverse_dynamics,     ///< and --lowpass HZ
  static_optimization,  ///< and --lowpass HZ, --exponent P, --passive-forces include|exclude
};

/// Declares the options of `command` with `a` their targets.
void motion_options(CommandLine& line, MotionArguments& a, MotionCommand command);

/// Parses the arguments after the command's name (`name`). @throws UsageError for unknown or
/// missing options and bad values.
[[nodiscard]] MotionArguments parse_motion_arguments(const std::string& name, const std::vector<std::string>& args,
                                                     MotionCommand command);

/// The model's evaluator and its motion; prints the motion report's warnings to stderr.
struct LoadedMotion {
  musculoskeletal::Evaluator evaluator;
  multibody::Motion motion;
};
[[nodiscard]] LoadedMotion load_motion(const MotionArguments& a);

/// The motion's q, q̇, q̈, low-pass filtered at --lowpass HZ when given (OpenSim's filter, order 3).
[[nodiscard]] multibody::MotionKinematics kinematics_of(const LoadedMotion& loaded, const MotionArguments& a);

/// A table of `columns` (frames × labels) against `time`, named as OpenSim's tools name theirs.
[[nodiscard]] multibody::Storage result_table(const std::string& name, const Eigen::VectorXd& time,
                                              const std::vector<std::string>& labels, const Eigen::MatrixXd& columns,
                                              const std::vector<std::string>& header = {});

/// Writes DIR/<model>_<suffix>.sto (DIR created if needed) and returns its path.
std::filesystem::path write_result(const MotionArguments& a, const std::string& model_name, const std::string& suffix,
                                   const multibody::Storage& table);

}  // namespace capkit::cli
