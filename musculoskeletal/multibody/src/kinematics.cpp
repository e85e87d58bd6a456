// The kinematics at a posture (kinematics.hpp) and the Workspace that holds them.
#include "capkit/multibody/kinematics.hpp"

#include "capkit/capacity/checks.hpp"
#include "evaluator_state.hpp"

namespace capkit::multibody {

namespace {

using Impl = Evaluator::Impl;

// Every model coordinate and its factor ∂q_c/∂q_slot(c): independent from q, locked at their
// default, dependent from their coupler (whose independent is never itself dependent).
void set_coordinates(const Impl& impl, const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::VectorXd& q_all,
                     Eigen::VectorXd& factor) {
  const std::size_t nc = impl.coordinates.size();
  for (std::size_t c = 0; c < nc; ++c) {
    const Impl::CoordinateMap& cm = impl.coordinates[c];
    if (cm.coupler >= 0) continue;
    const Eigen::Index ci = static_cast<Eigen::Index>(c);
    const bool locked = impl.model.coordinates[c].locked;
    q_all(ci) = locked ? impl.model.coordinates[c].default_value : q(cm.slot);
    factor(ci) = locked ? 0.0 : 1.0;
  }
  for (std::size_t c = 0; c < nc; ++c) {
    const Impl::CoordinateMap& cm = impl.coordinates[c];
    if (cm.coupler < 0) continue;
    const std::size_t k = static_cast<std::size_t>(cm.coupler);
    const Function& f = impl.model.couplers[k].function;
    const Eigen::Index i = impl.coupler_independent[k];
    q_all(static_cast<Eigen::Index>(c)) = f.value(q_all(i));
    factor(static_cast<Eigen::Index>(c)) = f.derivative(q_all(i)) * factor(i);
  }
}

// The Simbody q (θ = function(q_c)) and the non-zeros of C; realizes positions and copies the
// body transforms.
void set_mobilities(const Impl& impl, Workspace::Data& w, const Eigen::VectorXd& q_all,
                    const Eigen::VectorXd& factor, std::vector<Eigen::Matrix3d>& rotation,
                    std::vector<Eigen::Vector3d>& origin) {
  SimTK::Vector& Q = w.state.updQ();
  for (std::size_t m = 0; m < impl.mobilities.size(); ++m) {
    const Impl::Mobility& mo = impl.mobilities[m];
    const double qc = q_all(mo.coordinate);
    Q[mo.q] = mo.function.value(qc);
    w.coefficient(static_cast<Eigen::Index>(m)) =
        mo.slot >= 0 ? mo.function.derivative(qc) * factor(mo.coordinate) : 0.0;
  }
  impl.system.realize(w.state, SimTK::Stage::Position);
  for (SimTK::MobilizedBodyIndex b(0); b < impl.matter.getNumBodies(); ++b) {
    const SimTK::Transform& X = impl.matter.getMobilizedBody(b).getBodyTransform(w.state);
    const SimTK::Mat33& R = X.R();
    Eigen::Matrix3d& out = rotation[b];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out(i, j) = R(i, j);
    origin[b] = Eigen::Vector3d(X.p()[0], X.p()[1], X.p()[2]);
  }
}

// The body Jacobians in the independent coordinates, from the body poses: each mobility adds
// its joint axis (Pin: ω = a, v(o_B) = a × (o_B − axis point); Slider: v = a) times ∂θ/∂q to
// every body outboard of it. The same mapping as Simbody's system Jacobian followed by C.
void body_jacobians(const Impl& impl, const Eigen::VectorXd& coefficient, const std::vector<Eigen::Matrix3d>& rotation,
                    const std::vector<Eigen::Vector3d>& origin, Eigen::MatrixXd& JB) {
  const Eigen::Index n = JB.cols();
  for (std::size_t b = 1; b < impl.parent.size(); ++b) {
    const Eigen::Index rb = 6 * static_cast<Eigen::Index>(b);
    const Eigen::Index rp = 6 * static_cast<Eigen::Index>(impl.parent[b]);
    const Eigen::Vector3d r = origin[b] - origin[static_cast<std::size_t>(impl.parent[b])];
    for (Eigen::Index s = 0; s < n; ++s) {
      const Eigen::Vector3d omega = JB.block<3, 1>(rp, s);
      JB.block<3, 1>(rb, s) = omega;
      JB.block<3, 1>(rb + 3, s) = JB.block<3, 1>(rp + 3, s) + omega.cross(r);
    }
    const int m = impl.mobility_of[b];
    if (m < 0) continue;
    const Impl::Mobility& mo = impl.mobilities[static_cast<std::size_t>(m)];
    if (mo.slot < 0) continue;
    const double c = coefficient(m);
    const Eigen::Vector3d a = rotation[b] * mo.axis_B;
    if (mo.rotation) {
      JB.block<3, 1>(rb, mo.slot) += c * a;
      JB.block<3, 1>(rb + 3, mo.slot) -= c * a.cross(rotation[b] * mo.point_B);
    } else {
      JB.block<3, 1>(rb + 3, mo.slot) += c * a;
    }
  }
}

}  // namespace

Workspace::Workspace(const Evaluator& evaluator) : data_(std::make_unique<Data>()) {
  const Impl& impl = *evaluator.impl_;
  Data& w = *data_;
  w.owner = &impl;
  w.state = impl.default_state;
  impl.system.realize(w.state, SimTK::Stage::Instance);
  const std::size_t nb = static_cast<std::size_t>(impl.matter.getNumBodies());
  const Eigen::Index n = evaluator.dof();
  const Eigen::Index nc = static_cast<Eigen::Index>(impl.coordinates.size());
  w.coefficient.setZero(static_cast<Eigen::Index>(impl.mobilities.size()));
  w.scratch_linear.setZero(3, n);
  w.scratch_angular.setZero(3, n);
  Kinematics& k = w.kinematics;
  k.q_.setZero(n);
  k.coordinates_.setZero(nc);
  k.rates_.setZero(nc);
  k.mobod_ = impl.mobod_of_body;
  k.rotation_.assign(nb, Eigen::Matrix3d::Identity());
  k.origin_.assign(nb, Eigen::Vector3d::Zero());
  k.jacobian_.setZero(6 * static_cast<Eigen::Index>(nb), n);
}
Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

Workspace::Data& Workspace::memory(const Evaluator& evaluator, const char* where) {
  if (data_->owner != evaluator.impl_.get())
    throw InvalidArgument(std::string(where) + ": argument 'workspace' was made for another evaluator");
  return *data_;
}

void Kinematics::reject(int body) const {
  checks::fail("Kinematics", "body",
               "is " + std::to_string(body) + ", expected 0 to " + std::to_string(bodies() - 1) +
                   " (0 ground, 1 + k the model's body k)");
}

const Kinematics& kinematics(const Evaluator& evaluator, Workspace& workspace,
                             const Eigen::Ref<const Eigen::VectorXd>& q) {
  Workspace::Data& w = workspace.memory(evaluator, "kinematics");
  evaluator.check_posture("kinematics", q);
  return w.compute_kinematics(q);
}

const Kinematics& Workspace::Data::compute_kinematics(const Eigen::Ref<const Eigen::VectorXd>& q) {
  Kinematics& k = kinematics;
  k.q_ = q;
  set_coordinates(*owner, q, k.coordinates_, k.rates_);
  set_mobilities(*owner, *this, k.coordinates_, k.rates_, k.rotation_, k.origin_);
  body_jacobians(*owner, coefficient, k.rotation_, k.origin_, k.jacobian_);
  return k;
}

}  // namespace capkit::multibody
