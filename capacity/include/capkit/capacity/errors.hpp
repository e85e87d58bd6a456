#pragma once
/// @file
/// Every exception type capkit throws. User errors are InvalidArgument (an argument that breaks a
/// documented contract: the message names the function, the argument, what was expected and what
/// came) or one of its refinements for files; a set that cannot be computed is EmptySet or
/// UnboundedSet; a numerical library's failure is SolverError with the library's status and words.
/// Each public function names the ones it throws under @throws; the types here throw nothing of
/// their own (but std::bad_alloc from their message strings).

#include <stdexcept>
#include <string>
#include <utility>

namespace capkit {

/// A user passed an argument that violates the documented contract.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The set asked for is empty (e.g. a bias beyond the limits).
class EmptySet : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The set asked for is unbounded (e.g. a force polytope with a rank-deficient Jacobian).
class UnboundedSet : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical library (Qhull, CLP, Ipopt) failed. The message is one line for a person: capkit's
/// words, the library's status and the gist of its own words (e.g. "Qhull could not build the
/// hull: QH6421 ..."); detail() keeps the library's full text (empty when it said nothing more),
/// for reports and files, never for a terminal.
class SolverError : public std::runtime_error {
 public:
  explicit SolverError(const std::string& message, std::string detail = "")
      : std::runtime_error(message), detail_(std::move(detail)) {}
  [[nodiscard]] const std::string& detail() const noexcept { return detail_; }

 private:
  std::string detail_;
};

/// A model (file or in-memory) that violates an invariant. `field()` names the offending item as a
/// path into the model (e.g. "joints[1].parent"); the YAML loader prefixes file:line:column.
class ModelError : public InvalidArgument {
 public:
  ModelError(std::string field, const std::string& what)
      : InvalidArgument(field + ": " + what), field_(std::move(field)), what_(what) {}
  /// With a source location prefix, e.g. "arm.yaml:12:7".
  ModelError(const std::string& location, std::string field, const std::string& what)
      : InvalidArgument(location + ": " + field + ": " + what),
        field_(std::move(field)),
        what_(what) {}
  [[nodiscard]] const std::string& field() const { return field_; }
  /// The message without the field prefix.
  [[nodiscard]] const std::string& problem() const { return what_; }

 private:
  std::string field_;
  std::string what_;
};

/// A URDF file that cannot be used: the message starts with the file name and names the link or joint
/// at fault, e.g. "arm.urdf: joint 'elbow': lower limit 1.0 > upper limit -1.0".
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace capkit
