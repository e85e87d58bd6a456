#include "cli/output/analysis_result.hpp"

#include <fstream>
#include <stdexcept>

#include "cli/cases/case_file.hpp"
#include "cli/cases/case_metrics.hpp"
#include "cli/output/atomic_file.hpp"

namespace capkit::cli {

nlohmann::json analysis_result(const AnalysedModel& model, const AnalysedPosture& posture, const std::string& frame,
                               const multibody::Evaluation& evaluation,
                               const Eigen::Ref<const Eigen::VectorXd>& q_min,
                               const Eigen::Ref<const Eigen::VectorXd>& q_max) {
  nlohmann::json result;
  result["format"] = "capkit-analysis/1";
  result["model"] = {{"file", model.file}, {"name", model.name}, {"kind", model.kind}};
  result["posture"] = {
      {"name", posture.name}, {"coordinates", posture.coordinates}, {"q", vector_to_json(posture.q)}};
  result["frame"] = frame;
  result["position"] = vector_to_json(evaluation.position);
  result["J"] = matrix_to_json(evaluation.J);
  result["J6"] = matrix_to_json(evaluation.J6);
  result["M"] = matrix_to_json(evaluation.M);
  result["gravity"] = vector_to_json(evaluation.gravity);
  result["q_min"] = vector_to_json(q_min);
  result["q_max"] = vector_to_json(q_max);
  return result;
}

nlohmann::json set_json(const CapacityPolytope<HpsmReport>& r) {
  return result_to_json({r.polytope, std::nullopt, hpsm_report(r.report, r.polytope)});
}
nlohmann::json set_json(const CapacityPolytope<Vepoli2Report>& r) {
  return result_to_json({r.polytope, std::nullopt, vepoli2_report(r.report, r.polytope)});
}
nlohmann::json set_json(const CapacityPolytope<IchmReport>& r) {
  return result_to_json({r.polytope, std::nullopt, ichm_report(r.report, r.polytope)});
}
nlohmann::json set_json(const Ellipsoid& e) {
  return result_to_json({std::nullopt, e, {{"algorithm", "closed form"}}});
}

std::filesystem::path write_analysis(const std::filesystem::path& dir, const nlohmann::json& result) {
  const std::filesystem::path file = dir / "result.json";
  write_file_atomically(file, result.dump(1) + "\n");
  return file;
}

}  // namespace capkit::cli
