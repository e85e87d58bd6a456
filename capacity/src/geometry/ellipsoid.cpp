#include "capkit/capacity/geometry/ellipsoid.hpp"

#include "capkit/capacity/checks.hpp"
#include "geometry/ellipsoid_building.hpp"
#include "geometry/polytope_building.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <utility>

namespace capkit {

Ellipsoid::Ellipsoid(Eigen::VectorXd center, Eigen::MatrixXd axes, Eigen::VectorXd radii)
    : center_(std::move(center)), axes_(std::move(axes)), radii_(std::move(radii)) {
  // The texts of the checks are made once (the closed-form metrics construct millions of these).
  static const std::string where = "Ellipsoid", axes_shape = "(dim x dim, dim = size of 'center')",
                           radii_size = "(the size of 'center')";
  if (center_.size() < 1) checks::fail(where, "center", "is empty, expected dimension >= 1");
  checks::finite(where, "center", center_);
  const Eigen::Index n = center_.size();
  checks::shape(where, "axes", axes_, n, n, axes_shape);
  checks::finite(where, "axes", axes_);
  checks::size(where, "radii", radii_, n, radii_size);
  checks::finite(where, "radii", radii_);
  for (Eigen::Index i = 0; i < n; ++i)
    if (radii_(i) < 0) {
      std::ostringstream s;
      s << "has " << radii_(i) << " at index " << i << ", expected radii >= 0";
      checks::fail(where, "radii", s.str());
    }
  double error = 0;  // max |RᵀR − I|, without a temporary
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j)
      error = std::max(error, std::abs(axes_.col(i).dot(axes_.col(j)) - (i == j ? 1.0 : 0.0)));
  if (error > 1e-8) {
    std::ostringstream s;
    s << "is not orthonormal (max |R^T R - I| = " << error << "), expected unit orthogonal columns";
    checks::fail(where, "axes", s.str());
  }
}

Ellipsoid Ellipsoid::from_shape_matrix(const Eigen::Ref<const Eigen::VectorXd>& center,
                                       const Eigen::Ref<const Eigen::MatrixXd>& S) {
  const std::string where = "Ellipsoid::from_shape_matrix";
  checks::shape(where, "S", S, center.size(), center.size(), "(dim x dim, dim = size of 'center')");
  checks::finite(where, "S", S);
  const double scale = S.cwiseAbs().maxCoeff();
  const double asymmetry = (S - S.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-9 * scale) {
    std::ostringstream s;
    s << "is not symmetric (max |S - S^T| = " << asymmetry << ")";
    checks::fail(where, "S", s.str());
  }
  const Eigen::MatrixXd sym = 0.5 * (S + S.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sym);
  const Eigen::Index n = center.size();
  const double largest = n > 0 ? eig.eigenvalues().cwiseAbs().maxCoeff() : 0.0;
  Eigen::VectorXd radii(n);
  Eigen::MatrixXd axes(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {  // decreasing order
    const double lambda = eig.eigenvalues()(n - 1 - i);
    if (lambda < -1e-12 * largest) {
      std::ostringstream s;
      s << "has eigenvalue " << lambda << ", expected positive semi-definite";
      checks::fail(where, "S", s.str());
    }
    radii(i) = std::sqrt(std::max(lambda, 0.0));
    axes.col(i) = eig.eigenvectors().col(n - 1 - i);
  }
  return Ellipsoid(center, std::move(axes), std::move(radii));
}

Eigen::MatrixXd Ellipsoid::shape_matrix() const {
  return axes_ * radii_.array().square().matrix().asDiagonal() * axes_.transpose();
}

namespace {

void check_point(const std::string& where, const Ellipsoid& E,
                 const Eigen::Ref<const Eigen::VectorXd>& c, const std::string& name) {
  checks::size(where, name, c, E.dim(), "(the dimension of the ellipsoid)");
  checks::finite(where, name, c);
}

}  // namespace

double support(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& c) {
  check_point("support", E, c, "c");
  return c.dot(E.center()) + (E.radii().asDiagonal() * (E.axes().transpose() * c)).norm();
}

Eigen::VectorXd support_point(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& c) {
  check_point("support_point", E, c, "c");
  const Eigen::VectorXd w = E.radii().asDiagonal() * (E.axes().transpose() * c);
  const double norm = w.norm();
  if (!(norm > 0)) return E.center();
  return E.center() + E.axes() * (E.radii().asDiagonal() * (w / norm));
}

bool contains(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& x, double tolerance) {
  check_point("contains", E, x, "x");
  checks::non_negative("contains", "tolerance", tolerance);
  const Eigen::VectorXd local = E.axes().transpose() * (x - E.center());
  const double largest = E.radii().maxCoeff();
  double sum = 0;
  for (Eigen::Index i = 0; i < E.dim(); ++i) {
    const double r = E.radii()(i);
    if (r > 0) {
      sum += (local(i) / r) * (local(i) / r);
    } else if (std::abs(local(i)) > tolerance * largest) {
      return false;
    }
  }
  return sum <= (1 + tolerance) * (1 + tolerance);
}

Eigen::MatrixXd boundary_points(const Ellipsoid& E, Eigen::Index count) {
  const Eigen::Index n = E.dim();
  if (count < 1 || (n == 1 && count != 2)) {
    std::ostringstream s;
    s << "is " << count << ", expected " << (n == 1 ? "2 in 1-D (the two ends)" : "count >= 1");
    checks::fail("boundary_points", "count", s.str());
  }
  Eigen::MatrixXd unit(n, count);
  if (n == 1) {
    unit << -1, 1;
  } else if (n == 2) {
    for (Eigen::Index j = 0; j < count; ++j) {
      const double a = 2 * M_PI * static_cast<double>(j) / static_cast<double>(count);
      unit.col(j) << std::cos(a), std::sin(a);
    }
  } else if (n == 3) {
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (Eigen::Index j = 0; j < count; ++j) {
      const double z = 1 - (2 * static_cast<double>(j) + 1) / static_cast<double>(count);
      const double r = std::sqrt(std::max(0.0, 1 - z * z));
      const double a = golden * static_cast<double>(j);
      unit.col(j) << r * std::cos(a), r * std::sin(a), z;
    }
  } else {
    // Box–Muller on mt19937 (whose sequence the standard fixes), so the points are the same on
    // every platform.
    std::mt19937 generator(20261213u);
    const auto uniform = [&] {
      return (static_cast<double>(generator()) + 0.5) / 4294967296.0;
    };
    for (Eigen::Index j = 0; j < count; ++j) {
      do {
        for (Eigen::Index i = 0; i < n; ++i)
          unit(i, j) = std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform());
      } while (unit.col(j).norm() < 1e-12);
      unit.col(j).normalize();
    }
  }
  return (E.axes() * E.radii().asDiagonal() * unit).colwise() + E.center();
}

}  // namespace capkit

namespace capkit::detail {
namespace {

constexpr Eigen::Index kMaxFixedColumns = 128;

/// One-sided Jacobi on the rows of A (Dim × k): plane rotations G from the left make the rows of
/// W = Gᵀ A orthogonal; then A = G W = G diag(σ) V with σ the row norms of W. Each rotation zeroes
/// the product of two rows; sweeps until every pair is orthogonal to machine precision. G starts as
/// the eigenvectors of A Aᵀ in closed form (computeDirect): W's rows are then orthogonal up to that
/// solver's error (~eps κ²), and a sweep or two of rotations bring them to full accuracy.
template <int Dim>
Eigen::MatrixXd jacobi_axes_radii(const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::VectorXd& radii) {
  using Square = Eigen::Matrix<double, Dim, Dim>;
  Square S;
  S.noalias() = A.lazyProduct(A.transpose());  // coefficient-wise: no GEMM set-up at 3 × 7
  Eigen::SelfAdjointEigenSolver<Square> eigen;
  eigen.computeDirect(S);
  Square G = eigen.eigenvectors();
  if (!G.allFinite()) G.setIdentity();  // A Aᵀ overflowed: start from the rows themselves
  Eigen::Matrix<double, Dim, Eigen::Dynamic, Eigen::RowMajor, Dim, kMaxFixedColumns> W(Dim, A.cols());
  W.noalias() = G.transpose().lazyProduct(A);
  const double eps = std::numeric_limits<double>::epsilon();
  for (int sweep = 0; sweep < 30; ++sweep) {
    bool rotated = false;
    for (int i = 0; i + 1 < Dim; ++i)
      for (int j = i + 1; j < Dim; ++j) {
        const double a = W.row(i).squaredNorm(), b = W.row(j).squaredNorm(), c = W.row(i).dot(W.row(j));
        if (!(c * c > eps * eps * a * b)) continue;  // |c| <= eps √(ab): orthogonal to machine precision
        rotated = true;
        // tan θ = t, the smaller root of t² + 2ζt − 1 = 0: rows i, j orthogonal after the rotation
        const double zeta = (b - a) / (2 * c);
        const double t = (zeta >= 0 ? 1.0 : -1.0) / (std::abs(zeta) + std::sqrt(1 + zeta * zeta));
        const double cs = 1 / std::sqrt(1 + t * t), sn = cs * t;
        for (Eigen::Index k = 0; k < W.cols(); ++k) {
          const double x = W(i, k), y = W(j, k);
          W(i, k) = cs * x - sn * y;
          W(j, k) = sn * x + cs * y;
        }
        for (int k = 0; k < Dim; ++k) {
          const double x = G(k, i), y = G(k, j);
          G(k, i) = cs * x - sn * y;
          G(k, j) = sn * x + cs * y;
        }
      }
    if (!rotated) break;
  }
  Eigen::Matrix<double, Dim, 1> sigma = W.rowwise().norm();
  Eigen::MatrixXd axes(Dim, Dim);
  radii.resize(Dim);
  for (int i = 0; i < Dim; ++i) {  // decreasing radii: pick the largest left, Dim <= 3 times
    Eigen::Index largest = 0;
    sigma.maxCoeff(&largest);
    radii(i) = sigma(largest);
    axes.col(i) = G.col(largest);
    sigma(largest) = -1;
  }
  return axes;
}

}  // namespace

Eigen::MatrixXd image_of_unit_ball_axes_radii(const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::VectorXd& radii) {
  // Far from 1, A Aᵀ and the rotations' squared norms under- or overflow: work on A / 2^k (exact)
  // and scale the radii back.
  if (const double scale = unit_power_of_two(A.size() > 0 ? A.cwiseAbs().maxCoeff() : 0.0); scale != 1) {
    Eigen::MatrixXd axes = image_of_unit_ball_axes_radii(A / scale, radii);
    radii *= scale;
    return axes;
  }
  if (A.rows() == 1) {  // a segment: U = [1], σ = ‖A‖
    radii = Eigen::VectorXd::Constant(1, A.norm());
    return Eigen::MatrixXd::Ones(1, 1);
  }
  if (A.cols() <= kMaxFixedColumns) {
    if (A.rows() == 2) return jacobi_axes_radii<2>(A, radii);
    if (A.rows() == 3) return jacobi_axes_radii<3>(A, radii);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU);
  radii = Eigen::VectorXd::Zero(A.rows());
  radii.head(svd.singularValues().size()) = svd.singularValues();
  return svd.matrixU();
}

Ellipsoid centred_ellipsoid(const std::string& where, Eigen::MatrixXd axes, Eigen::VectorXd radii) {
  if (!radii.allFinite())
    throw SolverError(where + ": the ellipsoid's radii overflowed (the inputs' scale is too large)");
  const Eigen::Index dim = axes.rows();
  return EllipsoidAccess::make(Eigen::VectorXd::Zero(dim), std::move(axes), std::move(radii));
}

}  // namespace capkit::detail
