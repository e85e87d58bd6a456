#pragma once
/// The physical checks of a posture (capkit/musculoskeletal/physical_checks.hpp) as the warnings of
/// `capkit analyse` and `capkit sweep`: one "warning: ..." line on stderr per violation, naming the
/// muscle (or coordinate) and the check; the violations in result.json ("warnings"); and, for the
/// readable summary, why a number built on a non-physical quantity is not shown as a result.

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "capkit/musculoskeletal/physical_checks.hpp"

namespace capkit::cli {

/// "<prefix>warning: <message> [<check>]\n" for each violation.
void print_physical_warnings(std::ostream& out, const std::vector<musculoskeletal::PhysicalViolation>& violations,
                             const std::string& prefix = "");

/// [{"check", "subject", "value", "limit", "unit", "message"}...] (a non-finite number as null).
[[nodiscard]] nlohmann::json physical_warnings_json(const std::vector<musculoskeletal::PhysicalViolation>& violations);

/// Why the numbers of a metric of human_capacity ("force_polytope", ..., "acceleration_ellipsoid")
/// are not physical, one phrase, or "" when they are: the force and acceleration sets rest on the
/// muscle forces (not physical when a passive force is above its limit), the acceleration sets on
/// M⁻¹ too.
[[nodiscard]] std::string non_physical_metric(const musculoskeletal::PhysicalChecks& checks, const std::string& metric);

/// Why a human force polytope (its vertices, task-space coordinates) is not a strength, or "": a
/// vertex beyond musculoskeletal::kHumanHandForceBound, said with the task Jacobian J_t's smallest singular value —
/// at a coordinate singularity of the model (the hand barely moves one way per radian) a hand force
/// along it needs almost no joint torque, and the set, right for the model, is no person's
/// strength.
[[nodiscard]] std::string non_physical_hand_force(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                                  const Eigen::Ref<const Eigen::MatrixXd>& J_t);

/// Why the muscle torque range about coordinate j (Σ N_jk [F_min, F_max]_k) is not physical, or "":
/// a muscle with a non-physical force crosses it (N_jk ≠ 0).
[[nodiscard]] std::string non_physical_torque(const musculoskeletal::PhysicalChecks& checks,
                                              const Eigen::Ref<const Eigen::MatrixXd>& N, Eigen::Index j);

/// The warnings of a sweep, gathered row by row and printed once each at the end: the first
/// posture's message and at how many postures the same check failed for the same muscle.
class PhysicalWarningTally {
 public:
  void add(const std::string& posture, const std::vector<musculoskeletal::PhysicalViolation>& violations);
  /// "<prefix>warning: <first message> [<check>] (at posture '<label>'[ and N more])\n" per (check, subject).
  void print(std::ostream& out, const std::string& prefix) const;

 private:
  struct Seen {
    std::string posture, message;
    std::size_t count = 0;
  };
  std::map<std::pair<std::string, std::string>, Seen> seen_;  ///< (check, subject)
  std::vector<std::pair<std::string, std::string>> order_;    ///< first seen first
};

}  // namespace capkit::cli
