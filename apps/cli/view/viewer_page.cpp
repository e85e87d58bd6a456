#include "cli/view/viewer_page.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cli/output/atomic_file.hpp"
#include "cli/view/viewer_scene.hpp"

namespace capkit::cli {

extern const char kViewerScript[];  // apps/cli/view/viewer.js, embedded by apps/CMakeLists.txt

namespace {

// Whether `text` contains "</script" in any case (it would end the inline <script> early).
bool ends_script(const std::string& text) {
  std::string lower(text.size(), ' ');
  std::transform(text.begin(), text.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find("</script") != std::string::npos;
}

std::string read_library_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::runtime_error("the 3-D viewer needs three.js: " + file.string() +
                             " is missing (install Debian's libjs-three, or set CAPKIT_THREE_JS to a directory "
                             "holding three.min.js and examples/js/controls/OrbitControls.js)");
  std::ostringstream s;
  s << in.rdbuf();
  if (ends_script(s.str())) throw std::runtime_error(file.string() + " contains '</script' and cannot be inlined");
  return s.str();
}

// HTML text: & < > " escaped.
std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

const char* const kStyle = R"css(
html, body { margin: 0; height: 100%; font: 13px/1.35 sans-serif; color: #222; background: #fff; }
#capkit-view { position: absolute; left: 0; top: 0; right: 340px; bottom: 0; }
#capkit-side { position: absolute; top: 0; right: 0; width: 332px; bottom: 0; overflow: auto; padding: 6px 4px;
               border-left: 1px solid #ccc; background: #fafafa; }
#capkit-side h1 { font-size: 14px; margin: 2px 0 6px; }
#capkit-side ul { padding-left: 16px; margin: 4px 0; }
#capkit-legend label { display: block; margin: 3px 0; }
.swatch { display: inline-block; width: 14px; height: 10px; margin-right: 4px; border: 1px solid #444; }
#capkit-tip { position: absolute; pointer-events: none; background: rgba(255,255,255,0.92); border: 1px solid #888;
              padding: 3px 5px; font: 12px monospace; display: none; white-space: pre; }
#capkit-timeline { position: absolute; left: 0; right: 340px; bottom: 0; height: 150px; background: #fff;
                   border-top: 1px solid #ccc; display: none; }
)css";

}  // namespace

std::filesystem::path viewer_library_directory() {
  const char* dir = std::getenv("CAPKIT_THREE_JS");
  return dir && *dir ? std::filesystem::path(dir) : std::filesystem::path("/usr/share/javascript/three");
}

ViewerLibrary find_viewer_library() {
  const std::filesystem::path dir = viewer_library_directory();
  return {dir, read_library_file(dir / "three.min.js"),
          read_library_file(dir / "examples" / "js" / "controls" / "OrbitControls.js")};
}

std::string viewer_page(const nlohmann::json& scene, const ViewerLibrary& library) {
  std::string data = scene.dump();
  // "</" inside a string would end the <script> element: JSON allows "<\/".
  for (std::size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3)) data.insert(at + 1, "\\");
  const std::string title = scene.contains("title") && scene["title"].is_string() ? scene["title"].get<std::string>() : "capkit";
  std::string page;
  page += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + escaped(title) +
          "</title>\n<meta name=\"generator\" content=\"capkit view\">\n<style>" + kStyle + "</style></head>\n<body>\n"
          "<div id=\"capkit-view\"></div><div id=\"capkit-timeline\"></div><div id=\"capkit-side\"></div>"
          "<div id=\"capkit-tip\"></div>\n"
          "<script type=\"application/json\" id=\"capkit-scene\">" + data + "</script>\n"
          "<script>/* three.js r111 (MIT), Debian libjs-three */\n" + library.three + "\n</script>\n"
          "<script>/* three.js OrbitControls (MIT), Debian libjs-three */\n" + library.orbit_controls + "\n</script>\n"
          "<script>\n" + std::string(kViewerScript) + "\n</script>\n</body></html>\n";
  return page;
}

void write_viewer_page(const std::filesystem::path& file, const nlohmann::json& result, const std::string& source,
                       const ViewerLibrary& library) {
  write_file_atomically(file, viewer_page(viewer_scene(result, source), library));
}

}  // namespace capkit::cli
