// `capkit analyse --model FILE [--posture NAME | --q "v1 v2 ..."] [--frame NAME] [--task-axes x,y,z]
// --out DIR`: evaluates a model at a posture and writes DIR/result.json, a capkit-analysis/1 result
// (analysis_result.hpp, docs/analysis.schema.json): the fields of every kind, then for a human model
// muscles, l, N, F_min, F_max, dl_min, dl_max, the task space, and the metrics of human_capacity.hpp
// (force, velocity, acceleration polytopes and ellipsoids) in that task space; plus a short
// readable summary on stdout. The task space is --task-axes, or automatic (the directions the hand
// moves along over the model's ranges: a planar model's plane, tilted or not). The frame is --frame,
// or the model's default end effector (multibody::default_end_effector, said in the summary). A
// model without muscles gets its kinematics (J, M, gravity, the task space) and every muscle set
// as a failure saying the model has no muscles.
// Beside it the picture DIR/picture.svg (the arm and its force polytope and ellipsoid in three views),
// the 3-D viewer page DIR/view.html and, with --meshes, the meshes of the 3-D polytopes
// (picture_output.hpp).
//
// The model kinds are dispatched on the file extension: .yaml/.yml (capkit) and .osim (OpenSim)
// are musculoskeletal models (musculoskeletal::load_model), .urdf robots (analyse_robot.hpp).
#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/arguments.hpp"
#include "cli/cases/case_file.hpp"
#include "cli/command.hpp"
#include "cli/commands/analyse_arguments.hpp"
#include "cli/human_posture.hpp"
#include "cli/output/analysis_result.hpp"
#include "cli/physical_warnings.hpp"
#include "cli/pictures/picture_output.hpp"
#include "cli/view/viewer_scene.hpp"
#ifdef CAPKIT_WITH_ROBOTS
#include "cli/commands/analyse_robot.hpp"
#endif
#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/numerical_rank.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/human_capacity.hpp"
#include "capkit/musculoskeletal/model_file.hpp"

namespace capkit::cli {
namespace {

namespace msk = capkit::musculoskeletal;
using nlohmann::json;

// Whether --model names a robot, which takes the robot options instead of the musculoskeletal ones.
bool is_robot(const std::filesystem::path& model) {
#ifdef CAPKIT_WITH_ROBOTS
  return is_urdf_model(model.string());
#else
  (void)model;
  return false;
#endif
}

// Declares the options of both model kinds, the ones they share once.
void declare(CommandLine& line, AnalyseArguments& a) {
  model_option(line, a.model, "FILE.yaml|.osim|.urdf",
               "a musculoskeletal model (.yaml, capkit-model/1, or OpenSim .osim) or a robot (.urdf)");
  posture_options(line, a.posture, a.q);
  frame_option(line, a.frame);
  task_axes_option(line, a.task_axes, "ground axes of the task space (default: every axis the hand moves along)");
#ifdef CAPKIT_WITH_ROBOTS
  robot_chain_options(line, a.base_link, a.tip_link, a.tool_offset);
  line.option("--horizon", "T", "robots: the reachable space's time horizon, s > 0 (default 0.2)",
              [&a](const std::string& value) {
                const std::vector<double> t = parse_numbers("--horizon", value);
                if (t.size() != 1 || !(t[0] > 0)) throw UsageError("--horizon takes one time > 0 (s)");
                a.horizon = t[0];
              });
  line.option("--reachable", "convex|wrap",
              "robots: the non-linear reachable space as its convex hull (default) or also as its alpha wrap, "
              "a closed non-convex mesh (CGAL; pycapacity's convex_hull False)",
              [&a](const std::string& value) {
                if (value != "convex" && value != "wrap")
                  throw UsageError("--reachable takes convex or wrap, not '" + value + "'");
                a.wrap_reachable = value == "wrap";
              });
#endif
  picture_options(line, a.pictures,
                  "the arm and its force polytope and ellipsoid at the hand in front, side and top views");
  out_option(line, a.out, "DIR", "writes DIR/result.json (capkit-analysis/1)");
}

std::string numbers(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3);
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? " " : "") << v(i);
  return s.str();
}

// A line of the summary for each set: its extent along the task axes, or its radii and axes.
std::string summary(const msk::TaskSpace& task, const capkit::CapacityPolytope<capkit::IchmReport>& r) {
  std::ostringstream s;
  const Eigen::MatrixXd& V = r.polytope.vertices();
  s << std::fixed << std::setprecision(3) << r.polytope.num_vertices() << " vertices, " << r.polytope.H().rows()
    << " facets; range";
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    s << " " << msk::task_coordinate_name(task, i) << " [" << V.row(i).minCoeff() << ", " << V.row(i).maxCoeff() << "]";
  s << "; " << r.report.summary();
  return s.str();
}
std::string summary(const msk::TaskSpace&, const capkit::Ellipsoid& e) {
  std::ostringstream s;
  s << "radii " << numbers(e.radii()) << " along";
  for (Eigen::Index i = 0; i < e.dim(); ++i) s << (i ? ", (" : " (") << numbers(e.axes().col(i)) << ")";
  return s.str();
}

// The picture (the skeleton, the force polytope and ellipsoid at the hand), the viewer page of the
// result and the meshes of the 3-D polytopes; returns the files written.
std::vector<std::filesystem::path> write_human_pictures(const AnalyseArguments& a, const msk::Evaluator& evaluator,
                                                        const HumanPosture& posture,
                                                        const msk::HumanCapacity& capacity, const json& result) {
  ArmPicture picture = human_picture(evaluator, posture, capacity);
  std::vector<std::filesystem::path> written;
  if (const std::filesystem::path svg = write_picture(a.pictures, a.out, std::move(picture)); !svg.empty())
    written.push_back(svg);
  if (const std::filesystem::path html = write_view(a.pictures, a.out, result, std::cerr); !html.empty())
    written.push_back(html);
  const auto polytope = [](const auto& set) { return set ? &set->polytope : nullptr; };
  for (const std::filesystem::path& mesh : write_meshes(a.pictures, {{"force_polytope", polytope(capacity.force_polytope)},
                                                                     {"velocity_polytope", polytope(capacity.velocity_polytope)},
                                                                     {"acceleration_polytope", polytope(capacity.acceleration_polytope)}}))
    written.push_back(mesh);
  return written;
}

// Why a model has no human sets: "model '<name>' has no muscles: ...", or nullopt when it has muscles.
std::optional<std::string> missing_muscle_sets(const msk::Model& model) {
  return msk::missing_muscles(model, "its force, velocity and acceleration polytopes and ellipsoids are what its "
                                     "muscles can produce, so they are not computed");
}

// The human metrics of human_capacity.hpp at the evaluation; for a model without muscles, none,
// each failing because the model has no muscles.
msk::HumanCapacity human_capacity_or_none(const msk::Evaluator& evaluator, const msk::Evaluation& ev,
                                          const msk::TaskSpace& task) {
  const std::optional<std::string> missing = missing_muscle_sets(evaluator.model());
  if (!missing) return msk::human_capacity(ev, task);
  msk::HumanCapacity none;
  none.evaluation = ev;
  none.task = task;
  for (const char* set : {"force_polytope", "velocity_polytope", "acceleration_polytope", "force_ellipsoid",
                          "velocity_ellipsoid", "acceleration_ellipsoid"})
    none.failures[set] = *missing;
  return none;
}

// One model kind: a musculoskeletal model (capkit YAML or OpenSim .osim); what an OpenSim model's
// reading ignored is said on stderr.
int analyse_musculoskeletal(const AnalyseArguments& a) {
  msk::ModelReport report;
  const msk::Evaluator evaluator(msk::load_model(a.model, report));
  if (!report.summary().empty()) std::cerr << a.model.string() << ": " << report.summary() << "\n";
  const msk::Model& model = evaluator.model();
  const HumanPosture chosen = human_posture(evaluator, a.posture, a.q, a.frame);
  const Eigen::VectorXd& q = chosen.q;
  const std::string& posture_name = chosen.name;
  const std::string& frame = chosen.frame;
  const msk::Evaluation ev = msk::evaluate(evaluator, q, {frame});
  const msk::TaskSpace task = msk::task_space(evaluator, {frame}, ev, a.task_axes);

  json result = analysis_result({a.model.string(), model.name, "musculoskeletal"},
                                {posture_name, evaluator.coordinate_names(), q}, frame, ev, evaluator.q_min(),
                                evaluator.q_max());
  result["muscles"] = evaluator.muscle_names();
  result["l"] = vector_to_json(ev.l);
  result["N"] = matrix_to_json(ev.N);
  result["F_min"] = vector_to_json(ev.F_min);
  result["F_max"] = vector_to_json(ev.F_max);
  result["dl_min"] = vector_to_json(ev.dl_min);
  result["dl_max"] = vector_to_json(ev.dl_max);
  result["skeleton"] = skeleton_json(skeleton(evaluator, q, {frame}));
  json axis_names = json::array(), coordinates = json::array();
  for (const int axis : task.axes) axis_names.push_back(msk::task_axes_name({axis}));
  for (Eigen::Index i = 0; i < task.basis.rows(); ++i) coordinates.push_back(msk::task_coordinate_name(task, i));
  result["task_space"] = {{"axes", axis_names}, {"basis", matrix_to_json(task.basis)}, {"coordinates", coordinates},
                          {"automatic", task.automatic}, {"note", task.note}};
  result["conventions"] = {
      {"J6", "angular rows first, ground axes"},
      {"gravity", "dV/dq: the joint torque that holds the posture (M ddq + c + gravity = tau)"},
      {"N", "moment arms n x L, N = -dl/dq^T; joint torques tau = N F"},
      {"metrics", "in the task space: J_t = task_space.basis J, the sets in the basis coordinates "
                  "(task_space.coordinates; basis^T maps them to ground); polytopes by ICHM with gravity "
                  "(tau_bias = gravity), ellipsoids centred at 0 without gravity (pycapacity's)"}};

  // The physical checks: warnings on stderr and in the result; what they make non-physical is not
  // shown as a result below.
  const msk::PhysicalChecks physical = msk::PhysicalChecker(evaluator).check(ev);
  print_physical_warnings(std::cerr, physical.violations());
  result["warnings"] = physical_warnings_json(physical.violations());

  // Human metrics in the task space; a failing metric (e.g. a singular posture) records its error,
  // and a model without muscles has every one failing for that reason.
  const msk::HumanCapacity capacity = human_capacity_or_none(evaluator, ev, task);
  const std::string hand_force =
      capacity.force_polytope ? non_physical_hand_force(capacity.force_polytope->polytope.vertices(), capacity.moving.J) : "";
  if (!hand_force.empty()) std::cerr << "warning: human.force_polytope: " << hand_force << "\n";
  json metrics = json::object();
  std::ostringstream lines;
  // How near the posture is to a singular one: σ_min of J_t in the coordinates that move something.
  const Eigen::MatrixXd& J_moving = capacity.moving.J.size() ? capacity.moving.J : task.J;
  const double smallest = smallest_singular_value(J_moving);
  result["hand_smallest_singular_value_m"] = smallest;
  lines << "  hand's smallest singular value: " << checks::formatted(smallest)
        << " m per rad (near 0: a singular posture, where the skeleton bears the force)\n";
  const std::optional<std::string> no_muscles = missing_muscle_sets(model);
  if (no_muscles) lines << "  human sets not computed: " << *no_muscles << "\n";
  const auto metric = [&](const char* name, const char* set, const auto& value) {
    const json* entry = add_metric(metrics, name, set, value, capacity.failures, capacity.failure_kinds, posture_name);
    if (!entry || no_muscles) return;
    lines << "  human." << name << ": ";
    if (const std::string why = non_physical_metric(physical, name); value && !why.empty()) lines << why << "\n";
    else if (value && std::string(name) == "force_polytope" && !hand_force.empty()) lines << hand_force << "\n";
    else if (value) lines << summary(task, *value) << "\n";
    else lines << "error: " << (*entry)["error"].get<std::string>() << "\n";
  };
  metric("force_polytope", "{f | J_t^T f = N F - gravity, F_min <= F <= F_max} [N]", capacity.force_polytope);
  metric("velocity_polytope", "{J_t dq | dl_min <= -N^T dq <= dl_max} [m/s]", capacity.velocity_polytope);
  metric("acceleration_polytope", "{J_t ddq | M ddq = N F - gravity, F_min <= F <= F_max} [m/s^2]",
         capacity.acceleration_polytope);
  metric("force_ellipsoid", "{f | J_t^T f = N F, |F / F_max| <= 1} [N]", capacity.force_ellipsoid);
  metric("velocity_ellipsoid", "{J_t dq | |N^T dq / dl_max| <= 1} [m/s]", capacity.velocity_ellipsoid);
  metric("acceleration_ellipsoid", "{J_t M^-1 N F | |F / F_max| <= 1} [m/s^2]", capacity.acceleration_ellipsoid);
  result["metrics"] = metrics;
  const std::filesystem::path file = write_analysis(a.out, result);
  const std::vector<std::filesystem::path> outputs = write_human_pictures(a, evaluator, chosen, capacity, result);

  // Maximal isometric joint torques: tau_j in [sum min(N F_min, N F_max), sum max(...)].
  const Eigen::MatrixXd lo = ev.N.array().rowwise() * ev.F_min.transpose().array();
  const Eigen::MatrixXd hi = ev.N.array().rowwise() * ev.F_max.transpose().array();
  const Eigen::VectorXd tau_min = lo.cwiseMin(hi).rowwise().sum(), tau_max = lo.cwiseMax(hi).rowwise().sum();
  const auto torque_range = [&](Eigen::Index j) {
    const std::string why = non_physical_torque(physical, ev.N, j);
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "[" << tau_min(j) << ", " << tau_max(j) << "]";
    return why.empty() ? s.str() : why + " (a passive force above 10 F0 crosses it)";
  };
  const bool muscles = !model.muscles.empty();
  std::cout << std::fixed << std::setprecision(3) << "model " << model.name << " (" << evaluator.dof()
            << " coordinates, " << ev.l.size() << " muscles), posture " << posture_name << "\n  " << chosen.frame_note
            << "\n  point in ground [m]: " << ev.position.transpose() << "\n"
            << "  coordinate            q [rad|m]   gravity [N m]" << (muscles ? "   muscle torque range [N m]" : "")
            << "\n";
  for (Eigen::Index j = 0; j < evaluator.dof(); ++j) {
    std::cout << "  " << std::left << std::setw(20) << evaluator.coordinate_names()[static_cast<std::size_t>(j)]
              << std::right << std::setw(10) << q(j) << std::setw(16) << ev.gravity(j);
    if (muscles) std::cout << "   " << torque_range(j);
    std::cout << "\n";
  }
  std::cout << "  task space " << msk::task_space_name(task)
            << (task.automatic ? " (automatic" + (task.note.empty() ? "" : ": " + task.note) + "; --task-axes to choose)"
                               : " (--task-axes)")
            << "; polytopes with gravity, ellipsoids without (N, m/s, m/s^2)\n"
            << lines.str() << "  wrote " << file.string() << "\n";
  for (const std::filesystem::path& output : outputs) std::cout << "  wrote " << output.string() << "\n";
  return 0;
}

}  // namespace

AnalyseArguments parse_analyse_arguments(const std::vector<std::string>& args) {
  AnalyseArguments a;
  CommandLine line("analyse");
  declare(line, a);
  line.parse(args);
  check_picture_options(a.pictures);
  const bool robot = is_robot(a.model);
  for (const char* option : {"--posture", "--frame", "--task-axes"})
    if (robot && line.given(option))
      throw UsageError(std::string(option) + " is for a musculoskeletal model, not a robot (.urdf)");
  for (const char* option : {"--base", "--tip", "--tool", "--horizon", "--reachable"})
    if (!robot && line.given(option)) throw UsageError(std::string(option) + " is for a robot (.urdf)");
  return a;
}

void analyse_options(CommandLine& line) { declare(line, line.keep(AnalyseArguments{})); }

int analyse(const std::vector<std::string>& args) {
  const AnalyseArguments a = parse_analyse_arguments(args);
#ifdef CAPKIT_WITH_ROBOTS
  if (is_urdf_model(a.model.string())) return robot_analysis(a);
#endif
  const std::string ext = a.model.extension().string();
  if (ext == ".yaml" || ext == ".yml" || ext == ".osim") return analyse_musculoskeletal(a);
  throw UsageError("--model '" + a.model.string() + "': unknown model kind '" + ext +
                   "' (expected .yaml, .osim or .urdf)");
}

}  // namespace capkit::cli
