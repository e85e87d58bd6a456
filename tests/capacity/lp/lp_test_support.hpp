#pragma once
// Test helpers shared by the LP solver tests: a brute-force vertex-enumeration oracle, random
// (generic, degenerate, partly free) programs and objectives, and scale-free error measures.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "capkit/capacity/lp/linear_program.hpp"

namespace capkit::testing {

/// max cᵀx over a bounded LinearProgram by enumerating every choice of n linearly independent
/// active bounds (rows or columns at a finite lower or upper bound): the maximum over the feasible
/// vertices. std::nullopt when no vertex is feasible (the set is empty). Exponential: n ≤ 6 only.
inline std::optional<double> brute_force_maximum(const LinearProgram& lp,
                                                 const Eigen::VectorXd& c) {
  const Eigen::Index n = lp.num_variables(), m = lp.num_rows();
  // Candidate active constraints: (normal, value).
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> values;
  auto add = [&](const Eigen::VectorXd& a, double v) {
    if (std::isfinite(v)) {
      normals.push_back(a);
      values.push_back(v);
    }
  };
  for (Eigen::Index i = 0; i < m; ++i) {
    add(lp.A().row(i).transpose(), lp.row_lower()(i));
    if (lp.row_upper()(i) != lp.row_lower()(i)) add(lp.A().row(i).transpose(), lp.row_upper()(i));
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j);
    add(e, lp.col_lower()(j));
    if (lp.col_upper()(j) != lp.col_lower()(j)) add(e, lp.col_upper()(j));
  }
  const int k = static_cast<int>(normals.size());
  std::optional<double> best;
  std::vector<int> pick(static_cast<std::size_t>(n));
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd rhs(n);
  std::function<void(int, int)> recurse = [&](int depth, int from) {
    if (depth == n) {
      for (Eigen::Index r = 0; r < n; ++r) {
        M.row(r) = normals[static_cast<std::size_t>(pick[static_cast<std::size_t>(r)])].transpose();
        rhs(r) = values[static_cast<std::size_t>(pick[static_cast<std::size_t>(r)])];
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
      if (lu.rank() < n) return;
      const Eigen::VectorXd v = lu.solve(rhs);
      if (lp.max_relative_violation(v) > 1e-9) return;
      const double value = c.dot(v);
      if (!best || value > *best) best = value;
      return;
    }
    for (int t = from; t < k; ++t) {
      pick[static_cast<std::size_t>(depth)] = t;
      recurse(depth + 1, t + 1);
    }
  };
  recurse(0, 0);
  return best;
}

/// Every nonbasic variable and row of `basis` sits at the bound it names in x (relative 1e-9).
inline bool basis_matches_point(const LinearProgram& lp, const LpBasis& basis,
                                const Eigen::VectorXd& x) {
  auto at = [](VariableStatus s, double v, double lower, double upper) {
    const auto close = [v](double b) { return std::abs(v - b) <= 1e-8 * (1.0 + std::abs(b)); };
    switch (s) {
      case VariableStatus::basic: return true;
      case VariableStatus::at_lower: return close(lower);
      case VariableStatus::at_upper: return close(upper);
      case VariableStatus::at_zero: return close(0.0);
    }
    return false;
  };
  const Eigen::VectorXd activity = lp.A() * x;
  for (Eigen::Index j = 0; j < lp.num_variables(); ++j)
    if (!at(basis.columns[static_cast<std::size_t>(j)], x(j), lp.col_lower()(j),
            lp.col_upper()(j)))
      return false;
  for (Eigen::Index i = 0; i < lp.num_rows(); ++i)
    if (!at(basis.rows[static_cast<std::size_t>(i)], activity(i), lp.row_lower()(i),
            lp.row_upper()(i)))
      return false;
  return true;
}

/// A random LP with every variable boxed, feasible by construction: a point x0 in the box, and
/// each row either an equality through x0 or an inequality band around A x0 (some one-sided).
inline LinearProgram random_feasible_program(std::mt19937& rng, Eigen::Index n, Eigen::Index m) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::MatrixXd A(m, n);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < n; ++j) A(i, j) = normal(rng);
  Eigen::VectorXd lower(n), upper(n), x0(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    lower(j) = -2.0 * uniform(rng);
    upper(j) = lower(j) + 0.1 + 3.0 * uniform(rng);
    x0(j) = lower(j) + (upper(j) - lower(j)) * uniform(rng);
  }
  const Eigen::VectorXd ax0 = A * x0;
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd row_lower(m), row_upper(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double r = uniform(rng);
    row_lower(i) = r < 0.4 ? ax0(i) : (r < 0.6 ? -inf : ax0(i) - uniform(rng));
    row_upper(i) = r < 0.4 ? ax0(i) : (r < 0.8 && r >= 0.6 ? inf : ax0(i) + uniform(rng));
  }
  return LinearProgram(A, row_lower, row_upper, lower, upper);
}

/// random_feasible_program with about half of the variables made free or half-bounded: still
/// feasible (x0 stays inside), bounded or unbounded depending on the objective.
inline LinearProgram random_partly_free_program(std::mt19937& rng, Eigen::Index n, Eigen::Index m) {
  const LinearProgram base = random_feasible_program(rng, n, m);
  Eigen::VectorXd lower = base.col_lower(), upper = base.col_upper();
  std::uniform_int_distribution<int> die(0, 5);
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < n; ++j) {
    const int kind = die(rng);
    if (kind == 0 || kind == 2) lower(j) = -inf;
    if (kind == 1 || kind == 2) upper(j) = inf;
  }
  return LinearProgram(base.A(), base.row_lower(), base.row_upper(), lower, upper);
}

inline Eigen::VectorXd random_direction(std::mt19937& rng, Eigen::Index n) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd c(n);
  for (Eigen::Index j = 0; j < n; ++j) c(j) = normal(rng);
  return c;
}

/// A feasible degenerate LP: small integer data, some zero-width boxes, duplicated (possibly
/// scaled) rows (rank-deficient A), and rows through one vertex of the box (a degenerate vertex).
inline LinearProgram random_degenerate_program(std::mt19937& rng, Eigen::Index n, Eigen::Index m) {
  std::uniform_int_distribution<int> entry(-1, 2), coin(0, 1), die(0, 9);
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd A(m, n);
  Eigen::VectorXd lower(n), upper(n), corner(n), row_lower(m), row_upper(m);
  for (Eigen::Index j = 0; j < n; ++j) {
    lower(j) = -coin(rng);
    const int kind = die(rng);
    upper(j) = kind < 2 ? lower(j) : (kind < 6 ? lower(j) + 1 : 1.0);  // some zero-width boxes
    corner(j) = coin(rng) ? upper(j) : lower(j);                        // a vertex of the box
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    const int kind = die(rng);
    if (i > 0 && kind < 3) {  // a duplicated (possibly scaled) row: rank-deficient rows
      std::uniform_int_distribution<Eigen::Index> pick(0, i - 1);
      const Eigen::Index k = pick(rng);
      const double f = coin(rng) ? 1.0 : 2.0;
      A.row(i) = f * A.row(k);
      row_lower(i) = f * row_lower(k);
      row_upper(i) = f * row_upper(k);
      continue;
    }
    for (Eigen::Index j = 0; j < n; ++j) A(i, j) = entry(rng) == 2 ? 0.0 : entry(rng);
    const double through = A.row(i).dot(corner);  // rows through the corner: degenerate vertex
    row_lower(i) = kind < 6 ? through : (kind < 8 ? -inf : through - 1.0);
    row_upper(i) = kind < 6 ? through : (kind < 8 ? through : inf);
  }
  return LinearProgram(A, row_lower, row_upper, lower, upper);
}

/// An objective with ties for a degenerate program: parallel to a row normal (a whole face is
/// optimal), small integers (ties everywhere) or, else, a random direction.
inline Eigen::VectorXd random_degenerate_objective(std::mt19937& rng, const LinearProgram& lp) {
  std::uniform_int_distribution<int> die(0, 9), small(-1, 1);
  const Eigen::Index n = lp.num_variables();
  const int kind = die(rng);
  if (kind < 3 && lp.num_rows() > 0) {
    std::uniform_int_distribution<Eigen::Index> pick(0, lp.num_rows() - 1);
    return lp.A().row(pick(rng)).transpose();
  }
  if (kind < 6) {
    Eigen::VectorXd c(n);
    for (Eigen::Index j = 0; j < n; ++j) c(j) = small(rng);
    return c;
  }
  return random_direction(rng, n);
}

/// The magnitude an objective value is compared against: Σ |c_j| · (|x_j| + finite |bounds|).
inline double objective_scale(const LinearProgram& lp, const Eigen::VectorXd& c,
                              const Eigen::VectorXd& x) {
  double s = 0.0;
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    double b = std::abs(x(j));
    for (double v : {lp.col_lower()(j), lp.col_upper()(j)})
      if (std::isfinite(v)) b = std::max(b, std::abs(v));
    s += std::abs(c(j)) * b;
  }
  return s;
}

/// Largest violation of any bound by x, relative to the magnitude of its terms: Σ_j |A_ij| m_j for
/// row i, m_j for column j, where m_j = max(|x_j|, finite |bounds of x_j|). Scale-free.
inline double scaled_violation(const LinearProgram& lp, const Eigen::VectorXd& x) {
  Eigen::VectorXd size = x.cwiseAbs();
  for (Eigen::Index j = 0; j < x.size(); ++j)
    for (double b : {lp.col_lower()(j), lp.col_upper()(j)})
      if (std::isfinite(b)) size(j) = std::max(size(j), std::abs(b));
  double worst = 0.0;
  auto account = [&worst](double v, double lower, double upper, double magnitude) {
    if (magnitude == 0.0) magnitude = 1.0;
    if (v < lower) worst = std::max(worst, (lower - v) / magnitude);
    if (v > upper) worst = std::max(worst, (v - upper) / magnitude);
  };
  const Eigen::VectorXd activity = lp.A() * x;
  const Eigen::VectorXd magnitude = lp.A().cwiseAbs() * size;
  for (Eigen::Index i = 0; i < lp.num_rows(); ++i)
    account(activity(i), lp.row_lower()(i), lp.row_upper()(i), magnitude(i));
  for (Eigen::Index j = 0; j < lp.num_variables(); ++j)
    account(x(j), lp.col_lower()(j), lp.col_upper()(j), size(j));
  return worst;
}

}  // namespace capkit::testing
