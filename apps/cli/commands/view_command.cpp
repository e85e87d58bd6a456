// `capkit view RESULT.json [--out FILE.html]`: the 3-D viewer page (view/viewer_page.hpp) of a result
// that `capkit analyse` (capkit-analysis/1) or `capkit compare` (capkit-comparison/1) wrote; by
// default beside it, as view.html. Needs three.js (Debian's libjs-three; docs/dependencies.md).
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/arguments.hpp"
#include "cli/command.hpp"
#include "cli/view/viewer_page.hpp"

namespace capkit::cli {
namespace {

struct Arguments {
  std::vector<std::string> result;  ///< RESULT.json, the first argument
  std::filesystem::path out;
};

void declare(CommandLine& line, Arguments& a) {
  line.positionals("RESULT.json", "a result of capkit analyse or capkit compare; first", a.result).required();
  out_option(line, a.out, "FILE.html", "the page (default: view.html beside RESULT.json)", false);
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
  if (args.empty() || args[0].rfind("--", 0) == 0) throw UsageError("the result RESULT.json comes first");
  Arguments a;
  CommandLine line("view");
  declare(line, a);
  line.parse(args);
  if (a.result.size() > 1) throw UsageError("unknown option '" + a.result[1] + "'");
  if (!a.out.empty() && a.out.extension() != ".html")
    throw UsageError("--out takes a file name ending in .html; got '" + a.out.string() + "'");
  const std::filesystem::path result = a.result[0];
  const std::filesystem::path out = a.out.empty() ? result.parent_path() / "view.html" : a.out;
  const ViewerLibrary library = find_viewer_library();
  write_viewer_page(out, read_result(result), result.string(), library);
  std::cout << "wrote " << out.string() << " (three.js from " << library.directory.string() << ")\n";
  return 0;
}

}  // namespace capkit::cli
