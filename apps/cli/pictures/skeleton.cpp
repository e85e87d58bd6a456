#include "cli/pictures/skeleton.hpp"

#include <map>
#include <string>

#include "capkit/capacity/errors.hpp"
#include "capkit/multibody/kinematics.hpp"

namespace capkit::cli {
namespace {

// The body an end-effector name is fixed on: a body itself, or a frame's or marker's body.
std::string end_effector_body(const multibody::Model& model, const std::string& name) {
  if (name == multibody::ground_body) return name;
  for (const multibody::Body& b : model.bodies)
    if (b.name == name) return name;
  for (const multibody::Frame& f : model.frames)
    if (f.name == name) return f.body;
  for (const multibody::Marker& m : model.markers)
    if (m.name == name) return m.body;
  throw InvalidArgument("skeleton: argument 'end_effector' names '" + name +
                        "', which is no body, frame or marker of model '" + model.name + "'");
}

}  // namespace

Skeleton skeleton(const multibody::Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const multibody::EndEffector& end_effector) {
  const multibody::Model& model = evaluator.model();
  const std::string hand_body = end_effector_body(model, end_effector.frame);
  multibody::Workspace workspace(evaluator);
  const multibody::Kinematics& k = multibody::kinematics(evaluator, workspace, q);
  Skeleton s;
  std::map<std::string, Eigen::Vector3d> centre_of_child;  // body → the centre of the joint moving it
  for (const multibody::Joint& j : model.joints) {
    const int child = evaluator.body_index(j.child);
    const Eigen::Vector3d centre = k.origin(child) + k.rotation(child) * j.child_frame.translation();
    s.joints.push_back(centre);
    centre_of_child[j.child] = centre;
  }
  for (const multibody::Joint& j : model.joints) {
    const Eigen::Vector3d& centre = centre_of_child[j.child];
    const auto parent = centre_of_child.find(j.parent);
    if (parent != centre_of_child.end()) s.bones.push_back({parent->second, centre, false});
    else if (centre.norm() > 1e-9) s.bones.push_back({Eigen::Vector3d::Zero(), centre, true});
  }
  const multibody::Evaluation e = multibody::evaluate(evaluator, workspace, q, end_effector, {false});
  s.end_effector = e.position;
  s.end_effector_axes = e.pose.rotation();
  const auto carrier = centre_of_child.find(hand_body);
  if (carrier != centre_of_child.end() && (carrier->second - e.position).norm() > 1e-9)
    s.bones.push_back({carrier->second, e.position, false});
  return s;
}

Skeleton transformed(Skeleton s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  for (Eigen::Vector3d& j : s.joints) j = R * j + t;
  for (Bone& b : s.bones) b.from = R * b.from + t, b.to = R * b.to + t;
  s.end_effector = R * s.end_effector + t;
  s.end_effector_axes = R * s.end_effector_axes;
  return s;
}

}  // namespace capkit::cli
