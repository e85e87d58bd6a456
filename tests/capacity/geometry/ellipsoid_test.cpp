#include "capkit/capacity/geometry/ellipsoid.hpp"

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/metrics/robot_metrics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>
#include "error_message.hpp"
#include "random_matrix.hpp"

namespace capkit {
namespace {

using capkit::testing::message_of;


Eigen::MatrixXd random_rotation(Eigen::Index n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(n, n);
  for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = g(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
}

Ellipsoid random_ellipsoid(Eigen::Index n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 3.0);
  Eigen::VectorXd c(n), r(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    c(i) = u(rng) - 1.5;
    r(i) = u(rng);
  }
  return Ellipsoid(c, random_rotation(n, rng), r);
}

TEST(Ellipsoid, BoundaryPointsSatisfyTheEquation) {
  std::mt19937 rng(1);
  for (Eigen::Index n = 1; n <= 6; ++n) {
    const Ellipsoid E = random_ellipsoid(n, rng);
    const Eigen::Index count = n == 1 ? 2 : 200;
    const Eigen::MatrixXd X = boundary_points(E, count);
    ASSERT_EQ(X.rows(), n);
    ASSERT_EQ(X.cols(), count);
    // (x - c)^T S^{-1} (x - c) = 1 on the boundary.
    const Eigen::MatrixXd S_inv = E.shape_matrix().inverse();
    for (Eigen::Index j = 0; j < count; ++j) {
      const Eigen::VectorXd y = X.col(j) - E.center();
      EXPECT_NEAR(y.dot(S_inv * y), 1.0, 1e-9) << "dim " << n << " point " << j;
      EXPECT_TRUE(contains(E, X.col(j)));
      EXPECT_FALSE(contains(E, E.center() + 1.001 * y));
    }
  }
}

TEST(Ellipsoid, BoundaryPointsAreDeterministic) {
  std::mt19937 rng(2);
  for (Eigen::Index n = 2; n <= 5; ++n) {
    const Ellipsoid E = random_ellipsoid(n, rng);
    EXPECT_EQ(boundary_points(E, 50), boundary_points(E, 50));
  }
}

TEST(Ellipsoid, SupportMatchesClosedFormAndSamples) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (Eigen::Index n = 2; n <= 3; ++n) {
    const Ellipsoid E = random_ellipsoid(n, rng);
    const Eigen::MatrixXd X = boundary_points(E, 20000);
    for (int k = 0; k < 20; ++k) {
      Eigen::VectorXd c(n);
      for (Eigen::Index i = 0; i < n; ++i) c(i) = g(rng);
      // Closed form: h(c) = c^T center + sqrt(c^T S c).
      const double h = support(E, c);
      EXPECT_NEAR(h, c.dot(E.center()) + std::sqrt(c.dot(E.shape_matrix() * c)), 1e-12 * (1 + std::abs(h)));
      const double sampled = (c.transpose() * X).maxCoeff();
      EXPECT_LE(sampled, h + 1e-12);
      EXPECT_GE(sampled, h - 1e-2 * c.norm());  // dense samples come close to the maximum
      const Eigen::VectorXd p = support_point(E, c);
      EXPECT_NEAR(c.dot(p), h, 1e-12 * (1 + std::abs(h)));
      EXPECT_TRUE(contains(E, p));
    }
  }
}

TEST(Ellipsoid, DegenerateRadiiGiveAFlatSet) {
  const Eigen::Vector3d c(1, 2, 3);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const Ellipsoid E(c, R, Eigen::Vector3d(2, 1, 0));
  EXPECT_TRUE(contains(E, c + 1.9 * R.col(0)));
  EXPECT_FALSE(contains(E, c + 0.01 * R.col(2)));  // off the plane of the flat ellipse
  EXPECT_NEAR(support(E, R.col(2)), c.dot(R.col(2)), 1e-14);
  const Eigen::MatrixXd X = boundary_points(E, 100);
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    EXPECT_NEAR(R.col(2).dot(X.col(j) - c), 0.0, 1e-12);
    EXPECT_TRUE(contains(E, X.col(j)));
  }
  const Ellipsoid point(c, R, Eigen::Vector3d::Zero());
  EXPECT_TRUE(contains(point, c));
  EXPECT_FALSE(contains(point, c + Eigen::Vector3d(0, 0, 1e-3)));
  EXPECT_EQ(support_point(point, Eigen::Vector3d(1, 0, 0)), Eigen::VectorXd(c));
}

// An Ellipsoid keeps c, R and r in one block, inside the object up to dimension 6 and on the heap
// beyond: for dimensions 1 to 9, its views show what the constructor took; a copy (constructed or
// assigned, into an ellipsoid of the same, a smaller or a larger dimension, or itself) equals its
// source and is independent of it (the source overwritten in place, the copy keeps its numbers); a
// move gives the same numbers and leaves the source of dimension 0.
TEST(Ellipsoid, CopiesAreIndependentValuesAtEveryStorage) {
  std::mt19937 rng(9);
  const auto same = [](const Ellipsoid& a, const Eigen::VectorXd& c, const Eigen::MatrixXd& R, const Eigen::VectorXd& r) {
    return a.dim() == c.size() && a.center() == c && a.axes() == R && a.radii() == r;
  };
  const auto inside = [](const Ellipsoid& E, const double* p) {  // p within the object's own bytes
    const auto* begin = reinterpret_cast<const char*>(&E);
    const auto* q = reinterpret_cast<const char*>(p);
    return q >= begin && q < begin + sizeof(Ellipsoid);
  };
  for (Eigen::Index n = 1; n <= 9; ++n) {
    SCOPED_TRACE(::testing::Message() << "dim " << n);
    const Ellipsoid E = random_ellipsoid(n, rng);
    const Eigen::VectorXd c = E.center(), r = E.radii();
    const Eigen::MatrixXd R = E.axes();
    EXPECT_EQ(inside(E, E.center().data()), n <= 6);
    EXPECT_EQ(inside(E, E.radii().data()), n <= 6);
    Ellipsoid copy = E;
    EXPECT_TRUE(same(copy, c, R, r));
    EXPECT_NE(copy.axes().data(), E.axes().data());
    // written in place (a 7-joint velocity ellipsoid of n rows), the copy keeps its numbers
    Eigen::MatrixXd J(n, 7);
    for (Eigen::Index i = 0; i < J.size(); ++i) J(i) = std::normal_distribution<double>()(rng);
    metrics::robot::velocity_ellipsoid(J, Eigen::VectorXd::Ones(7), copy);
    EXPECT_TRUE(same(E, c, R, r));
    EXPECT_FALSE(same(copy, c, R, r));
    const Ellipsoid written = copy;
    for (const Eigen::Index m : {Eigen::Index(1), n, Eigen::Index(8)}) {  // assigned over another dimension
      Ellipsoid other = random_ellipsoid(m, rng);
      other = E;
      EXPECT_TRUE(same(other, c, R, r)) << "over dim " << m;
      other = written;
      EXPECT_TRUE(same(E, c, R, r)) << "over dim " << m;
      EXPECT_TRUE(same(other, written.center(), written.axes(), written.radii())) << "over dim " << m;
      const Ellipsoid& alias = other;
      other = alias;  // self-assignment
      EXPECT_TRUE(same(other, written.center(), written.axes(), written.radii())) << "over dim " << m;
    }
    Ellipsoid moved = std::move(copy);
    EXPECT_TRUE(same(moved, written.center(), written.axes(), written.radii()));
    EXPECT_EQ(copy.dim(), 0);  // NOLINT(bugprone-use-after-move): the documented moved-from state
    Ellipsoid target = random_ellipsoid(n == 1 ? 8 : 1, rng);
    target = std::move(moved);
    EXPECT_TRUE(same(target, written.center(), written.axes(), written.radii()));
    EXPECT_EQ(moved.dim(), 0);  // NOLINT(bugprone-use-after-move)
    copy = E;  // a moved-from ellipsoid takes a value again
    EXPECT_TRUE(same(copy, c, R, r));
  }
}

TEST(Ellipsoid, FromShapeMatrixRecoversRadiiAndAxes) {
  std::mt19937 rng(4);
  const Ellipsoid E = random_ellipsoid(4, rng);
  const Ellipsoid F = Ellipsoid::from_shape_matrix(E.center(), E.shape_matrix());
  EXPECT_TRUE(F.shape_matrix().isApprox(E.shape_matrix(), 1e-12));
  for (Eigen::Index i = 0; i + 1 < F.dim(); ++i) EXPECT_GE(F.radii()(i), F.radii()(i + 1));
  Eigen::VectorXd sorted = E.radii();
  std::sort(sorted.data(), sorted.data() + sorted.size(), std::greater<double>());
  EXPECT_TRUE(F.radii().isApprox(sorted, 1e-12));
  // A rank-deficient J J^T (a velocity ellipsoid at a singularity) gives a zero radius.
  Eigen::MatrixXd J(3, 2);
  J << 1, 0, 0, 1, 1, 1;
  const Ellipsoid flat = Ellipsoid::from_shape_matrix(Eigen::Vector3d::Zero(), J * J.transpose());
  EXPECT_NEAR(flat.radii()(2), 0.0, 1e-7);
}

// The ellipsoids {A u | ‖u‖ <= 1} of the metrics take a fixed-size path for 1-, 2- and 3-row A
// (one-sided Jacobi from the eigenvectors of A Aᵀ, ellipsoid.cpp) and Eigen's JacobiSVD otherwise.
// On random J with 1 to 3 rows and 1 to 9 columns (fewer columns than rows: zero radii), scaled by
// 1e-9 … 1e9, full rank or rank-deficient, the fixed path's velocity ellipsoid of J (limits 1, so
// A = J) equals the JacobiSVD of J: the radii to 1e-13 of the largest, each separated axis up to its
// sign; a rank-deficient J keeps a zero radius (~1e-16, where the eigenvalues of J Jᵀ alone would
// give ~1e-8) and so an unbounded force ellipsoid.
TEST(Ellipsoid, FixedSizePathEqualsTheGeneralSvd) {
  std::mt19937 rng(12);
  for (Eigen::Index dim = 1; dim <= 3; ++dim)
    for (Eigen::Index k = 1; k <= 9; ++k)
      for (const double scale : {1e-9, 1.0, 1e9})
        for (const bool deficient : {false, true}) {
          if (deficient && (dim == 1 || k < dim)) continue;
          Eigen::MatrixXd J = scale * testing::random_matrix(rng, dim, k);
          if (deficient) J.row(dim - 1) = 0.5 * J.row(0) - 2 * J.row(dim - 2);
          SCOPED_TRACE(::testing::Message() << dim << " x " << k << ", scale " << scale
                                            << (deficient ? ", rank-deficient" : ""));
          const Ellipsoid E = metrics::robot::velocity_ellipsoid(J, Eigen::VectorXd::Ones(k));
          const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU);
          Eigen::VectorXd sigma = Eigen::VectorXd::Zero(dim);
          sigma.head(svd.singularValues().size()) = svd.singularValues();
          const double largest = sigma(0);
          EXPECT_LE((E.radii() - sigma).cwiseAbs().maxCoeff(), 1e-13 * largest)
              << E.radii().transpose() << " vs " << sigma.transpose();
          for (Eigen::Index i = 0; i < dim; ++i) {
            bool separated = sigma(i) > 1e-6 * largest;
            for (Eigen::Index j = 0; j < dim; ++j)
              if (j != i && std::abs(sigma(i) - sigma(j)) < 1e-3 * largest) separated = false;
            if (separated) {
              EXPECT_NEAR(std::abs(E.axes().col(i).dot(svd.matrixU().col(i))), 1.0, 1e-10) << "axis " << i;
            }
          }
          if (deficient) {
            EXPECT_LE(E.radii()(dim - 1), 1e-14 * largest);
            EXPECT_THROW((void)metrics::robot::force_ellipsoid(J, Eigen::VectorXd::Ones(k)), UnboundedSet);
          }
        }
}

// The fixed path's accuracy where computeDirect alone is weak. A = Q diag(σ) H / 2 with Q =
// [[1,2,2],[2,1,-2],[2,-2,1]] (Q Qᵀ = 9 I) and H / 2 a 3 × 4 block of a Hadamard matrix (orthonormal
// rows of ±1/2): with σ of few significant bits every entry of A is exact, so its singular values
// are exactly 3σ — the oracle. σ nearly repeated (computeDirect's eigenvectors are then orthogonal
// only to ~1e-9), repeated, and spread over 1e12: every radius within 1e-14 of the largest of 3σ,
// the axes orthonormal to 1e-14 (RᵀR = I), the shape matrix R diag(r²) Rᵀ equal to A Aᵀ to 1e-14
// of its norm, and the support h(u) = ‖Aᵀ u‖ (the definition, sqrt(uᵀ A Aᵀ u)) in random directions
// u to 1e-14; the 2-D block (Q2 = [[1,2],[2,-1]]) likewise. The second half: random A = U diag(σ) Vᵀ
// of condition 1e3 … 1e12 or with σ repeated to 1e-6 … 1e-12, against the iterative solver
// (JacobiSVD) to 1e-13, the axes orthonormal to 1e-14 (without the repair of computeDirect's
// eigenvectors: ~1e-9 at nearly repeated σ).
TEST(Ellipsoid, FixedSizePathIsAccurateAtRepeatedAndSpreadRadii) {
  const Eigen::Matrix3d Q = (Eigen::Matrix3d() << 1, 2, 2, 2, 1, -2, 2, -2, 1).finished();
  const Eigen::Matrix<double, 3, 4> H =
      0.5 * (Eigen::Matrix<double, 3, 4>() << 1, 1, 1, 1, 1, -1, 1, -1, 1, 1, -1, -1).finished();
  const double t = std::ldexp(1.0, -30), tiny = std::ldexp(1.0, -40);
  std::mt19937 rng(31);
  std::normal_distribution<double> g;
  const auto check = [&](const Eigen::MatrixXd& A, const Eigen::VectorXd& expected) {
    const Ellipsoid E = metrics::robot::velocity_ellipsoid(A, Eigen::VectorXd::Ones(A.cols()));
    const Eigen::Index n = A.rows();
    const double largest = expected.maxCoeff();
    Eigen::VectorXd sorted = expected;
    std::sort(sorted.data(), sorted.data() + n, std::greater<>());
    EXPECT_LE((E.radii() - sorted).cwiseAbs().maxCoeff(), 1e-14 * largest)
        << E.radii().transpose() << " vs " << sorted.transpose();
    EXPECT_LE((E.axes().transpose() * E.axes() - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-14);
    const Eigen::MatrixXd S = A * A.transpose();
    EXPECT_LE((E.shape_matrix() - S).cwiseAbs().maxCoeff(), 1e-14 * S.cwiseAbs().maxCoeff());
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd u(n);
      for (Eigen::Index i = 0; i < n; ++i) u(i) = g(rng);
      u.normalize();
      EXPECT_NEAR(support(E, u), (A.transpose() * u).norm(), 1e-14 * largest);
    }
  };
  for (const Eigen::Vector3d& sigma : {Eigen::Vector3d(1, 1 + t, 2), Eigen::Vector3d(1, 1 + t, 1 + 2 * t),
                                      Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 1, 1), Eigen::Vector3d(1, 1, 0.5),
                                      Eigen::Vector3d(1, t, tiny), Eigen::Vector3d(1, 1, tiny)}) {
    SCOPED_TRACE(::testing::Message() << "sigma " << sigma.transpose());
    check(Q * sigma.asDiagonal() * H, 3 * sigma);
    const Eigen::Matrix2d Q2 = (Eigen::Matrix2d() << 1, 2, 2, -1).finished();  // Q2 Q2ᵀ = 5 I
    const Eigen::Vector2d s2 = sigma.head<2>();
    check(Q2 * s2.asDiagonal() * H.topRows<2>(), std::sqrt(5.0) * s2);
  }
  std::vector<Eigen::VectorXd> spreads;  // condition 1e3 … 1e12, and nearly repeated σ
  for (const double condition : {1e3, 1e6, 1e9, 1e12})
    for (const Eigen::Index dim : {2, 3})
      spreads.push_back(Eigen::VectorXd::LinSpaced(dim, 0, 1).unaryExpr([&](double x) { return std::pow(condition, -x); }));
  for (const double gap : {1e-6, 1e-9, 1e-12}) {
    spreads.push_back(Eigen::Vector3d(1, 1 - gap, 0.3));
    spreads.push_back(Eigen::Vector3d(1, 1 - gap, 1 - 2 * gap));
    spreads.push_back(Eigen::Vector2d(1, 1 - gap));
  }
  for (const Eigen::VectorXd& sigma : spreads)
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Index dim = sigma.size();
      SCOPED_TRACE(::testing::Message() << dim << " x 7, sigma " << sigma.transpose());
      const Eigen::MatrixXd A = random_rotation(dim, rng) * sigma.asDiagonal() *
                                random_rotation(7, rng).topRows(dim);
      const Eigen::VectorXd oracle = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
      const Ellipsoid E = metrics::robot::velocity_ellipsoid(A, Eigen::VectorXd::Ones(7));
      EXPECT_LE((E.radii() - oracle).cwiseAbs().maxCoeff(), 1e-13 * oracle(0))
          << E.radii().transpose() << " vs " << oracle.transpose();
      EXPECT_LE((E.axes().transpose() * E.axes() - Eigen::MatrixXd::Identity(dim, dim)).cwiseAbs().maxCoeff(), 1e-14);
    }
}

TEST(Ellipsoid, ErrorsNameTheArgument) {
  const Eigen::Vector3d c(0, 0, 0);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  EXPECT_EQ(message_of([&] { Ellipsoid(c, I, Eigen::Vector3d(1, -1, 1)); }),
            "Ellipsoid: argument 'radii' has -1 at index 1, expected radii >= 0");
  EXPECT_EQ(message_of([&] { Ellipsoid(c, 2 * I, Eigen::Vector3d(1, 1, 1)); }),
            "Ellipsoid: argument 'axes' is not orthonormal (max |R^T R - I| = 3), expected unit "
            "orthogonal columns");
  EXPECT_EQ(message_of([&] { Ellipsoid(c, Eigen::Matrix2d::Identity(), Eigen::Vector3d(1, 1, 1)); }),
            "Ellipsoid: argument 'axes' is 2x2, expected 3x3 (dim x dim, dim = size of 'center')");
  EXPECT_EQ(message_of([&] { Ellipsoid(c, I, Eigen::Vector2d(1, 1)); }),
            "Ellipsoid: argument 'radii' has size 2, expected 3 (the size of 'center')");
  EXPECT_EQ(message_of([&] { Ellipsoid(Eigen::VectorXd(0), Eigen::MatrixXd(0, 0), Eigen::VectorXd(0)); }),
            "Ellipsoid: argument 'center' is empty, expected dimension >= 1");
  Eigen::Vector3d nan_c(0, std::numeric_limits<double>::quiet_NaN(), 0);
  EXPECT_EQ(message_of([&] { Ellipsoid(nan_c, I, Eigen::Vector3d(1, 1, 1)); }),
            "Ellipsoid: argument 'center' has a non-finite entry nan at (1, 0), expected finite numbers");
  Eigen::Matrix3d S = I;
  S(0, 1) = 0.5;
  EXPECT_EQ(message_of([&] { (void)Ellipsoid::from_shape_matrix(c, S); }),
            "Ellipsoid::from_shape_matrix: argument 'S' is not symmetric (max |S - S^T| = 0.5)");
  EXPECT_EQ(message_of([&] { (void)Ellipsoid::from_shape_matrix(c, -I); }),
            "Ellipsoid::from_shape_matrix: argument 'S' has eigenvalue -1, expected positive "
            "semi-definite");
  const Ellipsoid E(c, I, Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(message_of([&] { (void)support(E, Eigen::Vector2d(1, 0)); }),
            "support: argument 'c' has size 2, expected 3 (the dimension of the ellipsoid)");
  EXPECT_EQ(message_of([&] { (void)contains(E, c, -1); }),
            "contains: argument 'tolerance' is -1, expected a finite number >= 0");
  EXPECT_EQ(message_of([&] { (void)boundary_points(E, 0); }),
            "boundary_points: argument 'count' is 0, expected count >= 1");
  const Ellipsoid segment(Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Ones(1));
  EXPECT_EQ(message_of([&] { (void)boundary_points(segment, 3); }),
            "boundary_points: argument 'count' is 3, expected 2 in 1-D (the two ends)");
}

}  // namespace
}  // namespace capkit
