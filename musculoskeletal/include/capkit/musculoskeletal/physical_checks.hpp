#pragma once
/// @file
/// Physical sanity of a musculoskeletal evaluation: what no sound model produces at a posture,
/// as four named checks, each violation naming the muscle (or coordinate), the value and the limit.
/// A violation means the numbers built on it (muscle forces, joint torques, the capacity sets) are
/// not physical: `capkit validate` fails on it, `capkit analyse` and `capkit sweep` warn and do not
/// print such numbers as results (docs/validation.md); validate_posture (validation.hpp) runs them.
///
/// With l the musculotendon length of a muscle at q (its wrapped path), s the straight path through
/// its active points (the same path with its wraps taken away: conditional points as at q, moving
/// points at q), and for its wraps w the largest finite radius ρ_w of the wrap surface (sphere r,
/// cylinder r, ellipsoid max(a, b, c), torus R + r):
///  - "wrapped_length_below_straight_path": l < s − tolerance. A wrap only lengthens a path (the
///    wrapped path is a curve from the same points, the straight one the shortest), so a shorter l
///    is a wrong wrap or a wrong path.
///  - "wrapped_length_beyond_wrap_surfaces": l > s + Σ_w 2π ρ_w + tolerance. A path that passes a
///    convex surface the short way round is at most the straight path with the chord inside the
///    surface replaced by the arc of the surface's section: at most half its circumference longer;
///    a side constraint may force it the long way (OpenSim's far-side wrap: MoBL-ARMS's supinator
///    round the radius in pronation goes past half a turn), but never more than once round, 2π ρ_w
///    (a cylinder's helix unrolled adds no more). More is a wrap on the wrong segment or a wrong
///    path (docs/wrapping.md "Which segment wraps").
///  - "passive_force_above_10_F0": the passive fibre force F0 f_PE(l̃) above max_passive_force × F0
///    (10 F0 by default; a muscle tears long before: f_PE = 1 at a strain of e0 = 0.6) — l̃ far
///    beyond any physiological stretch, the path probably wrong (muscle_model.hpp).
///  - "acceleration_scale_from_ill_conditioned_mass_matrix": M (in the coordinates that move
///    something, moving_coordinates.hpp) with a condition number λ_max/λ_min above
///    max_mass_matrix_condition, or a coordinate j whose (M⁻¹)_jj (its acceleration per unit
///    torque, 1/(kg m²) or 1/kg) is above max_inverse_inertia: the acceleration sets' scale then
///    comes from an inertia that is numerically or physically near zero. Names the coordinate (the
///    largest component of λ_min's eigenvector, or the j of the diagonal).

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "capkit/musculoskeletal/evaluator.hpp"

namespace capkit::musculoskeletal {

/// The names of the four checks, in the order of PhysicalChecks::checks.
inline constexpr const char* kWrappedLengthBelowStraightPath = "wrapped_length_below_straight_path";
inline constexpr const char* kWrappedLengthBeyondWrapSurfaces = "wrapped_length_beyond_wrap_surfaces";
inline constexpr const char* kPassiveForceAbove10F0 = "passive_force_above_10_F0";
inline constexpr const char* kIllConditionedMassMatrix = "acceleration_scale_from_ill_conditioned_mass_matrix";

/// No hand force of a person reaches this (N): isometric maxima of adults are a few hundred N
/// (docs/models.md). Beyond it, a hand force is borne by the skeleton near a singular posture —
/// said so by `capkit analyse` and `capkit sweep`.
inline constexpr double kHumanHandForceBound = 2000.0;

struct PhysicalCheckOptions {
  double length_tolerance = 1e-6;          ///< m, both length checks (rounding, discrete geodesics)
  double max_passive_force = 10.0;         ///< × F0, > 0
  double max_mass_matrix_condition = 1e8;  ///< λ_max / λ_min of M, > 1
  double max_inverse_inertia = 1e6;        ///< (M⁻¹)_jj, 1/(kg m²) (rotational) or 1/kg, > 0
};

/// One violation at one posture.
struct PhysicalViolation {
  std::string check;    ///< one of the four names above
  std::string subject;  ///< the muscle or the coordinate
  double value = std::numeric_limits<double>::quiet_NaN();  ///< what was measured (unit)
  double limit = std::numeric_limits<double>::quiet_NaN();  ///< its limit (unit)
  std::string unit;     ///< "m", "N", ""
  /// One sentence naming the subject, the value and the limit, e.g. "muscle 'BIClong': its wrapped
  /// length 1.1 m is 0.67 m longer than its straight path 0.43 m plus what its wrap surfaces
  /// explain (0.05 m): the path is probably wrong".
  std::string message;
};

/// One check at one posture: its worst figure over the muscles (or coordinates) and its violations.
struct PhysicalCheck {
  std::string name;
  double figure = std::numeric_limits<double>::quiet_NaN();  ///< the worst value (see detail)
  double threshold = std::numeric_limits<double>::quiet_NaN();
  std::string unit;
  std::string detail;  ///< what the figure is, and where it is worst
  std::vector<PhysicalViolation> violations;  ///< empty: passed
  [[nodiscard]] bool passed() const { return violations.empty(); }
};

struct PhysicalChecks {
  std::vector<PhysicalCheck> checks;  ///< the four, in the order of the names above
  /// Per muscle (L): its passive force is above the limit (its F_min, F_max are not physical).
  std::vector<bool> non_physical_force;
  [[nodiscard]] bool passed() const;
  /// Every violation, check by check.
  [[nodiscard]] std::vector<PhysicalViolation> violations() const;
  /// The violations of one check (by name).
  [[nodiscard]] const PhysicalCheck& check(const std::string& name) const;
};

/// The checks of a model, built once (it holds the model's evaluator and one of the same model
/// with every wrap taken away, for the straight paths), run at any posture; immutable, shared by
/// copies, usable from several threads.
class PhysicalChecker {
 public:
  /// @throws InvalidArgument naming the option that is not finite and in its range.
  explicit PhysicalChecker(const Evaluator& evaluator, PhysicalCheckOptions options = {});

  /// The four checks at evaluation.q. The evaluation must have its muscles (l) and, for the mass
  /// matrix check, M (an evaluation without M passes that check with a NaN figure).
  /// @throws InvalidArgument when the evaluation's l does not have the model's L muscles or q the
  ///         model's n coordinates.
  [[nodiscard]] PhysicalChecks check(const Evaluation& evaluation) const;

  [[nodiscard]] const PhysicalCheckOptions& options() const { return options_; }

 private:
  Evaluator evaluator_;
  Evaluator straight_;         ///< the model without wraps
  Eigen::VectorXd allowances_;  ///< per muscle, what its wrap surfaces explain (m): fixed by the model
  PhysicalCheckOptions options_;
};

}  // namespace capkit::musculoskeletal
