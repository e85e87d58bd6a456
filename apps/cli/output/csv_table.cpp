#include "cli/output/csv_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

#include "studies/csv.hpp"

namespace capkit::cli {
namespace {

// The known unit suffixes of column names and how they are written, longest first.
const std::pair<const char*, const char*> kUnits[] = {
    {"m3_s3", "m^3/s^3"}, {"m3_s6", "m^3/s^6"}, {"m_s2", "m/s^2"}, {"rad_s", "rad/s"}, {"N_m", "N m"},
    {"m_s", "m/s"},       {"Nm", "N m"},        {"N3", "N^3"},     {"m3", "m^3"},     {"rad", "rad"},
    {"deg", "deg"},       {"mm", "mm"},         {"N", "N"},        {"m", "m"},        {"s", "s"},
    {"kg", "kg"},         {"J", "J"},           {"W", "W"},        {"pct", "%"}};

std::string unit_suffix(const std::string& name, std::size_t* length) {
  for (const auto& [suffix, unit] : kUnits) {
    const std::string tail = std::string("_") + suffix;
    if (name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0) {
      if (length) *length = tail.size();
      return unit;
    }
  }
  return "";
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it != header.end()) return static_cast<std::size_t>(it - header.begin());
  std::string known;
  for (const std::string& h : header) known += (known.empty() ? "" : ", ") + h;
  throw std::runtime_error(file.string() + ": no column '" + name + "' (the columns: " + known + ")");
}

Eigen::VectorXd CsvTable::numbers(const std::string& name, bool allow_missing) const {
  const std::size_t c = column(name);
  Eigen::VectorXd v(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string& f = rows[r][c];
    const bool missing = f.empty() || f == "nan" || f == "NaN";
    double x = std::numeric_limits<double>::quiet_NaN();
    std::size_t used = 0;
    if (!missing) {
      try {
        x = std::stod(f, &used);
      } catch (const std::exception&) {
        used = 0;
      }
    }
    if ((missing && !allow_missing) || (!missing && used != f.size()) || (!missing && !std::isfinite(x)))
      throw std::runtime_error(file.string() + ":" + std::to_string(lines[r]) + ": column '" + name + "': '" + f +
                               "' is not a number");
    v(static_cast<Eigen::Index>(r)) = x;
  }
  return v;
}

CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the file");
  CsvTable t;
  t.file = file;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || (t.header.empty() && line[0] == '#')) continue;
    const std::string where = file.string() + ":" + std::to_string(number);
    std::vector<std::string> fields = studies::split_csv_line(line, where);
    if (t.header.empty()) {
      t.header = std::move(fields);
      continue;
    }
    if (fields.size() != t.header.size())
      throw std::runtime_error(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(t.header.size()));
    t.rows.push_back(std::move(fields));
    t.lines.push_back(number);
  }
  if (t.header.empty()) throw std::runtime_error(file.string() + ": no header line");
  return t;
}

std::string unit_of_column(const std::string& name) {
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    const std::size_t a = name.rfind(open);
    if (a != std::string::npos && !name.empty() && name.back() == close) return name.substr(a + 1, name.size() - a - 2);
  }
  return unit_suffix(name, nullptr);
}

std::string label_of_column(const std::string& name) {
  std::string label = name;
  std::size_t length = 0;
  const std::size_t bracket = std::min(name.rfind('['), name.rfind('('));
  if (!name.empty() && (name.back() == ']' || name.back() == ')') && bracket != std::string::npos)
    label = name.substr(0, bracket);
  else if (!unit_suffix(name, &length).empty())
    label = name.substr(0, name.size() - length);
  std::replace(label.begin(), label.end(), '_', ' ');
  label.erase(label.find_last_not_of(' ') + 1);
  return label;
}

}  // namespace capkit::cli
