#include "cli/human_posture.hpp"

#include "cli/command.hpp"

namespace capkit::cli {

HumanPosture human_posture(const musculoskeletal::Evaluator& evaluator, const std::string& posture,
                           const std::optional<Eigen::VectorXd>& q, const std::string& frame) {
  const musculoskeletal::Model& model = evaluator.model();
  HumanPosture out{evaluator.default_posture(), "default", frame.empty() ? model.end_effector : frame};
  if (!posture.empty()) {
    out.q = evaluator.posture(posture);
    out.name = posture;
  } else if (q) {
    if (q->size() != evaluator.dof())
      throw UsageError("--q has " + std::to_string(q->size()) + " values, model '" + model.name + "' has " +
                       std::to_string(evaluator.dof()) + " independent coordinates");
    out.q = *q;
    out.name = "q";
  }
  if (out.frame.empty()) throw UsageError("model '" + model.name + "' names no end_effector: give --frame");
  return out;
}

}  // namespace capkit::cli
