#pragma once
// Internal: the scaling both LP solvers apply before solving, so that their absolute tolerances
// become relative to the data. x = col_scale ∘ y; row i is multiplied by row_scale(i); the
// objective σ ∘ c is divided by its largest magnitude. All factors are positive, so statuses
// (basic, at_lower, at_upper) carry over unchanged between the scaled and the original problem.

#include <Eigen/Core>
#include <cmath>

#include "capkit/capacity/lp/linear_program.hpp"

namespace capkit::detail {

struct ScaledProgram {
  Eigen::MatrixXd A;  ///< diag(row_scale) · A · diag(col_scale)
  Eigen::VectorXd row_lower, row_upper, col_lower, col_upper;
  Eigen::VectorXd col_scale, row_scale;

  explicit ScaledProgram(const LinearProgram& program)
      : col_scale(program.num_variables()), row_scale(program.num_rows()) {
    for (Eigen::Index j = 0; j < program.num_variables(); ++j) {
      double s = 0.0;
      for (double b : {program.col_lower()(j), program.col_upper()(j)})
        if (std::isfinite(b)) s = std::max(s, std::abs(b));
      col_scale(j) = s > 0.0 ? s : 1.0;
    }
    A = program.A() * col_scale.asDiagonal();
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      const double s = A.row(i).cwiseAbs().maxCoeff();
      row_scale(i) = s > 0.0 ? 1.0 / s : 1.0;
    }
    A = row_scale.asDiagonal() * A;
    row_lower = program.row_lower().cwiseProduct(row_scale);
    row_upper = program.row_upper().cwiseProduct(row_scale);
    col_lower = program.col_lower().cwiseQuotient(col_scale);
    col_upper = program.col_upper().cwiseQuotient(col_scale);
  }

  /// The scaled objective (σ ∘ c) / max|σ ∘ c| (zero stays zero).
  [[nodiscard]] Eigen::VectorXd objective(const Eigen::Ref<const Eigen::VectorXd>& c) const {
    Eigen::VectorXd scaled(c.size());
    objective(c, scaled);
    return scaled;
  }
  /// The same, written into `out` (c.size() entries).
  void objective(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> out) const {
    out = c.cwiseProduct(col_scale);
    const double s = out.size() > 0 ? out.cwiseAbs().maxCoeff() : 0.0;
    if (s > 0.0) out /= s;
  }
};

}  // namespace capkit::detail
