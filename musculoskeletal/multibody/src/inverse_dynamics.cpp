// Inverse dynamics through Simbody's residual forces (inverse_dynamics.hpp).
#include "capkit/multibody/inverse_dynamics.hpp"

#include <cmath>
#include <string>

#include "capkit/capacity/checks.hpp"
#include "evaluator_state.hpp"

namespace capkit::multibody {

namespace {

using Impl = Evaluator::Impl;

// f''(x) by central differences of the exact f' (0 for constant and linear functions).
double curvature(const Function& f, double x) {
  const double h = 1e-5 * std::max(1.0, std::abs(x));
  return (f.derivative(x + h) - f.derivative(x - h)) / (2.0 * h);
}

// ∂²θ_m/∂q_s² for mobility m, θ_m = f(q_c), q_c = g(q_s) (g a coupler, or the identity).
double mobility_curvature(const Impl& impl, const Impl::Mobility& mo, const Kinematics& k) {
  const double qc = k.coordinates()(mo.coordinate), rate = k.coordinate_rates()(mo.coordinate);
  double result = curvature(mo.function, qc) * rate * rate;
  const int coupler = impl.coordinates[static_cast<std::size_t>(mo.coordinate)].coupler;
  if (coupler >= 0) {
    const Function& g = impl.model.couplers[static_cast<std::size_t>(coupler)].function;
    const double qs = k.coordinates()(impl.coupler_independent[static_cast<std::size_t>(coupler)]);
    result += mo.function.derivative(qc) * curvature(g, qs);
  }
  return result;
}

}  // namespace

Eigen::VectorXd inverse_dynamics(const Evaluator& evaluator, Workspace& workspace,
                                 const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  const std::string where = "inverse_dynamics";
  evaluator.check_posture(where, q);
  for (const auto& [name, v] : {std::pair{"qd", &qd}, std::pair{"qdd", &qdd}}) {
    checks::size(where, name, *v, evaluator.dof(), "(the independent coordinates)");
    checks::finite(where, name, *v);
  }
  const Kinematics& k = kinematics(evaluator, workspace, q);
  Workspace::Data& w = workspace.memory(evaluator, where.c_str());
  const Impl& impl = *w.owner;
  SimTK::Vector& U = w.state.updU();
  SimTK::Vector udot(w.state.getNU(), 0.0);
  for (std::size_t m = 0; m < impl.mobilities.size(); ++m) {
    const Impl::Mobility& mo = impl.mobilities[m];
    if (mo.slot < 0) {
      U[mo.u] = 0.0;
      continue;
    }
    const double c = w.coefficient(static_cast<Eigen::Index>(m)), v = qd(mo.slot);
    U[mo.u] = c * v;
    udot[mo.u] = c * qdd(mo.slot) + mobility_curvature(impl, mo, k) * v * v;
  }
  impl.system.realize(w.state, SimTK::Stage::Velocity);
  SimTK::Vector_<SimTK::SpatialVec> gravity(impl.matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  const SimTK::Vec3 g(impl.model.gravity.x(), impl.model.gravity.y(), impl.model.gravity.z());
  for (const Impl::Mass& mass : impl.masses) {
    const SimTK::MobilizedBodyIndex b(static_cast<int>(impl.mobod_of_body[static_cast<std::size_t>(mass.body)]));
    impl.matter.addInStationForce(w.state, b, SimTK::Vec3(mass.com.x(), mass.com.y(), mass.com.z()), mass.mass * g,
                                  gravity);
  }
  SimTK::Vector residual;
  impl.matter.calcResidualForceIgnoringConstraints(w.state, SimTK::Vector(w.state.getNU(), 0.0), gravity, udot,
                                                   residual);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(evaluator.dof());
  for (std::size_t m = 0; m < impl.mobilities.size(); ++m) {
    const Impl::Mobility& mo = impl.mobilities[m];
    if (mo.slot >= 0) tau(mo.slot) += w.coefficient(static_cast<Eigen::Index>(m)) * residual[mo.u];
  }
  return tau;
}

Eigen::MatrixXd inverse_dynamics(const Evaluator& evaluator, const MotionKinematics& kinematics) {
  if (kinematics.coordinates != evaluator.coordinate_names())
    checks::fail("inverse_dynamics", "kinematics", "has other coordinates than the evaluator's independent ones");
  Workspace workspace(evaluator);
  Eigen::MatrixXd tau(evaluator.dof(), kinematics.time.size());
  for (Eigen::Index k = 0; k < kinematics.time.size(); ++k)
    tau.col(k) = inverse_dynamics(evaluator, workspace, kinematics.q.col(k), kinematics.qd.col(k),
                                  kinematics.qdd.col(k));
  return tau;
}

}  // namespace capkit::multibody
