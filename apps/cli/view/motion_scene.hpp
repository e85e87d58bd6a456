#pragma once
/// The scene of a motion page (viewer_page.hpp, viewer.js's time slider): a `capkit sweep` over a
/// motion (sweep_file.hpp: OUT.csv and its manifest OUT.csv.json) replayed — at each posture of the
/// sweep's posture file, with the sweep's model, frame, task space, force tolerance and gravity, the
/// arm's skeleton and its force polytope at the hand — with one column of the sweep's CSV plotted
/// over time. The scene is viewer_scene.hpp's with, in addition,
///
///   "frames": [{"time": s, "anchor": the hand [m], "arms": [arm], "sets": {"force_polytope":
///              {"values": the vertex columns (the task space's coordinates, N, 6 significant
///              digits), "faces", "edges"}}, "note": why the set is missing, or absent}],
///   "plot": {"column", "label", "unit", "values": one per frame (null where the row has none)},
///   and each set's "basis" (k × 3 rows: ground = basisᵀ v), from which the page places the points.
///
/// The polytope's scale is one for the whole motion: the median over the frames of the round number
/// that draws that frame's polytope about 0.9 times the arm (picture_scale).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace capkit::cli {

/// The motion scene of the sweep output `sweep` (OUT.csv), plotting `column` (e.g.
/// "force_max_+z_N"; empty: that column if the sweep has it, else its first force column).
/// @throws std::runtime_error naming the file: no manifest, a shard (merge the shards first), a
///         model or posture file changed since the sweep (its hash), rows that do not follow the
///         postures, an unknown column or one that is not a number column; what the readers throw.
[[nodiscard]] nlohmann::json motion_scene(const std::filesystem::path& sweep, const std::string& column);

}  // namespace capkit::cli
