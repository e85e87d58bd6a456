// `capkit inverse-dynamics --model FILE --motion FILE [--lowpass HZ] --out DIR`: generalised forces
// along a motion (gravity included; q̇, q̈ from splines of q after OpenSim's low-pass filter when
// --lowpass is given) in DIR/<model>_InverseDynamics.sto, columns <coordinate>_moment (rotational,
// N·m) or <coordinate>_force (translational, N), as OpenSim's InverseDynamicsTool writes them.
#include <iostream>

#include "capkit/multibody/inverse_dynamics.hpp"
#include "cli/command.hpp"
#include "cli/output/motion_files.hpp"

namespace capkit::cli {
namespace {

std::vector<std::string> generalized_force_labels(const multibody::Evaluator& evaluator) {
  std::vector<std::string> labels;
  for (const std::string& name : evaluator.coordinate_names())
    for (const multibody::Coordinate& c : evaluator.model().coordinates)
      if (c.name == name)
        labels.push_back(name + (c.type == multibody::CoordinateType::rotational ? "_moment" : "_force"));
  return labels;
}

}  // namespace

void inverse_dynamics_options(CommandLine& line) {
  motion_options(line, line.keep(MotionArguments{}), MotionCommand::inverse_dynamics);
}

int inverse_dynamics(const std::vector<std::string>& args) {
  const MotionArguments a = parse_motion_arguments("inverse-dynamics", args, MotionCommand::inverse_dynamics);
  const LoadedMotion loaded = load_motion(a);
  const multibody::MotionKinematics k = kinematics_of(loaded, a);
  const Eigen::MatrixXd tau = multibody::inverse_dynamics(loaded.evaluator, k);
  const multibody::Storage table = result_table("Inverse Dynamics Generalized Forces", k.time,
                                                generalized_force_labels(loaded.evaluator), tau.transpose());
  std::cout << "wrote " << write_result(a, loaded.evaluator.model().name, "InverseDynamics", table).string() << "\n";
  return 0;
}

}  // namespace capkit::cli
