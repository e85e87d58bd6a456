#include "capkit/musculoskeletal/human_capacity.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <exception>
#include <iomanip>
#include <sstream>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/metrics/set_failures.hpp"
#include "capkit/capacity/metrics/human_metrics.hpp"
#include "capkit/capacity/metrics/human_metrics_ichm.hpp"

namespace capkit::musculoskeletal {
namespace {

constexpr const char* axis_names[] = {"x", "y", "z"};

std::string vector_text(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::ostringstream s;
  s << std::setprecision(4) << "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v(i);
  s << ")";
  return s.str();
}

TaskSpace select(const Evaluation& e, std::vector<int> axes) {
  TaskSpace t;
  t.J.resize(static_cast<Eigen::Index>(axes.size()), e.J.cols());
  for (std::size_t i = 0; i < axes.size(); ++i) t.J.row(static_cast<Eigen::Index>(i)) = e.J.row(axes[i]);
  t.axes = std::move(axes);
  return t;
}

// The force sets are unbounded when J_t has rank < dim: a force in its left null space costs no
// torque. Said here in the words of the posture (capacity/ would only name J's rank).
void require_full_rank(const std::string& where, const Evaluation& e, const TaskSpace& task) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(task.J, Eigen::ComputeFullU);
  const Eigen::VectorXd& s = svd.singularValues();
  Eigen::Index rank = 0;
  while (rank < s.size() && s(rank) > 1e-10 * s(0) && s(rank) > 0) ++rank;
  const Eigen::Index dim = task.J.rows();
  if (rank == dim) return;
  // A force direction that costs no torque, printed without rounding noise and sign-normalised.
  Eigen::VectorXd direction = svd.matrixU().col(dim - 1);
  Eigen::Index largest = 0;
  direction.cwiseAbs().maxCoeff(&largest);
  if (direction(largest) < 0) direction = -direction;
  direction = direction.unaryExpr([](double x) { return std::abs(x) < 1e-9 ? 0.0 : x; });
  std::ostringstream m;
  m << where << ": the posture q = " << vector_text(e.q) << " is singular in the task space "
    << task_axes_name(task.axes) << ": J has rank " << rank << " < " << dim << " (singular values "
    << vector_text(s) << "), so a hand force along " << vector_text(direction)
    << " needs no joint torque and the force set is unbounded; use a non-singular posture or fewer "
       "task axes (HumanCapacityOptions::task_axes, capkit analyse --task-axes)";
  throw UnboundedSet(m.str());
}

}  // namespace

std::string task_axes_name(const std::vector<int>& axes) {
  std::string s;
  for (const int a : axes) {
    if (!s.empty()) s += ",";
    s += (a >= 0 && a < 3) ? axis_names[a] : "?";
  }
  return s;
}

TaskSpace task_space(const Evaluation& e, const std::optional<std::vector<int>>& axes) {
  const std::string where = "task_space";
  if (axes) {
    if (axes->empty() || axes->size() > 3)
      checks::fail(where, "task_axes", "has " + std::to_string(axes->size()) +
                                           " axes, expected 1 to 3 of 0 (x), 1 (y), 2 (z)");
    for (std::size_t i = 0; i < axes->size(); ++i) {
      const int a = (*axes)[i];
      if (a < 0 || a > 2)
        checks::fail(where, "task_axes", "holds " + std::to_string(a) + ", expected 0 (x), 1 (y) or 2 (z)");
      for (std::size_t j = 0; j < i; ++j)
        if ((*axes)[j] == a) checks::fail(where, "task_axes", "holds axis " + std::string(axis_names[a]) + " twice");
    }
    return select(e, *axes);
  }
  const double scale = e.J.norm();
  std::vector<int> moving, still;
  for (int a = 0; a < 3; ++a) (scale > 0 && e.J.row(a).norm() <= 1e-12 * scale ? still : moving).push_back(a);
  if (moving.empty() || still.empty()) {
    TaskSpace t = select(e, {0, 1, 2});
    t.automatic = true;
    return t;
  }
  TaskSpace t = select(e, moving);
  t.automatic = true;
  t.note = "the end effector cannot move along " + task_axes_name(still) + " (J's " + task_axes_name(still) +
           (still.size() == 1 ? " row is" : " rows are") + " zero: a planar model), so the task space is " +
           task_axes_name(moving);
  return t;
}

IchmProblem force_polytope_problem(const Evaluation& e, const TaskSpace& task,
                                   const Eigen::Ref<const Eigen::VectorXd>& tau_bias) {
  checks::size("force_polytope_problem", "tau_bias", tau_bias, e.J.cols(), "(the coordinates of J)");
  const MovingCoordinates m = moving_coordinates(e, task.J);
  return metrics::human::force_polytope_problem(m.J, m.N, e.F_min, e.F_max, m.reduce(tau_bias));
}

IchmProblem velocity_polytope_problem(const Evaluation& e, const TaskSpace& task) {
  const MovingCoordinates m = moving_coordinates(e, task.J);
  return metrics::human::velocity_polytope_problem(m.J, m.N, e.dl_min, e.dl_max);
}

IchmProblem acceleration_polytope_problem(const Evaluation& e, const TaskSpace& task,
                                          const Eigen::Ref<const Eigen::VectorXd>& tau_bias) {
  checks::size("acceleration_polytope_problem", "tau_bias", tau_bias, e.J.cols(), "(the coordinates of J)");
  const MovingCoordinates m = moving_coordinates(e, task.J);
  IchmProblem p;
  p.A = m.M;
  p.B = m.N;
  p.y_min = e.F_min;
  p.y_max = e.F_max;
  p.b = -m.reduce(tau_bias);
  p.P = m.J;
  return p;
}

namespace {

// The joint quantities of a set computed in the moving coordinates, back in q.
CapacityPolytope<IchmReport> lifted(CapacityPolytope<IchmReport> set, const MovingCoordinates& m) {
  set.inputs.joint_torques = m.lift(set.inputs.joint_torques);
  set.inputs.joint_velocities = m.lift(set.inputs.joint_velocities);
  set.inputs.joint_accelerations = m.lift(set.inputs.joint_accelerations);
  return set;
}

CapacityPolytope<IchmReport> force_polytope(const Evaluation& e, const TaskSpace& task, const MovingCoordinates& m,
                                            const Eigen::Ref<const Eigen::VectorXd>& tau_bias,
                                            const IchmOptions& options) {
  require_full_rank("force_polytope", e, task);
  return lifted(metrics::human::force_polytope(m.J, m.N, e.F_min, e.F_max, m.reduce(tau_bias), options), m);
}

Ellipsoid force_ellipsoid(const Evaluation& e, const TaskSpace& task, const MovingCoordinates& m) {
  require_full_rank("force_ellipsoid", e, task);
  // A muscle with F_max = 0 (a fibre far from its optimal length) has F = 0 in the set: leave it out
  // (the same set; capacity/'s closed form asks for F_max > 0 to scale by diag(F_max)⁻¹).
  std::vector<Eigen::Index> active;
  for (Eigen::Index i = 0; i < e.F_max.size(); ++i)
    if (e.F_max(i) != 0) active.push_back(i);
  return metrics::human::force_ellipsoid(m.J, m.N(Eigen::all, active), e.F_max(active));
}


}  // namespace

HumanCapacity human_capacity(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const multibody::EndEffector& end_effector, const HumanCapacityOptions& options) {
  EvaluationOptions eval = options.evaluation;
  eval.mass_matrix = true;
  eval.muscles = true;
  Evaluation evaluation = evaluate(evaluator, q, end_effector, eval);
  TaskSpace task = task_space(evaluation, options.task_axes);
  return human_capacity(std::move(evaluation), std::move(task), options);
}

HumanCapacity human_capacity(Evaluation evaluation, TaskSpace task, const HumanCapacityOptions& options) {
  const std::string where = "human_capacity";
  const Eigen::Index n = evaluation.J.cols();
  if (evaluation.N.rows() != n || evaluation.N.cols() == 0)
    checks::fail(where, "evaluation", "has no moment arms N, expected an evaluation with its muscles");
  checks::shape(where, "evaluation.M", evaluation.M, n, n, "(an evaluation with its mass matrix)");
  checks::shape(where, "task.J", task.J, static_cast<Eigen::Index>(task.axes.size()), n,
                "(one row per task axis, the columns of the evaluation's J)");
  HumanCapacity out;
  out.evaluation = std::move(evaluation);
  out.task = std::move(task);
  const Evaluation& e = out.evaluation;
  const TaskSpace& t = out.task;
  out.tau_bias = options.gravity_bias ? e.gravity : Eigen::VectorXd::Zero(n);
  out.moving = moving_coordinates(e, t.J);
  const MovingCoordinates& m = out.moving;
  const HumanMetricSwitches& c = options.compute;
  metrics::compute_set(c.force_polytope, "force_polytope", out.force_polytope, out.failures,
          [&] { return force_polytope(e, t, m, out.tau_bias, options.force); }, &out.failure_kinds);
  metrics::compute_set(c.velocity_polytope, "velocity_polytope", out.velocity_polytope, out.failures, [&] {
    return lifted(metrics::human::velocity_polytope(m.J, m.N, e.dl_min, e.dl_max, options.velocity), m);
  }, &out.failure_kinds);
  metrics::compute_set(c.acceleration_polytope, "acceleration_polytope", out.acceleration_polytope, out.failures, [&] {
    return lifted(metrics::human::acceleration_polytope_ichm(m.J, m.N, m.M, e.F_min, e.F_max, m.reduce(out.tau_bias),
                                                             options.acceleration),
                  m);
  }, &out.failure_kinds);
  metrics::compute_set(c.force_ellipsoid, "force_ellipsoid", out.force_ellipsoid, out.failures,
          [&] { return force_ellipsoid(e, t, m); }, &out.failure_kinds);
  metrics::compute_set(c.velocity_ellipsoid, "velocity_ellipsoid", out.velocity_ellipsoid, out.failures,
          [&] { return metrics::human::velocity_ellipsoid(m.J, m.N, e.dl_max); }, &out.failure_kinds);
  metrics::compute_set(c.acceleration_ellipsoid, "acceleration_ellipsoid", out.acceleration_ellipsoid, out.failures,
          [&] { return metrics::human::acceleration_ellipsoid(m.J, m.N, m.M, e.F_max); }, &out.failure_kinds);
  return out;
}

}  // namespace capkit::musculoskeletal
