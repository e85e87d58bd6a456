#pragma once
// Private (not installed): an independent coordinate by name, for the functions that take one.

#include <algorithm>
#include <sstream>
#include <string>

#include "capkit/capacity/checks.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"

namespace capkit::musculoskeletal::detail {

/// The position in q of the independent coordinate `name`.
/// @throws InvalidArgument "<where>: argument '<argument>' is '<name>', expected an independent
///         coordinate of model '<model>' (<the names>)".
inline Eigen::Index independent_coordinate(const Evaluator& evaluator, const std::string& where,
                                           const std::string& argument, const std::string& name) {
  const std::vector<std::string>& names = evaluator.coordinate_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return it - names.begin();
  std::ostringstream s;
  s << "is '" << name << "', expected an independent coordinate of model '" << evaluator.model().name << "' (";
  for (std::size_t i = 0; i < names.size(); ++i) s << (i ? ", " : "") << names[i];
  s << ")";
  checks::fail(where, argument, s.str());
}

}  // namespace capkit::musculoskeletal::detail
