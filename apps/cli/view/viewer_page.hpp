#pragma once
/// The viewer page: one self-contained HTML file (no network, no server; it opens from disk) that
/// draws a scene (viewer_scene.hpp) in 3-D — the arms, the capacity sets at the hand with a toggle
/// and a legend entry each, vertex coordinates on hover, orbit, pan and zoom — and states it in
/// words. Its script is apps/cli/view/viewer.js (embedded at build time); three.js r111 and its
/// OrbitControls come from Debian's libjs-three and are inlined when the page is written.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace capkit::cli {

/// three.js as the page inlines it.
struct ViewerLibrary {
  std::filesystem::path directory;  ///< where it was found
  std::string three;                ///< DIR/three.min.js
  std::string orbit_controls;       ///< DIR/examples/js/controls/OrbitControls.js (the global build)
};

/// The directory looked in: $CAPKIT_THREE_JS when set, else Debian's /usr/share/javascript/three.
[[nodiscard]] std::filesystem::path viewer_library_directory();

/// Reads three.js from viewer_library_directory().
/// @throws std::runtime_error naming the file missing and the package that installs it
///         (libjs-three), or a file that cannot be inlined (it contains "</script").
[[nodiscard]] ViewerLibrary find_viewer_library();

/// The page of `scene` (viewer_scene's output), `library` inlined.
[[nodiscard]] std::string viewer_page(const nlohmann::json& scene, const ViewerLibrary& library);

/// viewer_page(viewer_scene(result, source), library) written (atomically) to `file`.
/// @throws as viewer_scene; std::runtime_error naming the file when it cannot be written.
void write_viewer_page(const std::filesystem::path& file, const nlohmann::json& result, const std::string& source,
                       const ViewerLibrary& library);

}  // namespace capkit::cli
