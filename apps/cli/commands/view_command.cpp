// `capkit view RESULT.json [--out FILE.html]`: the 3-D viewer page (view/viewer_page.hpp) of a result
// that `capkit analyse` (capkit-analysis/1) or `capkit compare` (capkit-comparison/1) wrote; by
// default beside it, as view.html.
// `capkit view SWEEP.csv [--column NAME] [--out FILE.html]`: the motion page of a `capkit sweep`
// over a motion (view/motion_scene.hpp): the arm and its force polytope at every time, a slider,
// play / pause, and the column NAME plotted; by default SWEEP.html beside it.
// Both need three.js (Debian's libjs-three; docs/dependencies.md).
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/arguments.hpp"
#include "cli/command.hpp"
#include "cli/output/atomic_file.hpp"
#include "cli/view/motion_scene.hpp"
#include "cli/view/viewer_page.hpp"

namespace capkit::cli {
namespace {

struct Arguments {
  std::vector<std::string> result;  ///< RESULT.json, the first argument
  std::filesystem::path out;
  std::string column;  ///< a motion page's plotted column
};

void declare(CommandLine& line, Arguments& a) {
  line.positionals("RESULT.json|SWEEP.csv", "a result of capkit analyse or compare, or a sweep over a motion; first",
                   a.result)
      .required();
  out_option(line, a.out, "FILE.html", "the page (default: view.html beside RESULT.json, SWEEP.html beside SWEEP.csv)",
             false);
  line.text("--column", "NAME", "a motion page: the sweep's column plotted over time (default force_max_+z_N)", a.column);
}

nlohmann::json read_result(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(file.string() + ": not JSON (byte " + std::to_string(e.byte) + ")");
  }
}

}  // namespace

void view_options(CommandLine& line) { declare(line, line.keep(Arguments{})); }

int view(const std::vector<std::string>& args) {
  if (args.empty() || args[0].rfind("--", 0) == 0) throw UsageError("the result RESULT.json or SWEEP.csv comes first");
  Arguments a;
  CommandLine line("view");
  declare(line, a);
  line.parse(args);
  if (a.result.size() > 1) throw UsageError("unknown option '" + a.result[1] + "'");
  if (!a.out.empty() && a.out.extension() != ".html")
    throw UsageError("--out takes a file name ending in .html; got '" + a.out.string() + "'");
  const std::filesystem::path result = a.result[0];
  const bool motion = result.extension() == ".csv";
  if (!motion && !a.column.empty()) throw UsageError("--column is for a sweep's motion page (SWEEP.csv)");
  const std::filesystem::path out =
      !a.out.empty() ? a.out : motion ? std::filesystem::path(result).replace_extension(".html") : result.parent_path() / "view.html";
  const ViewerLibrary library = find_viewer_library();
  if (motion) write_file_atomically(out, viewer_page(motion_scene(result, a.column), library));
  else write_viewer_page(out, read_result(result), result.string(), library);
  std::cout << "wrote " << out.string() << " (three.js from " << library.directory.string() << ")\n";
  return 0;
}

}  // namespace capkit::cli
