#pragma once
// A seeded random matrix for tests: entries uniform in [−1, 1], drawn column by column from rng.

#include <Eigen/Core>
#include <random>

namespace capkit::testing {

inline Eigen::MatrixXd random_matrix(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = u(rng);
  return M;
}

}  // namespace capkit::testing
