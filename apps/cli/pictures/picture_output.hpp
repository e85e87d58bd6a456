#pragma once
/// The picture and mesh outputs of `capkit analyse` and `capkit compare`, and their options:
///
///   --svg FILE.svg | --svg off   the picture (arm_picture.hpp); default DIR/picture.svg
///   --svg-scale S                set units per metre of the picture (N per m for forces); default
///                                automatic (a round number, printed in the picture)
///   --meshes DIR                 also write every 3-D polytope as a triangle mesh DIR/<set>.<ext>
///   --mesh-format obj|stl|ply    the meshes' format (default obj; capacity's mesh exporter)
///   --html FILE.html | --html off  the 3-D viewer page of the result (view/viewer_page.hpp);
///                                default DIR/view.html

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "capkit/capacity/geometry/mesh_export.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "cli/command_line.hpp"
#include "cli/human_posture.hpp"
#include "cli/pictures/arm_picture.hpp"
#include "capkit/musculoskeletal/human_capacity.hpp"

namespace capkit::cli {

struct PictureOptions {
  std::optional<std::filesystem::path> svg;  ///< --svg FILE
  bool svg_off = false;                      ///< --svg off
  double scale = 0.0;                        ///< --svg-scale, 0 automatic
  std::filesystem::path meshes;              ///< --meshes DIR, empty for none
  std::optional<MeshFormat> mesh_format;     ///< --mesh-format
  std::optional<std::filesystem::path> html; ///< --html FILE
  bool html_off = false;                     ///< --html off
};

/// Declares the options above; `what` says what the picture shows. Parsing them throws UsageError
/// for a bad value (a scale not > 0, an unknown mesh format).
void picture_options(CommandLine& line, PictureOptions& options, const std::string& what);

/// After parsing: @throws UsageError for --svg-scale with --svg off.
void check_picture_options(const PictureOptions& options);

/// The picture of a human model at a posture: its skeleton, and the force polytope and ellipsoid
/// of `capacity` (those computed) at the hand, anatomical axes.
[[nodiscard]] ArmPicture human_picture(const musculoskeletal::Evaluator& evaluator, const HumanPosture& posture,
                                       const musculoskeletal::HumanCapacity& capacity);

/// Writes the picture unless --svg off (to --svg or DIR/picture.svg, options.scale applied) and
/// returns the path written (empty when off).
std::filesystem::path write_picture(const PictureOptions& options, const std::filesystem::path& out_dir,
                                    ArmPicture picture);

/// Writes the viewer page of `result` (the DIR/result.json written) unless --html off: to --html
/// or DIR/view.html. Without three.js (viewer_page.hpp's find_viewer_library) the default page is
/// left out with one line on `warnings` saying why, and an explicit --html FILE is an error.
/// Returns the path written (empty when none).
/// @throws std::runtime_error for --html FILE without three.js, or a page that cannot be written.
std::filesystem::path write_view(const PictureOptions& options, const std::filesystem::path& out_dir,
                                 const nlohmann::json& result, std::ostream& warnings);

/// Writes each named 3-D polytope with faces as a mesh when --meshes was given; the others (2-D, or
/// flat without faces) are skipped. Returns the paths written.
std::vector<std::filesystem::path> write_meshes(
    const PictureOptions& options, const std::vector<std::pair<std::string, const Polytope*>>& polytopes);

}  // namespace capkit::cli
