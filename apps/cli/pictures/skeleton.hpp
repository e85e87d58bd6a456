#pragma once
/// The skeleton of a multibody model at a posture, for pictures: the joint centres in ground and the
/// bones between them, from the multibody kinematics (capkit/multibody/kinematics.hpp).
///
/// The centre of joint j (parent P, child C) is the origin of its child-side frame M in ground,
/// p_GC + R_GC · child_frame.translation. A bone joins the centre of the joint that moves P to the
/// centre of j; a joint on ground is joined to the ground origin (drawn as the fixed base: the thorax
/// of a human model, the base of a robot) unless it is there; the body carrying the end effector is
/// joined from its joint centre to the end-effector point.

#include <Eigen/Core>
#include <vector>

#include "capkit/multibody/evaluator.hpp"

namespace capkit::cli {

struct Bone {
  Eigen::Vector3d from, to;  ///< m, in ground
  bool on_ground = false;    ///< a bone from the ground origin (the fixed base)
};

struct Skeleton {
  std::vector<Eigen::Vector3d> joints;  ///< the joint centres (m, ground), one per joint of the model
  std::vector<Bone> bones;
  Eigen::Vector3d end_effector = Eigen::Vector3d::Zero();  ///< the end-effector point (m, ground)
  Eigen::Matrix3d end_effector_axes = Eigen::Matrix3d::Identity();  ///< its frame's axes (columns, ground)
};

/// The skeleton of `evaluator`'s model at q with the end effector `end_effector` (a body, frame or
/// marker name and an offset).
/// @throws InvalidArgument for a bad q or an end effector naming nothing in the model.
[[nodiscard]] Skeleton skeleton(const multibody::Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const multibody::EndEffector& end_effector);

/// The skeleton moved by x → R x + t (its points, and its end-effector axes rotated).
[[nodiscard]] Skeleton transformed(Skeleton skeleton, const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

}  // namespace capkit::cli
