// `capkit cases DIR... [--json] [--repeat N]`: solves every capkit-case/1 file under the
// directories (DIR/*.json and DIR/*/*.json) and prints, per case family: the number of instances,
// our median time, the reference's median time, their ratio (reference / ours: the speed-up), and
// the largest relative distance to the reference result (Hausdorff distance over the reference's
// bounding-box diagonal for polytopes; see case_metrics.hpp for ellipsoids). An instance's time is
// the median of N timed solves (--repeat, default 5) after one untimed warm-up solve (first-call
// costs: page faults, lazy binding, allocator growth), as a benchmark measures a steady state.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli/cases/case_file.hpp"
#include "cli/cases/case_metrics.hpp"
#include "cli/command.hpp"

namespace capkit::cli {
namespace {
double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Family {
  std::vector<double> ours, reference;
  std::optional<double> worst;
  int instances = 0;
  std::string error;  ///< why the family was not computed (a metric capkit does not know, a bad option)
};

void declare(CommandLine& line, std::vector<std::string>& dirs, bool& json, int& repeat) {
  line.positionals("DIR...", "directories of capkit-case/1 files (DIR/*.json, DIR/*/*.json)", dirs)
      .required("needs at least one directory");
  line.flag("--json", "print the table as JSON", json);
  line.option("--repeat", "N", "timed solves per instance after one warm-up, N >= 1 (default 5)",
              [&repeat](const std::string& value) {
                try {
                  repeat = std::stoi(value);
                } catch (const std::exception&) {
                  throw UsageError("--repeat needs a whole number, got '" + value + "'");
                }
                if (repeat < 1) throw UsageError("--repeat needs a number >= 1, got " + value);
              });
}

}  // namespace

void cases_options(CommandLine& line) {
  std::vector<std::string>& dirs = line.keep(std::vector<std::string>{});
  bool& json = line.keep(false);
  int& repeat = line.keep(5);
  declare(line, dirs, json, repeat);
}

int cases(const std::vector<std::string>& args) {
  bool json = false;
  int repeat = 5;
  std::vector<std::string> names;
  CommandLine command_line("cases");
  declare(command_line, names, json, repeat);
  command_line.parse(args);
  const std::vector<std::filesystem::path> dirs(names.begin(), names.end());
  std::vector<std::filesystem::path> files;
  for (const auto& dir : dirs) {
    if (!std::filesystem::is_directory(dir)) throw CaseError(dir.string() + ": not a directory");
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::map<std::string, Family> families;
  for (const auto& path : files) {
    const CaseFile file = CaseFile::read(path);
    if (!has_case_metric(file.metric())) {  // reported in the table, the other families still run
      Family& f = families[file.case_name()];
      ++f.instances;
      f.error = "metric '" + file.metric() + "' is not one capkit knows";
      continue;
    }
    const CaseMetric metric = case_metric(file, file.metric());
    std::vector<double> times;
    CaseResult result;
    try {
      result = metric(file);  // warm-up, untimed
      for (int r = 0; r < repeat; ++r) {
        const auto start = std::chrono::steady_clock::now();
        result = metric(file);
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      }
    } catch (const CaseError& e) {  // e.g. an algorithm option the metric does not know
      Family& f = families[file.case_name()];
      ++f.instances;
      f.error = e.what();
      continue;
    }
    Family& f = families[file.case_name()];
    ++f.instances;
    f.ours.push_back(median(times));
    if (file.reference().time_ms) f.reference.push_back(*file.reference().time_ms);
    if (const auto d = relative_distance_to_reference(file, result)) f.worst = std::max(f.worst.value_or(0.0), *d);
  }
  nlohmann::json table = nlohmann::json::array();
  for (const auto& [name, f] : families) {
    const double ours = median(f.ours), ref = median(f.reference);
    nlohmann::json row = {{"case", name}, {"instances", f.instances}, {"median_ms", ours}};
    row["reference_median_ms"] = f.reference.empty() ? nlohmann::json(nullptr) : nlohmann::json(ref);
    row["ratio"] = f.reference.empty() || !(ours > 0) ? nlohmann::json(nullptr) : nlohmann::json(ref / ours);
    row["max_hausdorff_rel"] = f.worst ? nlohmann::json(*f.worst) : nlohmann::json(nullptr);
    if (!f.error.empty()) row["error"] = f.error;
    table.push_back(row);
  }
  if (json) {
    std::cout << table.dump(1) << "\n";
    return 0;
  }
  char line[256];
  std::snprintf(line, sizeof line, "%-32s %9s %12s %14s %10s %18s\n", "case", "instances", "median_ms",
                "reference_ms", "ratio", "max_hausdorff_rel");
  std::cout << line;
  for (const auto& row : table) {
    auto num = [](const nlohmann::json& v, const char* fmt) {
      char buf[32];
      if (v.is_null() || std::isnan(v.get<double>())) return std::string("-");
      std::snprintf(buf, sizeof buf, fmt, v.get<double>());
      return std::string(buf);
    };
    std::snprintf(line, sizeof line, "%-32s %9d %12s %14s %10s %18s\n", row["case"].get<std::string>().c_str(),
                  row["instances"].get<int>(), num(row["median_ms"], "%.4f").c_str(),
                  num(row["reference_median_ms"], "%.3f").c_str(), num(row["ratio"], "%.1f").c_str(),
                  num(row["max_hausdorff_rel"], "%.2e").c_str());
    std::cout << line;
    if (row.contains("error")) std::cout << "    " << row["error"].get<std::string>() << "\n";
  }
  std::cout << "(ratio = reference / ours; max_hausdorff_rel = Hausdorff distance to the reference / its "
               "bounding-box diagonal)\n";
  return 0;
}

}  // namespace capkit::cli
