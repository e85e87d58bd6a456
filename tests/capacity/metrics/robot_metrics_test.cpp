#include "capkit/capacity/metrics/robot_metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>

#include <Eigen/Dense>
#include <random>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "capkit/capacity/lp/linear_program.hpp"
#include "algorithms/zonotope_oracles.hpp"
#include "geometry/polytope_test_util.hpp"
#include "random_matrix.hpp"
#include "error_message.hpp"

namespace capkit::metrics::robot {
namespace {

using capkit::testing::random_matrix;
using capkit::testing::message_of;

Eigen::MatrixXd random_inertia(std::mt19937& rng, Eigen::Index n) {
  const Eigen::MatrixXd A = random_matrix(rng, n, n);
  return A * A.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
}
Eigen::VectorXd random_direction(std::mt19937& rng, Eigen::Index n) {
  std::normal_distribution<double> g;
  Eigen::VectorXd u(n);
  for (auto& x : u) x = g(rng);
  return u.normalized();
}

/// max cᵀf over {f | lo <= A f <= hi} by CLP, the oracle on the original constraints.
double lp_support(const Eigen::MatrixXd& A, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                  const Eigen::VectorXd& c) {
  const Eigen::Index m = A.cols();
  ClpSolver clp(LinearProgram(A, lo, hi, Eigen::VectorXd::Constant(m, -INFINITY),
                              Eigen::VectorXd::Constant(m, INFINITY)));
  const LpResult r = clp.maximize(c);
  EXPECT_EQ(r.status, LpStatus::optimal);
  return r.objective;
}

TEST(RobotMetrics, VelocityAndAccelerationPolytopesAreTheMappedBoxes) {
  std::mt19937 rng(1);
  const Eigen::MatrixXd J = random_matrix(rng, 3, 7), M = random_inertia(rng, 7);
  const Eigen::VectorXd lo = -Eigen::VectorXd::LinSpaced(7, 1, 2), hi = Eigen::VectorXd::LinSpaced(7, 2, 1);
  const Eigen::VectorXd bias = 0.3 * Eigen::VectorXd::LinSpaced(7, -1, 1);
  const CapacityPolytope<HpsmReport> v = velocity_polytope(J, lo, hi);
  const CapacityPolytope<HpsmReport> a = acceleration_polytope(J, M, lo, hi, bias);
  const Eigen::MatrixXd JMinv = J * M.inverse();
  for (int t = 0; t < 100; ++t) {
    const Eigen::VectorXd u = random_direction(rng, 3);
    EXPECT_NEAR(support(v.polytope, u), testing::zonotope_support(J, lo, hi, u), 1e-12);
    EXPECT_NEAR(support(a.polytope, u), testing::zonotope_support(JMinv, lo - bias, hi + -bias, u), 1e-10);
  }
  // the joint values at each vertex produce it and respect the limits (torques include the bias)
  EXPECT_LE((J * v.inputs.joint_velocities - v.polytope.vertices()).norm(), 1e-12 * v.inputs.joint_velocities.cols());
  EXPECT_LE((JMinv * (a.inputs.joint_torques.colwise() - bias) - a.polytope.vertices()).norm(), 1e-9);
  EXPECT_GE((a.inputs.joint_torques.colwise() - lo).minCoeff(), -1e-12);
  EXPECT_GE(((-a.inputs.joint_torques).colwise() + hi).minCoeff(), -1e-12);
  testing::expect_closed_outward_mesh(a.polytope);
}

TEST(RobotMetrics, RankDeficientJacobianGivesAFlatVelocityPolygon) {
  // a planar arm in 3-D: the z row is zero
  Eigen::MatrixXd J(3, 3);
  J << 1, 0.5, 0.2, 0.3, 1, -0.4, 0, 0, 0;
  const CapacityPolytope<HpsmReport> v = velocity_polytope(J, -Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones());
  EXPECT_EQ(v.polytope.affine_dim(), 2);
  EXPECT_EQ(v.polytope.num_vertices(), 6);
  EXPECT_LE(v.polytope.vertices().row(2).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(message_of<UnboundedSet>([&] { (void)force_polytope(J, -Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones()); }),
            "force_polytope: the force set is unbounded: argument 'J' has rank < 3 (its rows), so a "
            "force in its left null space costs no joint torque");
}

TEST(RobotMetrics, ForcePolytopeEqualsTheLpOnTheTorqueLimits) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::MatrixXd J = random_matrix(rng, 3, 7);
    const Eigen::VectorXd lo = -Eigen::VectorXd::LinSpaced(7, 1, 3), hi = Eigen::VectorXd::LinSpaced(7, 3, 1);
    const Eigen::VectorXd bias = 0.4 * random_direction(rng, 7);
    const CapacityPolytope<Vepoli2Report> f = force_polytope(J, lo, hi, bias);
    testing::expect_same_point_sets(f.polytope.vertices(),
                                    testing::section_vertices_brute_force(J.transpose(), lo - bias, hi - bias),
                                    1e-9);
    for (int t = 0; t < 30; ++t) {
      const Eigen::VectorXd c = random_direction(rng, 3);
      EXPECT_NEAR(support(f.polytope, c), lp_support(J.transpose(), lo - bias, hi - bias, c), 1e-8);
    }
    EXPECT_LE((J.transpose() * f.polytope.vertices() - (f.inputs.joint_torques.colwise() - bias)).norm(), 1e-10);
    testing::expect_closed_outward_mesh(f.polytope);
  }
}

TEST(RobotMetrics, GravityBiasLeavesLessForceUpwardsThanDownwards) {
  // one link of length l, horizontal: the upward hand force f needs τ = l f + g, g = m·9.81·l/2
  const double l = 0.8, m = 3, g = m * 9.81 * l / 2, tau = 20;
  const Eigen::MatrixXd J = Eigen::MatrixXd::Constant(1, 1, l);
  const CapacityPolytope<Vepoli2Report> f =
      force_polytope(J, Eigen::VectorXd::Constant(1, -tau), Eigen::VectorXd::Constant(1, tau),
                     Eigen::VectorXd::Constant(1, g));
  const double down = f.polytope.vertices()(0, 0), up = f.polytope.vertices()(0, 1);
  EXPECT_NEAR(up, (tau - g) / l, 1e-12);
  EXPECT_NEAR(down, (-tau - g) / l, 1e-12);
  EXPECT_LT(up, -down);
  EXPECT_NEAR(f.inputs.joint_torques(0, 1), tau, 1e-12);  // the motor at its limit at the upward vertex
  // the acceleration polytope of the same link: gravity pulls the available range down
  const CapacityPolytope<HpsmReport> a = acceleration_polytope(J, Eigen::MatrixXd::Constant(1, 1, m * l * l / 3),
                                                      Eigen::VectorXd::Constant(1, -tau),
                                                      Eigen::VectorXd::Constant(1, tau),
                                                      Eigen::VectorXd::Constant(1, g));
  EXPECT_LT(a.polytope.vertices()(0, 1), -a.polytope.vertices()(0, 0));
  // a bias no force can balance: τ₁ = f + 2, τ₂ = f − 2 in [−1, 1]²
  const Eigen::MatrixXd J2 = Eigen::MatrixXd::Ones(1, 2);
  EXPECT_EQ(message_of<EmptySet>([&] {
              (void)force_polytope(J2, -Eigen::Vector2d::Ones(), Eigen::Vector2d::Ones(), Eigen::Vector2d(2, -2));
            }),
            "force_polytope: the force set is empty: no force f satisfies t_min <= J^T f + t_bias <= "
            "t_max (the torque bias is beyond what the limits can supply)");
  EXPECT_THROW((void)force_polytope(J2, -Eigen::Vector2d::Ones(), Eigen::Vector2d::Ones(), Eigen::Vector2d(2, -2)),
               EmptySet);
}

TEST(RobotMetrics, SumAndIntersectionOfTwoArms) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd J1 = random_matrix(rng, 3, 7), J2 = random_matrix(rng, 3, 6);
  const Eigen::VectorXd lo1 = -Eigen::VectorXd::Ones(7), hi1 = Eigen::VectorXd::Ones(7);
  const Eigen::VectorXd lo2 = -2 * Eigen::VectorXd::Ones(6), hi2 = Eigen::VectorXd::Ones(6);
  const Eigen::VectorXd b2 = 0.2 * Eigen::VectorXd::Ones(6);
  const Polytope P1 = force_polytope(J1, lo1, hi1).polytope;
  const Polytope P2 = force_polytope(J2, lo2, hi2, b2).polytope;
  const CapacityPolytope<Vepoli2Report> s = force_polytope_sum(J1, J2, lo1, hi1, lo2, hi2, Eigen::VectorXd(), b2);
  const CapacityPolytope<Vepoli2Report> x = force_polytope_intersection(J1, J2, lo1, hi1, lo2, hi2, Eigen::VectorXd(), b2);
  Eigen::MatrixXd A(13, 3);
  A << J1.transpose(), J2.transpose();
  Eigen::VectorXd lo(13), hi(13);
  lo << lo1, lo2 - b2;
  hi << hi1, hi2 - b2;
  for (int t = 0; t < 50; ++t) {
    const Eigen::VectorXd c = random_direction(rng, 3);
    EXPECT_NEAR(support(s.polytope, c), support(P1, c) + support(P2, c), 1e-9);
    EXPECT_NEAR(support(x.polytope, c), lp_support(A, lo, hi, c), 1e-8);
  }
  // each sum vertex is f1 + f2 with f_i produced by arm i's torques within its limits
  for (Eigen::Index v = 0; v < s.polytope.num_vertices(); ++v) {
    const Eigen::VectorXd f1 = J1.transpose().colPivHouseholderQr().solve(s.inputs.joint_torques.topRows(J1.cols()).col(v));
    const Eigen::VectorXd f2 = J2.transpose().colPivHouseholderQr().solve(s.inputs.joint_torques.bottomRows(J2.cols()).col(v) - b2);
    EXPECT_LE((J1.transpose() * f1 - s.inputs.joint_torques.topRows(J1.cols()).col(v)).norm(), 1e-9);
    EXPECT_LE((f1 + f2 - s.polytope.vertices().col(v)).norm(), 1e-9);
  }
  EXPECT_LE((J1.transpose() * x.polytope.vertices() - x.inputs.joint_torques.topRows(J1.cols())).norm(), 1e-10);
  EXPECT_LE((J2.transpose() * x.polytope.vertices() - (x.inputs.joint_torques.bottomRows(J2.cols()).colwise() - b2)).norm(), 1e-10);
  // disjoint arms: one can only push +x hard, the other only -x
  Eigen::MatrixXd K = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_EQ(message_of<EmptySet>([&] {
              (void)force_polytope_intersection(K, K, Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(2, 1, 1),
                                                Eigen::Vector3d(-2, -1, -1), Eigen::Vector3d(-1, 1, 1));
            }),
            "force_polytope_intersection: the intersection is empty: no force f satisfies both arms' "
            "limits t_min <= J_i^T f + t_bias_i <= t_max at once");
  EXPECT_EQ(message_of([&] {
              (void)force_polytope_sum(J1, Eigen::MatrixXd::Identity(2, 2), lo1, hi1, -Eigen::Vector2d::Ones(),
                                       Eigen::Vector2d::Ones());
            }),
            "force_polytope_sum: argument 'J2' has 2 rows, expected 3 (the rows of J1)");
}

TEST(RobotMetrics, EllipsoidsAtExtremeScales) {
  std::mt19937 rng(14);
  const Eigen::MatrixXd J = random_matrix(rng, 3, 7);
  const Eigen::VectorXd limit = Eigen::VectorXd::LinSpaced(7, 0.5, 3);
  const Ellipsoid unit = velocity_ellipsoid(J, limit);
  // J dq_max of order 1e300: A Aᵀ overflows (the rotations then start from the identity) but the
  // radii do not; they scale exactly with the limits, the axes stay put.
  for (const double scale : {1e-300, 1e150, 1e300}) {
    const Ellipsoid big = velocity_ellipsoid(J, limit * scale);
    EXPECT_LE(((big.radii() / scale) - unit.radii()).cwiseAbs().maxCoeff(), 1e-12 * unit.radii()(0)) << scale;
    EXPECT_LE(((big.axes().transpose() * unit.axes()).cwiseAbs() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
              1e-9) << scale;
  }
  // beyond the doubles' range the radii overflow: an error, not an ellipsoid with infinite radii
  EXPECT_EQ(message_of<SolverError>([&] { (void)velocity_ellipsoid(J * 1e200, limit * 1e200); }),
            "velocity_ellipsoid: the ellipsoid's radii overflowed (the inputs' scale is too large)");
}

TEST(RobotMetrics, EllipsoidBoundariesSatisfyTheirDefinitions) {
  std::mt19937 rng(4);
  const Eigen::MatrixXd J = random_matrix(rng, 3, 7), M = random_inertia(rng, 7);
  const Eigen::VectorXd limit = Eigen::VectorXd::LinSpaced(7, 0.5, 3);
  const Eigen::MatrixXd W = limit.asDiagonal();
  const Ellipsoid v = velocity_ellipsoid(J, limit);
  const Ellipsoid a = acceleration_ellipsoid(J, M, limit);
  const Ellipsoid f = force_ellipsoid(J, limit);
  // x on the boundary: the least ‖W⁻¹ q̇‖ with J q̇ = x is 1 (q̇ = W (J W)⁺ x)
  auto least = [](const Eigen::MatrixXd& B, const Eigen::VectorXd& x) {
    return B.completeOrthogonalDecomposition().solve(x).norm();
  };
  for (const auto& [E, B] : {std::pair{v, Eigen::MatrixXd(J * W)}, std::pair{a, Eigen::MatrixXd(J * M.inverse() * W)}}) {
    const Eigen::MatrixXd X = boundary_points(E, 200);
    for (Eigen::Index i = 0; i < X.cols(); ++i) EXPECT_NEAR(least(B, X.col(i)), 1.0, 1e-9);
  }
  const Eigen::MatrixXd F = boundary_points(f, 200);
  for (Eigen::Index i = 0; i < F.cols(); ++i)
    EXPECT_NEAR((W.inverse() * J.transpose() * F.col(i)).norm(), 1.0, 1e-9);
  // closed form: radii are the singular values of J W
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(J * W).singularValues();
  EXPECT_LE((v.radii() - sv).norm(), 1e-12);
  EXPECT_EQ(message_of([&] { (void)force_ellipsoid(J, Eigen::VectorXd::Zero(7)); }),
            "force_ellipsoid: argument 't_max' is 0 at index 0, expected limits > 0");
  Eigen::MatrixXd Jr = J;
  Jr.row(2) = Jr.row(0);
  EXPECT_EQ(message_of<UnboundedSet>([&] { (void)force_ellipsoid(Jr, limit); }),
            "force_ellipsoid: the force ellipsoid is unbounded: argument 'J' has rank < 3 (its rows), "
            "so a force in its left null space costs no joint torque");
}

// The in-place overloads write the value functions' ellipsoids bit for bit into any Ellipsoid: one
// of another dimension is resized, one of the right dimension keeps its arrays (the same storage,
// frame after frame); refused inputs leave it unchanged, a singular J's force ellipsoid throws and
// leaves a valid ellipsoid.
TEST(RobotMetrics, InPlaceEllipsoidsEqualTheValueFunctionsAndKeepTheirStorage) {
  std::mt19937 rng(21);
  const Eigen::VectorXd limit = Eigen::VectorXd::LinSpaced(7, 0.5, 3);
  const Eigen::MatrixXd M = random_inertia(rng, 7);
  const auto same = [](const Ellipsoid& a, const Ellipsoid& b) {
    return a.center() == b.center() && a.axes() == b.axes() && a.radii() == b.radii();
  };
  Ellipsoid v(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Ones(2));
  Ellipsoid a = v, f = v;
  const double *center = nullptr, *axes = nullptr, *radii = nullptr;
  for (int frame = 0; frame < 4; ++frame) {
    SCOPED_TRACE(::testing::Message() << "frame " << frame);
    const Eigen::MatrixXd J = random_matrix(rng, 3, 7);
    velocity_ellipsoid(J, limit, v);
    acceleration_ellipsoid(J, M, limit, a);
    force_ellipsoid(J, limit, f);
    EXPECT_TRUE(same(v, velocity_ellipsoid(J, limit)));
    EXPECT_TRUE(same(a, acceleration_ellipsoid(J, M, limit)));
    EXPECT_TRUE(same(f, force_ellipsoid(J, limit)));
    if (frame > 0) {
      EXPECT_EQ(v.center().data(), center);
      EXPECT_EQ(v.axes().data(), axes);
      EXPECT_EQ(v.radii().data(), radii);
    }
    center = v.center().data();
    axes = v.axes().data();
    radii = v.radii().data();
  }
  const Ellipsoid before = v;
  EXPECT_EQ(message_of([&] { velocity_ellipsoid(random_matrix(rng, 3, 7), -limit, v); }),
            "velocity_ellipsoid: argument 'dq_max' is -0.5 at index 0, expected limits >= 0");
  EXPECT_TRUE(same(v, before));
  Eigen::MatrixXd Jr = random_matrix(rng, 3, 7);
  Jr.row(2) = Jr.row(0);
  EXPECT_THROW(force_ellipsoid(Jr, limit, f), UnboundedSet);
  EXPECT_NO_THROW(Ellipsoid(f.center(), f.axes(), f.radii()));  // still a valid ellipsoid
  EXPECT_EQ(f.radii(), Eigen::VectorXd::Zero(3));                 // the point {0}
  Jr(1, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of([&] { velocity_ellipsoid(Jr, limit, v); }),
            "velocity_ellipsoid: argument 'J' has a non-finite entry nan at (1, 4), expected finite numbers");
  EXPECT_NO_THROW(Ellipsoid(v.center(), v.axes(), v.radii()));
  EXPECT_EQ(v.radii(), Eigen::VectorXd::Zero(3));
}

// The one-pass checks of the ellipsoids give the messages of the checks they stand for, whichever
// argument fails first: J's shape, J's entries, the limits' size, entries and sign.
TEST(RobotMetrics, EllipsoidChecksNameTheFirstBadArgument) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(3, 4);
  const Eigen::VectorXd ok = Eigen::VectorXd::Ones(4);
  EXPECT_EQ(message_of([&] { (void)velocity_ellipsoid(Eigen::MatrixXd(0, 4), ok); }),
            "velocity_ellipsoid: argument 'J' is 0x4, expected at least one row and one column");
  J(1, 2) = inf;
  EXPECT_EQ(message_of([&] { (void)force_ellipsoid(J, Eigen::VectorXd::Ones(3)); }),
            "force_ellipsoid: argument 'J' has a non-finite entry inf at (1, 2), expected finite numbers");
  J(1, 2) = 0;
  EXPECT_EQ(message_of([&] { (void)force_ellipsoid(J, Eigen::VectorXd::Ones(3)); }),
            "force_ellipsoid: argument 't_max' has size 3, expected 4 (the columns of J)");
  Eigen::VectorXd bad = ok;
  bad(3) = nan;
  EXPECT_EQ(message_of([&] { (void)velocity_ellipsoid(J, bad); }),
            "velocity_ellipsoid: argument 'dq_max' has a non-finite entry nan at (3, 0), expected finite numbers");
  bad(3) = 0;
  EXPECT_NO_THROW((void)velocity_ellipsoid(J, bad));
  EXPECT_EQ(message_of([&] { (void)acceleration_ellipsoid(J, Eigen::MatrixXd::Identity(4, 4), -bad); }),
            "acceleration_ellipsoid: argument 't_max' is -1 at index 0, expected limits >= 0");
  EXPECT_EQ(message_of([&] { (void)force_ellipsoid(J, bad); }),
            "force_ellipsoid: argument 't_max' is 0 at index 3, expected limits > 0");
  const Eigen::MatrixXd wide = Eigen::MatrixXd::Identity(3, 6);  // a block: J with an outer stride
  EXPECT_NO_THROW((void)velocity_ellipsoid(wide.leftCols(4), ok));
  Eigen::MatrixXd wide_nan = wide;
  wide_nan(1, 3) = nan;
  EXPECT_EQ(message_of([&] { (void)velocity_ellipsoid(wide_nan.topRows(2).leftCols(4), ok); }),
            "velocity_ellipsoid: argument 'J' has a non-finite entry nan at (1, 3), expected finite numbers");
}

// Arms up to 8 joints take the fixed-capacity substitution, larger ones Eigen's general solve: both
// give the ellipsoid of J M⁻¹ W (radii = its singular values) and the acceleration polytope's
// vertices J M⁻¹ τ at the torques of its vertices, for 1 to 12 joints and 2, 3 or 6 task rows (3 and
// 6 rows take a path of their own).
TEST(RobotMetrics, InverseInertiaAgreesWithEigensInverseAtEveryArmSize) {
  std::mt19937 rng(11);
  for (const Eigen::Index rows : {2, 3, 6})
    for (Eigen::Index n = 1; n <= 12; ++n) {
      const Eigen::MatrixXd J = random_matrix(rng, rows, n), M = random_inertia(rng, n);
      const Eigen::VectorXd limit = Eigen::VectorXd::LinSpaced(n, 0.5, 3);
      const Eigen::MatrixXd B = J * M.inverse() * limit.asDiagonal();
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B);
      const Ellipsoid a = acceleration_ellipsoid(J, M, limit);
      Eigen::VectorXd expected = Eigen::VectorXd::Zero(rows);
      expected.head(svd.singularValues().size()) = svd.singularValues();
      Eigen::VectorXd radii = a.radii();
      std::sort(radii.data(), radii.data() + radii.size(), std::greater<>());
      EXPECT_LE((radii - expected).norm(), 1e-9 * (1 + expected.norm())) << rows << " x " << n;
      if (rows != 2 || n > 8) continue;  // the polytope: planar cases of at most 8 joints (HPSM size)
      const CapacityPolytope<HpsmReport> p = acceleration_polytope(J, M, -limit, limit);
      const Eigen::MatrixXd V = J * M.inverse() * p.inputs.joint_torques;
      EXPECT_LE((V - p.polytope.vertices()).cwiseAbs().maxCoeff(), 1e-9 * (1 + V.cwiseAbs().maxCoeff()))
          << rows << " x " << n;
    }
}

// The in-place velocity and force polytopes with one workspace and one result each, across arms of
// 7, 6 and 3 joints, biased and not, a rank-deficient J and failures: the same sets and joint
// quantities, matrix for matrix, as the functions returning new results, and the same messages.
TEST(RobotMetrics, InPlacePolytopesEqualTheFunctionsReturningNewResults) {
  std::mt19937 rng(20);
  RobotPolytopeWorkspace workspace;
  CapacityPolytope<HpsmReport> velocity;
  CapacityPolytope<Vepoli2Report> force;
  const auto same = [](const auto& a, const auto& b) {
    capkit::testing::expect_identical(a.polytope, b.polytope);
    EXPECT_EQ(a.inputs.joint_velocities, b.inputs.joint_velocities);
    EXPECT_EQ(a.inputs.joint_torques, b.inputs.joint_torques);
  };
  Eigen::MatrixXd planar(3, 3);
  planar << 1, 0.5, 0.2, 0.3, 1, -0.4, 0, 0, 0;
  for (const Eigen::MatrixXd& J : {random_matrix(rng, 3, 7), random_matrix(rng, 3, 6), planar, random_matrix(rng, 3, 7)}) {
    const Eigen::Index n = J.cols();
    SCOPED_TRACE(n);
    const Eigen::VectorXd lo = -Eigen::VectorXd::LinSpaced(n, 1, 2), hi = Eigen::VectorXd::LinSpaced(n, 0.5, 3);
    const Eigen::VectorXd bias = 0.2 * Eigen::VectorXd::LinSpaced(n, -1, 1);
    velocity_polytope(J, lo, hi, {}, workspace, velocity);
    same(velocity, velocity_polytope(J, lo, hi));
    for (const Eigen::VectorXd& b : {bias, Eigen::VectorXd()}) {
      if (J.row(2).isZero()) {  // rank 2: unbounded, said as force_polytope says it
        EXPECT_EQ(message_of<UnboundedSet>([&] { force_polytope(J, lo, hi, b, {}, workspace, force); }),
                  message_of<UnboundedSet>([&] { (void)force_polytope(J, lo, hi, b); }));
        continue;
      }
      force_polytope(J, lo, hi, b, {}, workspace, force);
      same(force, force_polytope(J, lo, hi, b));
    }
  }
  const Eigen::MatrixXd J2 = Eigen::MatrixXd::Ones(1, 2);  // a bias no force can balance
  EXPECT_EQ(message_of<EmptySet>([&] {
              force_polytope(J2, -Eigen::Vector2d::Ones(), Eigen::Vector2d::Ones(), Eigen::Vector2d(2, -2), {}, workspace, force);
            }),
            "force_polytope: the force set is empty: no force f satisfies t_min <= J^T f + t_bias <= "
            "t_max (the torque bias is beyond what the limits can supply)");
  const Eigen::MatrixXd J = Eigen::MatrixXd::Identity(3, 4);
  const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(4), hi = Eigen::VectorXd::Ones(4);
  EXPECT_EQ(message_of([&] { force_polytope(J, lo, hi, Eigen::Vector3d::Zero(), {}, workspace, force); }),
            "force_polytope: argument 't_bias' has size 3, expected 4 (the columns of J)");
  EXPECT_EQ(message_of([&] { velocity_polytope(J, lo, Eigen::VectorXd::Ones(5), {}, workspace, velocity); }),
            "velocity_polytope: argument 'dq_max' has size 5, expected 4 (the columns of J)");
}

TEST(RobotMetrics, BadInputIsRejectedNamingTheArgument) {
  const Eigen::MatrixXd J = Eigen::MatrixXd::Identity(3, 4);
  const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(4), hi = Eigen::VectorXd::Ones(4);
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(4, 4);
  M(0, 1) = 0.5;
  EXPECT_EQ(message_of([&] { (void)acceleration_polytope(J, M, lo, hi); }),
            "acceleration_polytope: argument 'M' is not symmetric (M(0, 1) = 0.5, M(1, 0) = 0), "
            "expected a symmetric positive definite inertia");
  EXPECT_EQ(message_of([&] { (void)acceleration_polytope(J, -Eigen::MatrixXd::Identity(4, 4), lo, hi); }),
            "acceleration_polytope: argument 'M' is not positive definite (eigenvalues from -1 to "
            "-1), expected a symmetric positive definite inertia");
  EXPECT_EQ(message_of([&] { (void)acceleration_polytope(J, Eigen::MatrixXd::Identity(3, 3), lo, hi); }),
            "acceleration_polytope: argument 'M' is 3x3, expected 4x4 (the joint-space inertia, n x n)");
  EXPECT_EQ(message_of([&] { (void)force_polytope(J, lo, hi, Eigen::Vector3d::Zero()); }),
            "force_polytope: argument 't_bias' has size 3, expected 4 (the columns of J)");
  EXPECT_EQ(message_of([&] { (void)force_polytope(J, hi, lo); }),
            "force_polytope: argument 't_max' is -1 at index 0, below 't_min' = 1; expected t_min <= "
            "t_max (limits are never swapped)");
  EXPECT_EQ(message_of([&] { (void)velocity_polytope(J, lo, Eigen::VectorXd::Ones(5)); }),
            "velocity_polytope: argument 'dq_max' has size 5, expected 4 (the columns of J)");
  Eigen::MatrixXd Jn = J;
  Jn(0, 0) = std::nan("");
  EXPECT_EQ(message_of([&] { (void)velocity_ellipsoid(Jn, hi); }),
            "velocity_ellipsoid: argument 'J' has a non-finite entry nan at (0, 0), expected finite numbers");
  EXPECT_EQ(message_of([&] { (void)velocity_ellipsoid(J, lo); }),
            "velocity_ellipsoid: argument 'dq_max' is -1 at index 0, expected limits >= 0");
}

}  // namespace
}  // namespace capkit::metrics::robot
