#pragma once
/// A `capkit-case/1` problem file (see ../shared/README.md for the format):
///
///   { "format": "capkit-case/1", "case": "robot_force", "index": 0, "metric": "robot.force_polytope",
///     "set": "...", "options": {...}, "inputs": {"J": [[...], ...], "t_min": [...], ...},
///     "reference": {"time_ms": 3.9, "vertices": [[x...], [y...], [z...]], "H": [[...]], "d": [...],
///                   "radii": [...], "rotation": [[...]]} }
///
/// Matrices are lists of rows, vectors lists of numbers. Every error names the file and the field,
/// e.g. "cases/robot_force/0.json: field 'inputs.J' row 2 has 6 entries, expected 7".

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace capkit::cli {

/// A malformed or unusable case file; the message names the file and the field.
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the reference peer returned for a case (all optional).
struct CaseReference {
  std::string tool;
  std::optional<double> time_ms;
  std::optional<Eigen::MatrixXd> vertices;  ///< dim × n
  std::optional<Eigen::MatrixXd> H;
  std::optional<Eigen::VectorXd> d;
  std::optional<Eigen::VectorXd> radii;
  std::optional<Eigen::MatrixXd> rotation;  ///< columns are the axes
};

class CaseFile {
 public:
  /// Reads and checks a file. @throws CaseError (unreadable file, JSON syntax error with its line
  /// and column, wrong format, missing or mistyped field).
  [[nodiscard]] static CaseFile read(const std::filesystem::path& path);
  /// Checks an already parsed document; `source` names it in error messages.
  [[nodiscard]] static CaseFile from_json(const nlohmann::json& document, const std::string& source);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::string& case_name() const { return case_; }
  [[nodiscard]] int index() const { return index_; }
  [[nodiscard]] const std::string& metric() const { return metric_; }
  [[nodiscard]] const nlohmann::json& options() const { return options_; }
  [[nodiscard]] const CaseReference& reference() const { return reference_; }

  [[nodiscard]] bool has_input(const std::string& name) const { return inputs_.count(name) > 0; }
  /// inputs.<name> as a matrix (a list of rows). @throws CaseError when absent or a vector.
  [[nodiscard]] const Eigen::MatrixXd& matrix(const std::string& name) const;
  /// inputs.<name> as a vector (a list of numbers). @throws CaseError when absent or a matrix.
  [[nodiscard]] Eigen::Ref<const Eigen::VectorXd> vector(const std::string& name) const;
  /// inputs.<name> as a vector, or an empty vector when absent.
  [[nodiscard]] Eigen::Ref<const Eigen::VectorXd> optional_vector(const std::string& name) const;
  /// options.<name> as a number, or `fallback` when absent. @throws CaseError when not a number.
  [[nodiscard]] double number_option(const std::string& name, double fallback) const;
  /// options.<name> as a string, or `fallback` when absent.
  [[nodiscard]] std::string string_option(const std::string& name, const std::string& fallback) const;

  /// "<source>: field '<field>' <what>" as a CaseError, for the metrics to complain with.
  [[nodiscard]] CaseError error(const std::string& field, const std::string& what) const;

 private:
  struct Input {
    Eigen::MatrixXd value;
    bool is_vector = false;
  };
  std::string source_, case_, metric_;
  int index_ = 0;
  nlohmann::json options_ = nlohmann::json::object();
  std::map<std::string, Input> inputs_;
  CaseReference reference_;
};

/// Reads a list of numbers or a list of rows into a matrix (a vector becomes one column).
/// @throws CaseError "<source>: field '<field>' ..." on any malformed entry.
[[nodiscard]] Eigen::MatrixXd json_to_matrix(const nlohmann::json& value, const std::string& source,
                                             const std::string& field, bool& is_vector);

/// A matrix as a list of rows, a vector as a list of numbers.
[[nodiscard]] nlohmann::json matrix_to_json(const Eigen::Ref<const Eigen::MatrixXd>& M);
[[nodiscard]] nlohmann::json vector_to_json(const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace capkit::cli
