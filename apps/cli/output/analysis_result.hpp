#pragma once
/// The capkit-analysis/1 result that `capkit analyse` writes for every model kind, a musculoskeletal
/// model and a URDF robot alike (the JSON Schema: docs/analysis.schema.json):
///
///   {"format": "capkit-analysis/1", "model": {"file", "name", "kind"},
///    "posture": {"name", "coordinates", "q"}, "frame", "position", "J" (3 × n), "J6" (6 × n, angular
///    rows first), "M", "gravity", "q_min", "q_max", ...what only the kind has..., "conventions",
///    "metrics": {name: entry}}
///
/// Each metrics entry is {"set": the set in words, then the polytope ("vertices" dim × k, "H", "d",
/// "faces", "affine_dimension", "report") or the ellipsoid ("center", "radii", "rotation",
/// "report") as `capkit solve` writes it}, or {"set", "error": why it could not be computed at this
/// posture, one line, and for a solver's failure "detail": the solver's own full text}. Matrices are lists of rows; an infinite limit is written as null.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/algorithms/vepoli2.hpp"
#include "capkit/capacity/geometry/ellipsoid.hpp"
#include "capkit/capacity/metrics/set_failures.hpp"
#include "capkit/capacity/polytope_result.hpp"
#include "capkit/multibody/evaluator.hpp"

namespace capkit::cli {

struct AnalysedModel {
  std::string file;  ///< the --model argument
  std::string name;  ///< the model's own name
  std::string kind;  ///< "musculoskeletal" or "robot"
};

struct AnalysedPosture {
  std::string name;  ///< a named posture, "q" for --q, "default" otherwise
  std::vector<std::string> coordinates;
  Eigen::VectorXd q;
};

/// The fields every kind has, from the model's evaluation at the posture (frame = the end-effector
/// frame whose point is evaluation.position); no metrics yet.
[[nodiscard]] nlohmann::json analysis_result(const AnalysedModel& model, const AnalysedPosture& posture,
                                             const std::string& frame,
                                             const multibody::Evaluation& evaluation,
                                             const Eigen::Ref<const Eigen::VectorXd>& q_min,
                                             const Eigen::Ref<const Eigen::VectorXd>& q_max);

/// A set as `capkit solve` writes it, with its algorithm's report.
[[nodiscard]] nlohmann::json set_json(const CapacityPolytope<HpsmReport>& polytope);
[[nodiscard]] nlohmann::json set_json(const CapacityPolytope<Vepoli2Report>& polytope);
[[nodiscard]] nlohmann::json set_json(const CapacityPolytope<IchmReport>& polytope);
[[nodiscard]] nlohmann::json set_json(const Ellipsoid& ellipsoid);

/// metrics[name] = the set (set_json) when computed, else {"error": "posture '<posture>': <why>"}
/// from `failures`, and "detail": the solver's full text when `kinds` has one (a Qhull, CLP or
/// Ipopt failure: never printed on the terminal); with "set" = `set` either way. Nothing is written
/// for a set neither computed nor failed (switched off). Returns the entry written, or nullptr.
template <class Set>
const nlohmann::json* add_metric(nlohmann::json& metrics, const std::string& name, const std::string& set,
                                 const std::optional<Set>& value, const metrics::SetFailures& failures,
                                 const metrics::SetFailureKinds& kinds, const std::string& posture) {
  if (value) {
    metrics[name] = set_json(*value);
  } else {
    const auto failure = failures.find(name);
    if (failure == failures.end()) return nullptr;
    metrics[name] = {{"error", "posture '" + posture + "': " + failure->second}};
    if (const auto kind = kinds.find(name); kind != kinds.end() && !kind->second.detail.empty())
      metrics[name]["detail"] = kind->second.detail;
  }
  metrics[name]["set"] = set;
  return &metrics[name];
}

/// Writes the result as DIR/result.json (creating DIR) and returns that path.
/// @throws std::runtime_error naming the file when it cannot be written.
std::filesystem::path write_analysis(const std::filesystem::path& dir, const nlohmann::json& result);

}  // namespace capkit::cli
