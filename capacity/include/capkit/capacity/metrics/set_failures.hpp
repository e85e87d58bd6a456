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

namespace capkit::metrics {

/// Set name → why it could not be computed (the exception's text).
using SetFailures = std::map<std::string, std::string>;

/// When `on`: out = compute(), or, if compute() throws, failures[name] = the exception's text and
/// `out` stays empty. When not `on`: nothing.
template <typename Result, typename Compute>
void compute_set(bool on, const char* name, std::optional<Result>& out, SetFailures& failures, Compute&& compute) {
  if (!on) return;
  try {
    out = std::forward<Compute>(compute)();
  } catch (const std::exception& error) {
    failures[name] = error.what();
  }
}

}  // namespace capkit::metrics
