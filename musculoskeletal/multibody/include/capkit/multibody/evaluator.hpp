#pragma once
/// @file
/// Evaluating a multibody model at a posture: the end-effector Jacobians, the mass matrix and the
/// gravity torques, exactly (no finite differences), with Simbody underneath (never visible here).
///
/// An `Evaluator` is built once from a validated Model (the Simbody system: one mobilizer per
/// non-constant joint motion, chained through massless bodies) and is immutable afterwards; copies
/// share it. Every evaluation is a pure function of (evaluator, q): thread-safe as long as each
/// thread uses its own `Workspace` (the Simbody State and scratch memory), or the overloads without
/// a workspace (which make one per call).
///
/// Posture: q ∈ ℝⁿ are the **independent coordinates** (neither locked nor coupled), in model
/// order (`coordinate_names()`), rad or m. Every quantity is projected onto them: with the Simbody
/// mobilities θ = θ(q) (joint functions of the coordinates, couplers dependent = f(independent),
/// locked coordinates at their default) and C = ∂θ/∂q (mobilities × n):
///   J  = J_θ C                (3 × n, ground frame; J6 = 6 × n, angular rows first)
///   M  = Cᵀ M_θ C             (n × n, kinetic energy T = ½ q̇ᵀ M q̇)
///   g  = Cᵀ g_θ = ∂V/∂q       (n; gravity torque: M q̈ + c + g = τ, the torque that holds the
///                              posture against gravity; V = −Σ mᵢ gᵀ pᵢ the potential energy)
/// all from the body Jacobians of kinematics.hpp (J_b = 6 × n per body, built once per posture from
/// Simbody's body transforms and the mobilizer axes).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "capkit/multibody/model.hpp"

namespace capkit::multibody {

class Evaluator;
class Workspace;
class Kinematics;
struct EndEffector;
struct EvaluationOptions;
struct Evaluation;

// Declared here for the friend declarations below; documented where they are defined in full.
[[nodiscard]] const Kinematics& kinematics(const Evaluator& evaluator, Workspace& workspace,
                                           const Eigen::Ref<const Eigen::VectorXd>& q);
[[nodiscard]] Evaluation evaluate(const Evaluator& evaluator, Workspace& workspace,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const EndEffector& end_effector, const EvaluationOptions& options);
[[nodiscard]] Evaluation evaluate(const Evaluator& evaluator, Workspace& workspace, const Kinematics& kinematics,
                                  const EndEffector& end_effector, const EvaluationOptions& options);
void evaluate(const Evaluator& evaluator, Workspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& q,
              const EndEffector& end_effector, const EvaluationOptions& options, Evaluation& out);
[[nodiscard]] double kinetic_energy(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& dq);
[[nodiscard]] Eigen::VectorXd inverse_dynamics(const Evaluator& evaluator, Workspace& workspace,
                                               const Eigen::Ref<const Eigen::VectorXd>& q,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                                               const Eigen::Ref<const Eigen::VectorXd>& qdd);

class Evaluator {
 public:
  /// Validates the model and builds its Simbody system. @throws ModelError.
  explicit Evaluator(const Model& model);

  [[nodiscard]] const Model& model() const;
  /// n, the number of independent coordinates.
  [[nodiscard]] Eigen::Index dof() const;
  /// Names of the independent coordinates, in q order.
  [[nodiscard]] const std::vector<std::string>& coordinate_names() const;
  /// Coordinate defaults.
  [[nodiscard]] Eigen::VectorXd default_posture() const;
  /// A named posture of the model (unlisted coordinates at their default).
  /// @throws InvalidArgument naming the posture if the model has none of that name.
  [[nodiscard]] Eigen::VectorXd posture(const std::string& name) const;
  /// Joint ranges of the independent coordinates (q_min <= q_max).
  [[nodiscard]] Eigen::VectorXd q_min() const;
  [[nodiscard]] Eigen::VectorXd q_max() const;
  /// Values of all model coordinates (Model::coordinates order) at q: independent from q, locked at
  /// their default, dependent from their coupler. @throws InvalidArgument for a bad q.
  [[nodiscard]] Eigen::VectorXd all_coordinates(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// @throws InvalidArgument "<where>: argument 'q' has size …, expected n (the independent
  ///         coordinates of model '<name>')" or "… is not finite" unless q is a posture of the model.
  void check_posture(const std::string& where, const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Number of Simbody mobilities (the non-constant joint motions).
  [[nodiscard]] int mobilities() const;

  /// The index of a body in Kinematics: 0 for ground, 1 + k for Model::bodies[k].
  /// @throws InvalidArgument naming 'name' if the model has no such body.
  [[nodiscard]] int body_index(const std::string& name) const;
  /// The independent coordinate that model coordinate c (Model::coordinates index) follows: its own
  /// index in q when independent, its coupler's independent's when coupled, −1 when locked (or
  /// coupled to a locked coordinate). ∂q_c/∂q = Kinematics::coordinate_rates()(c) · e_slot.
  /// @throws InvalidArgument naming 'coordinate' outside 0 … Model::coordinates.size() − 1.
  [[nodiscard]] int independent_slot(Eigen::Index coordinate) const;

  struct Impl;  // the Simbody system, defined in the library's sources

 private:
  friend class Workspace;
  std::shared_ptr<const Impl> impl_;
};

/// Per-thread evaluation memory (a Simbody State of the evaluator's system, the kinematics at the
/// last posture and scratch space). Not shareable between threads; cheap to keep, costly to create
/// (~ a State copy).
class Workspace {
 public:
  explicit Workspace(const Evaluator& evaluator);
  ~Workspace();
  Workspace(Workspace&&) noexcept;
  Workspace& operator=(Workspace&&) noexcept;
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  struct Data;  // the Simbody State and scratch memory, defined in the library's sources

 private:
  friend const Kinematics& kinematics(const Evaluator&, Workspace&, const Eigen::Ref<const Eigen::VectorXd>&);
  friend Evaluation evaluate(const Evaluator&, Workspace&, const Eigen::Ref<const Eigen::VectorXd>&,
                             const EndEffector&, const EvaluationOptions&);
  friend Evaluation evaluate(const Evaluator&, Workspace&, const Kinematics&, const EndEffector&,
                             const EvaluationOptions&);
  friend void evaluate(const Evaluator&, Workspace&, const Eigen::Ref<const Eigen::VectorXd>&, const EndEffector&,
                       const EvaluationOptions&, Evaluation&);
  friend double kinetic_energy(const Evaluator&, const Eigen::Ref<const Eigen::VectorXd>&,
                               const Eigen::Ref<const Eigen::VectorXd>&);
  friend Eigen::VectorXd inverse_dynamics(const Evaluator&, Workspace&, const Eigen::Ref<const Eigen::VectorXd>&,
                                          const Eigen::Ref<const Eigen::VectorXd>&,
                                          const Eigen::Ref<const Eigen::VectorXd>&);
  /// This workspace's memory; @throws InvalidArgument "<where>: argument 'workspace' was made for
  /// another evaluator" unless it was made for `evaluator` (or a copy of it).
  Data& memory(const Evaluator& evaluator, const char* where);
  std::unique_ptr<Data> data_;
};

/// The point where a task force acts: a body, frame or marker name, plus an offset expressed in
/// that frame's axes (m). The frame's orientation gives the angular rows of J6.
struct EndEffector {
  std::string frame;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

struct EvaluationOptions {
  bool mass_matrix = true;  ///< compute M
};

/// The kinematics and dynamics at one posture (sizes: n = dof; M empty when not asked for).
struct Evaluation {
  Eigen::VectorXd q;                           ///< n
  Eigen::Isometry3d pose;                      ///< end-effector frame in ground, origin at the point
  Eigen::Vector3d position;                    ///< end-effector point in ground (m)
  Eigen::Matrix3Xd J;                          ///< 3 × n, ∂position/∂q
  Eigen::Matrix<double, 6, Eigen::Dynamic> J6;  ///< 6 × n, angular rows first (ground axes)
  Eigen::MatrixXd M;                           ///< n × n
  Eigen::VectorXd gravity;                     ///< n, ∂V/∂q
};

/// @throws InvalidArgument if q has the wrong size or is not finite, the workspace was made for
///         another evaluator, or the end effector names no body, frame or marker.
[[nodiscard]] Evaluation evaluate(const Evaluator& evaluator, Workspace& workspace,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const EndEffector& end_effector, const EvaluationOptions& options = {});
[[nodiscard]] Evaluation evaluate(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const EndEffector& end_effector, const EvaluationOptions& options = {});
/// The same evaluation written into `out` (its vectors and matrices reused: once they have this
/// model's sizes it allocates nothing, for a controller's frames).
/// @throws as above; `out` is then unchanged.
void evaluate(const Evaluator& evaluator, Workspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& q,
              const EndEffector& end_effector, const EvaluationOptions& options, Evaluation& out);

/// Single quantities (each makes its own workspace): the end-effector pose, the kinetic energy
/// ½ q̇ᵀ M q̇ as computed by Simbody from body velocities, and the potential energy
/// V = −Σ mᵢ gᵀ pᵢ (pᵢ the centres of mass in ground).
[[nodiscard]] Eigen::Isometry3d end_effector_pose(const Evaluator& evaluator,
                                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                                  const EndEffector& end_effector);
[[nodiscard]] double kinetic_energy(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& dq);
[[nodiscard]] double potential_energy(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace capkit::multibody
