// `capkit strongest-posture --model FILE --direction "x y z" [--fix COORD=VALUE]... [--bounds
// COORD=MIN:MAX]... [--weakest] [--starts N] [--singularity-margin M] [--tolerance T] [--frame NAME]
// --out DIR`: the posture within the ranges in which the hand pushes hardest (or, --weakest, least)
// along the direction, gravity included (musculoskeletal/strongest_posture.hpp), written as
//   DIR/result.json  {"format": "capkit-strongest-posture/1", "model", "frame", "direction",
//                     "weakest", "singularity_margin_m", "optima": [{"force_N", "q": {coordinate:
//                     value}, "hand_force_N", "smallest_singular_value_m", "active_muscles",
//                     "start", "iterations", "converged", "status"}...] best first, "skipped"}
//   DIR/picture.svg  the arm in the best posture with its force polytope (with gravity)
// and the best force, posture and active muscles on stdout.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "capkit/musculoskeletal/human_capacity.hpp"
#include "capkit/musculoskeletal/model_file.hpp"
#include "capkit/musculoskeletal/strongest_posture.hpp"
#include "cli/arguments.hpp"
#include "cli/command.hpp"
#include "cli/human_posture.hpp"
#include "cli/output/atomic_file.hpp"
#include "cli/pictures/picture_output.hpp"

namespace capkit::cli {
namespace {

namespace msk = capkit::musculoskeletal;
using nlohmann::json;

struct Arguments {
  std::filesystem::path model, out;
  std::string frame;
  std::optional<Eigen::Vector3d> direction;
  msk::StrongestPostureOptions options;
};

// "NAME=VALUE" → (NAME, VALUE text). @throws UsageError naming the option.
std::pair<std::string, std::string> assignment(const std::string& option, const std::string& text, const char* form) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw UsageError(option + " takes " + form + ", got '" + text + "'");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

void declare(CommandLine& line, Arguments& a) {
  model_option(line, a.model, "FILE.yaml|.osim", "the musculoskeletal model");
  line.option("--direction", "\"x y z\"", "the task direction in ground (normalised), e.g. \"1 0 0\" forward",
              [&a](const std::string& value) {
                const Eigen::VectorXd d = parse_vector("--direction", value, 3);
                if (!(d.norm() > 0)) throw UsageError("--direction must not be zero");
                a.direction = Eigen::Vector3d(d);
              })
      .required();
  line.option("--fix", "COORD=VALUE", "hold a coordinate at a value (rad or m); repeatable",
              [&a](const std::string& value) {
                const auto [name, number] = assignment("--fix", value, "COORD=VALUE");
                a.options.fixed[name] = parse_vector("--fix", number, 1)(0);
              },
              true);
  line.option("--bounds", "COORD=MIN:MAX", "narrow a coordinate's range (rad or m); repeatable",
              [&a](const std::string& value) {
                const auto [name, range] = assignment("--bounds", value, "COORD=MIN:MAX");
                const std::size_t colon = range.find(':');
                if (colon == std::string::npos) throw UsageError("--bounds takes COORD=MIN:MAX, got '" + value + "'");
                a.options.bounds[name] = {parse_vector("--bounds", range.substr(0, colon), 1)(0),
                                          parse_vector("--bounds", range.substr(colon + 1), 1)(0)};
              },
              true);
  line.flag("--weakest", "the posture where the hand force along the direction is smallest instead",
            a.options.weakest);
  line.option("--starts", "N", "Ipopt starts: the default posture, then random ones (seed 1), 1 <= N <= 1000 (default 8)",
              [&a](const std::string& value) {
                const Eigen::VectorXd n = parse_vector("--starts", value, 1);
                if (!(n(0) >= 1) || n(0) != std::floor(n(0)) || n(0) > 1000)
                  throw UsageError("--starts takes a whole number from 1 to 1000");
                a.options.starts = static_cast<int>(n(0));
              });
  line.option("--singularity-margin", "M",
              "keep the hand's smallest singular value at least M m per radian, away from the postures where the "
              "skeleton bears the force (default 0.1; 0: no margin)",
              [&a](const std::string& value) {
                const Eigen::VectorXd m = parse_vector("--singularity-margin", value, 1);
                if (!(m(0) >= 0)) throw UsageError("--singularity-margin takes a number >= 0 (m)");
                a.options.singularity_margin = m(0);
              });
  line.option("--tolerance", "T", "Ipopt's tolerance on its scaled optimality error (default 1e-6)",
              [&a](const std::string& value) {
                const Eigen::VectorXd t = parse_vector("--tolerance", value, 1);
                if (!(t(0) > 0)) throw UsageError("--tolerance takes a number > 0");
                a.options.tolerance = t(0);
              });
  frame_option(line, a.frame);
  out_option(line, a.out, "DIR", "writes DIR/result.json and DIR/picture.svg");
}

json optimum_json(const msk::PostureOptimum& o, const std::vector<std::string>& coordinates) {
  json q = json::object();
  for (std::size_t i = 0; i < coordinates.size(); ++i) q[coordinates[i]] = o.q(static_cast<Eigen::Index>(i));
  return {{"force_N", o.force.force},
          {"q", q},
          {"hand_force_N", {o.force.hand_force(0), o.force.hand_force(1), o.force.hand_force(2)}},
          {"smallest_singular_value_m", o.force.smallest_singular_value},
          {"active_muscles", o.active_muscles},
          {"start", o.start},
          {"iterations", o.iterations},
          {"converged", o.converged},
          {"status", o.status}};
}

}  // namespace

void strongest_posture_options(CommandLine& line) { declare(line, line.keep(Arguments{})); }

int strongest_posture(const std::vector<std::string>& args) {
  Arguments a;
  CommandLine line("strongest-posture");
  declare(line, a);
  line.parse(args);
  const msk::Evaluator evaluator(msk::load_model(a.model));
  const multibody::EndEffectorChoice end_effector = multibody::end_effector_or_default(evaluator.model(), a.frame);
  const msk::StrongestPosture s = msk::strongest_posture(evaluator, {end_effector.frame}, *a.direction, a.options);
  const std::vector<std::string>& names = evaluator.coordinate_names();
  json optima = json::array();
  for (const msk::PostureOptimum& o : s.optima) optima.push_back(optimum_json(o, names));
  const json result = {{"format", "capkit-strongest-posture/1"},
                       {"model", {{"file", a.model.string()}, {"name", evaluator.model().name}}},
                       {"frame", end_effector.frame},
                       {"direction", {s.direction(0), s.direction(1), s.direction(2)}},
                       {"weakest", a.options.weakest},
                       {"singularity_margin_m", a.options.singularity_margin},
                       {"optima", optima},
                       {"skipped", s.skipped}};
  std::filesystem::create_directories(a.out);
  write_file_atomically(a.out / "result.json", result.dump(2) + "\n");

  const msk::PostureOptimum& best = s.best();
  msk::HumanCapacityOptions force_only;
  force_only.compute = {true, false, false, false, false, false};
  const HumanPosture posture{best.q, a.options.weakest ? "weakest" : "strongest", end_effector.frame,
                             frame_note(end_effector)};
  arm_picture(human_picture(evaluator, posture,
                            msk::human_capacity(evaluator, best.q, {end_effector.frame}, force_only)))
      .write(a.out / "picture.svg");

  std::ostringstream q;
  q << std::setprecision(4);
  for (std::size_t i = 0; i < names.size(); ++i) q << (i ? ", " : "") << names[i] << " " << best.q(static_cast<Eigen::Index>(i));
  std::cout << (a.options.weakest ? "weakest" : "strongest") << " posture along (" << s.direction.transpose()
            << ") for " << frame_note(end_effector) << ": " << std::fixed << std::setprecision(1) << best.force.force
            << " N (every muscle at full activation, gravity included)\n  at " << q.str()
            << " (rad or m)\n  hand's smallest singular value " << std::setprecision(3)
            << best.force.smallest_singular_value << " m (margin " << a.options.singularity_margin << ")\n  "
            << best.active_muscles.size() << " active muscles; " << s.optima.size() << " distinct local optima from "
            << a.options.starts << " starts; Ipopt " << best.status << "\n";
  for (const std::string& k : s.skipped) std::cout << "  " << k << "\n";
  std::cout << "wrote " << (a.out / "result.json").string() << "\nwrote " << (a.out / "picture.svg").string() << "\n";
  return 0;
}

}  // namespace capkit::cli
