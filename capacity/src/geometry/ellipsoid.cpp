#include "capkit/capacity/geometry/ellipsoid.hpp"

#include "capkit/capacity/checks.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>

namespace capkit {

Ellipsoid::Ellipsoid(const Eigen::Ref<const Eigen::VectorXd>& center,
                     const Eigen::Ref<const Eigen::MatrixXd>& axes,
                     const Eigen::Ref<const Eigen::VectorXd>& radii)
    : center_(center), axes_(axes), radii_(radii) {
  const std::string where = "Ellipsoid";
  if (center.size() < 1) checks::fail(where, "center", "is empty, expected dimension >= 1");
  checks::finite(where, "center", center);
  const Eigen::Index n = center.size();
  checks::shape(where, "axes", axes, n, n, "(dim x dim, dim = size of 'center')");
  checks::finite(where, "axes", axes);
  checks::size(where, "radii", radii, n, "(the size of 'center')");
  checks::finite(where, "radii", radii);
  for (Eigen::Index i = 0; i < n; ++i)
    if (radii(i) < 0) {
      std::ostringstream s;
      s << "has " << radii(i) << " at index " << i << ", expected radii >= 0";
      checks::fail(where, "radii", s.str());
    }
  const double error = (axes.transpose() * axes - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff();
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
  return Ellipsoid(center, axes, radii);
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
