// Reachable space over a horizon (ICHM): against a direct LP on the torques (pycapacity's own
// formulation, with τ as the variable), the bench-case references, and input errors.
#include "capkit/capacity/metrics/reachable_space.hpp"

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/algorithms/support_check.hpp"
#include "algorithms/ichm_test_util.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

namespace capkit::metrics::robot {
namespace {

using capkit::testing::json_matrix;
using capkit::testing::json_vector;
using capkit::testing::message_of;
using capkit::testing::random_matrix;
using capkit::testing::random_reachable_problem;

// pycapacity's formulation: y = τ in its box, Δx = J M⁻¹ τ h²/2, velocity/position limits as
// inequality rows on τ — solved by CLP on the original variables, independent of our Δq form.
IchmProblem pycapacity_form(const ReachableSpaceProblem& p) {
  const Eigen::Index n = p.J.cols();
  const double h = p.horizon;
  const Eigen::MatrixXd Minv = p.M.inverse();
  IchmProblem q;
  q.A = Eigen::MatrixXd::Identity(p.J.rows(), p.J.rows());
  q.B = p.J * Minv * (h * h / 2);
  q.y_min = p.t_min - (p.t_bias.size() ? p.t_bias : Eigen::VectorXd::Zero(n));
  q.y_max = p.t_max - (p.t_bias.size() ? p.t_bias : Eigen::VectorXd::Zero(n));
  q.G_in.resize(4 * n + p.A_x.rows(), n);
  q.h_in.resize(q.G_in.rows());
  q.G_in << Minv * h, -Minv * h, Minv * (h * h / 2), -Minv * (h * h / 2),
      p.A_x.rows() ? Eigen::MatrixXd(p.A_x * p.J * Minv * (h * h / 2)) : Eigen::MatrixXd(0, n);
  q.h_in << p.dq_max, -p.dq_min, p.q_max - p.q0, -(p.q_min - p.q0),
      p.A_x.rows() ? Eigen::VectorXd(p.b_x - p.A_x * (p.x0.size() ? p.x0 : Eigen::VectorXd::Zero(3)))
                   : Eigen::VectorXd(0);
  return q;
}

TEST(ReachableSpace, FacetGapsAgainstPycapacityFormulation) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 3; ++trial) {
    ReachableSpaceProblem p = random_reachable_problem(rng, 5);
    if (trial == 1) p.t_bias = 0.3 * p.t_max.cwiseProduct(random_matrix(5, 1, rng));
    if (trial == 2) {  // a Cartesian wall x ≤ x0 + small
      p.x0 = Eigen::Vector3d(0.4, 0.1, 0.3);
      p.A_x = Eigen::RowVector3d(1, 0, 0);
      p.b_x = Eigen::VectorXd::Constant(1, 0.4 + 0.001);
    }
    const CapacityPolytope<IchmReport> r = reachable_space_approximation(p, IchmOptions{1e-4});
    ASSERT_TRUE(r.report.converged) << r.report.summary();
    // Facet gaps recomputed with τ as the variable (pycapacity's LP); x0 shifts the set.
    const IchmProblem q = pycapacity_form(p);
    testing::OriginalLp lp(q);
    const Eigen::VectorXd x0 = p.x0.size() ? p.x0 : Eigen::VectorXd::Zero(3);
    double worst = -1;
    for (Eigen::Index i = 0; i < r.polytope.H().rows(); ++i) {
      const Eigen::VectorXd n = r.polytope.H().row(i).transpose();
      worst = std::max(worst, lp.support(n) + n.dot(x0) - r.polytope.d()(i));
    }
    const double eps = 1e-8 * extent(r.polytope);
    EXPECT_LE(worst, 1e-4 + eps);
    EXPECT_NEAR(worst, r.report.tolerance_reached, eps);
    // Every vertex: its torque within the limits, its Δq within the joint limits, Δx = J Δq.
    for (Eigen::Index j = 0; j < r.polytope.num_vertices(); ++j) {
      const Eigen::VectorXd tau = r.inputs.joint_torques.col(j), dq = r.inputs.joint_displacements.col(j);
      EXPECT_LE((tau - p.t_max).maxCoeff(), 1e-7 * p.t_max.maxCoeff());
      EXPECT_LE((p.t_min - tau).maxCoeff(), 1e-7 * p.t_max.maxCoeff());
      EXPECT_LE((p.q0 + dq - p.q_max).maxCoeff(), 1e-9);
      EXPECT_LE((dq * 2 / p.horizon - p.dq_max).maxCoeff(), 1e-9);
      EXPECT_LT((x0 + p.J * dq - r.polytope.vertices().col(j)).norm(), 1e-12);
      if (p.A_x.rows()) {
        EXPECT_LE((p.A_x * r.polytope.vertices().col(j) - p.b_x).maxCoeff(), 1e-9);
      }
    }
  }
}

// The warm-started overload along a small motion of a random robot (J, M, x0 and q0 moving a
// little each frame): the first solve cold, the next warm, each certified against pycapacity's
// formulation by CLP; a set that fails leaves the warm start empty.
TEST(ReachableSpace, WarmStartedAlongAMotion) {
  std::mt19937 rng(22);
  ReachableSpaceProblem p = random_reachable_problem(rng, 5);
  p.horizon = 0.05;  // the torque rows bind: LPs with bases
  p.x0 = Eigen::Vector3d(0.4, 0.1, 0.3);
  const Eigen::MatrixXd dJ = 0.01 * random_matrix(3, 5, rng), R = random_matrix(5, 5, rng);
  const Eigen::MatrixXd dM = 0.01 * (R + R.transpose());
  IchmWarmStart warm;
  int from_bases = 0;
  for (int k = 0; k < 8; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const CapacityPolytope<IchmReport> r = reachable_space_approximation(p, IchmOptions{1e-4}, &warm);
    const CapacityPolytope<IchmReport> cold = reachable_space_approximation(p, IchmOptions{1e-4});
    EXPECT_EQ(r.report.start, k == 0 ? IchmStart::cold : IchmStart::warm) << r.report.start_note;
    from_bases += r.report.vertices_from_bases;
    ASSERT_TRUE(r.report.converged) << r.report.summary();
    testing::OriginalLp lp(pycapacity_form(p));
    double worst = -1;
    for (Eigen::Index i = 0; i < r.polytope.H().rows(); ++i) {
      const Eigen::VectorXd n = r.polytope.H().row(i).transpose();
      worst = std::max(worst, lp.support(n) + n.dot(p.x0) - r.polytope.d()(i));
    }
    EXPECT_LE(worst, 1e-4 + 1e-8 * extent(r.polytope));
    for (Eigen::Index j = 0; j < r.polytope.num_vertices(); ++j)
      EXPECT_LT((p.x0 + p.J * r.inputs.joint_displacements.col(j) - r.polytope.vertices().col(j)).norm(), 1e-12);
    EXPECT_LE(hausdorff_distance(r.polytope, cold.polytope), 1e-4);
    p.J += dJ;
    p.M += dM;
    p.x0 += Eigen::Vector3d(0.001, 0, 0);
    p.q0 = (p.q0.array() + 0.002).matrix();
  }
  EXPECT_GT(from_bases, 0);
  ReachableSpaceProblem outside = p;
  outside.q0(0) = 2 * outside.q_max(0);
  EXPECT_THROW(static_cast<void>(reachable_space_approximation(outside, IchmOptions{1e-4}, &warm)), EmptySet);
  EXPECT_TRUE(warm.empty()) << "a solve that throws empties the warm start";
  EXPECT_EQ(reachable_space_approximation(p, IchmOptions{1e-4}, &warm).report.start, IchmStart::cold);
}

// Over a box (torque limits so wide that the velocity and position limits imply them: the LPs are
// the box's corners, without bases), the warm start re-evaluates each previous vertex's corner on
// the moved problem instead of solving an LP for it: each frame certified by CLP on pycapacity's
// formulation as a cold solve is, within the tolerance of the cold set, and with fewer LPs.
TEST(ReachableSpace, WarmStartedOverABoxReusesTheCorners) {
  std::mt19937 rng(23);
  ReachableSpaceProblem p = random_reachable_problem(rng, 5);
  p.t_max *= 1e4;
  p.t_min *= 1e4;
  const Eigen::MatrixXd dJ = 0.01 * random_matrix(3, 5, rng);
  IchmWarmStart warm;
  for (int k = 0; k < 6; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const CapacityPolytope<IchmReport> r = reachable_space_approximation(p, IchmOptions{1e-4}, &warm);
    const CapacityPolytope<IchmReport> cold = reachable_space_approximation(p, IchmOptions{1e-4});
    ASSERT_TRUE(r.report.converged) << r.report.summary();
    EXPECT_EQ(r.report.simplex_iterations, 0);  // a box: no simplex
    EXPECT_EQ(r.report.start, k == 0 ? IchmStart::cold : IchmStart::warm) << r.report.start_note;
    if (k > 0) {
      EXPECT_GT(r.report.vertices_from_bases, 0);
      EXPECT_LT(r.report.lp_count, cold.report.lp_count);
    }
    testing::OriginalLp lp(pycapacity_form(p));
    double worst = -1;
    for (Eigen::Index i = 0; i < r.polytope.H().rows(); ++i) {
      const Eigen::VectorXd n = r.polytope.H().row(i).transpose();
      worst = std::max(worst, lp.support(n) - r.polytope.d()(i));
    }
    EXPECT_LE(worst, 1e-4 + 1e-8 * extent(r.polytope));
    for (Eigen::Index j = 0; j < r.polytope.num_vertices(); ++j) {  // a point of the set: x = J Δq
      const Eigen::VectorXd dq = r.inputs.joint_displacements.col(j);
      EXPECT_LT((p.J * dq - r.polytope.vertices().col(j)).norm(), 1e-12);
      EXPECT_LE((p.q0 + dq - p.q_max).maxCoeff(), 1e-9);
      EXPECT_LE((p.q_min - p.q0 - dq).maxCoeff(), 1e-9);
      EXPECT_LE((dq * 2 / p.horizon - p.dq_max).maxCoeff(), 1e-9);
    }
    EXPECT_LE(hausdorff_distance(r.polytope, cold.polytope), 1e-4);
    p.J += dJ;
    p.q0 = (p.q0.array() + 0.002).matrix();
  }
}

TEST(ReachableSpace, BenchCasesAgainstReference) {
  for (int index = 0; index < 3; ++index) {
    char name[64];
    std::snprintf(name, sizeof name, "bench-cases/robot_reachable_space/%03d.json", index);
    CAPKIT_SHARED_FILE_OR_SKIP(path, name);
    const nlohmann::json c = testing::load_json(path);
    ReachableSpaceProblem p = capkit::testing::reachable_problem_of_case(c);
    const double tol = c.at("options").at("tolerance");
    const CapacityPolytope<IchmReport> r = reachable_space_approximation(p, IchmOptions{tol});
    EXPECT_TRUE(r.report.converged) << r.report.summary();
    const Eigen::MatrixXd ref_V = json_matrix(c.at("reference").at("vertices"));
    const Eigen::MatrixXd ref_H = json_matrix(c.at("reference").at("H"));
    const Eigen::VectorXd ref_d = json_vector(c.at("reference").at("d"));
    const double eps = 1e-7 * extent(r.polytope);
    // Reference vertices (true points) satisfy our facets shifted by our reached tolerance; our
    // vertices satisfy the reference's facets shifted by its tolerance (it converged here).
    EXPECT_LE(((r.polytope.H() * ref_V).colwise() - r.polytope.d()).maxCoeff(),
              r.report.tolerance_reached + eps);
    EXPECT_FALSE(c.at("reference").at("hit_iteration_limit").get<bool>());
    EXPECT_LE(((ref_H * r.polytope.vertices()).colwise() - ref_d).maxCoeff(), tol + eps);
  }
}

TEST(ReachableSpace, EmptyAndBadInput) {
  std::mt19937 rng(22);
  const ReachableSpaceProblem good = random_reachable_problem(rng, 5);
  ReachableSpaceProblem outside = good;
  outside.q0(2) = 0.6;  // beyond q_max = 0.55
  EXPECT_THROW(static_cast<void>(reachable_space_approximation(outside)), EmptySet);
  EXPECT_EQ(message_of([&] { static_cast<void>(reachable_space_approximation(outside)); }),
            "reachable_space_approximation: the set is empty: q0 is outside its limits at joint 2 "
            "(q0 = 0.6, q_min = -0.55, q_max = 0.55)");
  ReachableSpaceProblem bias = good;
  bias.t_bias = 2 * good.t_max;  // the bias exceeds the torque limits: even Δq = 0 is impossible
  bias.dq_min = Eigen::VectorXd::Zero(5);  // and no motion may compensate it
  bias.dq_max = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(static_cast<void>(reachable_space_approximation(bias)), EmptySet);
  ReachableSpaceProblem bad = good;
  bad.horizon = -1;
  EXPECT_EQ(message_of([&] { static_cast<void>(reachable_space_approximation(bad)); }),
            "reachable_space_approximation: argument 'horizon' is -1, expected a finite horizon > 0 (s)");
  bad = good;
  bad.dq_max.resize(0);
  EXPECT_EQ(message_of([&] { static_cast<void>(reachable_space_approximation(bad)); }),
            "reachable_space_approximation: argument 'dq_max' is empty while 'dq_min' is given, "
            "expected both or neither");
  bad = good;
  bad.M.row(4) = bad.M.row(3);  // symmetric positive semi-definite, rank 4
  bad.M.col(4) = bad.M.col(3);
  EXPECT_EQ(message_of([&] { static_cast<void>(reachable_space_approximation(bad)); })
                .rfind("reachable_space_approximation: argument 'M' is not positive definite "
                       "(eigenvalues from ", 0),
            0u);
  bad = good;
  bad.t_max(0) = bad.t_min(0) - 1;
  EXPECT_NE(message_of([&] { static_cast<void>(reachable_space_approximation(bad)); })
                .find("reachable_space_approximation: argument 't_max'"),
            std::string::npos);
  bad = good;
  bad.J(0, 0) = std::nan("");
  EXPECT_NE(message_of([&] { static_cast<void>(reachable_space_approximation(bad)); })
                .find("reachable_space_approximation: argument 'J'"),
            std::string::npos);
}

}  // namespace
}  // namespace capkit::metrics::robot
