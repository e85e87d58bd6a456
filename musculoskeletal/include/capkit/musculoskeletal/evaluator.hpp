#pragma once
/// @file
/// Evaluating a model at a posture: everything the capacity metrics need, exactly (no finite
/// differences), with Simbody underneath (never visible here).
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
///   l  = muscle–tendon path lengths (L muscles, m)
///   L  = ∂l/∂q                (L × n), analytically: the unit-tension forces along the path —
///                              at the points and the wrap tangent geometry, on their bodies — mapped
///                              through the system Jacobian transpose, L_k = Σ_b [m_kb; f_kb]ᵀ J_b
///                              (J_b = 6 × n body Jacobian, built once per posture from Simbody's body
///                              transforms and the mobilizer axes; one dense product for all
///                              muscles), plus the explicit term of moving path points
///   N  = −Lᵀ                  (n × L moment-arm matrix: joint torques τ = N F for tensions F)
///   F_min, F_max, dl_min, dl_max: muscle force and contraction-velocity bounds (muscle_model.hpp)
/// Conditional path points switch at their range ends (l is continuous only if the point lies on
/// the straight line there; L is one-sided at the switch).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "capkit/musculoskeletal/model.hpp"
#include "capkit/musculoskeletal/muscle_model.hpp"
#include "capkit/musculoskeletal/wrapping.hpp"

namespace capkit::musculoskeletal {

/// The point where a task force acts: a body, frame or marker name, plus an offset expressed in
/// that frame's axes (m). The frame's orientation gives the angular rows of J6.
struct EndEffector {
  std::string frame;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

class Evaluator {
 public:
  /// Validates the model and builds its Simbody system. @throws ModelError.
  explicit Evaluator(const Model& model);

  [[nodiscard]] const Model& model() const;
  /// n, the number of independent coordinates.
  [[nodiscard]] Eigen::Index dof() const;
  /// Names of the independent coordinates, in q order.
  [[nodiscard]] const std::vector<std::string>& coordinate_names() const;
  [[nodiscard]] std::vector<std::string> muscle_names() const;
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
  /// Number of Simbody mobilities (the non-constant joint motions).
  [[nodiscard]] int mobilities() const;

  struct Impl;
  [[nodiscard]] const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

/// Per-thread evaluation memory (a Simbody State of the evaluator's system and scratch space).
/// Not shareable between threads; cheap to keep, costly to create (~ a State copy).
class Workspace {
 public:
  explicit Workspace(const Evaluator& evaluator);
  ~Workspace();
  Workspace(Workspace&&) noexcept;
  Workspace& operator=(Workspace&&) noexcept;
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  struct Data;
  [[nodiscard]] Data& data() { return *data_; }

 private:
  std::unique_ptr<Data> data_;
};

struct EvaluationOptions {
  bool mass_matrix = true;  ///< compute M
  bool muscles = true;      ///< compute l, L, N and the bounds
  MuscleForceOptions forces;                           ///< activation bounds
  VelocityPennation velocity = VelocityPennation::ignore;  ///< dl bounds, see muscle_model.hpp
  WrapOptions wrapping;
};

/// Everything at one posture (sizes: n = dof, L = muscles; empty when not asked for).
struct Evaluation {
  Eigen::VectorXd q;                           ///< n
  Eigen::Isometry3d pose;                      ///< end-effector frame in ground, origin at the point
  Eigen::Vector3d position;                    ///< end-effector point in ground (m)
  Eigen::Matrix3Xd J;                          ///< 3 × n, ∂position/∂q
  Eigen::Matrix<double, 6, Eigen::Dynamic> J6;  ///< 6 × n, angular rows first (ground axes)
  Eigen::MatrixXd M;                           ///< n × n
  Eigen::VectorXd gravity;                     ///< n, ∂V/∂q
  Eigen::VectorXd l;                           ///< L
  Eigen::MatrixXd L;                           ///< L × n, ∂l/∂q
  Eigen::MatrixXd N;                           ///< n × L, −Lᵀ
  Eigen::VectorXd F_min, F_max;                ///< L, N
  Eigen::VectorXd dl_min, dl_max;              ///< L, m/s
};

/// @throws InvalidArgument if q has the wrong size or is not finite, or the end effector names no
///         body, frame or marker; SolverError from an ellipsoid wrap that does not converge.
[[nodiscard]] Evaluation evaluate(const Evaluator& evaluator, Workspace& workspace,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const EndEffector& end_effector,
                                  const EvaluationOptions& options = {});
[[nodiscard]] Evaluation evaluate(const Evaluator& evaluator,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const EndEffector& end_effector,
                                  const EvaluationOptions& options = {});

/// Single quantities (each makes its own workspace): the end-effector pose, muscle–tendon lengths,
/// the kinetic energy ½ q̇ᵀ M q̇ as computed by Simbody from body velocities, and the potential
/// energy V = −Σ mᵢ gᵀ pᵢ (pᵢ the centres of mass in ground).
[[nodiscard]] Eigen::Isometry3d end_effector_pose(const Evaluator& evaluator,
                                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                                  const EndEffector& end_effector);
[[nodiscard]] Eigen::VectorXd muscle_lengths(const Evaluator& evaluator,
                                             const Eigen::Ref<const Eigen::VectorXd>& q,
                                             const WrapOptions& wrapping = {});
[[nodiscard]] double kinetic_energy(const Evaluator& evaluator,
                                    const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& dq);
[[nodiscard]] double potential_energy(const Evaluator& evaluator,
                                      const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace capkit::musculoskeletal
