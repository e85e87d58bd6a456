#include "capkit/capacity/metrics/robot_metrics.hpp"

#include <Eigen/Dense>
#include <sstream>
#include <utility>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "geometry/ellipsoid_building.hpp"
#include "metrics/metric_checks.hpp"
#include "capkit/capacity/numerical_rank.hpp"
#include "geometry/polytope_building.hpp"

namespace capkit::metrics::robot {
namespace {
using namespace detail;

/// Checks an arm's data and returns the torque box shifted by the bias: b_min = t_min − t_bias.
struct ArmLimits {
  Eigen::VectorXd lo, hi, bias;
};
ArmLimits arm_limits(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& J,
                     const std::string& J_name, const Eigen::Ref<const Eigen::VectorXd>& t_min,
                     const std::string& min_name, const Eigen::Ref<const Eigen::VectorXd>& t_max,
                     const std::string& max_name, const Eigen::Ref<const Eigen::VectorXd>& t_bias,
                     const std::string& bias_name) {
  check_jacobian(where, J_name, J);
  const std::string why = "(the columns of " + J_name + ")";
  checks::bounds(where, min_name, t_min, max_name, t_max, J.cols(), why);
  ArmLimits a;
  a.bias = bias_or_zero(where, bias_name, t_bias, J.cols(), why);
  a.lo = t_min - a.bias;
  a.hi = t_max - a.bias;
  return a;
}

/// solve() (VEPOLI² on {f | lo <= A f <= hi}, A with `cols` columns) with the errors restated for the
/// force polytope.
template <class Solve>
auto restating_force_errors(const std::string& where, Eigen::Index cols, const std::string& J_names, Solve&& solve) {
  try {
    return solve();
  } catch (const UnboundedSet&) {
    throw UnboundedSet(where + ": the force set is unbounded: " + J_names + " has rank < " +
                       std::to_string(cols) +
                       " (its rows), so a force in its left null space costs no joint torque");
  } catch (const EmptySet&) {
    throw EmptySet(where + ": the force set is empty: no force f satisfies t_min <= J^T f + t_bias "
                           "<= t_max (the torque bias is beyond what the limits can supply)");
  } catch (const InvalidArgument& e) {  // only the candidate count can fail here (A = Jᵀ)
    throw InvalidArgument(where + ": " + e.what());
  }
}

Vepoli2Result force_section(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& A,
                            const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                            const std::string& J_names, const Vepoli2Options& options) {
  return restating_force_errors(where, A.cols(), J_names, [&] { return vepoli2(A, lo, hi, options); });
}
}  // namespace

CapacityPolytope<HpsmReport> velocity_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& dq_min,
                                      const Eigen::Ref<const Eigen::VectorXd>& dq_max,
                                      const HpsmOptions& options) {
  RobotPolytopeWorkspace workspace;
  CapacityPolytope<HpsmReport> r;
  velocity_polytope(J, dq_min, dq_max, options, workspace, r);
  return r;
}

CapacityPolytope<HpsmReport> acceleration_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                          const Eigen::Ref<const Eigen::MatrixXd>& M,
                                          const Eigen::Ref<const Eigen::VectorXd>& t_min,
                                          const Eigen::Ref<const Eigen::VectorXd>& t_max,
                                          const Eigen::Ref<const Eigen::VectorXd>& t_bias,
                                          const HpsmOptions& options) {
  const std::string where = "acceleration_polytope";
  const ArmLimits a = arm_limits(where, J, "J", t_min, "t_min", t_max, "t_max", t_bias, "t_bias");
  const Eigen::MatrixXd B = jacobian_inverse_inertia(where, J, M);  // J M⁻¹
  ZonotopeResult z = hpsm(B, a.lo, a.hi, options);
  CapacityPolytope<HpsmReport> r{std::move(z.polytope), {}, z.report, {}};
  r.inputs.joint_torques = z.inputs.colwise() + a.bias;
  return r;
}

CapacityPolytope<Vepoli2Report> force_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                   const Eigen::Ref<const Eigen::VectorXd>& t_min,
                                   const Eigen::Ref<const Eigen::VectorXd>& t_max,
                                   const Eigen::Ref<const Eigen::VectorXd>& t_bias,
                                   const Vepoli2Options& options) {
  RobotPolytopeWorkspace workspace;
  CapacityPolytope<Vepoli2Report> r;
  force_polytope(J, t_min, t_max, t_bias, options, workspace, r);
  return r;
}

void velocity_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& dq_min,
                       const Eigen::Ref<const Eigen::VectorXd>& dq_max, const HpsmOptions& options,
                       RobotPolytopeWorkspace& workspace, CapacityPolytope<HpsmReport>& out) {
  static const std::string where = "velocity_polytope", why = "(the columns of J)";  // static: no allocation per call
  check_jacobian(where, "J", J);
  checks::bounds(where, "dq_min", dq_min, "dq_max", dq_max, J.cols(), why);
  ZonotopeResult z{std::move(out.polytope), std::move(out.inputs.joint_velocities), {}, {}};
  hpsm(J, dq_min, dq_max, options, workspace.hpsm, z);
  out.polytope = std::move(z.polytope);
  out.inputs.joint_velocities = std::move(z.inputs);
  out.report = z.report;
}

void force_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& t_min,
                    const Eigen::Ref<const Eigen::VectorXd>& t_max, const Eigen::Ref<const Eigen::VectorXd>& t_bias,
                    const Vepoli2Options& options, RobotPolytopeWorkspace& workspace,
                    CapacityPolytope<Vepoli2Report>& out) {
  static const std::string where = "force_polytope", why = "(the columns of J)", J_names = "argument 'J'";
  check_jacobian(where, "J", J);
  checks::bounds(where, "t_min", t_min, "t_max", t_max, J.cols(), why);
  const bool biased = t_bias.size() != 0;  // as bias_or_zero: empty is none
  if (biased) {
    checks::size(where, "t_bias", t_bias, J.cols(), why);
    checks::finite(where, "t_bias", t_bias);
  }
  workspace.A = J.transpose();
  workspace.lo = t_min;
  workspace.hi = t_max;
  if (biased) {
    workspace.lo -= t_bias;
    workspace.hi -= t_bias;
  }
  Vepoli2Result s{std::move(out.polytope), std::move(out.inputs.joint_torques), {}, {}};
  restating_force_errors(where, workspace.A.cols(), J_names, [&] {
    vepoli2(workspace.A, workspace.lo, workspace.hi, options, workspace.vepoli2, s);
  });
  out.polytope = std::move(s.polytope);
  out.inputs.joint_torques = std::move(s.inputs);
  if (biased) out.inputs.joint_torques.colwise() += t_bias;
  out.report = s.report;
}

namespace {
/// The checked limits of two arms acting in one task space (J1, J2 with the same rows).
std::pair<ArmLimits, ArmLimits> two_arm_limits(
    const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& J1,
    const Eigen::Ref<const Eigen::MatrixXd>& J2, const Eigen::Ref<const Eigen::VectorXd>& t1_min,
    const Eigen::Ref<const Eigen::VectorXd>& t1_max, const Eigen::Ref<const Eigen::VectorXd>& t2_min,
    const Eigen::Ref<const Eigen::VectorXd>& t2_max, const Eigen::Ref<const Eigen::VectorXd>& t1_bias,
    const Eigen::Ref<const Eigen::VectorXd>& t2_bias) {
  ArmLimits a1 = arm_limits(where, J1, "J1", t1_min, "t1_min", t1_max, "t1_max", t1_bias, "t1_bias");
  ArmLimits a2 = arm_limits(where, J2, "J2", t2_min, "t2_min", t2_max, "t2_max", t2_bias, "t2_bias");
  if (J2.rows() != J1.rows()) {
    std::ostringstream s;
    s << "has " << J2.rows() << " rows, expected " << J1.rows() << " (the rows of J1)";
    checks::fail(where, "J2", s.str());
  }
  return {std::move(a1), std::move(a2)};
}
}  // namespace

CapacityPolytope<Vepoli2Report> force_polytope_sum(
    const Eigen::Ref<const Eigen::MatrixXd>& J1, const Eigen::Ref<const Eigen::MatrixXd>& J2,
    const Eigen::Ref<const Eigen::VectorXd>& t1_min, const Eigen::Ref<const Eigen::VectorXd>& t1_max,
    const Eigen::Ref<const Eigen::VectorXd>& t2_min, const Eigen::Ref<const Eigen::VectorXd>& t2_max,
    const Eigen::Ref<const Eigen::VectorXd>& t1_bias, const Eigen::Ref<const Eigen::VectorXd>& t2_bias,
    const Vepoli2Options& options) {
  const std::string where = "force_polytope_sum";
  const auto [a1, a2] = two_arm_limits(where, J1, J2, t1_min, t1_max, t2_min, t2_max, t1_bias, t2_bias);
  const Vepoli2Result p = force_section(where, J1.transpose(), a1.lo, a1.hi, "argument 'J1'", options);
  const Vepoli2Result q = force_section(where, J2.transpose(), a2.lo, a2.hi, "argument 'J2'", options);
  // the sum with the vertex pair of each of its vertices: the torques of each arm there
  detail::VertexSum sum = detail::minkowski_sum_pairs(where, p.polytope, q.polytope,
                                                                        HullOptions{}.tolerance);
  CapacityPolytope<Vepoli2Report> r;
  r.polytope = std::move(sum.polytope);
  r.report = {p.report.candidates + q.report.candidates, p.report.feasible + q.report.feasible};
  const Eigen::Index k = r.polytope.num_vertices(), n1 = J1.cols(), n2 = J2.cols();
  r.inputs.joint_torques.resize(n1 + n2, k);
  for (Eigen::Index v = 0; v < k; ++v) {
    r.inputs.joint_torques.col(v).head(n1) = p.inputs.col(sum.pairs(0, v)) + a1.bias;
    r.inputs.joint_torques.col(v).tail(n2) = q.inputs.col(sum.pairs(1, v)) + a2.bias;
  }
  return r;
}

CapacityPolytope<Vepoli2Report> force_polytope_intersection(
    const Eigen::Ref<const Eigen::MatrixXd>& J1, const Eigen::Ref<const Eigen::MatrixXd>& J2,
    const Eigen::Ref<const Eigen::VectorXd>& t1_min, const Eigen::Ref<const Eigen::VectorXd>& t1_max,
    const Eigen::Ref<const Eigen::VectorXd>& t2_min, const Eigen::Ref<const Eigen::VectorXd>& t2_max,
    const Eigen::Ref<const Eigen::VectorXd>& t1_bias, const Eigen::Ref<const Eigen::VectorXd>& t2_bias,
    const Vepoli2Options& options) {
  const std::string where = "force_polytope_intersection";
  const auto [a1, a2] = two_arm_limits(where, J1, J2, t1_min, t1_max, t2_min, t2_max, t1_bias, t2_bias);
  const Eigen::Index n1 = J1.cols(), n2 = J2.cols();
  Eigen::MatrixXd A(n1 + n2, J1.rows());
  A << J1.transpose(), J2.transpose();
  Eigen::VectorXd lo(n1 + n2), hi(n1 + n2);
  lo << a1.lo, a2.lo;
  hi << a1.hi, a2.hi;
  Vepoli2Result s;
  try {
    s = force_section(where, A, lo, hi, "the stacked [J1 J2]", options);
  } catch (const EmptySet&) {
    throw EmptySet(where + ": the intersection is empty: no force f satisfies both arms' limits "
                           "t_min <= J_i^T f + t_bias_i <= t_max at once");
  }
  CapacityPolytope<Vepoli2Report> r{std::move(s.polytope), {}, s.report, {}};
  Eigen::VectorXd bias(n1 + n2);
  bias << a1.bias, a2.bias;
  r.inputs.joint_torques = s.inputs.colwise() + bias;
  return r;
}

namespace {

/// After image_of_unit_ball wrote a non-finite B = J diag(s) into `out`: J's entries (check_jacobian's
/// message, `out` reset to a valid ellipsoid first), or else an overflow that centre_at_origin reports.
void refuse_non_finite(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& J, Ellipsoid& out) {
  if (J.allFinite()) return;
  reset_to_origin(out);
  check_jacobian(where, "J", J);
}

}  // namespace

void velocity_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& dq_max,
                        Ellipsoid& out) {
  static const std::string where = "velocity_ellipsoid";  // static: no allocation per call
  check_jacobian_shape_and_limits(where, J, "dq_max", dq_max, false);
  if (!image_of_unit_ball(J, dq_max, ColumnScale::times, out))
    refuse_non_finite(where, J, out);  // J diag(dq_max) not finite: J's entries, or an overflow (below)
  centre_at_origin(where, out);
}

void acceleration_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::MatrixXd>& M,
                            const Eigen::Ref<const Eigen::VectorXd>& t_max, Ellipsoid& out) {
  static const std::string where = "acceleration_ellipsoid";  // static: no allocation per call
  check_jacobian_shape_and_limits(where, J, "t_max", t_max, false);
  checks::finite(where, "J", J);
  const Eigen::MatrixXd B = jacobian_inverse_inertia(where, J, M);  // J M⁻¹
  static_cast<void>(image_of_unit_ball(B, t_max, ColumnScale::times, out));  // not finite: an overflow (below)
  centre_at_origin(where, out);
}

void force_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& t_max,
                     Ellipsoid& out) {
  static const std::string where = "force_ellipsoid";  // static: no allocation per call
  check_jacobian_shape_and_limits(where, J, "t_max", t_max, true);
  if (!image_of_unit_ball(J, t_max, ColumnScale::divided_by, out))  // radii = σ
    refuse_non_finite(where, J, out);  // J diag(t_max)⁻¹ not finite: J's entries, or an overflow
  EllipsoidAccess::Vector radii = EllipsoidAccess::radii(out);
  if (numerical_rank(radii, ellipsoid_rank_tolerance) < J.rows()) {
    reset_to_origin(out);  // a valid Ellipsoid under the exception
    throw UnboundedSet(where + ": the force ellipsoid is unbounded: argument 'J' has rank < " +
                       std::to_string(J.rows()) +
                       " (its rows), so a force in its left null space costs no joint torque");
  }
  radii = radii.cwiseInverse();  // 1/σ, in place
  centre_at_origin(where, out);
}

Ellipsoid velocity_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                             const Eigen::Ref<const Eigen::VectorXd>& dq_max) {
  Ellipsoid E = EllipsoidAccess::of_dim(J.rows());  // no allocation up to 6 rows
  velocity_ellipsoid(J, dq_max, E);
  return E;
}

Ellipsoid acceleration_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                 const Eigen::Ref<const Eigen::MatrixXd>& M,
                                 const Eigen::Ref<const Eigen::VectorXd>& t_max) {
  Ellipsoid E = EllipsoidAccess::of_dim(J.rows());  // no allocation up to 6 rows
  acceleration_ellipsoid(J, M, t_max, E);
  return E;
}

Ellipsoid force_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                          const Eigen::Ref<const Eigen::VectorXd>& t_max) {
  Ellipsoid E = EllipsoidAccess::of_dim(J.rows());  // no allocation up to 6 rows
  force_ellipsoid(J, t_max, E);
  return E;
}

}  // namespace capkit::metrics::robot
