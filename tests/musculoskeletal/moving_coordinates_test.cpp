// moving_coordinates(): regular postures are left as they are (bit for bit); the 7-DOF arm at
// shoulder elevation 0 (its gimbal singularity: elv_angle moves nothing) has one idle direction,
// elv_angle, and there every set of human_capacity is computed — the polytopes checked against CLP
// on the original, unreduced constraints (singular M, rank-deficient N), their vertices against the
// original equations; a null direction of M that moves the hand (a broken model) is not idle.
#include "capkit/musculoskeletal/moving_coordinates.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <limits>
#include <random>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "capkit/capacity/metrics/human_metrics_ichm.hpp"
#include "capkit/musculoskeletal/human_capacity.hpp"
#include "capkit/musculoskeletal/model_file.hpp"
#include "error_message.hpp"
#include "shared_data.hpp"

namespace capkit::musculoskeletal {
namespace {

Evaluator seven_dof() { return Evaluator(load_model(capkit::testing::source_dir() / "data/models/upper_limb_7dof.yaml")); }

Eigen::Index coordinate(const Evaluator& e, const std::string& name) {
  const auto& names = e.coordinate_names();
  return std::find(names.begin(), names.end(), name) - names.begin();
}

// The problem as exact arithmetic has it: entries below 1e-12 of their matrix's largest set to 0.
// (At the singularity elv_angle's column of J and row of N are zero up to roundoff, ~1e-17; left
// in, such a row reads 1e-17 aᵀ f = 1e-17 b — a hyperplane of noise that flattens the set.)
IchmProblem without_roundoff(IchmProblem p) {
  for (Eigen::MatrixXd* X : {&p.A, &p.B, &p.P}) {
    const double scale = X->size() ? X->cwiseAbs().maxCoeff() : 0.0;
    *X = X->unaryExpr([scale](double x) { return std::abs(x) <= 1e-12 * scale ? 0.0 : x; });
  }
  const double scale = p.b.size() ? p.b.cwiseAbs().maxCoeff() : 0.0;
  p.b = p.b.unaryExpr([scale](double x) { return std::abs(x) <= 1e-12 * scale ? 0.0 : x; });
  return p;
}

// max cᵀ P z over the original constraints A z = B y + b, y_min ≤ y ≤ y_max, z free (roundoff
// removed): CLP on the variables (z, y), however singular A is.
double lp_support(const IchmProblem& original, const Eigen::VectorXd& c) {
  const IchmProblem p = without_roundoff(original);
  const Eigen::Index m = p.A.cols(), L = p.B.cols(), k = p.A.rows();
  Eigen::MatrixXd A(k, m + L);
  A << p.A, -p.B;
  const Eigen::VectorXd b = p.b.size() ? p.b : Eigen::VectorXd::Zero(k);
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd lo(m + L), hi(m + L), cost = Eigen::VectorXd::Zero(m + L);
  lo << Eigen::VectorXd::Constant(m, -inf), p.y_min;
  hi << Eigen::VectorXd::Constant(m, inf), p.y_max;
  cost.head(m) = (p.P.size() ? p.P : Eigen::MatrixXd::Identity(m, m)).transpose() * c;
  const LpResult r = ClpSolver(LinearProgram(A, b, b, lo, hi)).maximize(cost);
  EXPECT_TRUE(r.optimal()) << r.message;
  return r.objective;
}

// {J q̈ | M q̈ = N F − g, F in its box} as it is, M singular or not.
IchmProblem acceleration_problem(const Evaluation& ev) {
  IchmProblem p;
  p.A = ev.M;
  p.B = ev.N;
  p.y_min = ev.F_min;
  p.y_max = ev.F_max;
  p.P = ev.J;
  p.b = -ev.gravity;
  return p;
}

TEST(MovingCoordinates, RegularPosturesAreLeftAsTheyAre) {
  const Evaluator e = seven_dof();
  const Evaluation ev = evaluate(e, e.posture("reference"), {"hand_point"});
  const MovingCoordinates m = moving_coordinates(ev, ev.J);
  EXPECT_EQ(m.idle.cols(), 0);
  EXPECT_EQ(m.basis, Eigen::MatrixXd::Identity(7, 7));
  EXPECT_EQ(m.J, Eigen::MatrixXd(ev.J));
  EXPECT_EQ(m.N, ev.N);
  EXPECT_EQ(m.M, ev.M);
  EXPECT_EQ(m.reduce(ev.gravity), ev.gravity);
  EXPECT_EQ(m.lift(ev.N), ev.N);
}

TEST(MovingCoordinates, TheSevenDofArmAtZeroElevationHasElvAngleIdle) {
  const Evaluator e = seven_dof();
  for (const char* posture : {"arm_at_side_elbow_90", "anatomical"}) {
    const Evaluation ev = evaluate(e, e.posture(posture), {"hand_point"});
    EXPECT_THROW(checks::inertia("test", "M", ev.M, 7), InvalidArgument) << posture;  // singular in q
    const MovingCoordinates m = moving_coordinates(ev, ev.J);
    ASSERT_EQ(m.idle.cols(), 1) << posture;
    EXPECT_NEAR(std::abs(m.idle(coordinate(e, "elv_angle"), 0)), 1.0, 1e-9) << posture;
    ASSERT_EQ(m.basis.cols(), 6);
    EXPECT_LT((m.basis.transpose() * m.basis - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-12);
    EXPECT_LT((m.basis.transpose() * m.idle).norm(), 1e-12);
    EXPECT_NO_THROW(checks::inertia("test", "M_r", m.M, 6));  // positive definite in r
    EXPECT_EQ(Eigen::JacobiSVD<Eigen::MatrixXd>(m.N).rank(), 6);
    EXPECT_LT((m.J - ev.J * m.basis).norm(), 1e-15);
    EXPECT_LT((m.lift(m.reduce(ev.gravity)) - ev.gravity).norm(), 1e-12 * ev.gravity.norm());
  }
}

// Every set at the singular posture; the polytopes against CLP on the original constraints.
TEST(MovingCoordinates, EverySetOfTheSingularPostureAgreesWithTheOriginalConstraints) {
  const Evaluator e = seven_dof();
  HumanCapacityOptions options;
  options.force.tolerance = 5.0;
  options.velocity.tolerance = 0.02;
  options.acceleration.tolerance = 0.5;
  const HumanCapacity h = human_capacity(e, e.posture("arm_at_side_elbow_90"), {"hand_point"}, options);
  const Evaluation& ev = h.evaluation;
  ASSERT_TRUE(h.failures.empty()) << h.failures.begin()->first << ": " << h.failures.begin()->second;
  ASSERT_EQ(h.moving.idle.cols(), 1);
  ASSERT_TRUE(h.force_polytope && h.velocity_polytope && h.acceleration_polytope && h.force_ellipsoid &&
              h.velocity_ellipsoid && h.acceleration_ellipsoid);
  const struct {
    const char* name;
    IchmProblem original;
    const CapacityPolytope<IchmReport>& set;
    double tolerance;
  } cases[] = {
      {"force", metrics::human::force_polytope_problem(ev.J, ev.N, ev.F_min, ev.F_max, ev.gravity), *h.force_polytope,
       options.force.tolerance},
      {"velocity", metrics::human::velocity_polytope_problem(ev.J, ev.N, ev.dl_min, ev.dl_max), *h.velocity_polytope,
       options.velocity.tolerance},
      {"acceleration", acceleration_problem(ev), *h.acceleration_polytope,
       options.acceleration.tolerance}};
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (const auto& c : cases) {
    EXPECT_TRUE(c.set.report.converged) << c.name;
    EXPECT_EQ(c.set.polytope.affine_dim(), 3) << c.name;
    const double eps = 1e-6 * extent(c.set.polytope);
    for (int k = 0; k < 30; ++k) {  // inside the set
      const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      EXPECT_LE(support(c.set.polytope, d), lp_support(c.original, d) + eps) << c.name;
    }
    const Polytope& P = c.set.polytope;  // ICHM's guarantee: every facet within the tolerance of the set
    for (Eigen::Index i = 0; i < P.H().rows(); ++i) {
      const double gap = lp_support(c.original, P.H().row(i).transpose()) - P.d()(i);
      EXPECT_GE(gap, -eps) << c.name << " facet " << i;
      EXPECT_LE(gap, c.tolerance + eps) << c.name << " facet " << i;
    }
  }
  // The vertices with their joint quantities (given back in q) satisfy the original equations.
  const double F_scale = ev.F_max.norm();
  const CapacityPolytope<IchmReport>& force = *h.force_polytope;
  for (Eigen::Index k = 0; k < force.polytope.num_vertices(); ++k) {
    const Eigen::VectorXd F = force.inputs.muscle_forces.col(k);
    EXPECT_LT((force.inputs.joint_torques.col(k) - ev.N * F).norm(), 1e-9 * F_scale);
    EXPECT_LT((ev.J.transpose() * force.polytope.vertices().col(k) - (ev.N * F - ev.gravity)).norm(), 1e-6 * F_scale);
  }
  const CapacityPolytope<IchmReport>& velocity = *h.velocity_polytope;
  for (Eigen::Index k = 0; k < velocity.polytope.num_vertices(); ++k) {
    const Eigen::VectorXd dq = velocity.inputs.joint_velocities.col(k);
    EXPECT_LT((ev.J * dq - velocity.polytope.vertices().col(k)).norm(), 1e-9);
    EXPECT_LT((-ev.N.transpose() * dq - velocity.inputs.muscle_velocities.col(k)).norm(), 1e-9);
  }
  const CapacityPolytope<IchmReport>& acceleration = *h.acceleration_polytope;
  for (Eigen::Index k = 0; k < acceleration.polytope.num_vertices(); ++k) {
    const Eigen::VectorXd ddq = acceleration.inputs.joint_accelerations.col(k);
    const Eigen::VectorXd F = acceleration.inputs.muscle_forces.col(k);
    EXPECT_LT((ev.J * ddq - acceleration.polytope.vertices().col(k)).norm(), 1e-6);
    EXPECT_LT((ev.M * ddq - (ev.N * F - ev.gravity)).norm(), 1e-6 * F_scale);
  }
}

TEST(MovingCoordinates, ANullDirectionThatMovesTheHandIsNotIdle) {
  const Evaluator e = seven_dof();
  Evaluation ev = evaluate(e, e.posture("reference"), {"hand_point"});
  const Eigen::Index elbow = coordinate(e, "elbow_flexion");
  ev.M.row(elbow).setZero();  // the elbow flexes without inertia, but it moves the hand
  ev.M.col(elbow).setZero();
  const MovingCoordinates m = moving_coordinates(ev, ev.J);
  EXPECT_EQ(m.idle.cols(), 0);
  EXPECT_EQ(m.M, ev.M);
  EXPECT_EQ(m.N, ev.N);
  capkit::testing::expect_message<InvalidArgument>([&] { (void)m.reduce(Eigen::VectorXd::Zero(3)); },
                                                   "MovingCoordinates::reduce: argument 'tau' has size 3, expected 7");
  capkit::testing::expect_message<InvalidArgument>([&] { (void)m.lift(Eigen::MatrixXd::Zero(3, 2)); },
                                                   "MovingCoordinates::lift: argument 'X'");
  capkit::testing::expect_message<InvalidArgument>([&] { (void)moving_coordinates(ev, Eigen::MatrixXd::Zero(3, 2)); },
                                                   "moving_coordinates: argument 'J_task'");
}

}  // namespace
}  // namespace capkit::musculoskeletal
