#include "capkit/capacity/checks.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <utility>

namespace capkit::checks {

void fail(const std::string& where, const std::string& name, const std::string& what) {
  throw InvalidArgument(where + ": argument '" + name + "' " + what);
}

std::string formatted(double value, int significant) {
  std::ostringstream s;
  s << std::setprecision(significant) << value;
  return s.str();
}

void finite(const std::string& where, const std::string& name,
            const Eigen::Ref<const Eigen::MatrixXd>& value) {
  if (value.allFinite()) return;  // the common case, vectorised; the loop below names the entry
  for (Eigen::Index j = 0; j < value.cols(); ++j)
    for (Eigen::Index i = 0; i < value.rows(); ++i)
      if (!std::isfinite(value(i, j))) {
        std::ostringstream s;
        s << "has a non-finite entry " << value(i, j) << " at (" << i << ", " << j
          << "), expected finite numbers";
        fail(where, name, s.str());
      }
}

void shape(const std::string& where, const std::string& name,
           const Eigen::Ref<const Eigen::MatrixXd>& value, Eigen::Index rows, Eigen::Index cols,
           const std::string& why) {
  if (value.rows() != rows || value.cols() != cols) {
    std::ostringstream s;
    s << "is " << value.rows() << "x" << value.cols() << ", expected " << rows << "x" << cols;
    if (!why.empty()) s << " " << why;
    fail(where, name, s.str());
  }
}

void size(const std::string& where, const std::string& name,
          const Eigen::Ref<const Eigen::MatrixXd>& value, Eigen::Index n, const std::string& why) {
  if (value.cols() != 1 || value.rows() != n) {
    std::ostringstream s;
    if (value.cols() != 1)
      s << "is " << value.rows() << "x" << value.cols() << ", expected a vector of size " << n;
    else
      s << "has size " << value.rows() << ", expected " << n;
    if (!why.empty()) s << " " << why;
    fail(where, name, s.str());
  }
}

void bounds(const std::string& where, const std::string& min_name,
            const Eigen::Ref<const Eigen::VectorXd>& min, const std::string& max_name,
            const Eigen::Ref<const Eigen::VectorXd>& max) {
  if (min.size() != max.size()) {
    std::ostringstream s;
    s << "has size " << max.size() << ", expected " << min.size() << " (the size of '" << min_name
      << "')";
    fail(where, max_name, s.str());
  }
  finite(where, min_name, min);
  finite(where, max_name, max);
  for (Eigen::Index i = 0; i < min.size(); ++i)
    if (min(i) > max(i)) {
      std::ostringstream s;
      s << "is " << max(i) << " at index " << i << ", below '" << min_name << "' = " << min(i)
        << "; expected " << min_name << " <= " << max_name << " (limits are never swapped)";
      fail(where, max_name, s.str());
    }
}

void bounds(const std::string& where, const std::string& min_name,
            const Eigen::Ref<const Eigen::VectorXd>& min, const std::string& max_name,
            const Eigen::Ref<const Eigen::VectorXd>& max, Eigen::Index count, const std::string& why) {
  size(where, min_name, min, count, why);
  size(where, max_name, max, count, why);
  bounds(where, min_name, min, max_name, max);
}

void rotation(const std::string& where, const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& R) {
  shape(where, name, R, 3, 3);
  finite(where, name, R);
  if (!(R.transpose() * R).isIdentity(1e-9) || R.determinant() < 0)
    fail(where, name, "is not a rotation matrix (orthonormal, determinant +1)");
}

double symmetric_inertia(const std::string& where, const std::string& name,
                         const Eigen::Ref<const Eigen::MatrixXd>& M, Eigen::Index n) {
  static const std::string why = "(the joint-space inertia, n x n)";  // made once: no allocation a call
  shape(where, name, M, n, n, why);
  finite(where, name, M);
  if (n == 0) return 0;
  // one pass over the upper triangle: max |M| and the pair (i < j) farthest apart
  double scale = 0, asymmetry = 0;
  Eigen::Index row = 0, col = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    scale = std::max(scale, std::abs(M(j, j)));
    for (Eigen::Index i = 0; i < j; ++i) {
      scale = std::max(scale, std::max(std::abs(M(i, j)), std::abs(M(j, i))));
      const double gap = std::abs(M(i, j) - M(j, i));
      if (gap > asymmetry) {
        asymmetry = gap;
        row = i;
        col = j;
      }
    }
  }
  if (asymmetry > 1e-9 * scale) {
    std::ostringstream s;
    s << "is not symmetric (" << name << "(" << row << ", " << col << ") = " << M(row, col) << ", "
      << name << "(" << col << ", " << row << ") = " << M(col, row)
      << "), expected a symmetric positive definite inertia";
    fail(where, name, s.str());
  }
  return scale;
}

bool inertia_pivots_pass(double scale, bool factorised, double smallest_pivot) {
  const double pivot = factorised ? smallest_pivot : 0.0;
  return scale > 0 && pivot * pivot > 1e-12 * scale;
}

void positive_definite_inertia(const std::string& where, const std::string& name,
                               const Eigen::Ref<const Eigen::MatrixXd>& M, double scale,
                               bool factorised, double smallest_pivot) {
  // The Cholesky factor proves positive definiteness (L_ii² ≥ the smallest eigenvalue's scale); the
  // eigenvalues are computed only for the message of a matrix that fails.
  if (inertia_pivots_pass(scale, factorised, smallest_pivot)) return;
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues();
  std::ostringstream s;
  s << "is not positive definite (eigenvalues from " << eigenvalues(0) << " to "
    << eigenvalues(M.rows() - 1) << "), expected a symmetric positive definite inertia";
  fail(where, name, s.str());
}

void limits(const std::string& where, const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& v,
            bool strict) {
  finite(where, name, v);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (v(i) < 0 || (strict && v(i) == 0)) {
      std::ostringstream s;
      s << "is " << v(i) << " at index " << i << ", expected limits " << (strict ? "> 0" : ">= 0");
      fail(where, name, s.str());
    }
}

void non_negative(const std::string& where, const std::string& name, double value, bool strict) {
  if (!std::isfinite(value) || value < 0.0 || (strict && value == 0.0)) {
    std::ostringstream s;
    s << "is " << value << ", expected a finite number " << (strict ? "> 0" : ">= 0");
    fail(where, name, s.str());
  }
}

}  // namespace capkit::checks
