#include "capkit/capacity/metrics/human_metrics.hpp"

#include <Eigen/Dense>
#include <sstream>
#include <utility>

#include "capkit/capacity/checks.hpp"
#include "geometry/ellipsoid_building.hpp"
#include "metrics/metric_checks.hpp"
#include "capkit/capacity/numerical_rank.hpp"

namespace capkit::metrics::human {
namespace {
using namespace detail;

void check_moment_arms(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& N,
                       Eigen::Index joints, const std::string& why) {
  if (joints >= 0) checks::shape(where, "N", N, joints, N.cols(), why);
  if (N.rows() < 1 || N.cols() < 1) {
    std::ostringstream s;
    s << "is " << N.rows() << "x" << N.cols() << ", expected at least one joint and one muscle";
    checks::fail(where, "N", s.str());
  }
  checks::finite(where, "N", N);
}

void check_positive(const std::string& where, const std::string& name,
                    const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Index size, bool strict) {
  checks::size(where, name, v, size, "(the columns of N)");
  checks::limits(where, name, v, strict);
}

/// U Σ⁻¹ for A = U Σ Vᵀ (n × L, rank n): (A Aᵀ)^{-1/2} up to a rotation.
Eigen::MatrixXd inverse_square_root_factor(const std::string& where, const std::string& what,
                                           const Eigen::Ref<const Eigen::MatrixXd>& A) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU);
  const Eigen::VectorXd& s = svd.singularValues();
  if (numerical_rank(s, ellipsoid_rank_tolerance) < A.rows())
    checks::fail(where, "N", "has rank < " + std::to_string(A.rows()) + " (its rows): " + what);
  return svd.matrixU() * s.cwiseInverse().asDiagonal();
}

/// The ellipsoid {A diag(s) u | ‖u‖ <= 1} centred at 0 (s empty: {A u}).
Ellipsoid centred_image_of_unit_ball(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& A,
                                     const Eigen::Ref<const Eigen::VectorXd>& s) {
  Ellipsoid E = EllipsoidAccess::of_dim(A.rows());
  // A's entries are checked: non-finite B would be an overflow, which centre_at_origin reports
  static_cast<void>(image_of_unit_ball(A, s, ColumnScale::times, E));
  centre_at_origin(where, E);
  return E;
}

CapacityPolytope<HpsmReport> muscle_zonotope(const Eigen::Ref<const Eigen::MatrixXd>& B,
                                     const Eigen::Ref<const Eigen::MatrixXd>& N,
                                     const Eigen::Ref<const Eigen::VectorXd>& F_min,
                                     const Eigen::Ref<const Eigen::VectorXd>& F_max,
                                     const HpsmOptions& options) {
  ZonotopeResult z = hpsm(B, F_min, F_max, options);
  CapacityPolytope<HpsmReport> r;
  r.inputs.joint_torques = N * z.inputs;
  r.polytope = std::move(z.polytope);
  r.inputs.muscle_forces = std::move(z.inputs);
  r.report = z.report;
  return r;
}
}  // namespace

CapacityPolytope<HpsmReport> joint_torques_polytope(const Eigen::Ref<const Eigen::MatrixXd>& N,
                                            const Eigen::Ref<const Eigen::VectorXd>& F_min,
                                            const Eigen::Ref<const Eigen::VectorXd>& F_max,
                                            const HpsmOptions& options) {
  const std::string where = "joint_torques_polytope";
  check_moment_arms(where, N, -1, "");
  checks::bounds(where, "F_min", F_min, "F_max", F_max, N.cols(), "(the columns of N)");
  return muscle_zonotope(N, N, F_min, F_max, options);
}

CapacityPolytope<HpsmReport> acceleration_polytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                           const Eigen::Ref<const Eigen::MatrixXd>& N,
                                           const Eigen::Ref<const Eigen::MatrixXd>& M,
                                           const Eigen::Ref<const Eigen::VectorXd>& F_min,
                                           const Eigen::Ref<const Eigen::VectorXd>& F_max,
                                           const HpsmOptions& options) {
  const std::string where = "acceleration_polytope";
  check_jacobian(where, "J", J);
  check_moment_arms(where, N, J.cols(), "(rows: the columns of J)");
  checks::bounds(where, "F_min", F_min, "F_max", F_max, N.cols(), "(the columns of N)");
  const Eigen::MatrixXd B = J * solve_inertia(where, M, N);
  return muscle_zonotope(B, N, F_min, F_max, options);
}

Ellipsoid velocity_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                             const Eigen::Ref<const Eigen::MatrixXd>& N,
                             const Eigen::Ref<const Eigen::VectorXd>& dl_max) {
  static const std::string where = "velocity_ellipsoid";  // static: no allocation per call
  check_jacobian(where, "J", J);
  check_moment_arms(where, N, J.cols(), "(rows: the columns of J)");
  check_positive(where, "dl_max", dl_max, N.cols(), true);
  Eigen::MatrixXd factor;
  try {
    factor = inverse_square_root_factor(where, "", N * dl_max.cwiseInverse().asDiagonal());
  } catch (const InvalidArgument&) {
    throw UnboundedSet(where + ": the velocity ellipsoid is unbounded: argument 'N' has rank < " +
                       std::to_string(N.rows()) +
                       " (its rows), so some joint velocity stretches no muscle");
  }
  return centred_image_of_unit_ball(where, J * factor, Eigen::VectorXd());
}

Ellipsoid acceleration_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                 const Eigen::Ref<const Eigen::MatrixXd>& N,
                                 const Eigen::Ref<const Eigen::MatrixXd>& M,
                                 const Eigen::Ref<const Eigen::VectorXd>& F_max) {
  static const std::string where = "acceleration_ellipsoid";  // static: no allocation per call
  check_jacobian(where, "J", J);
  check_moment_arms(where, N, J.cols(), "(rows: the columns of J)");
  check_positive(where, "F_max", F_max, N.cols(), false);
  const Eigen::MatrixXd B = J * solve_inertia(where, M, N);
  return centred_image_of_unit_ball(where, B, F_max);
}

Ellipsoid force_ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J,
                          const Eigen::Ref<const Eigen::MatrixXd>& N,
                          const Eigen::Ref<const Eigen::VectorXd>& F_max) {
  static const std::string where = "force_ellipsoid";  // static: no allocation per call
  check_jacobian(where, "J", J);
  check_moment_arms(where, N, J.cols(), "(rows: the columns of J)");
  check_positive(where, "F_max", F_max, N.cols(), true);
  const Eigen::MatrixXd factor = inverse_square_root_factor(
      where, "some joint torque no muscle produces", N * F_max.asDiagonal());
  Ellipsoid E = EllipsoidAccess::of_dim(J.rows());
  static_cast<void>(image_of_unit_ball(J * factor, Eigen::VectorXd(), ColumnScale::times, E));  // radii = σ
  EllipsoidAccess::Vector radii = EllipsoidAccess::radii(E);
  if (numerical_rank(radii, ellipsoid_rank_tolerance) < J.rows())
    throw UnboundedSet(where + ": the force ellipsoid is unbounded: argument 'J' has rank < " +
                       std::to_string(J.rows()) +
                       " (its rows), so a force in its left null space costs no joint torque");
  radii = radii.cwiseInverse();  // 1/σ, in place
  centre_at_origin(where, E);
  return E;
}

}  // namespace capkit::metrics::human
