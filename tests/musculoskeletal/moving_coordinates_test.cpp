// moving_coordinates(): regular postures are left as they are (bit for bit); the 7-DOF arm at
// shoulder elevation 0 (its gimbal singularity: elv_angle moves nothing) has one idle direction,
// elv_angle, hiding the shoulder's rotation out of its plane of elevation; there every set of
// human_capacity is the limit of the neighbouring postures' sets — the polytopes checked against
// CLP on the neighbours' original constraints, their vertices against the equations at q and the
// hidden rotation's; a null direction of M that moves the hand (a broken model) is not idle.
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
  EXPECT_FALSE(ev.singular_limit);
  const MovingCoordinates m = moving_coordinates(ev, Eigen::Matrix3d::Identity(), SetsOf::acceleration);
  EXPECT_EQ(m.idle.cols(), 0);
  EXPECT_FALSE(m.hidden_rotation);
  EXPECT_EQ(m.basis, Eigen::MatrixXd::Identity(7, 7));
  EXPECT_EQ(m.J, Eigen::MatrixXd(ev.J));
  EXPECT_EQ(m.N, ev.N);
  EXPECT_EQ(m.M, ev.M);
  EXPECT_EQ(m.gravity, ev.gravity);
  EXPECT_EQ(m.reduce(ev.gravity), ev.gravity);
  EXPECT_EQ(m.lift(ev.N), ev.N);
}

// At zero elevation elv_angle is idle and shoulder_elv unlocks it: the hidden rotation's matrices
// are the limits of the neighbouring postures' (one-sided differences at ε = 1e-3 as the oracle).
TEST(MovingCoordinates, TheSevenDofArmAtZeroElevationHasElvAngleIdleAndItsHiddenRotation) {
  const Evaluator e = seven_dof();
  const Eigen::Index elevation = coordinate(e, "shoulder_elv");
  for (const char* posture : {"arm_at_side_elbow_90", "anatomical"}) {
    const Evaluation ev = evaluate(e, e.posture(posture), {"hand_point"});
    EXPECT_THROW(checks::inertia("test", "M", ev.M, 7), InvalidArgument) << posture;  // singular in q
    const MovingCoordinates m = moving_coordinates(ev, Eigen::Matrix3d::Identity(), SetsOf::acceleration);
    ASSERT_EQ(m.idle.cols(), 1) << posture;
    EXPECT_NEAR(std::abs(m.idle(coordinate(e, "elv_angle"), 0)), 1.0, 1e-9) << posture;
    ASSERT_EQ(m.basis.cols(), 6);
    EXPECT_LT((m.basis.transpose() * m.basis - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-12);
    EXPECT_LT((m.basis.transpose() * m.idle).norm(), 1e-12);
    ASSERT_TRUE(ev.singular_limit && m.hidden_rotation) << posture;
    const SingularLimit& limit = *ev.singular_limit;
    EXPECT_EQ(limit.coordinate, elevation);
    ASSERT_EQ(m.J.cols(), 7);
    EXPECT_NO_THROW(checks::inertia("test", "M_r", m.M, 7));  // positive definite in r, w included
    EXPECT_EQ(Eigen::JacobiSVD<Eigen::MatrixXd>(m.N).rank(), 7);
    EXPECT_LT((m.J.leftCols(6) - ev.J * m.basis).norm(), 1e-15);
    EXPECT_LT((m.lift(m.reduce(ev.gravity)) - ev.gravity).norm(), 1e-12 * ev.gravity.norm());
    // The limits against the posture 1e-3 away, divided by 1e-3 (its error O(1e-3)).
    const double eps = 1e-3;
    Eigen::VectorXd q = ev.q;
    q(elevation) += eps;
    const Evaluation near = evaluate(e, q, {"hand_point"});
    const Eigen::VectorXd& v = limit.direction;
    EXPECT_LT((near.J * v / eps - limit.J).norm(), 2e-3 * limit.J.norm()) << posture;
    EXPECT_LT((near.N.transpose() * v / eps - limit.N).norm(), 2e-3 * limit.N.norm()) << posture;
    EXPECT_NEAR(v.dot(near.gravity) / eps, limit.gravity, 2e-3 * ev.gravity.norm()) << posture;
    EXPECT_NEAR(v.dot(near.M * v) / (eps * eps), limit.M_ww, 4e-3 * limit.M_ww) << posture;
    EXPECT_LT((m.basis.transpose() * (near.M * v / eps - limit.M)).norm(), 2e-3 * ev.M.norm()) << posture;
    EXPECT_GT(limit.J.norm(), 0.1 * ev.J.norm());  // the hidden rotation moves the hand
  }
}

// The original constraints at the neighbouring posture q + δ e_s (elevation δ = ±1e-3), as CLP solves them.
struct Neighbour {
  IchmProblem force, velocity, acceleration;
};

Neighbour neighbour(const Evaluator& e, Eigen::VectorXd q, Eigen::Index s, double delta) {
  q(s) += delta;
  const Evaluation ev = evaluate(e, q, {"hand_point"});
  return {metrics::human::force_polytope_problem(ev.J, ev.N, ev.F_min, ev.F_max, ev.gravity),
          metrics::human::velocity_polytope_problem(ev.J, ev.N, ev.dl_min, ev.dl_max), acceleration_problem(ev)};
}

// Every set at the singular posture is the limit of its neighbours': each facet of the ICHM
// polytope within the tolerance of the neighbours' true support (CLP on their original
// constraints), each direction's support inside it. Without the hidden rotation the force polytope
// reaches 2 kN forward where the neighbours stay near 430 N, and the velocity polytope is too small.
TEST(MovingCoordinates, EverySetOfTheSingularPostureIsTheLimitOfItsNeighbours) {
  const Evaluator e = seven_dof();
  HumanCapacityOptions options;
  options.force.tolerance = 5.0;
  options.velocity.tolerance = 0.02;
  options.acceleration.tolerance = 0.5;
  const Eigen::VectorXd q0 = e.posture("arm_at_side_elbow_90");
  const Eigen::Index elevation = coordinate(e, "shoulder_elv");
  const HumanCapacity h = human_capacity(e, q0, {"hand_point"}, options);
  const Evaluation& ev = h.evaluation;
  ASSERT_TRUE(h.failures.empty()) << h.failures.begin()->first << ": " << h.failures.begin()->second;
  ASSERT_EQ(h.moving.idle.cols(), 1);
  ASSERT_TRUE(h.moving.hidden_rotation && ev.singular_limit);
  ASSERT_TRUE(h.force_polytope && h.velocity_polytope && h.acceleration_polytope && h.force_ellipsoid &&
              h.velocity_ellipsoid && h.acceleration_ellipsoid);
  for (const double delta : {1e-3, -1e-3}) {
    const Neighbour n = neighbour(e, q0, elevation, delta);
    const struct {
      const char* name;
      const IchmProblem& original;
      const CapacityPolytope<IchmReport>& set;
      double tolerance;
    } cases[] = {{"force", n.force, *h.force_polytope, options.force.tolerance},
                 {"velocity", n.velocity, *h.velocity_polytope, options.velocity.tolerance},
                 {"acceleration", n.acceleration, *h.acceleration_polytope, options.acceleration.tolerance}};
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    for (const auto& c : cases) {
      EXPECT_TRUE(c.set.report.converged) << c.name;
      EXPECT_EQ(c.set.polytope.affine_dim(), 3) << c.name;
      const double drift = 2e-3 * extent(c.set.polytope);  // the neighbour's sets move by O(δ)
      for (int k = 0; k < 30; ++k) {
        const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
        EXPECT_LE(support(c.set.polytope, d), lp_support(c.original, d) + drift) << c.name << " " << delta;
      }
      const Polytope& P = c.set.polytope;
      for (Eigen::Index i = 0; i < P.H().rows(); ++i) {
        const double gap = lp_support(c.original, P.H().row(i).transpose()) - P.d()(i);
        EXPECT_GE(gap, -drift) << c.name << " facet " << i << " " << delta;
        EXPECT_LE(gap, c.tolerance + drift) << c.name << " facet " << i << " " << delta;
      }
    }
  }
  // The vertices satisfy the equations at q and the hidden rotation's: the force balance about its
  // axis, and q's rates plus a rate ρ of the hidden rotation (least squares, exact when it fits).
  const SingularLimit& w = *ev.singular_limit;
  const double F_scale = ev.F_max.norm();
  const CapacityPolytope<IchmReport>& force = *h.force_polytope;
  for (Eigen::Index k = 0; k < force.polytope.num_vertices(); ++k) {
    const Eigen::VectorXd F = force.inputs.muscle_forces.col(k);
    const Eigen::Vector3d f = force.polytope.vertices().col(k);
    EXPECT_LT((force.inputs.joint_torques.col(k) - ev.N * F).norm(), 1e-9 * F_scale);
    EXPECT_LT((ev.J.transpose() * f - (ev.N * F - ev.gravity)).norm(), 1e-6 * F_scale);
    EXPECT_NEAR(w.J.dot(f), w.N.dot(F) - w.gravity, 1e-6 * F_scale);
  }
  const CapacityPolytope<IchmReport>& velocity = *h.velocity_polytope;
  for (Eigen::Index k = 0; k < velocity.polytope.num_vertices(); ++k) {
    const Eigen::VectorXd dq = velocity.inputs.joint_velocities.col(k);
    const Eigen::Vector3d rest = velocity.polytope.vertices().col(k) - ev.J * dq;
    const double rho = w.J.dot(rest) / w.J.squaredNorm();
    EXPECT_LT((rest - rho * w.J).norm(), 1e-9);
    EXPECT_LT((-ev.N.transpose() * dq - rho * w.N - velocity.inputs.muscle_velocities.col(k)).norm(), 1e-9);
  }
  // Without the hidden rotation, the rows of elv_angle are dropped: the forward force costs almost nothing.
  HumanCapacityOptions dropped = options;
  dropped.evaluation.singular_limit = false;
  dropped.compute = HumanMetricSwitches{true, false, false, false, false, false};
  const HumanCapacity without = human_capacity(e, q0, {"hand_point"}, dropped);
  ASSERT_TRUE(without.force_polytope);
  EXPECT_FALSE(without.moving.hidden_rotation);
  const Eigen::Vector3d forward = Eigen::Vector3d::UnitX();
  EXPECT_GT(support(without.force_polytope->polytope, forward), 1000.0);
  EXPECT_LT(support(h.force_polytope->polytope, forward), 600.0);
}

TEST(MovingCoordinates, ANullDirectionThatMovesTheHandIsNotIdle) {
  const Evaluator e = seven_dof();
  Evaluation ev = evaluate(e, e.posture("reference"), {"hand_point"});
  const Eigen::Index elbow = coordinate(e, "elbow_flexion");
  ev.M.row(elbow).setZero();  // the elbow flexes without inertia, but it moves the hand
  ev.M.col(elbow).setZero();
  const MovingCoordinates m = moving_coordinates(ev, Eigen::Matrix3d::Identity(), SetsOf::acceleration);
  EXPECT_EQ(m.idle.cols(), 0);
  EXPECT_EQ(m.M, ev.M);
  EXPECT_EQ(m.N, ev.N);
  capkit::testing::expect_message<InvalidArgument>([&] { (void)m.reduce(Eigen::VectorXd::Zero(3)); },
                                                   "MovingCoordinates::reduce: argument 'tau' has size 3, expected 7");
  capkit::testing::expect_message<InvalidArgument>([&] { (void)m.lift(Eigen::MatrixXd::Zero(3, 2)); },
                                                   "MovingCoordinates::lift: argument 'X'");
  capkit::testing::expect_message<InvalidArgument>([&] { (void)moving_coordinates(ev, Eigen::MatrixXd::Zero(3, 2), SetsOf::acceleration); },
                                                   "moving_coordinates: argument 'task_basis'");
}

}  // namespace
}  // namespace capkit::musculoskeletal
