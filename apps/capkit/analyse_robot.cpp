#include "analyse_robot.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "capkit/arguments.hpp"
#include "capkit/case_file.hpp"
#include "capkit/case_metrics.hpp"
#include "capkit/command.hpp"
#include "capkit/robots/nonlinear_reachable_space.hpp"
#include "capkit/robots/robot_capacity.hpp"
#include "capkit/robots/urdf.hpp"

namespace capkit::app {
namespace {

using nlohmann::json;

// A polytope as in `capkit solve` (vertices, H, d, faces, report) with the algorithm that made it.
json polytope(const Polytope& p, const std::string& algorithm) {
  return result_to_json({p, std::nullopt, {{"algorithm", algorithm}}});
}

}  // namespace

bool is_urdf_model(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".urdf";
}

int analyse_robot(const std::vector<std::string>& args) {
  std::string model, q_text, out_dir;
  robots::UrdfChainOptions chain;
  robots::NonlinearReachableOptions nonlinear;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--model") model = value();
    else if (a == "--q") q_text = value();
    else if (a == "--base") chain.base_link = value();
    else if (a == "--tip") chain.tip_link = value();
    else if (a == "--out") out_dir = value();
    else if (a == "--tool") {
      const std::vector<double> t = parse_numbers("--tool", value());
      if (t.size() != 3) throw UsageError("--tool takes 3 numbers (x y z in the tip link, m)");
      chain.tool_offset = Eigen::Vector3d(t[0], t[1], t[2]);
    } else if (a == "--horizon") {
      const std::vector<double> t = parse_numbers("--horizon", value());
      if (t.size() != 1 || !(t[0] > 0)) throw UsageError("--horizon takes one time > 0 (s)");
      nonlinear.horizon = t[0];
    } else {
      throw UsageError("unknown argument '" + a + "'");
    }
  }
  if (model.empty()) throw UsageError("--model is required");
  if (out_dir.empty()) throw UsageError("--out is required");

  const robots::Robot robot = robots::load_urdf(model, chain);
  Eigen::VectorXd q = robot.default_posture();
  if (!q_text.empty()) {
    const std::vector<double> v = parse_numbers("--q", q_text);
    if (static_cast<Eigen::Index>(v.size()) != robot.dof())
      throw UsageError("--q has " + std::to_string(v.size()) + " values, the robot has " +
                       std::to_string(robot.dof()) + " joints");
    q = Eigen::Map<const Eigen::VectorXd>(v.data(), robot.dof());
  }

  multibody::Workspace workspace(robot.evaluator());
  const multibody::Evaluation e = robot.evaluate(workspace, q);
  const robots::RobotLimits& l = robot.limits();
  json result = {{"model", robot.name()},
                 {"file", model},
                 {"kind", "robot"},
                 {"tip", robot.tool().frame},
                 {"tool_offset", vector_to_json(robot.tool().offset)},
                 {"coordinates", robot.coordinate_names()},
                 {"q", vector_to_json(q)},
                 {"position", vector_to_json(e.position)},
                 {"J", matrix_to_json(e.J)},
                 {"J6", matrix_to_json(e.J6)},
                 {"M", matrix_to_json(e.M)},
                 {"gravity", vector_to_json(e.gravity)},
                 {"q_min", vector_to_json(l.q_min)},
                 {"q_max", vector_to_json(l.q_max)},
                 {"dq_min", vector_to_json(l.dq_min)},
                 {"dq_max", vector_to_json(l.dq_max)},
                 {"t_min", vector_to_json(l.t_min)},
                 {"t_max", vector_to_json(l.t_max)}};

  robots::RobotCapacityOptions options;
  options.horizon = nonlinear.horizon;
  const robots::RobotCapacity capacity = robots::robot_capacity(robot, workspace, q, options);
  json metrics = json::object();
  // Each set on its own: a singular posture (unbounded force set) is reported, not fatal.
  const auto record = [&](const std::string& name, const std::string& set, const auto& value, auto&& to_json) {
    if (value) metrics[name] = to_json(*value);
    else metrics[name] = {{"error", capacity.failures.at(name)}};
    metrics[name]["set"] = set;
  };
  const auto hpsm = [&](const auto& r) { return polytope(r.polytope, "hpsm"); };
  const auto vepoli2 = [&](const auto& r) { return polytope(r.polytope, "vepoli2"); };
  // Ellipsoids with the writer of `capkit solve` and the human branch (center, radii, rotation).
  const auto ellipsoid = [](const Ellipsoid& E) {
    return result_to_json({std::nullopt, E, {{"algorithm", "closed form"}}});
  };
  record("velocity_polytope", "{J dq | dq_min <= dq <= dq_max}", capacity.velocity_polytope, hpsm);
  record("acceleration_polytope", "{J M^-1 (t - gravity) | t_min <= t <= t_max}", capacity.acceleration_polytope,
         hpsm);
  record("force_polytope", "{f | J^T f + gravity = t, t_min <= t <= t_max}", capacity.force_polytope, vepoli2);
  record("velocity_ellipsoid", "{J dq | |dq / dq_max| <= 1}", capacity.velocity_ellipsoid, ellipsoid);
  record("acceleration_ellipsoid", "{J M^-1 t | |t / t_max| <= 1}", capacity.acceleration_ellipsoid, ellipsoid);
  record("force_ellipsoid", "{f | |J^T f / t_max| <= 1}", capacity.force_ellipsoid, ellipsoid);
  record("reachable_space",
         "{x(q) + J dq | dq = M^-1 (t - gravity) h^2/2, t_min <= t <= t_max, "
         "dq_min <= M^-1 (t - gravity) h <= dq_max, q_min <= q + dq <= q_max} (ICHM, 1 mm)",
         capacity.reachable_space, [&](const CapacityPolytope<IchmReport>& r) {
           json out = result_to_json({r.polytope, std::nullopt, ichm_report(r.report, r.polytope)});
           out["horizon"] = options.horizon;
           return out;
         });
  const std::string linear_summary =
      capacity.reachable_space ? std::to_string(capacity.reachable_space->polytope.num_vertices()) + " vertices, " +
                                     capacity.reachable_space->report.summary()
                               : capacity.failures.at("reachable_space");
  const robots::NonlinearReachableSpace reach = robots::nonlinear_reachable_space(robot, q, nonlinear);
  metrics["nonlinear_reachable_space"] = polytope(reach.polytope, "convex hull of the sampled tool positions");
  metrics["nonlinear_reachable_space"]["horizon"] = nonlinear.horizon;
  metrics["nonlinear_reachable_space"]["samples"] = reach.points.cols();
  result["metrics"] = metrics;

  std::filesystem::create_directories(out_dir);
  const std::filesystem::path file = std::filesystem::path(out_dir) / "result.json";
  std::ofstream(file) << result.dump(1) << "\n";
  std::cout << "robot " << robot.name() << " (" << model << "), " << robot.dof() << " joints, tool on "
            << robot.tool().frame << "\n  q = " << q.transpose() << "\n  tool position = "
            << e.position.transpose() << " m\n  reachable space (" << nonlinear.horizon
            << " s, linearised, ICHM): " << linear_summary << "\n  reachable space (" << nonlinear.horizon
            << " s, non-linear): " << reach.polytope.num_vertices() << " vertices\n  wrote " << file.string()
            << "\n";
  return 0;
}

}  // namespace capkit::app
