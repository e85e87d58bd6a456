#include "cli/cases/case_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace capkit::cli {
namespace {
std::string describe(const nlohmann::json& v) {
  return std::string(v.type_name());
}
}  // namespace

Eigen::MatrixXd json_to_matrix(const nlohmann::json& value, const std::string& source,
                               const std::string& field, bool& is_vector) {
  auto fail = [&](const std::string& what) {
    return CaseError(source + ": field '" + field + "' " + what);
  };
  if (!value.is_array()) throw fail("is a " + describe(value) + ", expected a list of numbers or of rows");
  auto number = [&](const nlohmann::json& x, const std::string& where) {
    if (!x.is_number()) throw fail(where + " is a " + describe(x) + ", expected a number");
    const double v = x.get<double>();
    if (!std::isfinite(v)) throw fail(where + " is not finite");
    return v;
  };
  is_vector = value.empty() || !value.front().is_array();
  if (is_vector) {
    Eigen::MatrixXd v(static_cast<Eigen::Index>(value.size()), 1);
    for (std::size_t i = 0; i < value.size(); ++i)
      v(static_cast<Eigen::Index>(i), 0) = number(value[i], "entry " + std::to_string(i));
    return v;
  }
  const std::size_t rows = value.size(), cols = value.front().size();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < rows; ++i) {
    const auto& row = value[i];
    if (!row.is_array()) throw fail("row " + std::to_string(i) + " is a " + describe(row) + ", expected a list");
    if (row.size() != cols) {
      std::ostringstream s;
      s << "row " << i << " has " << row.size() << " entries, expected " << cols;
      throw fail(s.str());
    }
    for (std::size_t j = 0; j < cols; ++j)
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          number(row[j], "entry (" + std::to_string(i) + ", " + std::to_string(j) + ")");
  }
  return M;
}

nlohmann::json matrix_to_json(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json vector_to_json(const Eigen::Ref<const Eigen::VectorXd>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

CaseFile CaseFile::read(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw CaseError(path.string() + ": cannot open the file");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // syntax errors, and numbers beyond double (406)
    throw CaseError(path.string() + ": not valid JSON: " + e.what());
  }
  return from_json(document, path.string());
}

CaseFile CaseFile::from_json(const nlohmann::json& document, const std::string& source) {
  CaseFile c;
  c.source_ = source;
  auto fail = [&](const std::string& field, const std::string& what) { return c.error(field, what); };
  if (!document.is_object()) throw CaseError(source + ": expected a JSON object at the top level");
  auto string_field = [&](const char* name, bool required) -> std::string {
    if (!document.contains(name)) {
      if (required) throw fail(name, "is missing");
      return "";
    }
    if (!document[name].is_string()) throw fail(name, "is a " + describe(document[name]) + ", expected a string");
    return document[name].get<std::string>();
  };
  const std::string format = string_field("format", true);
  if (format != "capkit-case/1") throw fail("format", "is '" + format + "', expected 'capkit-case/1'");
  c.metric_ = string_field("metric", true);
  c.case_ = string_field("case", false);
  if (c.case_.empty()) c.case_ = c.metric_;
  if (document.contains("index")) {
    if (!document["index"].is_number_integer()) throw fail("index", "is not an integer");
    c.index_ = document["index"].get<int>();
  }
  if (document.contains("options")) {
    if (!document["options"].is_object()) throw fail("options", "is a " + describe(document["options"]) + ", expected an object");
    c.options_ = document["options"];
  }
  if (!document.contains("inputs")) throw fail("inputs", "is missing");
  if (!document["inputs"].is_object()) throw fail("inputs", "is a " + describe(document["inputs"]) + ", expected an object");
  for (const auto& [name, value] : document["inputs"].items()) {
    Input input;
    input.value = json_to_matrix(value, source, "inputs." + name, input.is_vector);
    c.inputs_.emplace(name, std::move(input));
  }
  if (document.contains("reference")) {
    const auto& r = document["reference"];
    if (!r.is_object()) throw fail("reference", "is a " + describe(r) + ", expected an object");
    if (r.contains("tool") && r["tool"].is_string()) c.reference_.tool = r["tool"].get<std::string>();
    if (r.contains("time_ms")) {
      if (!r["time_ms"].is_number()) throw fail("reference.time_ms", "is not a number");
      c.reference_.time_ms = r["time_ms"].get<double>();
    }
    bool is_vector = false;
    auto read = [&](const char* name) -> std::optional<Eigen::MatrixXd> {
      if (!r.contains(name) || r[name].is_null()) return std::nullopt;
      return json_to_matrix(r[name], source, std::string("reference.") + name, is_vector);
    };
    c.reference_.vertices = read("vertices");
    c.reference_.H = read("H");
    if (auto d = read("d")) c.reference_.d = Eigen::VectorXd(d->col(0));
    if (auto radii = read("radii")) c.reference_.radii = Eigen::VectorXd(radii->col(0));
    c.reference_.rotation = read("rotation");
  }
  return c;
}

CaseError CaseFile::error(const std::string& field, const std::string& what) const {
  return CaseError(source_ + ": field '" + field + "' " + what);
}

const Eigen::MatrixXd& CaseFile::matrix(const std::string& name) const {
  const auto it = inputs_.find(name);
  if (it == inputs_.end()) throw error("inputs." + name, "is missing (metric " + metric_ + ")");
  if (it->second.is_vector && it->second.value.rows() > 0)
    throw error("inputs." + name, "is a list of numbers, expected a matrix (a list of rows)");
  return it->second.value;
}

Eigen::Ref<const Eigen::VectorXd> CaseFile::vector(const std::string& name) const {
  const auto it = inputs_.find(name);
  if (it == inputs_.end()) throw error("inputs." + name, "is missing (metric " + metric_ + ")");
  if (!it->second.is_vector) throw error("inputs." + name, "is a matrix, expected a list of numbers");
  return it->second.value.col(0);
}

Eigen::Ref<const Eigen::VectorXd> CaseFile::optional_vector(const std::string& name) const {
  static const Eigen::VectorXd absent;
  return has_input(name) ? vector(name) : Eigen::Ref<const Eigen::VectorXd>(absent);
}

double CaseFile::number_option(const std::string& name, double fallback) const {
  if (!options_.contains(name)) return fallback;
  if (!options_[name].is_number()) throw error("options." + name, "is not a number");
  return options_[name].get<double>();
}

std::string CaseFile::string_option(const std::string& name, const std::string& fallback) const {
  if (!options_.contains(name)) return fallback;
  if (!options_[name].is_string()) throw error("options." + name, "is not a string");
  return options_[name].get<std::string>();
}

}  // namespace capkit::cli
