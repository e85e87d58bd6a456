// Every metric that takes a joint-space inertia M checks it by the one check, checks::inertia:
// each rejects a non-symmetric and an indefinite M with the same message, and accepts a
// symmetric positive definite one.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/metrics/human_metrics.hpp"
#include "capkit/capacity/metrics/human_metrics_ichm.hpp"
#include "capkit/capacity/metrics/reachable_space.hpp"
#include "capkit/capacity/metrics/robot_metrics.hpp"
#include "error_message.hpp"
#include "random_matrix.hpp"

namespace capkit {
namespace {

using testing::message_of;

// A metric of a 3 × 4 Jacobian with the inertia M (4 × 4), its other inputs fixed and valid.
struct Metric {
  std::string where;
  std::function<void(const Eigen::MatrixXd& M)> compute;
};

std::vector<Metric> metrics_taking_an_inertia() {
  std::mt19937 rng(3);
  const Eigen::MatrixXd J = testing::random_matrix(rng, 3, 4), N = testing::random_matrix(rng, 4, 6);
  const Eigen::VectorXd t_max = Eigen::VectorXd::Constant(4, 2.0), t_min = -t_max;
  const Eigen::VectorXd F_max = Eigen::VectorXd::Ones(6), F_min = Eigen::VectorXd::Zero(6);
  metrics::robot::ReachableSpaceProblem reachable;
  reachable.J = J;
  reachable.horizon = 0.2;
  reachable.t_min = t_min;
  reachable.t_max = t_max;
  return {
      {"acceleration_polytope",
       [=](const Eigen::MatrixXd& M) { (void)metrics::robot::acceleration_polytope(J, M, t_min, t_max); }},
      {"acceleration_ellipsoid",
       [=](const Eigen::MatrixXd& M) { (void)metrics::robot::acceleration_ellipsoid(J, M, t_max); }},
      {"acceleration_polytope",
       [=](const Eigen::MatrixXd& M) {
         (void)metrics::human::acceleration_polytope(J, N, M, F_min, F_max);
       }},
      {"acceleration_polytope_ichm",
       [=](const Eigen::MatrixXd& M) {
         (void)metrics::human::acceleration_polytope_ichm(J, N, M, F_min, F_max, Eigen::VectorXd());
       }},
      {"acceleration_ellipsoid",
       [=](const Eigen::MatrixXd& M) { (void)metrics::human::acceleration_ellipsoid(J, N, M, F_max); }},
      {"reachable_space_approximation",
       [=](const Eigen::MatrixXd& M) {
         metrics::robot::ReachableSpaceProblem p = reachable;
         p.M = M;
         (void)metrics::robot::reachable_space_approximation(p);
       }},
  };
}

TEST(MetricChecks, EveryMetricTakingAnInertiaRejectsANonSymmetricOrIndefiniteOne) {
  std::mt19937 rng(5);
  const Eigen::MatrixXd R = testing::random_matrix(rng, 4, 4);
  const Eigen::MatrixXd M = R * R.transpose() + 0.1 * Eigen::MatrixXd::Identity(4, 4);
  Eigen::MatrixXd skewed = M;
  skewed(2, 0) += 0.5;
  const Eigen::MatrixXd indefinite = Eigen::Vector4d(1, 2, -1, 3).asDiagonal();
  Eigen::MatrixXd singular = M;  // symmetric positive semi-definite, rank 3
  singular.row(3) = singular.row(2);
  singular.col(3) = singular.col(2);
  std::ostringstream not_symmetric;
  not_symmetric << "argument 'M' is not symmetric (M(0, 2) = " << skewed(0, 2)
                << ", M(2, 0) = " << skewed(2, 0)
                << "), expected a symmetric positive definite inertia";
  for (const Metric& metric : metrics_taking_an_inertia()) {
    SCOPED_TRACE(metric.where);
    EXPECT_EQ(message_of([&] { metric.compute(M); }), "(no exception)");
    EXPECT_EQ(message_of([&] { metric.compute(skewed); }),
              metric.where + ": " + not_symmetric.str());
    EXPECT_EQ(message_of([&] { metric.compute(indefinite); }),
              metric.where + ": argument 'M' is not positive definite (eigenvalues from -1 to 3), "
                             "expected a symmetric positive definite inertia");
    EXPECT_EQ(message_of([&] { metric.compute(singular); }).rfind(
                  metric.where + ": argument 'M' is not positive definite (eigenvalues from ", 0),
              0u);
    EXPECT_EQ(message_of([&] { metric.compute(Eigen::MatrixXd::Identity(3, 3)); }),
              metric.where + ": argument 'M' is 3x3, expected 4x4 (the joint-space inertia, n x n)");
  }
}

}  // namespace
}  // namespace capkit
