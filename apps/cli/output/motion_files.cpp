// Options, inputs and outputs of the motion commands (motion_files.hpp).
#include "cli/output/motion_files.hpp"

#include <iostream>

#include "capkit/musculoskeletal/model_yaml.hpp"
#include "cli/arguments.hpp"
#include "cli/command.hpp"

namespace capkit::cli {

void motion_options(CommandLine& line, MotionArguments& a, MotionCommand command) {
  model_option(line, a.model, "FILE", "a musculoskeletal model (.yaml, or .osim)");
  line.path("--motion", "FILE.mot|.sto",
            "the motion: an OpenSim .mot or .sto table, columns by coordinate name or 4.x state path "
            "(/jointset/J/C/value); degrees when its header says inDegrees=yes; missing coordinates at their default "
            "(with a warning)",
            a.motion)
      .required();
  if (command != MotionCommand::muscle_analysis)
    lowpass_option(line, a.lowpass,
                   "low-pass filter the coordinates first, cut-off in Hz > 0 (OpenSim's zero-lag 3rd-order Butterworth "
                   "after its padding; default: no filter)");
  if (command == MotionCommand::static_optimization) {
    line.option("--exponent", "P", "minimise the sum of activations to the power P >= 1 (default 2)",
                [&a](const std::string& value) {
                  a.exponent = parse_vector("--exponent", value, 1)(0);
                  if (!(a.exponent >= 1.0)) throw UsageError("--exponent: expected an exponent >= 1");
                });
    line.option("--passive-forces", "include|exclude",
                "whether the muscles' passive forces act in the torque balance (default include; exclude is OpenSim's "
                "StaticOptimization, whose results it matches)",
                [&a](const std::string& value) {
                  if (value != "include" && value != "exclude")
                    throw UsageError("--passive-forces: expected 'include' or 'exclude', got '" + value + "'");
                  a.passive_forces = value == "include";
                });
  }
  const char* written = command == MotionCommand::muscle_analysis
                            ? "writes DIR/<model>_Length.sto and DIR/<model>_MomentArm_<coordinate>.sto for every "
                              "independent coordinate a muscle crosses (one column per muscle, m)"
                        : command == MotionCommand::inverse_dynamics
                            ? "writes DIR/<model>_InverseDynamics.sto: <coordinate>_moment (N m) or _force (N) per "
                              "independent coordinate, one row per frame"
                            : "writes DIR/<model>_StaticOptimization_force.sto (N) and _activation.sto, one column per "
                              "muscle; an infeasible frame is reported on stderr and its row is nan";
  out_option(line, a.out, "DIR", written);
}

MotionArguments parse_motion_arguments(const std::string& name, const std::vector<std::string>& args,
                                       MotionCommand command) {
  MotionArguments a;
  CommandLine line(name);
  motion_options(line, a, command);
  line.parse(args);
  return a;
}

LoadedMotion load_motion(const MotionArguments& a) {
  musculoskeletal::Evaluator evaluator(musculoskeletal::load_model(a.model));
  multibody::Motion motion = multibody::read_motion(a.motion, evaluator.model());
  for (const std::string& w : motion.report.warnings(evaluator.model()))
    std::cerr << "warning: " << a.motion.string() << ": " << w << "\n";
  return {std::move(evaluator), std::move(motion)};
}

multibody::MotionKinematics kinematics_of(const LoadedMotion& loaded, const MotionArguments& a) {
  multibody::MotionKinematicsOptions options;
  options.lowpass = a.lowpass.has_value();
  if (a.lowpass) options.filter.cutoff = *a.lowpass;
  return multibody::motion_kinematics(loaded.motion, options);
}

multibody::Storage result_table(const std::string& name, const Eigen::VectorXd& time,
                                const std::vector<std::string>& labels, const Eigen::MatrixXd& columns,
                                const std::vector<std::string>& header) {
  multibody::Storage s;
  s.name = name;
  s.header = header;
  s.labels = {"time"};
  s.labels.insert(s.labels.end(), labels.begin(), labels.end());
  s.time = time;
  s.data = columns;
  return s;
}

std::filesystem::path write_result(const MotionArguments& a, const std::string& model_name, const std::string& suffix,
                                   const multibody::Storage& table) {
  std::filesystem::create_directories(a.out);
  const std::string stem = model_name.empty() ? a.model.stem().string() : model_name;
  const std::filesystem::path path = a.out / (stem + "_" + suffix + ".sto");
  multibody::write_storage(path, table);
  return path;
}

}  // namespace capkit::cli
