// The metrics of `capkit solve` and `capkit cases` and their table, kCaseMetrics: the name a
// capkit-case/1 file gives in `metric` → the function that reads the file's inputs and computes the
// set (the ICHM ones are in case_metrics_ichm.cpp).
#include "cli/cases/case_metrics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <sstream>

#include "capkit/capacity/geometry/hausdorff_distance.hpp"
#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/metrics/human_metrics.hpp"
#include "capkit/capacity/metrics/robot_metrics.hpp"
#include "capkit/capacity/algorithms/vepoli2.hpp"
#include "cli/cases/case_metrics_ichm.hpp"

namespace capkit::cli {
namespace {

CaseResult polytope_result(Polytope p, nlohmann::json report = nlohmann::json::object()) {
  CaseResult r;
  report["vertices"] = p.num_vertices();
  report["facets"] = p.H().rows();
  r.polytope = std::move(p);
  r.report = std::move(report);
  return r;
}
CaseResult ellipsoid_result(Ellipsoid e) {
  CaseResult r;
  r.ellipsoid = std::move(e);
  return r;
}

// The robot force-polytope sum / intersection cases give one set of limits for both arms.
Eigen::VectorXd arm2(const CaseFile& c, const std::string& name) {
  return c.has_input(name + "2") ? c.vector(name + "2") : c.vector(name);
}

CaseResult hpsm_case(const CaseFile& c) {
  const ZonotopeResult z = hpsm(c.matrix("B"), c.vector("y_min"), c.vector("y_max"));
  return polytope_result(z.polytope, hpsm_report(z.report, z.polytope));
}
CaseResult vepoli2_case(const CaseFile& c) {
  const Vepoli2Result v = vepoli2(c.matrix("A"), c.vector("b_min"), c.vector("b_max"));
  return polytope_result(v.polytope, vepoli2_report(v.report, v.polytope));
}
CaseResult robot_velocity_polytope_case(const CaseFile& c) {
  return polytope_result(
      metrics::robot::velocity_polytope(c.matrix("J"), c.vector("dq_min"), c.vector("dq_max")).polytope,
      {{"algorithm", "hpsm"}});
}
CaseResult robot_acceleration_polytope_case(const CaseFile& c) {
  return polytope_result(metrics::robot::acceleration_polytope(c.matrix("J"), c.matrix("M"), c.vector("t_min"),
                                                               c.vector("t_max"), c.optional_vector("t_bias"))
                             .polytope,
                         {{"algorithm", "hpsm"}});
}
CaseResult robot_force_polytope_case(const CaseFile& c) {
  return polytope_result(
      metrics::robot::force_polytope(c.matrix("J"), c.vector("t_min"), c.vector("t_max"), c.optional_vector("t_bias"))
          .polytope,
      {{"algorithm", "vepoli2"}});
}
CaseResult robot_force_polytope_sum_case(const CaseFile& c) {
  return polytope_result(metrics::robot::force_polytope_sum(c.matrix("J"), c.matrix("J2"), c.vector("t_min"),
                                                            c.vector("t_max"), arm2(c, "t_min"), arm2(c, "t_max"),
                                                            c.optional_vector("t_bias"), c.optional_vector("t_bias2"))
                             .polytope,
                         {{"algorithm", "vepoli2 + Minkowski sum (Gauss-map overlay in 3-D, else Qhull)"}});
}
CaseResult robot_force_polytope_intersection_case(const CaseFile& c) {
  return polytope_result(metrics::robot::force_polytope_intersection(
                             c.matrix("J"), c.matrix("J2"), c.vector("t_min"), c.vector("t_max"), arm2(c, "t_min"),
                             arm2(c, "t_max"), c.optional_vector("t_bias"), c.optional_vector("t_bias2"))
                             .polytope,
                         {{"algorithm", "vepoli2 on the stacked limits"}});
}
CaseResult robot_velocity_ellipsoid_case(const CaseFile& c) {
  return ellipsoid_result(metrics::robot::velocity_ellipsoid(c.matrix("J"), c.vector("dq_max")));
}
CaseResult robot_acceleration_ellipsoid_case(const CaseFile& c) {
  return ellipsoid_result(metrics::robot::acceleration_ellipsoid(c.matrix("J"), c.matrix("M"), c.vector("t_max")));
}
CaseResult robot_force_ellipsoid_case(const CaseFile& c) {
  return ellipsoid_result(metrics::robot::force_ellipsoid(c.matrix("J"), c.vector("t_max")));
}
CaseResult human_joint_torques_polytope_case(const CaseFile& c) {
  const CapacityPolytope<HpsmReport> r =
      metrics::human::joint_torques_polytope(c.matrix("N"), c.vector("F_min"), c.vector("F_max"));
  return polytope_result(r.polytope, hpsm_report(r.report, r.polytope));
}
// options.algorithm "hpsm" (the default, exact) or "ichm" (human_acceleration_polytope_ichm_case).
CaseResult human_acceleration_polytope_case(const CaseFile& c) {
  const std::string algorithm = c.string_option("algorithm", "hpsm");
  if (algorithm == "ichm") return human_acceleration_polytope_ichm_case(c);
  if (algorithm != "hpsm") throw c.error("options.algorithm", "is '" + algorithm + "', expected 'hpsm' or 'ichm'");
  const CapacityPolytope<HpsmReport> r = metrics::human::acceleration_polytope(
      c.matrix("J"), c.matrix("N"), c.matrix("M"), c.vector("F_min"), c.vector("F_max"));
  return polytope_result(r.polytope, hpsm_report(r.report, r.polytope));
}
CaseResult human_velocity_ellipsoid_case(const CaseFile& c) {
  return ellipsoid_result(metrics::human::velocity_ellipsoid(c.matrix("J"), c.matrix("N"), c.vector("dl_max")));
}
CaseResult human_acceleration_ellipsoid_case(const CaseFile& c) {
  return ellipsoid_result(
      metrics::human::acceleration_ellipsoid(c.matrix("J"), c.matrix("N"), c.matrix("M"), c.vector("F_max")));
}
CaseResult human_force_ellipsoid_case(const CaseFile& c) {
  return ellipsoid_result(metrics::human::force_ellipsoid(c.matrix("J"), c.matrix("N"), c.vector("F_max")));
}

// Every metric of a capkit-case/1 file, by name (sorted).
struct NamedCaseMetric {
  const char* name;
  CaseMetric solve;
};
const NamedCaseMetric kCaseMetrics[] = {
    {"hpsm", &hpsm_case},
    {"human.acceleration_ellipsoid", &human_acceleration_ellipsoid_case},
    {"human.acceleration_polytope", &human_acceleration_polytope_case},
    {"human.force_ellipsoid", &human_force_ellipsoid_case},
    {"human.force_polytope", &human_force_polytope_case},
    {"human.joint_torques_polytope", &human_joint_torques_polytope_case},
    {"human.velocity_ellipsoid", &human_velocity_ellipsoid_case},
    {"human.velocity_polytope", &human_velocity_polytope_case},
    {"ichm", &ichm_case},
    {"robot.acceleration_ellipsoid", &robot_acceleration_ellipsoid_case},
    {"robot.acceleration_polytope", &robot_acceleration_polytope_case},
    {"robot.force_ellipsoid", &robot_force_ellipsoid_case},
    {"robot.force_polytope", &robot_force_polytope_case},
    {"robot.force_polytope_intersection", &robot_force_polytope_intersection_case},
    {"robot.force_polytope_sum", &robot_force_polytope_sum_case},
    {"robot.reachable_space_approximation", &robot_reachable_space_approximation_case},
    {"robot.velocity_ellipsoid", &robot_velocity_ellipsoid_case},
    {"robot.velocity_polytope", &robot_velocity_polytope_case},
    {"vepoli2", &vepoli2_case},
};

double ellipsoid_distance(const Eigen::VectorXd& r1, const Eigen::MatrixXd& R1, const Eigen::VectorXd& r2,
                          const Eigen::MatrixXd& R2) {
  auto ends = [](const Eigen::VectorXd& r, const Eigen::MatrixXd& R) {
    Eigen::MatrixXd E(R.rows(), 2 * r.size());
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      E.col(2 * i) = r(i) * R.col(i);
      E.col(2 * i + 1) = -r(i) * R.col(i);
    }
    return E;
  };
  return point_set_hausdorff_distance(ends(r1, R1), ends(r2, R2));
}
}  // namespace

bool has_case_metric(const std::string& name) {
  return std::any_of(std::begin(kCaseMetrics), std::end(kCaseMetrics),
                     [&](const NamedCaseMetric& m) { return name == m.name; });
}

CaseMetric case_metric(const CaseFile& file, const std::string& name) {
  for (const NamedCaseMetric& m : kCaseMetrics)
    if (name == m.name) return m.solve;
  std::ostringstream s;
  s << "is '" << name << "', which capkit does not know; known metrics:";
  for (const NamedCaseMetric& m : kCaseMetrics) s << " " << m.name;
  throw file.error("metric", s.str());
}

std::vector<std::string> case_metric_names() {
  std::vector<std::string> names;
  for (const NamedCaseMetric& m : kCaseMetrics) names.emplace_back(m.name);
  return names;
}

nlohmann::json hpsm_report(const HpsmReport& h, const Polytope& p) {
  return {{"algorithm", "hpsm"},          {"rank", h.rank},
          {"generators", h.generators},   {"facet_candidates", h.facet_candidates},
          {"vertices", p.num_vertices()}, {"facets", p.H().rows()}};
}

nlohmann::json vepoli2_report(const Vepoli2Report& v, const Polytope& p) {
  return {{"algorithm", "vepoli2"},
          {"candidates", v.candidates},
          {"feasible", v.feasible},
          {"vertices", p.num_vertices()},
          {"facets", p.H().rows()}};
}

CaseResult solve_case(const CaseFile& file) { return case_metric(file, file.metric())(file); }

nlohmann::json result_to_json(const CaseResult& result) {
  nlohmann::json out = nlohmann::json::object();
  if (result.polytope) {
    const Polytope& p = *result.polytope;
    out["vertices"] = matrix_to_json(p.vertices());
    out["H"] = matrix_to_json(p.H());
    out["d"] = vector_to_json(p.d());
    out["faces"] = matrix_to_json(p.faces().cast<double>());
    for (auto& row : out["faces"])
      for (auto& x : row) x = static_cast<int>(x.get<double>());
    out["affine_dimension"] = p.affine_dim();
  }
  if (result.ellipsoid) {
    out["center"] = vector_to_json(result.ellipsoid->center());
    out["radii"] = vector_to_json(result.ellipsoid->radii());
    out["rotation"] = matrix_to_json(result.ellipsoid->axes());
  }
  out["report"] = result.report;
  return out;
}

std::optional<double> relative_distance_to_reference(const CaseFile& file, const CaseResult& result) {
  const CaseReference& ref = file.reference();
  if (result.polytope && ref.vertices && ref.vertices->cols() > 0) {
    if (ref.vertices->rows() != result.polytope->dim())
      throw file.error("reference.vertices", "has " + std::to_string(ref.vertices->rows()) +
                                                 " rows, expected the dimension " +
                                                 std::to_string(result.polytope->dim()));
    const Polytope reference = Polytope::from_vertices(*ref.vertices);
    const double diagonal = (ref.vertices->rowwise().maxCoeff() - ref.vertices->rowwise().minCoeff()).norm();
    return hausdorff_distance(*result.polytope, reference) / (diagonal > 0 ? diagonal : 1.0);
  }
  if (result.ellipsoid && ref.radii && ref.rotation) {
    const double size = 2 * ref.radii->maxCoeff();
    return ellipsoid_distance(result.ellipsoid->radii(), result.ellipsoid->axes(), *ref.radii, *ref.rotation) /
           (size > 0 ? size : 1.0);
  }
  return std::nullopt;
}

}  // namespace capkit::cli
