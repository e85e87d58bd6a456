#pragma once
/// @file
/// How the model layers (musculoskeletal::human_capacity, robots::robot_capacity) compute their sets
/// one by one: a set that cannot be computed at a posture (missing limits, a singular posture, an
/// empty set, a solver failure) is recorded under its name and the other sets go on.

#include <exception>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "capkit/capacity/errors.hpp"

namespace capkit::metrics {

/// Set name → why it could not be computed (the exception's text).
using SetFailures = std::map<std::string, std::string>;

/// What a set met, from the type of the exception (errors.hpp): a bad argument or posture, an empty
/// set (e.g. gravity beyond what the actuators can hold), an unbounded set (a singular posture), a
/// numerical library's failure, anything else.
enum class FailureKind { invalid_argument, empty_set, unbounded_set, solver_error, other };

/// The kind of a set's failure and, for a numerical library's failure, the library's full text
/// (SolverError::detail(): for reports, not for a terminal; empty otherwise).
struct SetFailureKind {
  FailureKind kind = FailureKind::other;
  std::string detail;
};

/// Set name → the kind of its failure, beside SetFailures (the same keys).
using SetFailureKinds = std::map<std::string, SetFailureKind>;

/// @throws nothing.
[[nodiscard]] inline FailureKind failure_kind(const std::exception& error) {
  if (dynamic_cast<const InvalidArgument*>(&error)) return FailureKind::invalid_argument;
  if (dynamic_cast<const EmptySet*>(&error)) return FailureKind::empty_set;
  if (dynamic_cast<const UnboundedSet*>(&error)) return FailureKind::unbounded_set;
  if (dynamic_cast<const SolverError*>(&error)) return FailureKind::solver_error;
  return FailureKind::other;
}

/// failures[name] (and (*kinds)[name]) for `error`, as compute_set records it.
inline void record_failure(const char* name, const std::exception& error, SetFailures& failures,
                           SetFailureKinds* kinds) {
  failures[name] = error.what();
  if (!kinds) return;
  const auto* solver = dynamic_cast<const SolverError*>(&error);
  (*kinds)[name] = {failure_kind(error), solver ? solver->detail() : std::string()};
}

/// When `on`: out = compute(), or, if compute() throws, failures[name] = the exception's text (and
/// (*kinds)[name] = its kind and a solver's detail when `kinds` is given) and `out` stays empty.
/// When not `on`: nothing.
/// @throws what compute() throws that is not a std::exception; a std::exception is recorded, never
///         rethrown.
template <typename Result, typename Compute>
void compute_set(bool on, const char* name, std::optional<Result>& out, SetFailures& failures, Compute&& compute,
                 SetFailureKinds* kinds = nullptr) {
  if (!on) return;
  try {
    out = std::forward<Compute>(compute)();
  } catch (const std::exception& error) {
    record_failure(name, error, failures, kinds);
  }
}

/// compute_set for a set written into its previous value (its storage reused, e.g. a tracker's
/// frames): when `on`, fill(*out) with out emplaced first when empty; if fill throws, out is reset
/// and the failure recorded as compute_set does. When not `on`: out is reset.
template <typename Result, typename Fill>
void compute_set_in_place(bool on, const char* name, std::optional<Result>& out, SetFailures& failures, Fill&& fill,
                          SetFailureKinds* kinds = nullptr) {
  if (!on) {
    out.reset();
    return;
  }
  if (!out) out.emplace();
  try {
    std::forward<Fill>(fill)(*out);
  } catch (const std::exception& error) {
    out.reset();
    record_failure(name, error, failures, kinds);
  }
}

}  // namespace capkit::metrics
