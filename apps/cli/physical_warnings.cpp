#include "cli/physical_warnings.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "capkit/capacity/numerical_rank.hpp"

namespace capkit::cli {
namespace {

namespace msk = capkit::musculoskeletal;
using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

bool any_non_physical_force(const msk::PhysicalChecks& checks) {
  for (const bool b : checks.non_physical_force)
    if (b) return true;
  return false;
}

constexpr const char* kForces = "not physical: it rests on passive muscle forces above 10 F0 (see the warnings)";

}  // namespace

void print_physical_warnings(std::ostream& out, const std::vector<msk::PhysicalViolation>& violations,
                             const std::string& prefix) {
  for (const msk::PhysicalViolation& v : violations)
    out << prefix << "warning: " << v.message << " [" << v.check << "]\n";
}

json physical_warnings_json(const std::vector<msk::PhysicalViolation>& violations) {
  json out = json::array();
  for (const msk::PhysicalViolation& v : violations)
    out.push_back({{"check", v.check}, {"subject", v.subject}, {"value", number(v.value)}, {"limit", number(v.limit)},
                   {"unit", v.unit}, {"message", v.message}});
  return out;
}

std::string non_physical_metric(const msk::PhysicalChecks& checks, const std::string& metric) {
  const bool forces = metric.rfind("force_", 0) == 0 || metric.rfind("acceleration_", 0) == 0;
  if (forces && any_non_physical_force(checks)) return kForces;
  if (metric.rfind("acceleration_", 0) == 0 && !checks.check(msk::kIllConditionedMassMatrix).passed())
    return "not physical: its scale comes from an ill-conditioned mass matrix (see the warnings)";
  return "";
}

std::string non_physical_hand_force(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXd>& J_t) {
  if (vertices.size() == 0) return "";
  Eigen::Index at = 0;
  const double largest = vertices.colwise().norm().maxCoeff(&at);
  if (!(largest > musculoskeletal::kHumanHandForceBound)) return "";
  std::ostringstream out;
  out << "not physical: it reaches " << std::setprecision(3) << largest / 1000.0
      << " kN, beyond any person's hand force (2 kN); the hand barely moves one way at this posture (the task "
         "Jacobian's smallest singular value is "
      << smallest_singular_value(J_t)
      << " m: the arm is near a singular posture, e.g. straight), so a force along it needs almost no joint "
         "torque (the bones, not the muscles, would bear it)";
  return out.str();
}

std::string non_physical_torque(const msk::PhysicalChecks& checks, const Eigen::Ref<const Eigen::MatrixXd>& N,
                                Eigen::Index j) {
  for (std::size_t k = 0; k < checks.non_physical_force.size(); ++k)
    if (checks.non_physical_force[k] && N(j, static_cast<Eigen::Index>(k)) != 0.0) return "not physical";
  return "";
}

void PhysicalWarningTally::add(const std::string& posture, const std::vector<msk::PhysicalViolation>& violations) {
  for (const msk::PhysicalViolation& v : violations) {
    const auto key = std::make_pair(v.check, v.subject);
    Seen& seen = seen_[key];
    if (seen.count++ == 0) {
      seen.posture = posture;
      seen.message = v.message;
      order_.push_back(key);
    }
  }
}

void PhysicalWarningTally::print(std::ostream& out, const std::string& prefix) const {
  for (const auto& key : order_) {
    const Seen& seen = seen_.at(key);
    out << prefix << "warning: " << seen.message << " [" << key.first << "] (at posture '" << seen.posture << "'";
    if (seen.count > 1) out << " and " << seen.count - 1 << " more";
    out << ")\n";
  }
}

}  // namespace capkit::cli
