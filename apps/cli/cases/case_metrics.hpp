#pragma once
/// The metrics that `capkit solve` and `capkit cases` can compute, by the `metric` name of a
/// capkit-case/1 file. All of them are listed in one table, kCaseMetrics in case_metrics.cpp
/// (metric name → function); the ICHM metrics' functions are in case_metrics_ichm.hpp. A metric with
/// an `algorithm` option chooses there: human.acceleration_polytope is HPSM by default and ICHM with
/// algorithm "ichm".

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "capkit/capacity/geometry/ellipsoid.hpp"
#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/algorithms/vepoli2.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "cli/cases/case_file.hpp"

namespace capkit::cli {

/// What a metric computed: a polytope or an ellipsoid, and a report (metric-specific fields such as
/// "lp_count", "tolerance_reached", "vertices").
struct CaseResult {
  std::optional<Polytope> polytope;
  std::optional<Ellipsoid> ellipsoid;
  nlohmann::json report = nlohmann::json::object();
};

/// A metric: reads the file's inputs and options, computes the set.
using CaseMetric = CaseResult (*)(const CaseFile& file);

/// The metric called `name`. @throws CaseError naming the file's field 'metric' and listing the
/// known metrics.
[[nodiscard]] CaseMetric case_metric(const CaseFile& file, const std::string& name);
/// Whether capkit knows a metric of that name.
[[nodiscard]] bool has_case_metric(const std::string& name);
/// The known names, sorted.
[[nodiscard]] std::vector<std::string> case_metric_names();

/// Runs the file's metric.
[[nodiscard]] CaseResult solve_case(const CaseFile& file);

/// The result as JSON: polytope → "vertices" (dim × n, list of rows), "H", "d", "faces" (k × 3),
/// "affine_dimension" (k = dim of its affine hull: a flat set of dimension k < dim has its facets
/// in the hull first in H, then one ± row pair per normal of the hull, conventions.md);
/// ellipsoid → "center", "radii", "rotation" (columns are the axes); always "report".
[[nodiscard]] nlohmann::json result_to_json(const CaseResult& result);

/// An HPSM report as JSON ("algorithm": "hpsm", "rank", "generators", "facet_candidates", and the
/// polytope's "vertices" and "facets"), a VEPOLI² report ("algorithm": "vepoli2", "candidates",
/// "feasible", "vertices", "facets").
[[nodiscard]] nlohmann::json hpsm_report(const HpsmReport& report, const Polytope& polytope);
[[nodiscard]] nlohmann::json vepoli2_report(const Vepoli2Report& report, const Polytope& polytope);

/// An ICHM report as JSON ("algorithm": "ichm", "lp_count", "simplex_iterations",
/// "tolerance_requested", "tolerance_reached", "converged", "lp_budget_exhausted", "summary",
/// "vertices", "facets" of the polytope).
[[nodiscard]] nlohmann::json ichm_report(const IchmReport& report, const Polytope& polytope);

/// How far our result is from the file's reference, relative to the reference's size:
/// polytopes: the exact Hausdorff distance (hausdorff_distance.hpp) to the Qhull hull of the
/// reference vertices / the diagonal of their bounding box;
/// ellipsoids: Hausdorff distance between the axis end points {±r_i R_i} / (2 max r_i), axes and
/// order being free. nullopt when the file has no reference result.
[[nodiscard]] std::optional<double> relative_distance_to_reference(const CaseFile& file,
                                                                   const CaseResult& result);

}  // namespace capkit::cli
