#pragma once
/// @file
/// The kinematics of every body at one posture q: what a layer on a multibody model (muscles and
/// wrap surfaces on its bodies) needs to place points on the bodies and to map the forces it
/// applies to them onto the independent coordinates. With n = dof, nc model coordinates:
///
///   coordinates()        q_c, every model coordinate (Model::coordinates order; locked ones at
///                        their default, coupled ones from their coupler)
///   coordinate_rates()   r_c with ∂q_c/∂q = r_c e_s, s = Evaluator::independent_slot(c) (each
///                        model coordinate follows at most one independent coordinate; r_c = 0
///                        when locked)
///   rotation(b), origin(b)   the pose of body b in ground, X_GB = (R_GB, p_GB)
///   jacobian(b)          J_b (6 × n), [ω_B; v of B's origin] = J_b q̇, ground axes
///
/// Bodies are numbered by Evaluator::body_index: 0 = ground, 1 + k = Model::bodies[k]. A spatial
/// force (moment m about B's origin; force f) applied to body b contributes J_bᵀ [m; f] to the
/// joint torques: this is how capkit::musculoskeletal turns unit muscle tensions into moment arms.
///
/// A Kinematics lives in the Workspace that computed it: the reference kinematics() returns stays
/// valid until that workspace is used for another posture or destroyed.

#include <Eigen/Core>
#include <vector>

#include "capkit/multibody/evaluator.hpp"

namespace capkit::multibody {

class Kinematics {
 public:
  using Jacobian = Eigen::MatrixXd::ConstNRowsBlockXpr<6>::Type;

  [[nodiscard]] const Eigen::VectorXd& q() const { return q_; }
  [[nodiscard]] const Eigen::VectorXd& coordinates() const { return coordinates_; }
  [[nodiscard]] const Eigen::VectorXd& coordinate_rates() const { return rates_; }
  /// 1 + Model::bodies.size().
  [[nodiscard]] int bodies() const { return static_cast<int>(mobod_.size()); }
  /// R_GB. @throws InvalidArgument naming 'body' outside 0 … bodies() − 1 (also below).
  [[nodiscard]] const Eigen::Matrix3d& rotation(int body) const { return rotation_[mobod(body)]; }
  /// p_GB, m.
  [[nodiscard]] const Eigen::Vector3d& origin(int body) const { return origin_[mobod(body)]; }
  /// J_b, 6 × n (angular rows first).
  [[nodiscard]] Jacobian jacobian(int body) const {
    return jacobian_.middleRows<6>(6 * static_cast<Eigen::Index>(mobod(body)));
  }

 private:
  friend class Workspace;
  friend const Kinematics& kinematics(const Evaluator&, Workspace&, const Eigen::Ref<const Eigen::VectorXd>&);
  Kinematics() = default;
  std::size_t mobod(int body) const {
    if (body < 0 || body >= bodies()) reject(body);
    return mobod_[static_cast<std::size_t>(body)];
  }
  [[noreturn]] void reject(int body) const;

  Eigen::VectorXd q_, coordinates_, rates_;
  std::vector<std::size_t> mobod_;        // body index → Simbody mobilized body
  std::vector<Eigen::Matrix3d> rotation_;  // per mobilized body (massless ones included)
  std::vector<Eigen::Vector3d> origin_;
  Eigen::MatrixXd jacobian_;               // rows 6m … 6m + 5: mobilized body m
};

/// Positions `workspace` at q and returns its kinematics there.
/// @throws InvalidArgument if q has not dof() finite entries or the workspace was made for another
///         evaluator.
[[nodiscard]] const Kinematics& kinematics(const Evaluator& evaluator, Workspace& workspace,
                                           const Eigen::Ref<const Eigen::VectorXd>& q);

/// The evaluation (evaluator.hpp) from the kinematics `workspace` holds, as kinematics(evaluator,
/// workspace, q) returned them: evaluate(evaluator, workspace, q, …) without computing them again,
/// for a layer that needs both (the muscles of capkit::musculoskeletal).
/// @throws InvalidArgument if `kinematics` is not the one `workspace` holds, the workspace was made
///         for another evaluator, or the end effector names no body, frame or marker.
[[nodiscard]] Evaluation evaluate(const Evaluator& evaluator, Workspace& workspace, const Kinematics& kinematics,
                                  const EndEffector& end_effector, const EvaluationOptions& options = {});

}  // namespace capkit::multibody
