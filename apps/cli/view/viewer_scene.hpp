#pragma once
/// The scene of the viewer page (viewer_page.hpp): what viewer.js draws, made from a result that
/// `capkit analyse` (capkit-analysis/1, docs/analysis.schema.json) or `capkit compare`
/// (capkit-comparison/1) wrote. Every point is in the result's ground (or task) frame, metres:
///
///   {"title", "lines": the words (model, posture, frame, each set's algorithm and tolerance, the
///    scales), "up", "forward": unit vectors, "axis_names": {"positive", "negative"} (3 each),
///    "anchor": the hand [m], "arms": [{"label", "colour", then skeleton_json's fields}],
///    "sets": [{"name", "label", "colour", "unit", "scale": set units per m, "at_hand": bool,
///      "visible": bool (shown at first: the force sets), "kind": "polytope" | "ellipsoid", "set": the
///      set in words, "algorithm": how it was computed, in words,
///      polytope: "points": [p...] (ground, set units), "values": the result's vertex columns,
///      "coordinates": their names, "faces": [[i, j, k]...], "edges": [[i, j]...];
///      ellipsoid: "centre" (ground, set units), "matrix": A (3 × 3 rows; the set is
///      {centre + A u | ‖u‖ ≤ 1}), "radii", "axes" (the result's)}],
///    "arrows": [{"label", "colour", "vector" (ground, set units), "unit", "scale"}]}
///
/// A set drawn at the hand has its points at anchor + p / scale; a set in metres (a reachable space:
/// positions) at p itself (scale 1, at_hand false). The scale of a unit is a round number
/// (picture_scale, arm_picture.hpp) drawing the largest set of that unit about 0.9 times the arms'
/// size. A set that failed at the posture is not drawn; its error is in the words.

#include <nlohmann/json.hpp>
#include <string>

#include "cli/pictures/skeleton.hpp"

namespace capkit::cli {

/// The scene of `result`, read from `source` (a file name for the messages).
/// @throws CaseError "<source>: field '<field>' ..." for a result that is not capkit-analysis/1 or
///         capkit-comparison/1, or lacks or malforms a field the scene needs.
[[nodiscard]] nlohmann::json viewer_scene(const nlohmann::json& result, const std::string& source);

/// A skeleton as result.json's "skeleton" field: {"joints": [p...], "bones": [{"from", "to",
/// "on_ground"}], "end_effector": p, "end_effector_axes": [x, y, z]} (m, the result's frame; the
/// axes are the frame's unit vectors).
[[nodiscard]] nlohmann::json skeleton_json(const Skeleton& skeleton);

}  // namespace capkit::cli
