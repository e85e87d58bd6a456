#include "capkit/capacity/lp/linear_program.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "capkit/capacity/checks.hpp"

namespace capkit {
namespace {

constexpr const char* kWhere = "LinearProgram";

// lower(i) is finite or −∞, upper(i) finite or +∞, no NaN, lower(i) <= upper(i).
void check_bound_pair(const std::string& where, const std::string& lower_name,
                      const Eigen::Ref<const Eigen::VectorXd>& lower, const std::string& upper_name,
                      const Eigen::Ref<const Eigen::VectorXd>& upper) {
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    std::ostringstream s;
    if (std::isnan(lower(i)) || lower(i) == std::numeric_limits<double>::infinity()) {
      s << "is " << lower(i) << " at index " << i << ", expected a finite number or -inf";
      checks::fail(where, lower_name, s.str());
    }
    if (std::isnan(upper(i)) || upper(i) == -std::numeric_limits<double>::infinity()) {
      s << "is " << upper(i) << " at index " << i << ", expected a finite number or +inf";
      checks::fail(where, upper_name, s.str());
    }
    if (lower(i) > upper(i)) {
      s << "is " << upper(i) << " at index " << i << ", below '" << lower_name << "' = " << lower(i)
        << "; expected " << lower_name << " <= " << upper_name << " (limits are never swapped)";
      checks::fail(where, upper_name, s.str());
    }
  }
}

}  // namespace

LinearProgram::LinearProgram(const Eigen::Ref<const Eigen::MatrixXd>& A,
                             const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                             const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                             const Eigen::Ref<const Eigen::VectorXd>& col_lower,
                             const Eigen::Ref<const Eigen::VectorXd>& col_upper) {
  if (A.cols() < 1) checks::fail(kWhere, "A", "has 0 columns, expected at least one variable");
  checks::finite(kWhere, "A", A);
  checks::size(kWhere, "row_lower", row_lower, A.rows(), "(the rows of A)");
  checks::size(kWhere, "row_upper", row_upper, A.rows(), "(the rows of A)");
  checks::size(kWhere, "col_lower", col_lower, A.cols(), "(the columns of A)");
  checks::size(kWhere, "col_upper", col_upper, A.cols(), "(the columns of A)");
  check_bound_pair(kWhere, "row_lower", row_lower, "row_upper", row_upper);
  check_bound_pair(kWhere, "col_lower", col_lower, "col_upper", col_upper);
  A_ = A;
  row_lower_ = row_lower;
  row_upper_ = row_upper;
  col_lower_ = col_lower;
  col_upper_ = col_upper;
}

LinearProgram LinearProgram::from_equalities_and_inequalities(
    const Eigen::Ref<const Eigen::MatrixXd>& A_eq, const Eigen::Ref<const Eigen::VectorXd>& b_eq,
    const Eigen::Ref<const Eigen::MatrixXd>& G, const Eigen::Ref<const Eigen::VectorXd>& h,
    const Eigen::Ref<const Eigen::VectorXd>& col_lower,
    const Eigen::Ref<const Eigen::VectorXd>& col_upper) {
  const std::string where = "LinearProgram::from_equalities_and_inequalities";
  const Eigen::Index n = col_lower.size();
  if (A_eq.rows() > 0) checks::shape(where, "A_eq", A_eq, A_eq.rows(), n, "(the size of col_lower)");
  if (G.rows() > 0) checks::shape(where, "G", G, G.rows(), n, "(the size of col_lower)");
  checks::size(where, "b_eq", b_eq, A_eq.rows(), "(the rows of A_eq)");
  checks::size(where, "h", h, G.rows(), "(the rows of G)");
  checks::finite(where, "b_eq", b_eq);
  for (Eigen::Index i = 0; i < h.size(); ++i)
    if (std::isnan(h(i)) || h(i) == -std::numeric_limits<double>::infinity()) {
      std::ostringstream s;
      s << "is " << h(i) << " at index " << i << ", expected a finite number or +inf";
      checks::fail(where, "h", s.str());
    }
  const Eigen::Index m = A_eq.rows() + G.rows();
  Eigen::MatrixXd A(m, n);
  Eigen::VectorXd lower(m), upper(m);
  if (A_eq.rows() > 0) A.topRows(A_eq.rows()) = A_eq;
  if (G.rows() > 0) A.bottomRows(G.rows()) = G;
  lower << b_eq, Eigen::VectorXd::Constant(G.rows(), -std::numeric_limits<double>::infinity());
  upper << b_eq, h;
  return LinearProgram(A, lower, upper, col_lower, col_upper);
}

double LinearProgram::max_relative_violation(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  checks::size("LinearProgram::max_relative_violation", "x", x, num_variables());
  double worst = 0.0;
  auto account = [&worst](double v, double lower, double upper) {
    if (v < lower) worst = std::max(worst, (lower - v) / (1.0 + std::abs(lower)));
    if (v > upper) worst = std::max(worst, (v - upper) / (1.0 + std::abs(upper)));
  };
  const Eigen::VectorXd activity = A_ * x;
  for (Eigen::Index i = 0; i < num_rows(); ++i) account(activity(i), row_lower_(i), row_upper_(i));
  for (Eigen::Index j = 0; j < num_variables(); ++j) account(x(j), col_lower_(j), col_upper_(j));
  return worst;
}

std::string to_string(LpStatus status) {
  switch (status) {
    case LpStatus::optimal: return "optimal";
    case LpStatus::infeasible: return "infeasible";
    case LpStatus::unbounded: return "unbounded";
    case LpStatus::iteration_limit: return "iteration_limit";
    case LpStatus::numerical_failure: return "numerical_failure";
  }
  return "unknown";
}

}  // namespace capkit
