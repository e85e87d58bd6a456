#pragma once
/// @file
/// The strongest (or weakest) posture for a task: the posture within the coordinates' ranges in
/// which the hand pushes hardest along a direction u, gravity included.
///
/// At a posture q, in the coordinates that move something (moving_coordinates.hpp: J_r, N_r, g_r),
/// the maximal hand force along the unit vector u is one LP over the hand force f (3, free) and the
/// muscle forces F:
///
///     h(q) = max { uᵀ f | J_rᵀ f = N_r F − g_r,  F_min ≤ F ≤ F_max }                        (N)
///
/// (+∞ when a force along u costs no joint torque — u leaves the range of J, the skeleton bears
/// it; infeasible when the muscles cannot hold the posture). Where its optimal basis is unique, h
/// is smooth and, with λ the multipliers of the rows and d = c − Aᵀλ the reduced costs of the
/// muscles at a bound (A = [J_rᵀ, −N_r], b = −g_r, x* = (f*, F*)),
///
///     ∂h/∂q_i = λᵀ (∂b/∂q_i − ∂A/∂q_i x*) + Σ_k d_k ∂(F_k's active bound)/∂q_i,
///
/// with ∂A, ∂b and ∂F_min, ∂F_max by central differences of the evaluator (step 1e-6).
///
/// The search: max h(q) (min with `weakest`) over lo ≤ q ≤ hi (the ranges, narrowed by `bounds`,
/// with `fixed` coordinates held) and σ_min(J_r(q)) ≥ `singularity_margin` — the hand must move at
/// least that much per radian along every direction, away from the postures where the skeleton,
/// not the muscles, carries the force — by Ipopt (smooth_maximum.hpp) from `starts` postures: the
/// first `start` (default the model's default posture, clamped into the box), then uniform random
/// ones (std::mt19937 seeded by `seed`: the same result every run). A posture where h cannot be
/// evaluated (infeasible, unbounded) makes Ipopt step back; a start where it cannot is skipped and
/// said. The local optima of all starts are reported, best first, equal ones merged.
///
/// h has kinks (where the LP's optimal basis changes) and the strongest postures usually lie on
/// the singularity margin, so Ipopt's KKT test often cannot be met there: each start stops after
/// `max_iterations` (50: the bundled 7-DOF arm's strongest forward push from 8 starts takes 1 s
/// and is within 0.2 % of what 200 iterations reach) and says so in its status; the best iterate is
/// kept whatever the status.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "capkit/musculoskeletal/evaluator.hpp"

namespace capkit::musculoskeletal {

/// h(q) and its optimum.
struct HandForceAlong {
  double force = 0;                  ///< h(q), N (the LP's value; meaningful when `bounded` and `feasible`)
  bool feasible = true;              ///< the muscles can hold the posture
  bool bounded = true;               ///< a force along u needs joint torque (u in the range of J_r)
  Eigen::Vector3d hand_force = Eigen::Vector3d::Zero();  ///< f*, N (ground)
  Eigen::VectorXd muscle_forces;     ///< F*, N
  double smallest_singular_value = 0;  ///< σ_min(J_r), m
};

/// h at an evaluation already made (with its M and muscles: its J is the end effector's).
/// @throws InvalidArgument for a zero or non-finite direction or an evaluation without M or
///         muscles; SolverError when the LP fails otherwise.
[[nodiscard]] HandForceAlong hand_force_along(const Evaluation& evaluation, const Eigen::Vector3d& direction);

/// h(q) for the end effector along `direction` (normalised). @throws InvalidArgument for a zero or
/// non-finite direction, and as evaluate(); SolverError when the LP fails otherwise.
[[nodiscard]] HandForceAlong hand_force_along(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                              const multibody::EndEffector& end_effector,
                                              const Eigen::Vector3d& direction, const EvaluationOptions& options = {});

/// ∇h(q) by the multipliers (file comment). @throws as hand_force_along(), and InvalidArgument
/// naming 'q' where h is not finite there.
[[nodiscard]] Eigen::VectorXd hand_force_gradient(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                                  const multibody::EndEffector& end_effector,
                                                  const Eigen::Vector3d& direction, const EvaluationOptions& options = {});

struct StrongestPostureOptions {
  bool weakest = false;                              ///< minimise h instead
  std::map<std::string, double> fixed;               ///< coordinate → value held (rad or m)
  std::map<std::string, std::pair<double, double>> bounds;  ///< coordinate → [min, max] within its range
  int starts = 8;                                    ///< 1 to 1000
  unsigned seed = 1;
  std::optional<Eigen::VectorXd> start;              ///< the first start (default: the default posture)
  double singularity_margin = 0.1;                   ///< m: σ_min(J_r) ≥ this
  double tolerance = 1e-6;                           ///< Ipopt's tol
  int max_iterations = 50;                           ///< per start (see the file comment)
  EvaluationOptions evaluation;                      ///< activation bounds, wrapping
};

struct PostureOptimum {
  Eigen::VectorXd q;
  HandForceAlong force;                 ///< at q
  std::vector<std::string> active_muscles;  ///< F* above F_min by more than 1e-3 (F_max − F_min)
  int start = 0;                        ///< which start reached it (the first of the merged ones)
  int iterations = 0;
  bool converged = false;
  std::string status;                   ///< Ipopt's verdict, in words
};

struct StrongestPosture {
  Eigen::Vector3d direction;            ///< u, unit
  std::vector<PostureOptimum> optima;   ///< best first (largest h, smallest with `weakest`), distinct
  std::vector<std::string> skipped;     ///< a line per start where h could not be evaluated
  [[nodiscard]] const PostureOptimum& best() const { return optima.front(); }
};

/// @throws InvalidArgument naming 'direction' (zero, not finite), 'options.fixed'/'options.bounds'
///         (an unknown coordinate, the names listed; a value outside the range, min > max),
///         'options.starts', 'options.singularity_margin', 'options.start' (size); SolverError when
///         no start gives a finite h.
[[nodiscard]] StrongestPosture strongest_posture(const Evaluator& evaluator, const multibody::EndEffector& end_effector,
                                                 const Eigen::Vector3d& direction,
                                                 const StrongestPostureOptions& options = {});

}  // namespace capkit::musculoskeletal
