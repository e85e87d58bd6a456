#include "capkit/capacity/metrics/cooperation.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"

namespace capkit::metrics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void solver_failure(const std::string& where, const LpResult& result) {
  throw SolverError(where + ": the LP ended with status " + to_string(result.status), result.message);
}

Eigen::VectorXd unit_direction(const std::string& where, const std::string& name,
                               const Eigen::Ref<const Eigen::VectorXd>& direction, Eigen::Index m) {
  checks::size(where, name, direction, m, "(the task dimension)");
  checks::finite(where, name, direction);
  const double norm = direction.norm();
  if (!(norm > 0)) checks::fail(where, name, "is zero, expected a non-zero direction");
  return direction / norm;
}

void same_task_dim(const std::string& where, const ArmForceModel& human,
                   const ArmForceModel& robot) {
  if (human.task_dim() != robot.task_dim()) {
    std::ostringstream s;
    s << "has task dimension " << robot.task_dim() << " (rows of J), expected "
      << human.task_dim() << " (the human's)";
    checks::fail(where, "robot", s.str());
  }
}

// The LP of max dᵀ f over F: variables [f (m, free); u (k, box)], rows Jᵀ f − N u = −τ_bias.
LinearProgram force_set_program(const ArmForceModel& arm) {
  const Eigen::Index m = arm.J().rows(), n = arm.J().cols(), k = arm.N().cols();
  Eigen::MatrixXd A(n, m + k);
  A << arm.J().transpose(), -arm.N();
  Eigen::VectorXd lower(m + k), upper(m + k);
  lower << Eigen::VectorXd::Constant(m, -kInf), arm.u_min();
  upper << Eigen::VectorXd::Constant(m, kInf), arm.u_max();
  return LinearProgram(A, -arm.tau_bias(), -arm.tau_bias(), lower, upper);
}

double solve_support(const std::string& where, ClpSolver& solver, const Eigen::VectorXd& d,
                     Eigen::Index k) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(d.size() + k);
  c.head(d.size()) = d;
  const LpResult result = solver.maximize(c);
  switch (result.status) {
    case LpStatus::optimal: return result.objective;
    case LpStatus::infeasible:
      throw EmptySet(where + ": the force set is empty (tau_bias is beyond what the actuator "
                             "limits can supply)");
    case LpStatus::unbounded: {
      std::ostringstream s;
      s << where << ": the force set is unbounded along (" << d.transpose()
        << ") (J is rank deficient: the arm cannot resist some force)";
      throw UnboundedSet(s.str());
    }
    default: solver_failure(where, result);
  }
}

}  // namespace

ArmForceModel::ArmForceModel(const Eigen::Ref<const Eigen::MatrixXd>& J,
                             const Eigen::Ref<const Eigen::MatrixXd>& N,
                             const Eigen::Ref<const Eigen::VectorXd>& u_min,
                             const Eigen::Ref<const Eigen::VectorXd>& u_max,
                             const Eigen::Ref<const Eigen::VectorXd>& tau_bias) {
  const std::string where = "ArmForceModel";
  if (J.rows() < 1 || J.cols() < 1) checks::fail(where, "J", "is empty, expected m x n with m, n >= 1");
  checks::finite(where, "J", J);
  if (N.cols() < 1) checks::fail(where, "N", "has no columns, expected n x k with k >= 1");
  checks::shape(where, "N", N, J.cols(), N.cols(), "(rows: the columns of J)");
  checks::finite(where, "N", N);
  checks::size(where, "u_min", u_min, N.cols(), "(the columns of N)");
  checks::bounds(where, "u_min", u_min, "u_max", u_max);
  checks::size(where, "tau_bias", tau_bias, J.cols(), "(the columns of J)");
  checks::finite(where, "tau_bias", tau_bias);
  J_ = J;
  N_ = N;
  u_min_ = u_min;
  u_max_ = u_max;
  tau_bias_ = tau_bias;
}

ArmForceModel ArmForceModel::robot(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                   const Eigen::Ref<const Eigen::VectorXd>& t_min,
                                   const Eigen::Ref<const Eigen::VectorXd>& t_max,
                                   const Eigen::Ref<const Eigen::VectorXd>& t_bias) {
  return ArmForceModel(J, Eigen::MatrixXd::Identity(J.cols(), J.cols()), t_min, t_max, t_bias);
}

double max_force_along(const ArmForceModel& arm, const Eigen::Ref<const Eigen::VectorXd>& direction,
                       const LpOptions& options) {
  const std::string where = "max_force_along";
  const Eigen::VectorXd d = unit_direction(where, "direction", direction, arm.task_dim());
  ClpSolver solver(force_set_program(arm), options);
  return solve_support(where, solver, d, arm.N().cols());
}

std::vector<DirectionalForce> max_forces_along(const ArmForceModel& human,
                                               const ArmForceModel& robot,
                                               const std::vector<NamedDirection>& directions,
                                               const LpOptions& options) {
  const std::string where = "max_forces_along";
  same_task_dim(where, human, robot);
  std::vector<DirectionalForce> out;
  std::vector<Eigen::VectorXd> units;
  for (std::size_t i = 0; i < directions.size(); ++i)
    units.push_back(unit_direction(where, "directions[" + std::to_string(i) + "] ('" +
                                              directions[i].name + "')",
                                   directions[i].direction, human.task_dim()));
  ClpSolver human_solver(force_set_program(human), options);
  ClpSolver robot_solver(force_set_program(robot), options);
  for (std::size_t i = 0; i < directions.size(); ++i) {
    DirectionalForce f;
    f.name = directions[i].name;
    f.direction = units[i];
    f.human = solve_support(where + " (human)", human_solver, units[i], human.N().cols());
    f.robot = solve_support(where + " (robot)", robot_solver, units[i], robot.N().cols());
    f.together = f.human + f.robot;
    out.push_back(f);
  }
  return out;
}

TaskForceResult assess_task_forces(const ArmForceModel& human, const ArmForceModel& robot,
                                   const Eigen::Ref<const Eigen::MatrixXd>& required,
                                   const LpOptions& options) {
  const std::string where = "assess_task_forces";
  same_task_dim(where, human, robot);
  const Eigen::Index m = human.task_dim();
  if (required.cols() < 1) checks::fail(where, "required", "has no columns, expected m x K, K >= 1");
  checks::shape(where, "required", required, m, required.cols(), "(rows: the task dimension)");
  checks::finite(where, "required", required);

  const Eigen::MatrixXd& Jh = human.J();
  const Eigen::MatrixXd& Jr = robot.J();
  const Eigen::Index nh = Jh.cols(), nr = Jr.cols(), kh = human.N().cols(), kr = robot.N().cols();

  // Human alone: ∃ u_h ∈ box with N_h u_h = J_hᵀ f* + τ_h (variables u_h).
  // Pair: variables [p (m) ≥ 0; q (m) ≥ 0; u_h; u_r], f_r = p − q, minimise 1ᵀ(p + q) subject to
  //   −J_hᵀ p + J_hᵀ q − N_h u_h = −τ_h − J_hᵀ f*   (the human produces f* − f_r)
  //    J_rᵀ p − J_rᵀ q − N_r u_r = −τ_r              (the robot produces f_r)
  Eigen::MatrixXd A_pair = Eigen::MatrixXd::Zero(nh + nr, 2 * m + kh + kr);
  A_pair.block(0, 0, nh, m) = -Jh.transpose();
  A_pair.block(0, m, nh, m) = Jh.transpose();
  A_pair.block(0, 2 * m, nh, kh) = -human.N();
  A_pair.block(nh, 0, nr, m) = Jr.transpose();
  A_pair.block(nh, m, nr, m) = -Jr.transpose();
  A_pair.block(nh, 2 * m + kh, nr, kr) = -robot.N();
  Eigen::VectorXd lower(2 * m + kh + kr), upper(2 * m + kh + kr);
  lower << Eigen::VectorXd::Zero(2 * m), human.u_min(), robot.u_min();
  upper << Eigen::VectorXd::Constant(2 * m, kInf), human.u_max(), robot.u_max();
  Eigen::VectorXd cost = Eigen::VectorXd::Zero(2 * m + kh + kr);
  cost.head(2 * m).setOnes();

  TaskForceResult out;
  out.human_alone = true;
  out.together = true;
  for (Eigen::Index j = 0; j < required.cols(); ++j) {
    TaskForceAssessment a;
    a.required = required.col(j);
    const Eigen::VectorXd rhs_h = human.tau_bias() + Jh.transpose() * a.required;

    ClpSolver alone(LinearProgram(human.N(), rhs_h, rhs_h, human.u_min(), human.u_max()), options);
    const LpResult r_alone = alone.maximize(Eigen::VectorXd::Zero(kh));
    ++out.report.lps_solved;
    out.report.iterations += r_alone.iterations;
    if (r_alone.status != LpStatus::optimal && r_alone.status != LpStatus::infeasible)
      solver_failure(where + " (human alone)", r_alone);
    a.human_alone = r_alone.optimal();

    Eigen::VectorXd rows(nh + nr);
    rows << -rhs_h, -robot.tau_bias();
    ClpSolver pair(LinearProgram(A_pair, rows, rows, lower, upper), options);
    const LpResult r = pair.minimize(cost);
    ++out.report.lps_solved;
    out.report.iterations += r.iterations;
    if (r.status != LpStatus::optimal && r.status != LpStatus::infeasible)
      solver_failure(where + " (human and robot)", r);
    a.together = r.optimal();
    if (!a.together) {  // beyond the pair (or the robot cannot even hold itself)
      a.robot_force = Eigen::VectorXd::Constant(m, kNaN);
      a.robot_force_norm = kNaN;
      a.human_force = Eigen::VectorXd::Constant(m, kNaN);
      a.human_actuation = Eigen::VectorXd::Constant(kh, kNaN);
      a.robot_actuation = Eigen::VectorXd::Constant(kr, kNaN);
    } else if (a.human_alone) {  // exactly no robot force: the human's own solution
      a.robot_force = Eigen::VectorXd::Zero(m);
      a.robot_force_norm = 0;
      a.human_force = a.required;
      a.human_actuation = r_alone.x;
      a.robot_actuation = r.x.tail(kr);
    } else {
      a.robot_force = r.x.head(m) - r.x.segment(m, m);
      a.robot_force_norm = a.robot_force.lpNorm<1>();
      a.human_force = a.required - a.robot_force;
      a.human_actuation = r.x.segment(2 * m, kh);
      a.robot_actuation = r.x.tail(kr);
    }
    out.human_alone = out.human_alone && a.human_alone;
    out.together = out.together && a.together;
    out.max_robot_force_norm =
        out.together ? std::max(out.max_robot_force_norm, a.robot_force_norm) : kNaN;
    out.forces.push_back(std::move(a));
  }
  return out;
}

}  // namespace capkit::metrics
