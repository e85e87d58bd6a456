// smooth_maximum: a concave quadratic's maximum inside the box and on its boundary (closed form,
// the KKT point), an active inequality constraint (the maximum on a circle), a fixed variable, a
// point that cannot be evaluated (Ipopt steps back), and bad input named.
#include "capkit/capacity/algorithms/smooth_maximum.hpp"

#include <gtest/gtest.h>

#include "capkit/capacity/errors.hpp"
#include "error_message.hpp"

namespace capkit {
namespace {

// f(x) = −½ (x − a)ᵀ (x − a), its maximum the point of the box nearest a.
SmoothMaximumProblem quadratic(const Eigen::Vector3d& a, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  SmoothMaximumProblem p;
  p.lo = lo;
  p.hi = hi;
  p.f = [a](const Eigen::VectorXd& x, double& v) {
    v = -0.5 * (x - a).squaredNorm();
    return true;
  };
  p.gradient = [a](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g = -(x - a);
    return true;
  };
  return p;
}

TEST(SmoothMaximum, TheNearestPointOfTheBoxToTheCentre) {
  const Eigen::Vector3d lo(-1, -1, -1), hi(1, 1, 1);
  for (const Eigen::Vector3d& a : {Eigen::Vector3d(0.2, -0.3, 0.5), Eigen::Vector3d(3, -0.3, -2)}) {
    const SmoothMaximum m = smooth_maximum(quadratic(a, lo, hi), Eigen::Vector3d::Zero());
    ASSERT_TRUE(m.converged) << m.status;
    EXPECT_LT((m.x - a.cwiseMax(lo).cwiseMin(hi)).norm(), 1e-6) << m.x.transpose();
    EXPECT_NEAR(m.value, -0.5 * (a - a.cwiseMax(lo).cwiseMin(hi)).squaredNorm(), 1e-6);
  }
}

TEST(SmoothMaximum, AnActiveConstraintAndAFixedVariable) {
  // max x0 + x1 on the disc x0² + x1² ≤ 1 (c = 1 − |x|² ≥ 0): (1, 1)/√2; x2 fixed at 0.3.
  SmoothMaximumProblem p;
  p.lo = Eigen::Vector3d(-5, -5, 0.3);
  p.hi = Eigen::Vector3d(5, 5, 0.3);
  p.f = [](const Eigen::VectorXd& x, double& v) { return v = x(0) + x(1) - x(2) * x(2), true; };
  p.gradient = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) { return g = Eigen::Vector3d(1, 1, -2 * x(2)), true; };
  p.constraints = 1;
  p.c = [](const Eigen::VectorXd& x, Eigen::VectorXd& c) { return c = Eigen::VectorXd::Constant(1, 1 - x.head<2>().squaredNorm()), true; };
  p.c_jacobian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& J) {
    J = Eigen::MatrixXd::Zero(1, 3);
    J(0, 0) = -2 * x(0), J(0, 1) = -2 * x(1);
    return true;
  };
  const SmoothMaximum m = smooth_maximum(p, Eigen::Vector3d(0.1, -0.2, 0.3));
  ASSERT_TRUE(m.converged) << m.status;
  EXPECT_NEAR(m.x(0), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(m.x(1), std::sqrt(0.5), 1e-6);
  EXPECT_EQ(m.x(2), 0.3);
  EXPECT_NEAR(m.value, std::sqrt(2.0) - 0.09, 1e-6);
}

TEST(SmoothMaximum, APointThatCannotBeEvaluatedMakesItStepBack) {
  // f = log(x0) + log(1 − x0) − x1², undefined for x0 ≤ 0 or ≥ 1 (box [-1, 2]): its maximum (0.5, 0).
  SmoothMaximumProblem p;
  p.lo = Eigen::Vector2d(-1, -1);
  p.hi = Eigen::Vector2d(2, 1);
  p.f = [](const Eigen::VectorXd& x, double& v) {
    if (x(0) <= 0 || x(0) >= 1) return false;
    v = std::log(x(0)) + std::log(1 - x(0)) - x(1) * x(1);
    return true;
  };
  p.gradient = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    if (x(0) <= 0 || x(0) >= 1) return false;
    g = Eigen::Vector2d(1 / x(0) - 1 / (1 - x(0)), -2 * x(1));
    return true;
  };
  const SmoothMaximum m = smooth_maximum(p, Eigen::Vector2d(0.9, 0.5));
  ASSERT_TRUE(m.converged) << m.status;
  EXPECT_NEAR(m.x(0), 0.5, 1e-5);
  EXPECT_NEAR(m.x(1), 0.0, 1e-5);
  EXPECT_THROW((void)smooth_maximum(p, Eigen::Vector2d(1.5, 0)), SolverError);  // not at the start
}

TEST(SmoothMaximum, BadInputIsNamed) {
  const SmoothMaximumProblem good = quadratic(Eigen::Vector3d::Zero(), -Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones());
  SmoothMaximumProblem p = good;
  p.lo(1) = 2;
  capkit::testing::expect_message<InvalidArgument>([&] { (void)smooth_maximum(p, Eigen::Vector3d::Zero()); },
                                                   "smooth_maximum: argument 'problem.hi' is 1 at index 1, below 'problem.lo' = 2");
  p = good;
  p.f = nullptr;
  capkit::testing::expect_message<InvalidArgument>([&] { (void)smooth_maximum(p, Eigen::Vector3d::Zero()); },
                                                   "smooth_maximum: argument 'problem.f' is empty");
  p = good;
  p.constraints = 1;
  capkit::testing::expect_message<InvalidArgument>([&] { (void)smooth_maximum(p, Eigen::Vector3d::Zero()); },
                                                   "smooth_maximum: argument 'problem.c'");
  capkit::testing::expect_message<InvalidArgument>([&] { (void)smooth_maximum(good, Eigen::Vector2d::Zero()); },
                                                   "smooth_maximum: argument 'start' has size 2");
  capkit::testing::expect_message<InvalidArgument>(
      [&] { (void)smooth_maximum(good, Eigen::Vector3d(0, std::nan(""), 0)); }, "smooth_maximum: argument 'start'");
}

}  // namespace
}  // namespace capkit
