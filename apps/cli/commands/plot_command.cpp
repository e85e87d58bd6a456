// `capkit plot SWEEP.csv --x COLUMN --y COLUMN --value COLUMN --out FILE.svg [--title TEXT]`: the
// heat map (heat_map.hpp) of a scalar column of a table — `capkit sweep`'s CSV, one row per posture
// — over two of its columns (e.g. two posture coordinates), with the units read from the column
// names (csv_table.hpp: "force_max_+x_N" is in N). Empty or "nan" values (failed postures) are
// drawn grey.
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "cli/arguments.hpp"
#include "cli/command.hpp"
#include "cli/output/csv_table.hpp"
#include "cli/pictures/heat_map.hpp"

namespace capkit::cli {
namespace {

// "elbow flexion [rad]" from "elbow_flexion_rad"; the name alone when it has no unit.
std::string axis_label(const std::string& column) {
  const std::string unit = unit_of_column(column);
  return label_of_column(column) + (unit.empty() ? "" : " [" + unit + "]");
}

struct Arguments {
  std::vector<std::string> table;  ///< SWEEP.csv, the first argument
  std::string x, y, value, title;
  std::filesystem::path out;
};

void declare(CommandLine& line, Arguments& a) {
  line.positionals("SWEEP.csv", "a CSV table with a header line (capkit sweep's output); first", a.table).required();
  const std::string xyz = "--x, --y and --value are required";
  line.text("--x", "COLUMN", "the column along the horizontal axis (numbers)", a.x).required(xyz);
  line.text("--y", "COLUMN", "the column along the vertical axis (numbers)", a.y).required(xyz);
  line.text("--value", "COLUMN", "the column coloured (numbers; empty or nan: a grey cell)", a.value).required(xyz);
  out_option(line, a.out, "FILE.svg",
             "the heat map with its colour bar; units from the column names (force_max_+x_N: N; docs/pictures.md)")
      .required("--out FILE.svg is required");
  line.text("--title", "TEXT", "the title (default: the value's name over the two others)", a.title);
}

}  // namespace

void plot_options(CommandLine& line) { declare(line, line.keep(Arguments{})); }

int plot(const std::vector<std::string>& args) {
  if (args.empty() || args[0].rfind("--", 0) == 0) throw UsageError("the table SWEEP.csv comes first");
  Arguments a;
  CommandLine line("plot");
  declare(line, a);
  line.parse(args);
  if (a.table.size() > 1) throw UsageError("unknown option '" + a.table[1] + "'");
  if (a.out.extension() != ".svg") throw UsageError("--out FILE.svg is required");
  const std::string &x = a.x, &y = a.y, &value = a.value, &title = a.title;
  const std::filesystem::path& out = a.out;
  const CsvTable table = read_csv(args[0]);
  if (table.rows.empty()) throw std::runtime_error(args[0] + ": no rows after the header");
  HeatMap map;
  map.x = table.numbers(x, false);
  map.y = table.numbers(y, false);
  map.value = table.numbers(value, true);
  map.x_label = axis_label(x);
  map.y_label = axis_label(y);
  map.value_label = axis_label(value);
  map.title = title.empty() ? label_of_column(value) + " over " + label_of_column(x) + " and " + label_of_column(y) : title;
  heat_map(map).write(out);
  Eigen::Index missing = 0;
  for (Eigen::Index k = 0; k < map.value.size(); ++k) missing += !std::isfinite(map.value(k));
  std::cout << "plotted " << map.value.size() << " rows of " << args[0] << " (" << missing
            << " without a value, in grey)\n  wrote " << out.string() << "\n";
  return 0;
}

}  // namespace capkit::cli
