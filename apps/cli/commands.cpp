// The table of `capkit` subcommands (command.hpp), `capkit --help` and the dispatch.
#include <exception>
#include <iostream>

#include "cli/command.hpp"

namespace capkit::cli {
namespace {

const Command kCommands[] = {
    {"analyse",
     "analyse --model FILE.yaml|FILE.osim|ROBOT.urdf [--posture NAME | --q \"v1 v2 ...\"] [--frame NAME] "
     "[--task-axes x,y,z] [--base LINK --tip LINK] [--svg FILE.svg|off] [--svg-scale N_PER_M] "
     "[--meshes DIR [--mesh-format obj|stl|ply]] --out DIR",
     "evaluate a model at a posture: J, M, gravity, moment arms, muscle bounds, capacity polytopes and "
     "ellipsoids -> DIR/result.json; the arm and its force polytope in three views -> DIR/picture.svg",
     &analyse},
    {"cases", "cases DIR... [--json] [--repeat N]",
     "solve every capkit-case/1 file under DIR and compare with the reference: time, ratio, distance", &cases},
#ifdef CAPKIT_WITH_ROBOTS
    {"compare",
     "compare --human MODEL.yaml|MODEL.osim [--posture NAME | --q \"...\"] [--frame NAME] [--human-rotation \"9 numbers\"] "
     "--robot ROBOT.urdf [--robot-q \"...\"] [--base LINK --tip LINK] [--tool \"x y z\"] "
     "[--robot-rotation \"9 numbers\"] [--force \"fx fy fz\"]... [--tolerance N] [--gravity on|off] "
     "[--svg FILE.svg|off] [--svg-scale N_PER_M] [--meshes DIR [--mesh-format obj|stl|ply]] --out DIR",
     "a human arm and a robot side by side: force polytopes, their sum, maximal forces, required forces "
     "-> DIR/result.json, DIR/picture.svg",
     &compare},
#endif
    {"inverse-dynamics", "inverse-dynamics --model FILE --motion FILE.mot|.sto [--lowpass HZ] --out DIR",
     "generalised forces along a motion, gravity included -> DIR/<model>_InverseDynamics.sto", &inverse_dynamics},
    {"muscle-analysis", "muscle-analysis --model FILE --motion FILE.mot|.sto --out DIR",
     "muscle lengths and moment arms along a motion -> DIR/<model>_Length.sto, DIR/<model>_MomentArm_<coordinate>.sto",
     &muscle_analysis},
    {"plot", "plot SWEEP.csv --x COLUMN --y COLUMN --value COLUMN --out FILE.svg [--title TEXT]",
     "a heat map of a column of a table (a sweep's CSV) over two others, with a colour bar and units", &plot},
    {"solve", "solve FILE.json [--out RESULT.json]",
     "solve one capkit-case/1 problem; the result JSON (vertices, H, d, faces, affine_dimension, report) to "
     "stdout or RESULT.json",
     &solve},
    {"static-optimization",
     "static-optimization --model FILE --motion FILE.mot|.sto [--lowpass HZ] [--exponent 2] "
     "[--passive-forces include|exclude] --out DIR",
     "muscle activations minimising sum a^p that produce the inverse dynamics -> "
     "DIR/<model>_StaticOptimization_force.sto, _activation.sto",
     &static_optimization},
    {"sweep",
     "sweep --model FILE.yaml|.osim --postures FILE.csv|.mot|.sto --out FILE.csv [--metrics force,velocity,acceleration] "
     "[--tolerance T] [--threads N] [--resume] [--shard K/N] [--frame NAME] [--task-axes x,y,z] "
     "[--gravity on|off] [--q-units rad|deg]",
     "capacity metrics at every posture of a posture file -> one CSV row per posture", &sweep},
    {"sweep-merge", "sweep-merge OUT.csv SHARD.csv...",
     "join the shards of a sweep (--shard K/N) into the output one machine would have written", &sweep_merge},
    {"validate",
     "validate --model FILE.yaml [--postures FILE.csv|.mot] [--posture NAME]... [--frame NAME] [--task-axes x,y,z] "
     "[--support-directions N] [--opensim-results DIR [--lowpass HZ]] --out DIR",
     "check a model at its postures (Ipopt support of the polytopes, moment arms and gravity by finite "
     "differences, ICHM vs HPSM, model sanity) -> DIR/report.json, DIR/report.md; exit 1 when a check fails",
     &validate},
};

void print_help(std::ostream& os) {
  os << "capkit — task-space capacity of human and robot arms\n\nusage: capkit COMMAND [ARGS]\n\n"
        "commands:\n";
  for (const Command& c : kCommands) os << "  " << c.usage << "\n      " << c.summary << "\n";
  os << "\n'capkit COMMAND --help' lists the options of a command, with their units.\n";
}

const Command* find(const std::string& name) {
  for (const Command& c : kCommands)
    if (name == c.name) return &c;
  return nullptr;
}

void print_command_help(const Command& c) {
  std::cout << "usage: capkit " << c.usage << "\n\n" << c.summary << "\n";
  if (const char* options = command_help(c.name)) std::cout << "\noptions:\n" << options;
}

}  // namespace

std::vector<std::string> command_names() {
  std::vector<std::string> names;
  for (const Command& c : kCommands) names.emplace_back(c.name);
  return names;
}

int run_main(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  const Command* command = find(args[0]);
  if (!command) {
    std::cerr << "capkit: unknown command '" << args[0] << "'\n\n";
    print_help(std::cerr);
    return 2;
  }
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i] == "--help" || args[i] == "-h") {
      print_command_help(*command);
      return 0;
    }
  try {
    return command->run(std::vector<std::string>(args.begin() + 1, args.end()));
  } catch (const UsageError& e) {
    std::cerr << "capkit " << command->name << ": " << e.what() << "\nusage: capkit " << command->usage << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "capkit " << command->name << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace capkit::cli
