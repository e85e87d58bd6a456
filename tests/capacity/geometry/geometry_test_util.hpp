#pragma once
// Helpers shared by the geometry tests: random point sets, set comparison, LP oracles.

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "capkit/capacity/geometry/polytope.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <string>

#include "error_message.hpp"

namespace capkit::testing {

inline Eigen::VectorXd random_unit(Eigen::Index dim, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::VectorXd v(dim);
  do {
    for (Eigen::Index i = 0; i < dim; ++i) v(i) = g(rng);
  } while (v.norm() < 1e-6);
  return v.normalized();
}

/// n points on the unit sphere (in convex position) and `interior` points strictly inside their
/// hull (convex combinations of them with weights summing to 0.9 about the centroid).
inline Eigen::MatrixXd sphere_points(Eigen::Index dim, Eigen::Index n, Eigen::Index interior,
                                     std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd P(dim, n + interior);
  for (Eigen::Index j = 0; j < n; ++j) P.col(j) = random_unit(dim, rng);
  const Eigen::VectorXd centroid = P.leftCols(n).rowwise().mean();
  for (Eigen::Index j = n; j < n + interior; ++j) {
    Eigen::VectorXd w(n);
    for (Eigen::Index i = 0; i < n; ++i) w(i) = u(rng);
    P.col(j) = centroid + 0.9 * (P.leftCols(n) * (w / w.sum()) - centroid);
  }
  return P;
}

/// Columns of A are columns of B (within tol), and vice versa.
inline bool same_point_sets(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double tol) {
  if (A.rows() != B.rows()) return false;
  const auto covered = [tol](const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
    for (Eigen::Index j = 0; j < X.cols(); ++j)
      if ((Y.colwise() - X.col(j)).colwise().norm().minCoeff() > tol) return false;
    return true;
  };
  return covered(A, B) && covered(B, A);
}

/// max cᵀx over {x | H x <= d} by CLP (the LP oracle of the H-form).
inline double lp_support(const Eigen::MatrixXd& H, const Eigen::VectorXd& d, const Eigen::VectorXd& c) {
  const double inf = std::numeric_limits<double>::infinity();
  ClpSolver solver(LinearProgram(H, Eigen::VectorXd::Constant(H.rows(), -inf), d,
                                 Eigen::VectorXd::Constant(H.cols(), -inf),
                                 Eigen::VectorXd::Constant(H.cols(), inf)));
  const LpResult r = solver.maximize(c);
  EXPECT_TRUE(r.optimal()) << r.message;
  return r.objective;
}

}  // namespace capkit::testing
