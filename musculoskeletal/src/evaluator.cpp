// The Simbody system behind Evaluator, and every evaluation at a posture (evaluator.hpp).
// Simbody names are always qualified: `using namespace SimTK;` does not compile next to Eigen.
#include "capkit/musculoskeletal/evaluator.hpp"

#include "capkit/capacity/checks.hpp"

#include "simbody.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

namespace capkit::musculoskeletal {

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

}  // namespace

struct Evaluator::Impl {
  struct Mobility {
    int coordinate;     // model coordinate driving it
    Function function;  // θ = function(q_coordinate)
    SimTK::QIndex q;
    SimTK::UIndex u;
    int mobod = -1;     // the mobilized body it moves
    int slot = -1;      // the independent coordinate it depends on (-1: locked)
    bool rotation = true;           // Pin (about the M frame's z) or Slider (along its x)
    Eigen::Vector3d axis_B;         // the joint axis in the mobod's body frame
    Eigen::Vector3d point_B;        // the M frame's origin (on the axis) in the body frame
  };
  // Each model coordinate depends on at most one independent coordinate:
  // ∂q_c/∂q = factor · e_slot (slot -1: locked, no dependence).
  struct CoordinateMap {
    int slot = -1;
    int coupler = -1;  // index into model.couplers if dependent
  };
  struct Point {
    int mobod;
    PathPoint::Type type;
    Eigen::Vector3d location;
    int coordinate;  // conditional
    double min, max;
    std::array<int, 3> moving_coordinates;  // -1: constant
    std::array<Function, 3> moving_functions;
  };
  struct Wrap {
    int object;
    int first, last;
  };
  struct CompiledMuscle {
    std::vector<Point> points;
    std::vector<Wrap> wraps;
  };
  struct Object {
    int mobod;
    Eigen::Isometry3d X_BW;
    WrapSurface surface;
  };
  struct Mass {
    int mobod;
    double mass;
    Eigen::Vector3d com;
    Eigen::Matrix3d inertia;  // about the centre of mass, body axes
  };
  struct Target {
    int mobod;
    Eigen::Isometry3d X_BF;
  };

  explicit Impl(const Model& m);

  Model model;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::State default_state;
  std::vector<Mobility> mobilities;
  std::vector<CoordinateMap> coordinates;
  std::vector<std::string> names;           // independent coordinates
  std::vector<int> independent;             // their model coordinate indices
  std::vector<CompiledMuscle> muscles;
  std::vector<Object> objects;
  std::vector<Mass> masses;
  std::map<std::string, Target> targets;    // bodies, frames, markers
  std::map<std::string, int> coordinate_index;
  std::vector<int> coupler_independent;     // model coordinate index of each coupler's independent
  std::vector<int> parent;                  // parent mobod of each mobod (-1 for ground)
  std::vector<int> mobility_of;             // mobility index of each mobod (-1: weld or ground)
  std::vector<int> muscle_body_slot;        // per mobod: its block in the muscle gradient (-1: none)
  std::vector<int> muscle_bodies;           // the mobods carrying path points or wrap surfaces
  std::size_t max_path_points = 0;

  const Target& target(const std::string& name) const {
    const auto it = targets.find(name);
    if (it == targets.end())
      throw InvalidArgument("evaluate: argument 'end_effector' names '" + name +
                            "', which is no body, frame or marker of model '" + model.name + "'");
    return it->second;
  }
};

Evaluator::Impl::Impl(const Model& m) : model(m) {
  validate(model);
  for (std::size_t c = 0; c < model.coordinates.size(); ++c)
    coordinate_index[model.coordinates[c].name] = static_cast<int>(c);
  coordinates.resize(model.coordinates.size());
  for (std::size_t k = 0; k < model.couplers.size(); ++k)
    coordinates[static_cast<std::size_t>(coordinate_index.at(model.couplers[k].dependent))].coupler =
        static_cast<int>(k);
  for (std::size_t c = 0; c < model.coordinates.size(); ++c)
    if (!model.coordinates[c].locked && coordinates[c].coupler < 0) {
      coordinates[c].slot = static_cast<int>(independent.size());
      independent.push_back(static_cast<int>(c));
      names.push_back(model.coordinates[c].name);
    }
  for (auto& cm : coordinates)
    if (cm.coupler >= 0)
      cm.slot = coordinates[static_cast<std::size_t>(
                                coordinate_index.at(model.couplers[static_cast<std::size_t>(cm.coupler)].independent))]
                    .slot;

  // Bodies in tree order (parents first), one mobilizer per non-constant motion.
  std::map<std::string, int> mobod_of{{ground_body, 0}};
  std::map<std::string, std::vector<const Joint*>> children;
  for (const Joint& j : model.joints) children[j.parent].push_back(&j);
  std::map<std::string, const Body*> body_of;
  for (const Body& b : model.bodies) body_of[b.name] = &b;
  std::queue<std::string> todo;
  todo.push(ground_body);
  while (!todo.empty()) {
    const std::string parent = todo.front();
    todo.pop();
    for (const Joint* j : children[parent]) {
      const Body& b = *body_of.at(j->child);
      SimTK::Body::Rigid body(SimTK::MassProperties(
          b.mass, to_simtk(b.com),
          b.mass > 0.0 ? SimTK::Inertia(SimTK::Mat33(b.inertia(0, 0), b.inertia(0, 1), b.inertia(0, 2),
                                                     b.inertia(1, 0), b.inertia(1, 1), b.inertia(1, 2),
                                                     b.inertia(2, 0), b.inertia(2, 1), b.inertia(2, 2)))
                             .shiftFromMassCenter(to_simtk(b.com), b.mass)
                       : SimTK::Inertia(0.0)));
      int last_variable = -1;
      for (std::size_t k = 0; k < j->motions.size(); ++k)
        if (!j->motions[k].coordinate.empty()) last_variable = static_cast<int>(k);
      SimTK::MobilizedBodyIndex current(mobod_of.at(parent));
      Eigen::Isometry3d X_acc = j->parent_frame;
      if (last_variable < 0) {
        for (const JointMotion& mo : j->motions) X_acc = X_acc * elementary(mo, mo.function.value(0.0));
        const SimTK::MobilizedBody::Weld weld(matter.updMobilizedBody(current), to_simtk(X_acc), body,
                                              to_simtk(j->child_frame));
        current = weld.getMobilizedBodyIndex();
      } else {
        Eigen::Isometry3d X_tail = Eigen::Isometry3d::Identity();
        for (std::size_t k = static_cast<std::size_t>(last_variable) + 1; k < j->motions.size(); ++k)
          X_tail = X_tail * elementary(j->motions[k], j->motions[k].function.value(0.0));
        const SimTK::Body::Massless massless;
        for (int k = 0; k <= last_variable; ++k) {
          const JointMotion& mo = j->motions[static_cast<std::size_t>(k)];
          if (mo.coordinate.empty()) {
            X_acc = X_acc * elementary(mo, mo.function.value(0.0));
            continue;
          }
          const bool rotation = mo.type == JointMotion::Type::rotation;
          const Eigen::Isometry3d R = align(rotation ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX(), mo.axis);
          const bool last = k == last_variable;
          const SimTK::Transform X_PF = to_simtk(X_acc * R);
          const SimTK::Transform X_BM = to_simtk(last ? j->child_frame * X_tail.inverse() * R : R);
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
      }
      const int index = static_cast<int>(current);
      mobod_of[b.name] = index;
      targets[b.name] = {index, Eigen::Isometry3d::Identity()};
      if (b.mass > 0.0) masses.push_back({index, b.mass, b.com, b.inertia});
      todo.push(b.name);
    }
  }
  targets[ground_body] = {0, Eigen::Isometry3d::Identity()};
  for (const Frame& f : model.frames) targets[f.name] = {mobod_of.at(f.body), f.pose};
  for (const Marker& mk : model.markers) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = mk.location;
    targets[mk.name] = {mobod_of.at(mk.body), X};
  }
  system.setUseUniformBackground(true);
  default_state = system.realizeTopology();
  system.realizeModel(default_state);
  // Mobilities were created in MobilizedBodyIndex order; one q and one u each. Parents come
  // before their children in that order.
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
  for (const CoordinateCoupler& cp : model.couplers) coupler_independent.push_back(coordinate_index.at(cp.independent));

  std::map<std::string, int> object_index;
  for (const WrapObject& o : model.wrap_surfaces) {
    object_index[o.name] = static_cast<int>(objects.size());
    objects.push_back({mobod_of.at(o.body), o.pose, o.surface});
  }
  for (const Muscle& mu : model.muscles) {
    CompiledMuscle cm;
    for (const PathPoint& p : mu.path) {
      Point pt{mobod_of.at(p.body), p.type, p.location, -1, p.min, p.max, {-1, -1, -1}, p.moving_functions};
      if (p.type == PathPoint::Type::conditional) pt.coordinate = coordinate_index.at(p.coordinate);
      for (std::size_t a = 0; a < 3; ++a)
        if (p.type == PathPoint::Type::moving && !p.moving_coordinates[a].empty())
          pt.moving_coordinates[a] = coordinate_index.at(p.moving_coordinates[a]);
      cm.points.push_back(pt);
    }
    for (const PathWrap& w : mu.wraps)
      cm.wraps.push_back({object_index.at(w.surface), w.first,
                          w.last < 0 ? static_cast<int>(mu.path.size()) - 1 : w.last});
    max_path_points = std::max(max_path_points, cm.points.size());
    muscles.push_back(cm);
  }
  // The bodies a muscle can pull on: its path points' and its wrap surfaces' (ground excluded:
  // it does not move).
  muscle_body_slot.assign(static_cast<std::size_t>(nb), -1);
  const auto use = [&](int mobod) {
    if (mobod == 0 || muscle_body_slot[static_cast<std::size_t>(mobod)] >= 0) return;
    muscle_body_slot[static_cast<std::size_t>(mobod)] = static_cast<int>(muscle_bodies.size());
    muscle_bodies.push_back(mobod);
  };
  for (const CompiledMuscle& cm : muscles) {
    for (const Point& p : cm.points) use(p.mobod);
    for (const Wrap& w : cm.wraps) use(objects[static_cast<std::size_t>(w.object)].mobod);
  }
}

// ---------------------------------------------------------------------------------------------
// ---------------------------------------------------------------------------------------------
// Workspace: the Simbody State and every buffer an evaluation needs, sized once.
struct WrapSegment {
  int wrap = -1;
  WrapResult result;
};

struct Workspace::Data {
  const Evaluator::Impl* owner = nullptr;
  SimTK::State state;
  Eigen::VectorXd q_all;
  Eigen::VectorXd factor;       // per model coordinate: ∂q_c/∂q_slot(c)
  Eigen::VectorXd coefficient;  // per mobility m: ∂θ_m/∂q_slot(m), the one non-zero of C's row m
  std::vector<Eigen::Vector3d> origin;  // body origins in ground (posture cache)
  std::vector<Eigen::Matrix3d> rotation;
  // Body Jacobians in the independent coordinates (J_θ C): rows 6b..6b+5 are mobod b's angular
  // velocity and its origin's velocity, ground axes, per unit q̇.
  Eigen::MatrixXd body_jacobian;
  Eigen::Matrix3Xd scratch_linear, scratch_angular;  // 3 × n
  // Muscles: per muscle the unit-tension spatial forces (∂l/∂x of its points as forces) on each
  // muscle body, [moment about the body origin; force] (L × 6 muscle bodies), and those bodies'
  // Jacobians gathered (6 muscle bodies × n): L = gradient · muscle_jacobian (+ moving points).
  Eigen::MatrixXd gradient;
  Eigen::MatrixXd muscle_jacobian;
  std::vector<Eigen::Vector3d> position, grad;  // per path point
  std::vector<int> active;
  std::vector<WrapSegment> segments;
};

Workspace::Workspace(const Evaluator& evaluator) : data_(std::make_unique<Data>()) {
  const Evaluator::Impl& impl = evaluator.impl();
  Data& w = *data_;
  w.owner = &impl;
  w.state = impl.default_state;
  impl.system.realize(w.state, SimTK::Stage::Instance);
  const std::size_t nb = static_cast<std::size_t>(impl.matter.getNumBodies());
  const Eigen::Index n = evaluator.dof();
  const Eigen::Index nc = static_cast<Eigen::Index>(impl.coordinates.size());
  w.q_all.setZero(nc);
  w.factor.setZero(nc);
  w.coefficient.setZero(static_cast<Eigen::Index>(impl.mobilities.size()));
  w.origin.assign(nb, Eigen::Vector3d::Zero());
  w.rotation.assign(nb, Eigen::Matrix3d::Identity());
  w.body_jacobian.setZero(6 * static_cast<Eigen::Index>(nb), n);
  w.scratch_linear.setZero(3, n);
  w.scratch_angular.setZero(3, n);
  const Eigen::Index nmb = 6 * static_cast<Eigen::Index>(impl.muscle_bodies.size());
  w.gradient.setZero(static_cast<Eigen::Index>(impl.muscles.size()), nmb);
  w.muscle_jacobian.setZero(nmb, n);
  w.position.resize(impl.max_path_points);
  w.grad.resize(impl.max_path_points);
  w.active.resize(impl.max_path_points);
  w.segments.resize(impl.max_path_points);
}
Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

Evaluator::Evaluator(const Model& model) : impl_(std::make_shared<const Impl>(model)) {}
const Model& Evaluator::model() const { return impl_->model; }
Eigen::Index Evaluator::dof() const { return static_cast<Eigen::Index>(impl_->independent.size()); }
const std::vector<std::string>& Evaluator::coordinate_names() const { return impl_->names; }
int Evaluator::mobilities() const { return static_cast<int>(impl_->mobilities.size()); }
std::vector<std::string> Evaluator::muscle_names() const {
  std::vector<std::string> out;
  for (const Muscle& m : impl_->model.muscles) out.push_back(m.name);
  return out;
}
Eigen::VectorXd Evaluator::default_posture() const {
  Eigen::VectorXd q(dof());
  for (Eigen::Index i = 0; i < dof(); ++i)
    q(i) = impl_->model.coordinates[static_cast<std::size_t>(impl_->independent[static_cast<std::size_t>(i)])].default_value;
  return q;
}
Eigen::VectorXd Evaluator::posture(const std::string& name) const {
  for (const Posture& p : impl_->model.postures) {
    if (p.name != name) continue;
    Eigen::VectorXd q = default_posture();
    for (Eigen::Index i = 0; i < dof(); ++i) {
      const auto it = p.values.find(impl_->names[static_cast<std::size_t>(i)]);
      if (it != p.values.end()) q(i) = it->second;
    }
    return q;
  }
  std::string known;
  for (const Posture& p : impl_->model.postures) known += (known.empty() ? "" : ", ") + p.name;
  throw InvalidArgument("Evaluator::posture: argument 'name' is '" + name + "', which is no posture of model '" +
                        impl_->model.name + "' (postures: " + (known.empty() ? "none" : known) + ")");
}
Eigen::VectorXd Evaluator::q_min() const {
  Eigen::VectorXd v(dof());
  for (Eigen::Index i = 0; i < dof(); ++i)
    v(i) = impl_->model.coordinates[static_cast<std::size_t>(impl_->independent[static_cast<std::size_t>(i)])].min;
  return v;
}
Eigen::VectorXd Evaluator::q_max() const {
  Eigen::VectorXd v(dof());
  for (Eigen::Index i = 0; i < dof(); ++i)
    v(i) = impl_->model.coordinates[static_cast<std::size_t>(impl_->independent[static_cast<std::size_t>(i)])].max;
  return v;
}


namespace {

using Impl = Evaluator::Impl;
using Data = Workspace::Data;

void check_posture(const Impl& impl, const char* where, const Eigen::Ref<const Eigen::VectorXd>& q) {
  checks::size(where, "q", q, static_cast<Eigen::Index>(impl.independent.size()),
               "(the independent coordinates of model '" + impl.model.name + "')");
  checks::finite(where, "q", q);
}

// q_all, factors, the non-zeros of C; sets the Simbody q and realizes positions; caches body poses.
void set_posture(const Impl& impl, Data& w, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const std::size_t nc = impl.coordinates.size();
  for (std::size_t c = 0; c < nc; ++c) {
    const auto& cm = impl.coordinates[c];
    const Eigen::Index ci = static_cast<Eigen::Index>(c);
    if (cm.coupler >= 0) continue;
    const bool locked = impl.model.coordinates[c].locked;
    w.q_all(ci) = locked ? impl.model.coordinates[c].default_value : q(cm.slot);
    w.factor(ci) = locked ? 0.0 : 1.0;
  }
  for (std::size_t c = 0; c < nc; ++c) {
    const auto& cm = impl.coordinates[c];
    if (cm.coupler < 0) continue;
    const std::size_t k = static_cast<std::size_t>(cm.coupler);
    const CoordinateCoupler& coupler = impl.model.couplers[k];
    const Eigen::Index i = impl.coupler_independent[k];
    w.q_all(static_cast<Eigen::Index>(c)) = coupler.function.value(w.q_all(i));
    w.factor(static_cast<Eigen::Index>(c)) = coupler.function.derivative(w.q_all(i)) * w.factor(i);
  }
  SimTK::Vector& Q = w.state.updQ();
  for (std::size_t m = 0; m < impl.mobilities.size(); ++m) {
    const auto& mo = impl.mobilities[m];
    const double qc = w.q_all(mo.coordinate);
    Q[mo.q] = mo.function.value(qc);
    w.coefficient(static_cast<Eigen::Index>(m)) = mo.slot >= 0 ? mo.function.derivative(qc) * w.factor(mo.coordinate) : 0.0;
  }
  impl.system.realize(w.state, SimTK::Stage::Position);
  for (SimTK::MobilizedBodyIndex b(0); b < impl.matter.getNumBodies(); ++b) {
    const SimTK::Transform& X = impl.matter.getMobilizedBody(b).getBodyTransform(w.state);
    const SimTK::Mat33& R = X.R();
    Eigen::Matrix3d& out = w.rotation[b];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out(i, j) = R(i, j);
    w.origin[b] = to_eigen(X.p());
  }
}

// The body Jacobians in the independent coordinates, from the body poses: each mobility adds
// its joint axis (Pin: ω = a, v(o_B) = a × (o_B − axis point); Slider: v = a) times ∂θ/∂q to
// every body outboard of it. The same mapping as Simbody's system Jacobian followed by C.
void body_jacobians(const Impl& impl, Data& w) {
  Eigen::MatrixXd& JB = w.body_jacobian;
  const Eigen::Index n = JB.cols();
  for (std::size_t b = 1; b < impl.parent.size(); ++b) {
    const Eigen::Index rb = 6 * static_cast<Eigen::Index>(b);
    const Eigen::Index rp = 6 * static_cast<Eigen::Index>(impl.parent[b]);
    const Eigen::Vector3d r = w.origin[b] - w.origin[static_cast<std::size_t>(impl.parent[b])];
    for (Eigen::Index s = 0; s < n; ++s) {
      const Eigen::Vector3d omega = JB.block<3, 1>(rp, s);
      JB.block<3, 1>(rb, s) = omega;
      JB.block<3, 1>(rb + 3, s) = JB.block<3, 1>(rp + 3, s) + omega.cross(r);
    }
    const int m = impl.mobility_of[b];
    if (m < 0) continue;
    const Impl::Mobility& mo = impl.mobilities[static_cast<std::size_t>(m)];
    if (mo.slot < 0) continue;
    const double c = w.coefficient(m);
    const Eigen::Vector3d a = w.rotation[b] * mo.axis_B;
    if (mo.rotation) {
      JB.block<3, 1>(rb, mo.slot) += c * a;
      JB.block<3, 1>(rb + 3, mo.slot) -= c * a.cross(w.rotation[b] * mo.point_B);
    } else {
      JB.block<3, 1>(rb + 3, mo.slot) += c * a;
    }
  }
}

// Linear Jacobian (3 × n) of the point at ground offset r from body b's origin.
void station_jacobian(const Data& w, std::size_t b, const Eigen::Vector3d& r, Eigen::Matrix3Xd& J) {
  const Eigen::Index rb = 6 * static_cast<Eigen::Index>(b);
  for (Eigen::Index s = 0; s < J.cols(); ++s)
    J.col(s) = w.body_jacobian.block<3, 1>(rb + 3, s) + w.body_jacobian.block<3, 1>(rb, s).cross(r);
}

// A unit-tension spatial force (`force` at ground `point`, on `mobod`) into muscle k's gradient row.
void add_force(const Impl& impl, Data& w, Eigen::Index k, int mobod, const Eigen::Vector3d& point,
               const Eigen::Vector3d& force) {
  if (mobod == 0) return;  // ground does not move
  const std::size_t b = static_cast<std::size_t>(mobod);
  const Eigen::Index col = 6 * impl.muscle_body_slot[b];
  w.gradient.block<1, 3>(k, col) += (point - w.origin[b]).cross(force).transpose();
  w.gradient.block<1, 3>(k, col + 3) += force.transpose();
}

// Length of muscle k; when `gradient`, fills w.gradient's row k with the unit-tension spatial
// forces (∂l/∂x at each point, as forces on its body; the wrap reactions on the surfaces' bodies)
// and `explicit_row` with the moving-point term (∂l/∂q through the points' coordinates).
double muscle_path(const Impl& impl, Data& w, std::size_t muscle, const WrapOptions& wrapping, bool gradient,
                   Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> explicit_row) {
  const Impl::CompiledMuscle& cm = impl.muscles[muscle];
  const Eigen::Index row = static_cast<Eigen::Index>(muscle);
  const std::size_t np = cm.points.size();
  std::vector<Eigen::Vector3d>& position = w.position;
  std::vector<int>& active = w.active;
  // Active points and their positions in ground.
  std::size_t na = 0;
  for (std::size_t k = 0; k < np; ++k) {
    const Impl::Point& p = cm.points[k];
    if (p.type == PathPoint::Type::conditional) {
      const double v = w.q_all(p.coordinate);
      if (v < p.min || v > p.max) continue;
    }
    Eigen::Vector3d local = p.location;
    if (p.type == PathPoint::Type::moving)
      for (int a = 0; a < 3; ++a) {
        const std::size_t ua = static_cast<std::size_t>(a);
        local(a) = p.moving_coordinates[ua] < 0 ? p.moving_functions[ua].value(0.0)
                                                : p.moving_functions[ua].value(w.q_all(p.moving_coordinates[ua]));
      }
    const std::size_t b = static_cast<std::size_t>(p.mobod);
    position[k] = w.origin[b] + w.rotation[b] * local;
    active[na++] = static_cast<int>(k);
  }
  // Wrap assignment: each wrap, in order, takes the first free segment in its range it wraps.
  std::vector<WrapSegment>& segments = w.segments;
  for (std::size_t s = 0; s + 1 < na; ++s) segments[s].wrap = -1;
  for (std::size_t wi = 0; wi < cm.wraps.size(); ++wi) {
    const Impl::Wrap& wr = cm.wraps[wi];
    const Impl::Object& o = impl.objects[static_cast<std::size_t>(wr.object)];
    const std::size_t b = static_cast<std::size_t>(o.mobod);
    const Eigen::Matrix3d R_GW = w.rotation[b] * o.X_BW.linear();
    const Eigen::Vector3d p_GW = w.origin[b] + w.rotation[b] * o.X_BW.translation();
    for (std::size_t s = 0; s + 1 < na; ++s) {
      if (segments[s].wrap >= 0 || active[s] < wr.first || active[s + 1] > wr.last) continue;
      const Eigen::Vector3d P = R_GW.transpose() * (position[static_cast<std::size_t>(active[s])] - p_GW);
      const Eigen::Vector3d S = R_GW.transpose() * (position[static_cast<std::size_t>(active[s + 1])] - p_GW);
      WrapResult r = wrap_path(o.surface, P, S, wrapping);
      if (!r.wrapped) continue;
      r.dlength_dP = R_GW * r.dlength_dP;  // to ground
      r.dlength_dS = R_GW * r.dlength_dS;
      segments[s].wrap = static_cast<int>(wi);
      segments[s].result = std::move(r);
      break;
    }
  }
  std::vector<Eigen::Vector3d>& grad = w.grad;  // ∂l/∂(point in ground)
  for (std::size_t k = 0; k < na; ++k) grad[static_cast<std::size_t>(active[k])].setZero();
  double length = 0.0;
  for (std::size_t s = 0; s + 1 < na; ++s) {
    const std::size_t a = static_cast<std::size_t>(active[s]), b = static_cast<std::size_t>(active[s + 1]);
    if (segments[s].wrap < 0) {
      const Eigen::Vector3d d = position[b] - position[a];
      const double len = d.norm();
      length += len;
      if (gradient && len > 0.0) {
        grad[a] -= d / len;
        grad[b] += d / len;
      }
      continue;
    }
    const WrapResult& r = segments[s].result;
    length += r.length;
    if (!gradient) continue;
    grad[a] += r.dlength_dP;
    grad[b] += r.dlength_dS;
    // The surface moving rigidly moves P and S by −v_W: gradient −∂l/∂P at P, −∂l/∂S at S on W's body.
    const int wb = impl.objects[static_cast<std::size_t>(cm.wraps[static_cast<std::size_t>(segments[s].wrap)].object)].mobod;
    add_force(impl, w, row, wb, position[a], -r.dlength_dP);
    add_force(impl, w, row, wb, position[b], -r.dlength_dS);
  }
  if (gradient) {
    explicit_row.setZero();
    for (std::size_t k = 0; k < na; ++k) {
      const std::size_t pi = static_cast<std::size_t>(active[k]);
      const Impl::Point& p = cm.points[pi];
      add_force(impl, w, row, p.mobod, position[pi], grad[pi]);
      if (p.type != PathPoint::Type::moving) continue;
      const Eigen::Matrix3d& R = w.rotation[static_cast<std::size_t>(p.mobod)];
      for (int ax = 0; ax < 3; ++ax) {
        const int c = p.moving_coordinates[static_cast<std::size_t>(ax)];
        if (c < 0) continue;
        const int slot = impl.coordinates[static_cast<std::size_t>(c)].slot;
        if (slot < 0) continue;
        explicit_row(slot) += grad[pi].dot(R.col(ax)) *
                              p.moving_functions[static_cast<std::size_t>(ax)].derivative(w.q_all(c)) * w.factor(c);
      }
    }
  }
  return length;
}

Data& checked(const Impl& impl, Workspace& workspace, const char* where) {
  Data& w = workspace.data();
  if (w.owner != &impl)
    throw InvalidArgument(std::string(where) + ": argument 'workspace' was made for another evaluator");
  return w;
}

}  // namespace

Eigen::VectorXd Evaluator::all_coordinates(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  check_posture(*impl_, "Evaluator::all_coordinates", q);
  Workspace workspace(*this);
  set_posture(*impl_, workspace.data(), q);
  return workspace.data().q_all;
}

Evaluation evaluate(const Evaluator& evaluator, Workspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const EndEffector& end_effector, const EvaluationOptions& options) {
  const Impl& impl = evaluator.impl();
  Data& w = checked(impl, workspace, "evaluate");
  check_posture(impl, "evaluate", q);
  checks::finite("evaluate", "end_effector.offset", end_effector.offset);
  const Impl::Target& target = impl.target(end_effector.frame);
  set_posture(impl, w, q);
  body_jacobians(impl, w);
  const Eigen::Index n = evaluator.dof();

  Evaluation out;
  out.q = q;
  // End effector: pose, J6 (angular rows first), J.
  const Eigen::Vector3d station = target.X_BF * end_effector.offset;
  const std::size_t tb = static_cast<std::size_t>(target.mobod);
  const Eigen::Vector3d r_station = w.rotation[tb] * station;
  out.position = w.origin[tb] + r_station;
  out.pose = Eigen::Isometry3d::Identity();
  out.pose.linear() = w.rotation[tb] * target.X_BF.linear();
  out.pose.translation() = out.position;
  out.J6.resize(6, n);
  out.J6.topRows<3>() = w.body_jacobian.middleRows<3>(6 * static_cast<Eigen::Index>(tb));
  station_jacobian(w, tb, r_station, w.scratch_linear);
  out.J6.bottomRows<3>() = w.scratch_linear;
  out.J = w.scratch_linear;

  // Gravity torque g = ∂V/∂q = −Σ J_cᵀ m g, and the mass matrix M = Σ m J_cᵀ J_c + J_ωᵀ I J_ω
  // (J_c the Jacobian of the centre of mass, I the inertia about it in ground axes).
  out.gravity.setZero(n);
  if (options.mass_matrix) out.M.setZero(n, n);
  for (const Impl::Mass& m : impl.masses) {
    const std::size_t b = static_cast<std::size_t>(m.mobod);
    const Eigen::Matrix3d& R = w.rotation[b];
    station_jacobian(w, b, R * m.com, w.scratch_linear);
    out.gravity.noalias() -= w.scratch_linear.transpose() * (m.mass * impl.model.gravity);
    if (!options.mass_matrix) continue;
    const Eigen::Index rb = 6 * static_cast<Eigen::Index>(b);
    w.scratch_angular.noalias() = (R * m.inertia * R.transpose()) * w.body_jacobian.middleRows<3>(rb);
    out.M.noalias() += m.mass * (w.scratch_linear.transpose() * w.scratch_linear);
    out.M.noalias() += w.body_jacobian.middleRows<3>(rb).transpose() * w.scratch_angular;
  }
  if (options.mass_matrix)  // exactly symmetric
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < i; ++j) out.M(i, j) = out.M(j, i) = 0.5 * (out.M(i, j) + out.M(j, i));

  // Muscles.
  if (options.muscles) {
    const Eigen::Index L = static_cast<Eigen::Index>(impl.muscles.size());
    out.l.resize(L);
    out.L.resize(L, n);
    out.F_min.resize(L), out.F_max.resize(L), out.dl_min.resize(L), out.dl_max.resize(L);
    w.gradient.setZero();
    for (Eigen::Index k = 0; k < L; ++k) {
      const std::size_t uk = static_cast<std::size_t>(k);
      out.l(k) = muscle_path(impl, w, uk, options.wrapping, true, out.L.row(k));
      const MuscleParameters& p = impl.model.muscles[uk].parameters;
      const MuscleForceBounds fb = muscle_force_bounds(p, out.l(k), options.forces);
      out.F_min(k) = fb.F_min;
      out.F_max(k) = fb.F_max;
      const ContractionVelocityBounds vb = contraction_velocity_bounds(p, out.l(k), options.velocity);
      out.dl_min(k) = vb.dl_min;
      out.dl_max(k) = vb.dl_max;
    }
    for (std::size_t i = 0; i < impl.muscle_bodies.size(); ++i)
      w.muscle_jacobian.middleRows<6>(6 * static_cast<Eigen::Index>(i)) =
          w.body_jacobian.middleRows<6>(6 * static_cast<Eigen::Index>(impl.muscle_bodies[i]));
    out.L.noalias() += w.gradient * w.muscle_jacobian;
    out.N = -out.L.transpose();
  }
  return out;
}

Evaluation evaluate(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const EndEffector& end_effector, const EvaluationOptions& options) {
  Workspace workspace(evaluator);
  return evaluate(evaluator, workspace, q, end_effector, options);
}

Eigen::Isometry3d end_effector_pose(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const EndEffector& end_effector) {
  const Impl& impl = evaluator.impl();
  check_posture(impl, "end_effector_pose", q);
  const Impl::Target& target = impl.target(end_effector.frame);
  Workspace workspace(evaluator);
  Data& w = workspace.data();
  set_posture(impl, w, q);
  const std::size_t b = static_cast<std::size_t>(target.mobod);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = w.rotation[b] * target.X_BF.linear();
  X.translation() = w.origin[b] + w.rotation[b] * (target.X_BF * end_effector.offset);
  return X;
}

Eigen::VectorXd muscle_lengths(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                               const WrapOptions& wrapping) {
  const Impl& impl = evaluator.impl();
  check_posture(impl, "muscle_lengths", q);
  Workspace workspace(evaluator);
  Data& w = workspace.data();
  set_posture(impl, w, q);
  Eigen::VectorXd l(static_cast<Eigen::Index>(impl.muscles.size()));
  Eigen::RowVectorXd unused(evaluator.dof());
  for (std::size_t k = 0; k < impl.muscles.size(); ++k)
    l(static_cast<Eigen::Index>(k)) = muscle_path(impl, w, k, wrapping, false, unused);
  return l;
}

double kinetic_energy(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& dq) {
  const Impl& impl = evaluator.impl();
  check_posture(impl, "kinetic_energy", q);
  checks::size("kinetic_energy", "dq", dq, evaluator.dof(), "(the independent coordinates)");
  checks::finite("kinetic_energy", "dq", dq);
  Workspace workspace(evaluator);
  Data& w = workspace.data();
  set_posture(impl, w, q);
  SimTK::Vector& U = w.state.updU();
  for (std::size_t m = 0; m < impl.mobilities.size(); ++m) {
    const auto& mo = impl.mobilities[m];
    U[mo.u] = mo.slot >= 0 ? w.coefficient(static_cast<Eigen::Index>(m)) * dq(mo.slot) : 0.0;
  }
  impl.system.realize(w.state, SimTK::Stage::Velocity);
  return impl.matter.calcKineticEnergy(w.state);
}

double potential_energy(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Impl& impl = evaluator.impl();
  check_posture(impl, "potential_energy", q);
  Workspace workspace(evaluator);
  Data& w = workspace.data();
  set_posture(impl, w, q);
  double V = 0.0;
  for (const Impl::Mass& m : impl.masses) {
    const std::size_t b = static_cast<std::size_t>(m.mobod);
    V -= m.mass * impl.model.gravity.dot(w.origin[b] + w.rotation[b] * m.com);
  }
  return V;
}

}  // namespace capkit::musculoskeletal
