#include "cli/cases/case_metrics_ichm.hpp"

#include <nlohmann/json.hpp>

#include "capkit/capacity/metrics/human_metrics_ichm.hpp"
#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/metrics/reachable_space.hpp"

namespace capkit::cli {
namespace {

IchmOptions ichm_options(const CaseFile& c) {
  IchmOptions o;
  o.tolerance = c.number_option("tolerance", o.tolerance);
  o.max_lps = static_cast<int>(c.number_option("max_lps", o.max_lps));
  return o;
}

template <class Result>
CaseResult ichm_case_result(const Result& r) {
  CaseResult out;
  out.report = ichm_report(r.report, r.polytope);
  out.polytope = r.polytope;
  return out;
}

Eigen::MatrixXd optional_matrix(const CaseFile& c, const std::string& name) {
  return c.has_input(name) ? c.matrix(name) : Eigen::MatrixXd();
}

}  // namespace

CaseResult human_force_polytope_case(const CaseFile& c) {
  return ichm_case_result(metrics::human::force_polytope(c.matrix("J"), c.matrix("N"), c.vector("F_min"),
                                                         c.vector("F_max"), c.optional_vector("tau_bias"),
                                                         ichm_options(c)));
}

// With joint velocity limits dq_min, dq_max when the file gives them.
CaseResult human_velocity_polytope_case(const CaseFile& c) {
  if (c.has_input("dq_min") || c.has_input("dq_max"))
    return ichm_case_result(metrics::human::velocity_polytope(c.matrix("J"), c.matrix("N"), c.vector("dl_min"),
                                                              c.vector("dl_max"), c.vector("dq_min"),
                                                              c.vector("dq_max"), ichm_options(c)));
  return ichm_case_result(metrics::human::velocity_polytope(c.matrix("J"), c.matrix("N"), c.vector("dl_min"),
                                                            c.vector("dl_max"), ichm_options(c)));
}

CaseResult human_acceleration_polytope_ichm_case(const CaseFile& c) {
  return ichm_case_result(metrics::human::acceleration_polytope_ichm(c.matrix("J"), c.matrix("N"), c.matrix("M"),
                                                                     c.vector("F_min"), c.vector("F_max"),
                                                                     Eigen::VectorXd(), ichm_options(c)));
}

CaseResult robot_reachable_space_approximation_case(const CaseFile& c) {
  metrics::robot::ReachableSpaceProblem p;
  p.J = c.matrix("J");
  p.M = c.matrix("M");
  p.q0 = c.optional_vector("q0");
  p.horizon = c.number_option("horizon", 0.0);
  p.t_min = c.vector("t_min");
  p.t_max = c.vector("t_max");
  p.t_bias = c.optional_vector("t_bias");
  p.dq_min = c.optional_vector("dq_min");
  p.dq_max = c.optional_vector("dq_max");
  p.q_min = c.optional_vector("q_min");
  p.q_max = c.optional_vector("q_max");
  p.A_x = optional_matrix(c, "A_x");
  p.b_x = c.optional_vector("b_x");
  p.x0 = c.optional_vector("x0");
  return ichm_case_result(metrics::robot::reachable_space_approximation(p, ichm_options(c)));
}

// Reads an IchmProblem field by field, as the reachable-space case above reads its problem: two
// different structs whose fields happen to be read in the same way.
CaseResult ichm_case(const CaseFile& c) {
  IchmProblem p;
  p.A = c.matrix("A");
  p.B = c.matrix("B");
  p.y_min = c.vector("y_min");
  p.y_max = c.vector("y_max");
  p.P = optional_matrix(c, "P");
  p.b = c.optional_vector("b");
  p.G_in = optional_matrix(c, "G_in");
  p.h_in = c.optional_vector("h_in");
  p.G_eq = optional_matrix(c, "G_eq");
  p.h_eq = c.optional_vector("h_eq");
  return ichm_case_result(ichm(p, ichm_options(c)));
}

nlohmann::json ichm_report(const IchmReport& r, const Polytope& p) {
  return {{"algorithm", "ichm"},
          {"lp_count", r.lp_count},
          {"simplex_iterations", r.simplex_iterations},
          {"tolerance_requested", r.tolerance_requested},
          {"tolerance_reached", r.tolerance_reached},
          {"converged", r.converged},
          {"lp_budget_exhausted", r.lp_budget_exhausted},
          {"summary", r.summary()},
          {"vertices", p.num_vertices()},
          {"facets", p.H().rows()}};
}
}  // namespace capkit::cli
