// Evaluator: the Simbody system of a model, built once (evaluator.hpp).
#include "capkit/multibody/evaluator.hpp"

#include <queue>

#include "capkit/capacity/checks.hpp"
#include "evaluator_state.hpp"

namespace capkit::multibody {

namespace {

SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

SimTK::Transform to_simtk(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return SimTK::Transform(SimTK::Rotation(SimTK::Quaternion(q.w(), q.x(), q.y(), q.z())),
                          to_simtk(Eigen::Vector3d(X.translation())));
}

// Elementary constant motion (rotation about / translation along a unit axis).
Eigen::Isometry3d elementary(const JointMotion& m, double amount) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (m.type == JointMotion::Type::rotation)
    X.linear() = Eigen::AngleAxisd(amount, m.axis).toRotationMatrix();
  else
    X.translation() = amount * m.axis;
  return X;
}

// Rotation taking `from` onto the unit `axis`.
Eigen::Isometry3d align(const Eigen::Vector3d& from, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond::FromTwoVectors(from, axis).toRotationMatrix();
  return X;
}

// Mass properties about the body origin (Simbody's convention) from the centre-of-mass ones.
SimTK::MassProperties mass_properties(const Body& b) {
  const Eigen::Matrix3d& I = b.inertia;
  const SimTK::Inertia about_origin =
      b.mass > 0.0 ? SimTK::Inertia(SimTK::Mat33(I(0, 0), I(0, 1), I(0, 2), I(1, 0), I(1, 1), I(1, 2),
                                                 I(2, 0), I(2, 1), I(2, 2)))
                         .shiftFromMassCenter(to_simtk(b.com), b.mass)
                   : SimTK::Inertia(0.0);
  return SimTK::MassProperties(b.mass, to_simtk(b.com), about_origin);
}

// `field` (min or max) of every independent coordinate.
Eigen::VectorXd bound(const Evaluator::Impl& impl, double Coordinate::*field) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(impl.independent.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i)
    v(i) = impl.model.coordinates[static_cast<std::size_t>(impl.independent[static_cast<std::size_t>(i)])].*field;
  return v;
}

}  // namespace

Evaluator::Impl::Impl(const Model& m) : model(m) {
  validate(model);
  index_coordinates();
  build_bodies();
  add_targets();
  system.setUseUniformBackground(true);
  default_state = system.realizeTopology();
  system.realizeModel(default_state);
  record_mobilities();
  // Valid numbers can still overflow in Simbody's mass properties (a centre of mass 1e308 m away):
  // its refusal, at the default posture, becomes a ModelError here rather than a Simbody exception
  // at the first evaluation.
  try {
    SimTK::State probe = default_state;
    system.realize(probe, SimTK::Stage::Position);
  } catch (const std::exception& e) {
    std::string what = e.what();
    const auto detected = what.find("Error detected");
    if (detected != std::string::npos) what = what.substr(detected);
    throw ModelError("bodies", "Simbody refuses the model at its default posture (a mass, centre of mass or inertia "
                               "too large?): " + what.substr(0, what.find('\n')));
  }
}

// Which independent coordinate (slot) each model coordinate follows.
void Evaluator::Impl::index_coordinates() {
  for (std::size_t c = 0; c < model.coordinates.size(); ++c)
    coordinate_index[model.coordinates[c].name] = static_cast<int>(c);
  coordinates.resize(model.coordinates.size());
  for (std::size_t k = 0; k < model.couplers.size(); ++k) {
    coordinates[static_cast<std::size_t>(coordinate_index.at(model.couplers[k].dependent))].coupler =
        static_cast<int>(k);
    coupler_independent.push_back(coordinate_index.at(model.couplers[k].independent));
  }
  for (std::size_t c = 0; c < model.coordinates.size(); ++c)
    if (!model.coordinates[c].locked && coordinates[c].coupler < 0) {
      coordinates[c].slot = static_cast<int>(independent.size());
      independent.push_back(static_cast<int>(c));
      names.push_back(model.coordinates[c].name);
    }
  for (CoordinateMap& cm : coordinates)
    if (cm.coupler >= 0)
      cm.slot = coordinates[static_cast<std::size_t>(coupler_independent[static_cast<std::size_t>(cm.coupler)])].slot;
}

// Bodies in tree order (parents first), one mobilizer per non-constant motion.
void Evaluator::Impl::build_bodies() {
  body_index[ground_body] = 0;
  for (std::size_t k = 0; k < model.bodies.size(); ++k) body_index[model.bodies[k].name] = static_cast<int>(k) + 1;
  mobod_of_body.assign(model.bodies.size() + 1, 0);
  std::map<std::string, std::vector<const Joint*>> children;
  for (const Joint& j : model.joints) children[j.parent].push_back(&j);
  std::queue<std::string> todo;
  todo.push(ground_body);
  while (!todo.empty()) {
    const std::string parent = todo.front();
    todo.pop();
    for (const Joint* j : children[parent]) {
      const int b = body_index.at(j->child);
      const SimTK::MobilizedBodyIndex mobod =
          add_joint(*j, SimTK::MobilizedBodyIndex(static_cast<int>(mobod_of_body[static_cast<std::size_t>(body_index.at(parent))])));
      mobod_of_body[static_cast<std::size_t>(b)] = static_cast<std::size_t>(static_cast<int>(mobod));
      const Body& body = model.bodies[static_cast<std::size_t>(b - 1)];
      if (body.mass > 0.0) masses.push_back({b, body.mass, body.com, body.inertia});
      todo.push(j->child);
    }
  }
}

// The joint's mobilizers from the parent's mobilized body: a Weld when no motion varies, else a
// Pin or Slider per variable motion, chained through massless bodies, the constant motions folded
// into their frames. Returns the child body's mobilized body.
SimTK::MobilizedBodyIndex Evaluator::Impl::add_joint(const Joint& joint, SimTK::MobilizedBodyIndex parent_mobod) {
  const SimTK::Body::Rigid body(mass_properties(model.bodies[static_cast<std::size_t>(body_index.at(joint.child) - 1)]));
  int last_variable = -1;
  for (std::size_t k = 0; k < joint.motions.size(); ++k)
    if (!joint.motions[k].coordinate.empty()) last_variable = static_cast<int>(k);
  SimTK::MobilizedBodyIndex current = parent_mobod;
  Eigen::Isometry3d X_acc = joint.parent_frame;
  if (last_variable < 0) {
    for (const JointMotion& mo : joint.motions) X_acc = X_acc * elementary(mo, mo.function.value(0.0));
    return SimTK::MobilizedBody::Weld(matter.updMobilizedBody(current), to_simtk(X_acc), body,
                                      to_simtk(joint.child_frame))
        .getMobilizedBodyIndex();
  }
  Eigen::Isometry3d X_tail = Eigen::Isometry3d::Identity();
  for (std::size_t k = static_cast<std::size_t>(last_variable) + 1; k < joint.motions.size(); ++k)
    X_tail = X_tail * elementary(joint.motions[k], joint.motions[k].function.value(0.0));
  const SimTK::Body::Massless massless;
  for (int k = 0; k <= last_variable; ++k) {
    const JointMotion& mo = joint.motions[static_cast<std::size_t>(k)];
    if (mo.coordinate.empty()) {
      X_acc = X_acc * elementary(mo, mo.function.value(0.0));
      continue;
    }
    const bool rotation = mo.type == JointMotion::Type::rotation;
    const Eigen::Isometry3d R = align(rotation ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX(), mo.axis);
    const bool last = k == last_variable;
    const SimTK::Transform X_PF = to_simtk(X_acc * R);
    const SimTK::Transform X_BM = to_simtk(last ? joint.child_frame * X_tail.inverse() * R : R);
    const SimTK::Body& on = last ? static_cast<const SimTK::Body&>(body) : static_cast<const SimTK::Body&>(massless);
    SimTK::MobilizedBody& from = matter.updMobilizedBody(current);
    if (rotation)
      current = SimTK::MobilizedBody::Pin(from, X_PF, on, X_BM).getMobilizedBodyIndex();
    else
      current = SimTK::MobilizedBody::Slider(from, X_PF, on, X_BM).getMobilizedBodyIndex();
    mobilities.push_back({coordinate_index.at(mo.coordinate), mo.function, SimTK::QIndex(), SimTK::UIndex(), -1,
                          -1, rotation, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
    X_acc = Eigen::Isometry3d::Identity();
  }
  return current;
}

// Every body, frame and marker as an end effector.
void Evaluator::Impl::add_targets() {
  for (const auto& [name, b] : body_index) targets[name] = {b, Eigen::Isometry3d::Identity()};
  for (const Frame& f : model.frames) targets[f.name] = {body_index.at(f.body), f.pose};
  for (const Marker& mk : model.markers) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = mk.location;
    targets[mk.name] = {body_index.at(mk.body), X};
  }
}

// Mobilities were created in MobilizedBodyIndex order, one q and one u each; parents come before
// their children in that order. Records their state indices, axes and the tree.
void Evaluator::Impl::record_mobilities() {
  const int nb = matter.getNumBodies();
  parent.assign(static_cast<std::size_t>(nb), -1);
  mobility_of.assign(static_cast<std::size_t>(nb), -1);
  std::size_t k = 0;
  for (SimTK::MobilizedBodyIndex b(1); b < nb; ++b) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(b);
    parent[b] = static_cast<int>(mb.getParentMobilizedBody().getMobilizedBodyIndex());
    if (mb.getNumQ(default_state) == 0) continue;
    Mobility& mo = mobilities[k];
    mo.q = mb.getFirstQIndex(default_state);
    mo.u = mb.getFirstUIndex(default_state);
    mo.mobod = static_cast<int>(b);
    mo.slot = coordinates[static_cast<std::size_t>(mo.coordinate)].slot;
    const SimTK::Transform X_BM = mb.getDefaultOutboardFrame();
    mo.axis_B = to_eigen(X_BM.R() * (mo.rotation ? SimTK::Vec3(0, 0, 1) : SimTK::Vec3(1, 0, 0)));
    mo.point_B = to_eigen(X_BM.p());
    mobility_of[b] = static_cast<int>(k);
    ++k;
  }
}

const Evaluator::Impl::Target& Evaluator::Impl::target(const std::string& name) const {
  const auto it = targets.find(name);
  if (it == targets.end())
    throw InvalidArgument("evaluate: argument 'end_effector' names '" + name +
                          "', which is no body, frame or marker of model '" + model.name + "'");
  return it->second;
}

Evaluator::Evaluator(const Model& model) : impl_(std::make_shared<const Impl>(model)) {}
const Model& Evaluator::model() const { return impl_->model; }
Eigen::Index Evaluator::dof() const { return static_cast<Eigen::Index>(impl_->independent.size()); }
const std::vector<std::string>& Evaluator::coordinate_names() const { return impl_->names; }
int Evaluator::mobilities() const { return static_cast<int>(impl_->mobilities.size()); }

Eigen::VectorXd Evaluator::default_posture() const {
  Eigen::VectorXd q(dof());
  for (Eigen::Index i = 0; i < dof(); ++i)
    q(i) = impl_->model.coordinates[static_cast<std::size_t>(impl_->independent[static_cast<std::size_t>(i)])].default_value;
  return q;
}

Eigen::VectorXd Evaluator::posture(const std::string& name) const {
  for (const NamedPosture& p : impl_->model.postures) {
    if (p.name != name) continue;
    Eigen::VectorXd q = default_posture();
    for (Eigen::Index i = 0; i < dof(); ++i) {
      const auto it = p.values.find(impl_->names[static_cast<std::size_t>(i)]);
      if (it != p.values.end()) q(i) = it->second;
    }
    return q;
  }
  std::string known;
  for (const NamedPosture& p : impl_->model.postures) known += (known.empty() ? "" : ", ") + p.name;
  throw InvalidArgument("Evaluator::posture: argument 'name' is '" + name + "', which is no posture of model '" +
                        impl_->model.name + "' (postures: " + (known.empty() ? "none" : known) + ")");
}

Eigen::VectorXd Evaluator::q_min() const { return bound(*impl_, &Coordinate::min); }
Eigen::VectorXd Evaluator::q_max() const { return bound(*impl_, &Coordinate::max); }

void Evaluator::check_posture(const std::string& where, const Eigen::Ref<const Eigen::VectorXd>& q) const {
  // (the note is a string: made only when the size is wrong)
  if (q.size() != dof()) checks::size(where, "q", q, dof(), "(the independent coordinates of model '" + impl_->model.name + "')");
  if (!q.allFinite()) checks::finite(where, "q", q);
}

Eigen::VectorXd Evaluator::all_coordinates(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  check_posture("Evaluator::all_coordinates", q);
  Workspace workspace(*this);
  return kinematics(*this, workspace, q).coordinates();
}

int Evaluator::body_index(const std::string& name) const {
  const auto it = impl_->body_index.find(name);
  if (it == impl_->body_index.end())
    checks::fail("Evaluator::body_index", "name", "is '" + name + "', which is no body of model '" +
                                                      impl_->model.name + "'");
  return it->second;
}

int Evaluator::independent_slot(Eigen::Index coordinate) const {
  const auto nc = static_cast<Eigen::Index>(impl_->coordinates.size());
  if (coordinate < 0 || coordinate >= nc)
    checks::fail("Evaluator::independent_slot", "coordinate",
                 "is " + std::to_string(coordinate) + ", expected 0 to " + std::to_string(nc - 1));
  return impl_->coordinates[static_cast<std::size_t>(coordinate)].slot;
}

}  // namespace capkit::multibody
