// `capkit muscle-analysis --model FILE --motion FILE --out DIR`: OpenSim's MuscleAnalysis lengths
// and moment arms along a motion, DIR/<model>_Length.sto and one DIR/<model>_MomentArm_<coordinate>.sto
// per independent coordinate some muscle crosses (columns time and one per muscle, m).
#include <iostream>

#include "capkit/musculoskeletal/muscle_analysis.hpp"
#include "cli/command.hpp"
#include "cli/output/motion_files.hpp"

namespace capkit::cli {

void muscle_analysis_options(CommandLine& line) {
  motion_options(line, line.keep(MotionArguments{}), MotionCommand::muscle_analysis);
}

int muscle_analysis(const std::vector<std::string>& args) {
  const MotionArguments a = parse_motion_arguments("muscle-analysis", args, MotionCommand::muscle_analysis);
  const LoadedMotion loaded = load_motion(a);
  musculoskeletal::require_muscles(loaded.evaluator.model(), "muscle-analysis reports its muscles' lengths and moment arms");
  const musculoskeletal::MuscleAnalysis r = musculoskeletal::muscle_analysis(loaded.evaluator, loaded.motion);
  const std::string& model = loaded.evaluator.model().name;
  std::cout << "wrote " << write_result(a, model, "Length", result_table("Length", r.time, r.muscles, r.lengths)).string()
            << "\n";
  for (std::size_t i = 0; i < r.coordinates.size(); ++i) {
    const std::string what = "MomentArm_" + r.coordinates[i];
    std::cout << "wrote " << write_result(a, model, what, result_table(what, r.time, r.muscles, r.moment_arms[i])).string()
              << "\n";
  }
  return 0;
}

}  // namespace capkit::cli
