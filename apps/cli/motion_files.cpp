// Options, inputs and outputs of the motion commands (motion_files.hpp).
#include "cli/motion_files.hpp"

#include <iostream>

#include "capkit/musculoskeletal/model_yaml.hpp"
#include "cli/arguments.hpp"

namespace capkit::cli {

MotionArguments parse_motion_arguments(const std::vector<std::string>& args, bool lowpass, bool static_optimization) {
  MotionArguments a;
  for_each_option(args, [&](const std::string& key, const std::string& value) {
    if (key == "--model") a.model = value;
    else if (key == "--motion") a.motion = value;
    else if (key == "--out") a.out = value;
    else if (lowpass && key == "--lowpass") a.lowpass = parse_vector("--lowpass", value, 1)(0);
    else if (static_optimization && key == "--exponent") a.exponent = parse_vector("--exponent", value, 1)(0);
    else if (static_optimization && key == "--passive-forces") {
      if (value != "include" && value != "exclude")
        throw UsageError("--passive-forces: expected 'include' or 'exclude', got '" + value + "'");
      a.passive_forces = value == "include";
    }
    else throw UsageError("unknown option '" + key + "'");
  });
  if (a.model.empty()) throw UsageError("--model is required");
  if (a.motion.empty()) throw UsageError("--motion is required");
  if (a.out.empty()) throw UsageError("--out is required");
  if (a.lowpass && !(*a.lowpass > 0.0)) throw UsageError("--lowpass: expected a cut-off frequency > 0 Hz");
  if (!(a.exponent >= 1.0)) throw UsageError("--exponent: expected an exponent >= 1");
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
