#include "lp/lp_checks.hpp"

#include <cmath>
#include <sstream>

#include "capkit/capacity/checks.hpp"

namespace capkit::detail {

void check_basis(const char* where, const char* name, const LinearProgram& program,
                 const LpBasis& basis) {
  const auto n = static_cast<std::size_t>(program.num_variables());
  const auto m = static_cast<std::size_t>(program.num_rows());
  if (basis.columns.size() != n || basis.rows.size() != m) {
    std::ostringstream s;
    s << "has " << basis.columns.size() << " column and " << basis.rows.size()
      << " row statuses, expected " << n << " and " << m << " (the size of the LinearProgram)";
    checks::fail(where, name, s.str());
  }
  std::size_t basic = 0;
  auto check_one = [&](VariableStatus status, double lower, double upper, const char* kind,
                       std::size_t index) {
    const bool ok = status == VariableStatus::basic ||
                    (status == VariableStatus::at_lower && std::isfinite(lower)) ||
                    (status == VariableStatus::at_upper && std::isfinite(upper)) ||
                    (status == VariableStatus::at_zero && !std::isfinite(lower) &&
                     !std::isfinite(upper));
    if (!ok) {
      std::ostringstream s;
      s << "puts " << kind << " " << index << " at a bound it does not have (lower " << lower
        << ", upper " << upper << ")";
      checks::fail(where, name, s.str());
    }
    basic += status == VariableStatus::basic ? 1 : 0;
  };
  for (std::size_t j = 0; j < n; ++j)
    check_one(basis.columns[j], program.col_lower()(static_cast<Eigen::Index>(j)),
              program.col_upper()(static_cast<Eigen::Index>(j)), "column", j);
  for (std::size_t i = 0; i < m; ++i)
    check_one(basis.rows[i], program.row_lower()(static_cast<Eigen::Index>(i)),
              program.row_upper()(static_cast<Eigen::Index>(i)), "row", i);
  if (basic != m) {
    std::ostringstream s;
    s << "has " << basic << " basic entries, expected " << m << " (the rows of A)";
    checks::fail(where, name, s.str());
  }
}

void check_objective(const char* where, const LinearProgram& program,
                     const Eigen::Ref<const Eigen::VectorXd>& c) {
  if (c.size() == program.num_variables() && c.allFinite()) return;  // fast path
  checks::size(where, "c", c, program.num_variables(), "(the variables of the LinearProgram)");
  checks::finite(where, "c", c);
}

namespace {

// A bound fits the program's own at one row: a number where that is finite, the same infinity
// where it is infinite.
bool fits(double value, double own) {
  return !std::isnan(value) && std::isfinite(value) == std::isfinite(own) &&
         (std::isfinite(own) || value == own);
}

}  // namespace

void check_row_bounds(const char* where, const LinearProgram& program,
                      const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                      const Eigen::Ref<const Eigen::VectorXd>& row_upper) {
  const Eigen::Index m = program.num_rows();
  if (row_lower.size() != m || row_upper.size() != m) {
    checks::size(where, "row_lower", row_lower, m, "(the rows of A)");
    checks::size(where, "row_upper", row_upper, m, "(the rows of A)");
  }
  auto check_pattern = [&](const char* name, double value, double own, Eigen::Index i) {
    if (fits(value, own)) return;
    std::ostringstream s;
    s << "has entry " << value << " at " << i << ", expected a finite number exactly where the "
      << "program's " << name << " is finite";
    checks::fail(where, name, s.str());
  };
  for (Eigen::Index i = 0; i < m; ++i) {
    check_pattern("row_lower", row_lower(i), program.row_lower()(i), i);
    check_pattern("row_upper", row_upper(i), program.row_upper()(i), i);
    if (row_lower(i) > row_upper(i)) {
      std::ostringstream s;
      s << "is " << row_upper(i) << " at index " << i << ", below 'row_lower' = " << row_lower(i)
        << "; expected row_lower <= row_upper (limits are never swapped)";
      checks::fail(where, "row_upper", s.str());
    }
  }
}

}  // namespace capkit::detail
