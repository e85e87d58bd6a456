#pragma once
/// @file
/// A model against published human strength (capkit::studies): a table of measured ranges (a CSV
/// file) and the validation checks that compare the model's values with them (`capkit validate
/// --strength-table FILE`; the bundled arm's table is data/strength/upper_limb_7dof.csv).
///
/// The file, one reference per line after the header
///
///     name,measure,posture,target,low,high,expect,source
///     elbow flexion at 90 deg,moment_positive,arm_at_side_elbow_90,elbow_flexion,50,90,above,"Askew 1987; …"
///     push forward,hand_force,reference,1 0 0,50,250,above,"Das & Wang 2004; La Delfa 2014"
///
/// `measure`: `moment_positive` / `moment_negative` — the maximal isometric moment about the
/// coordinate `target` in its positive / negative sense at the named posture (strength_curve.hpp:
/// every muscle at full activation, the limb supported), compared by magnitude; `hand_force` — the
/// maximal hand force along the direction `target` ("x y z" in ground) with gravity
/// (strongest_posture.hpp, hand_force_along). `low`, `high`: the published range (N m, N),
/// 0 ≤ low ≤ high. `expect`: where the model's value lies — `in_range`, `above` or `below` the
/// range widened by the tolerance (a model whose every muscle is fully active at once exceeds
/// voluntary strength; the table says so rather than the model being tuned). `source`: the
/// citation (quoted when it holds commas). Blank lines and lines starting with '#' are skipped.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/validation.hpp"

namespace capkit::studies {

enum class StrengthMeasure { moment_positive, moment_negative, hand_force };
enum class StrengthExpectation { in_range, above, below };

struct StrengthReference {
  std::string name;
  StrengthMeasure measure = StrengthMeasure::moment_positive;
  std::string posture;              ///< a named posture of the model
  std::string coordinate;           ///< for the moments
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< for hand_force (ground, as written)
  double low = 0, high = 0;         ///< N m or N
  StrengthExpectation expect = StrengthExpectation::in_range;
  std::string source;
};

/// @throws InvalidArgument "<file>:<line>: ..." naming the column and what was expected (an
///         unreadable file, a wrong header, a bad measure, number, direction or expectation,
///         low > high, no reference at all).
[[nodiscard]] std::vector<StrengthReference> read_strength_table(const std::filesystem::path& file);

/// One check per reference, named "strength: <name>": its figure the model's value, its threshold
/// the range end it is compared with, passed when the value is where `expect` says, the range
/// widened by `tolerance` (relative, on either end).
/// @throws InvalidArgument for a posture or coordinate the model does not have, and as
///         evaluate(); a reference whose value cannot be computed (the muscles cannot hold the
///         posture) gives a failed check saying why.
[[nodiscard]] std::vector<musculoskeletal::ValidationCheck> check_strength(const musculoskeletal::Evaluator& evaluator,
                                                          const multibody::EndEffector& end_effector,
                                                          const std::vector<StrengthReference>& table,
                                                          double tolerance = 0.1);

}  // namespace capkit::studies
