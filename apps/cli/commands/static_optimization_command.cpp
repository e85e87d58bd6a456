// `capkit static-optimization --model FILE --motion FILE [--lowpass HZ] [--exponent 2]
// [--passive-forces include|exclude] --out DIR`: muscle activations minimising Σ aᵖ that produce the
// inverse dynamics of the motion (rigid tendons, force–length–velocity, passive forces included
// unless excluded as OpenSim's StaticOptimization does), DIR/<model>_StaticOptimization_force.sto
// and _activation.sto (columns by muscle). An infeasible frame is reported on stderr (time,
// coordinate, shortfall) and in the files' header, its row is nan, and the run goes on.
#include <iostream>

#include "capkit/multibody/inverse_dynamics.hpp"
#include "capkit/musculoskeletal/static_optimization.hpp"
#include "cli/command.hpp"
#include "cli/output/motion_files.hpp"

namespace capkit::cli {

void static_optimization_options(CommandLine& line) {
  motion_options(line, line.keep(MotionArguments{}), MotionCommand::static_optimization);
}

int static_optimization(const std::vector<std::string>& args) {
  const MotionArguments a = parse_motion_arguments("static-optimization", args, MotionCommand::static_optimization);
  const LoadedMotion loaded = load_motion(a);
  musculoskeletal::require_muscles(loaded.evaluator.model(),
                                   "static optimization shares the joint torques of the motion among its muscles");
  const multibody::MotionKinematics k = kinematics_of(loaded, a);
  const Eigen::MatrixXd tau = multibody::inverse_dynamics(loaded.evaluator, k);
  musculoskeletal::StaticOptimizationOptions options;
  options.solver.exponent = a.exponent;
  options.passive_forces = a.passive_forces;
  const musculoskeletal::MotionStaticOptimization so =
      musculoskeletal::static_optimization(loaded.evaluator, k, tau, options);
  std::vector<std::string> header;
  for (const musculoskeletal::Shortfall& s : so.infeasible) {
    std::cerr << "infeasible: frame " << s.frame + 1 << ", time " << s.time << " s: the muscles fall short of "
              << s.coordinate << " by " << s.shortfall << "\n";
    header.push_back("infeasible frame at time " + std::to_string(s.time) + ": " + s.coordinate + " short by " +
                     std::to_string(s.shortfall));
  }
  const std::string& model = loaded.evaluator.model().name;
  for (const auto& [what, values] : {std::pair{"force", &so.force}, std::pair{"activation", &so.activation}}) {
    const std::string suffix = std::string("StaticOptimization_") + what;
    std::cout << "wrote " << write_result(a, model, suffix, result_table("Static Optimization", so.time, so.muscles,
                                                                         *values, header)).string()
              << "\n";
  }
  std::cout << so.time.size() << " frames, " << so.iterations << " Ipopt iterations";
  if (!so.infeasible.empty()) std::cout << "; infeasible frames marked nan (see stderr)";
  std::cout << "\n";
  return 0;
}

}  // namespace capkit::cli
