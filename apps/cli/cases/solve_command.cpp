// `capkit solve FILE.json [--out RESULT.json]`: computes one capkit-case/1 problem and writes the
// result JSON (vertices dim × n, H, d, faces, affine_dimension, report; or center, radii, rotation)
// to RESULT.json or stdout.
#include <chrono>
#include <fstream>
#include <iostream>

#include "cli/arguments.hpp"
#include "cli/cases/case_file.hpp"
#include "cli/cases/case_metrics.hpp"
#include "cli/command.hpp"
#include "cli/output/atomic_file.hpp"

namespace capkit::cli {

namespace {

struct Arguments {
  std::vector<std::string> inputs;
  std::filesystem::path output;
};

void declare(CommandLine& line, Arguments& a) {
  line.positionals("FILE.json", "one capkit-case/1 problem", a.inputs).required("needs a problem file");
  out_option(line, a.output, "RESULT.json", "write the result there (default: stdout)", false);
}

}  // namespace

void solve_options(CommandLine& line) { declare(line, line.keep(Arguments{})); }

int solve(const std::vector<std::string>& args) {
  Arguments a;
  CommandLine line("solve");
  declare(line, a);
  line.parse(args);
  if (a.inputs.size() > 1) throw UsageError("takes one problem file, got also '" + a.inputs[1] + "'");
  const std::string& input = a.inputs.front();
  const std::filesystem::path& output = a.output;
  const CaseFile file = CaseFile::read(input);
  const auto start = std::chrono::steady_clock::now();
  const CaseResult result = solve_case(file);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json out = result_to_json(result);
  out["format"] = "capkit-result/1";
  out["case"] = file.case_name();
  out["index"] = file.index();
  out["metric"] = file.metric();
  out["report"]["time_ms"] = ms;
  if (output.empty()) {
    std::cout << out.dump(1) << "\n";
  } else {
    write_file_atomically(output, out.dump(1) + "\n");
  }
  return 0;
}

}  // namespace capkit::cli
