// The end-effector Jacobians, mass matrix and gravity torques at a posture (evaluator.hpp), from
// the body Jacobians of kinematics.cpp.
#include "capkit/capacity/checks.hpp"
#include "capkit/multibody/evaluator.hpp"
#include "capkit/multibody/kinematics.hpp"
#include "evaluator_state.hpp"

namespace capkit::multibody {

namespace {

using Impl = Evaluator::Impl;

// Linear Jacobian (3 × n) of the point at ground offset r from body b's origin.
void station_jacobian(const Kinematics& k, int b, const Eigen::Vector3d& r, Eigen::Matrix3Xd& J) {
  const Kinematics::Jacobian Jb = k.jacobian(b);
  for (Eigen::Index s = 0; s < J.cols(); ++s)
    J.col(s) = Jb.block<3, 1>(3, s) + Jb.block<3, 1>(0, s).cross(r);
}

// End effector (`offset` in the frame `target`): pose, J6 (angular rows first), J.
void end_effector(const Kinematics& k, const Impl::Target& target, const Eigen::Vector3d& offset,
                  Workspace::Data& w, Evaluation& out) {
  const Eigen::Matrix3d& R = k.rotation(target.body);
  const Eigen::Vector3d r_station = R * (target.X_BF * offset);
  out.position = k.origin(target.body) + r_station;
  out.pose = Eigen::Isometry3d::Identity();
  out.pose.linear() = R * target.X_BF.linear();
  out.pose.translation() = out.position;
  out.J6.resize(6, k.q().size());
  out.J6.topRows<3>() = k.jacobian(target.body).topRows<3>();
  station_jacobian(k, target.body, r_station, w.scratch_linear);
  out.J6.bottomRows<3>() = w.scratch_linear;
  out.J = w.scratch_linear;
}

// Gravity torque g = ∂V/∂q = −Σ J_cᵀ m g, and the mass matrix M = Σ m J_cᵀ J_c + J_ωᵀ I J_ω
// (J_c the Jacobian of the centre of mass, I the inertia about it in ground axes).
void dynamics(const Impl& impl, const Kinematics& k, bool mass_matrix, Workspace::Data& w, Evaluation& out) {
  const Eigen::Index n = k.q().size();
  out.gravity.setZero(n);
  if (mass_matrix) out.M.setZero(n, n);
  for (const Impl::Mass& m : impl.masses) {
    const Eigen::Matrix3d& R = k.rotation(m.body);
    station_jacobian(k, m.body, R * m.com, w.scratch_linear);
    out.gravity.noalias() -= w.scratch_linear.transpose() * (m.mass * impl.model.gravity);
    if (!mass_matrix) continue;
    const auto J_omega = k.jacobian(m.body).topRows<3>();
    w.scratch_angular.noalias() = (R * m.inertia * R.transpose()) * J_omega;
    out.M.noalias() += m.mass * (w.scratch_linear.transpose() * w.scratch_linear);
    out.M.noalias() += J_omega.transpose() * w.scratch_angular;
  }
  if (mass_matrix)  // exactly symmetric
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < i; ++j) out.M(i, j) = out.M(j, i) = 0.5 * (out.M(i, j) + out.M(j, i));
}

// Everything from the kinematics the workspace holds, for the point `offset` in the frame `target`,
// into `out`.
void evaluation_at(Workspace::Data& w, const Impl::Target& target, const Eigen::Vector3d& offset,
                   const EvaluationOptions& options, Evaluation& out) {
  const Kinematics& k = w.kinematics;
  out.q = k.q();
  end_effector(k, target, offset, w, out);
  if (!options.mass_matrix) out.M.resize(0, 0);
  dynamics(*w.owner, k, options.mass_matrix, w, out);
}

Evaluation evaluation_at(Workspace::Data& w, const Impl::Target& target, const Eigen::Vector3d& offset,
                         const EvaluationOptions& options) {
  Evaluation out;
  evaluation_at(w, target, offset, options, out);
  return out;
}

void check_offset(const EndEffector& end_effector) {  // (the names are strings: made only on failure)
  if (!end_effector.offset.allFinite()) checks::finite("evaluate", "end_effector.offset", end_effector.offset);
}

}  // namespace

Evaluation evaluate(const Evaluator& evaluator, Workspace& workspace, const Kinematics& kinematics,
                    const EndEffector& end_effector, const EvaluationOptions& options) {
  Workspace::Data& w = workspace.memory(evaluator, "evaluate");
  if (&kinematics != &w.kinematics)
    checks::fail("evaluate", "kinematics", "is not the kinematics 'workspace' holds (kinematics(evaluator, "
                                           "workspace, q) returns them)");
  check_offset(end_effector);
  return evaluation_at(w, w.owner->target(end_effector.frame), end_effector.offset, options);
}

void evaluate(const Evaluator& evaluator, Workspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& q,
              const EndEffector& end_effector, const EvaluationOptions& options, Evaluation& out) {
  Workspace::Data& w = workspace.memory(evaluator, "evaluate");
  evaluator.check_posture("evaluate", q);
  check_offset(end_effector);
  const Impl::Target& target = w.owner->target(end_effector.frame);  // reported before any work
  w.compute_kinematics(q);
  evaluation_at(w, target, end_effector.offset, options, out);
}

Evaluation evaluate(const Evaluator& evaluator, Workspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const EndEffector& end_effector, const EvaluationOptions& options) {
  Evaluation out;
  evaluate(evaluator, workspace, q, end_effector, options, out);
  return out;
}

Evaluation evaluate(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const EndEffector& end_effector, const EvaluationOptions& options) {
  Workspace workspace(evaluator);
  return evaluate(evaluator, workspace, q, end_effector, options);
}

Eigen::Isometry3d end_effector_pose(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const EndEffector& end_effector) {
  evaluator.check_posture("end_effector_pose", q);
  EvaluationOptions kinematics_only;
  kinematics_only.mass_matrix = false;
  return evaluate(evaluator, q, end_effector, kinematics_only).pose;
}

double kinetic_energy(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& dq) {
  Workspace workspace(evaluator);
  Workspace::Data& w = workspace.memory(evaluator, "kinetic_energy");
  const Impl& impl = *w.owner;
  evaluator.check_posture("kinetic_energy", q);
  checks::size("kinetic_energy", "dq", dq, evaluator.dof(), "(the independent coordinates)");
  checks::finite("kinetic_energy", "dq", dq);
  (void)kinematics(evaluator, workspace, q);
  SimTK::Vector& U = w.state.updU();
  for (std::size_t m = 0; m < impl.mobilities.size(); ++m) {
    const Impl::Mobility& mo = impl.mobilities[m];
    U[mo.u] = mo.slot >= 0 ? w.coefficient(static_cast<Eigen::Index>(m)) * dq(mo.slot) : 0.0;
  }
  impl.system.realize(w.state, SimTK::Stage::Velocity);
  return impl.matter.calcKineticEnergy(w.state);
}

double potential_energy(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q) {
  evaluator.check_posture("potential_energy", q);
  const Model& model = evaluator.model();
  Workspace workspace(evaluator);
  const Kinematics& k = kinematics(evaluator, workspace, q);
  double V = 0.0;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    if (!(b.mass > 0.0)) continue;
    const int body = static_cast<int>(i) + 1;
    V -= b.mass * model.gravity.dot(k.origin(body) + k.rotation(body) * b.com);
  }
  return V;
}

}  // namespace capkit::multibody
