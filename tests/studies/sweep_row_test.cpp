// studies/sweep_row.hpp: the columns with their units; a row's scalars against oracles on the
// original constraints (CLP's maximal force along ±x, ±y, ±z via metrics::max_force_along, which
// the inner ICHM polytope approaches from inside within its tolerance; the strongest force as the
// largest vertex norm, at least every axis maximum; the volume and Chebyshev radius of capacity/);
// the bad postures: out of range (no evaluation), singular (unbounded), each with its message.
#include <gtest/gtest.h>

#include "capkit/capacity/geometry/chebyshev_ball.hpp"
#include "capkit/capacity/geometry/volume.hpp"
#include "capkit/capacity/lp/bounded_simplex.hpp"
#include "capkit/capacity/metrics/cooperation.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "capkit/musculoskeletal/strongest_posture.hpp"
#include "error_message.hpp"
#include "shared_data.hpp"
#include "studies/sweep_row.hpp"

namespace cs = capkit::studies;
namespace cm = capkit::musculoskeletal;

namespace {

cm::Evaluator bundled(const char* name) {
  return cm::Evaluator(cm::load_model(capkit::testing::source_dir() / "data/models" / name));
}

cs::SweepOptions force_at(double tolerance) {
  cs::SweepOptions o;
  o.capacity.force.tolerance = tolerance;
  return o;
}

}  // namespace

TEST(SweepRow, ColumnsNameTheirUnits) {
  cs::SweepOptions o = force_at(5);
  o.sets = {cs::SweepSet::force, cs::SweepSet::velocity};
  const cs::Sweep sweep(bundled("upper_limb_7dof.yaml"), o);
  const std::vector<std::string>& c = sweep.columns();
  EXPECT_EQ(c.front(), "elv_angle_rad");
  EXPECT_EQ(c[7], "force_max_+x_N");
  EXPECT_EQ(c[8], "force_max_-x_N");
  EXPECT_EQ(c[13], "force_strongest_N");
  EXPECT_EQ(c[14], "force_strongest_dir_x");
  EXPECT_EQ(c[17], "force_volume_N3");
  EXPECT_EQ(c[18], "force_chebyshev_radius_N");
  EXPECT_EQ(c[19], "force_ellipsoid_isotropy");
  EXPECT_EQ(c[20], "force_tolerance_reached_N");
  EXPECT_EQ(c[21], "velocity_max_+x_m_s");
  EXPECT_EQ(c[31], "velocity_volume_m3_s3");
  EXPECT_EQ(c[c.size() - 3], "hand_smallest_singular_value_m");
  EXPECT_EQ(c[c.size() - 2], "status");
  EXPECT_EQ(c.back(), "message");
  EXPECT_EQ(c.size(), 7u + 2 * 14u + 3u);
  EXPECT_EQ(sweep.csv_header("posture").substr(0, 22), "posture,elv_angle_rad,");
  // The planar arm's task space is its x-y plane: areas in N^2.
  const cs::Sweep planar(bundled("planar_arm.yaml"), force_at(1));
  EXPECT_EQ(planar.task_space().axes, (std::vector<int>{0, 1}));
  EXPECT_EQ(planar.columns()[2 + 10], "force_volume_N2");
}

TEST(SweepRow, ScalarsAgreeWithTheOriginalConstraints) {
  const double tolerance = 5;
  const cs::Sweep sweep(bundled("upper_limb_7dof.yaml"), force_at(tolerance));
  cm::Workspace workspace(sweep.evaluator());
  const cs::Posture posture{"reference", sweep.evaluator().posture("reference")};
  const cs::SweepRow row = sweep.row(workspace, posture);
  ASSERT_EQ(row.status, cs::PostureStatus::ok) << row.message;
  EXPECT_EQ(row.message, "");
  const cs::SetScalars& s = row.sets.at(0);

  const cm::Evaluation ev = cm::evaluate(sweep.evaluator(), posture.q, {"hand_point"});
  const capkit::metrics::ArmForceModel arm(ev.J, ev.N, ev.F_min, ev.F_max, ev.gravity);
  for (int a = 0; a < 6; ++a) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(a / 2) = a % 2 ? -1 : 1;
    const double exact = capkit::metrics::max_force_along(arm, d);
    EXPECT_LE(s.max_along[static_cast<std::size_t>(a)], exact + 1e-6 * std::abs(exact)) << a;
    EXPECT_GE(s.max_along[static_cast<std::size_t>(a)], exact - 3 * tolerance) << a;
    EXPECT_GE(s.strongest, s.max_along[static_cast<std::size_t>(a)]);
  }
  EXPECT_NEAR(s.strongest_direction.norm(), 1, 1e-12);
  // The strongest force is inside the true set: CLP's maximum along its direction reaches it.
  EXPECT_GE(capkit::metrics::max_force_along(arm, s.strongest_direction), s.strongest - 1e-6 * s.strongest);
  // The rest are the library's on human_capacity's polytope and ellipsoid.
  cm::HumanCapacityOptions only_force;
  only_force.force.tolerance = tolerance;
  only_force.compute = {true, false, false, true, false, false};
  const cm::HumanCapacity c = cm::human_capacity(ev, cm::task_space(sweep.evaluator(), {"hand_point"}, ev), only_force);
  EXPECT_EQ(s.volume, capkit::volume(c.force_polytope->polytope));
  EXPECT_EQ(s.chebyshev_radius, capkit::chebyshev_ball(c.force_polytope->polytope).radius);
  EXPECT_GT(s.chebyshev_radius, 0);
  const Eigen::VectorXd& r = c.force_ellipsoid->radii();
  EXPECT_EQ(s.ellipsoid_isotropy, r.minCoeff() / r.maxCoeff());
  EXPECT_LE(s.tolerance_reached, tolerance);
  // The line: label, q, the scalars, status, empty message.
  const std::string line = sweep.csv_row(row);
  EXPECT_EQ(line.rfind("reference,1.0472,0.6981,0,1.5708,0,0,0,", 0), 0u) << line;
  EXPECT_EQ(line.substr(line.size() - 5), ",ok,\n");
}

TEST(SweepRow, BadPosturesSayWhyAndHaveNoMetrics) {
  const cs::Sweep sweep(bundled("planar_arm.yaml"), force_at(1));
  cm::Workspace workspace(sweep.evaluator());
  const cs::SweepRow out = sweep.row(workspace, {"far", Eigen::Vector2d(5, 1)});
  EXPECT_EQ(out.status, cs::PostureStatus::out_of_range);
  EXPECT_EQ(out.message, "coordinate 'shoulder_flexion' = 5 rad is outside its range [-0.3491, 2.2689] rad");
  EXPECT_TRUE(std::isnan(out.sets[0].strongest));
  EXPECT_EQ(sweep.csv_row(out),
            "far,5,1" + std::string(16, ',') + "out_of_range,\"coordinate 'shoulder_flexion' = 5 rad is outside its range "
            "[-0.3491, 2.2689] rad\"\n");  // quoted: the message holds a comma
  const cs::SweepRow singular = sweep.row(workspace, {"stretched", Eigen::Vector2d(0.3, 0)});
  EXPECT_EQ(singular.status, cs::PostureStatus::unbounded);
  EXPECT_EQ(singular.message.rfind("force_polytope: the posture q = (0.3, 0) is singular", 0), 0u)
      << singular.message;
  EXPECT_NE(singular.message.find("; force_ellipsoid: "), std::string::npos);
  EXPECT_TRUE(std::isnan(singular.sets[0].volume));
  EXPECT_EQ(cs::status_name(cs::PostureStatus::solver_error), std::string("solver_error"));
}

TEST(SweepRow, OptionsAreChecked) {
  cs::SweepOptions none;
  none.sets.clear();
  EXPECT_EQ(capkit::testing::message_of([&] { cs::Sweep s(bundled("planar_arm.yaml"), none); }),
            "Sweep: argument 'options.sets' is empty, expected force, velocity or acceleration");
  cs::SweepOptions twice;
  twice.sets = {cs::SweepSet::velocity, cs::SweepSet::velocity};
  EXPECT_EQ(capkit::testing::message_of([&] { cs::Sweep s(bundled("planar_arm.yaml"), twice); }),
            "Sweep: argument 'options.sets' holds velocity twice");
  EXPECT_EQ(capkit::testing::message_of([&] { cs::Sweep s(bundled("planar_arm.yaml"), force_at(-1)); }),
            "Sweep: argument 'options.capacity.force.tolerance' is -1, expected a finite tolerance >= 0");
  cs::SweepOptions frame;
  frame.frame = "nowhere";
  EXPECT_NE(capkit::testing::message_of([&] { cs::Sweep s(bundled("planar_arm.yaml"), frame); }).find("nowhere"),
            std::string::npos);
  EXPECT_EQ(capkit::testing::message_of([] { (void)cs::sweep_set("torque"); }),
            "sweep_set: argument 'name' is 'torque', expected force, velocity or acceleration");
}

// The bundled grid (data/datasets/upper_limb_7dof_grid.csv, 441 postures, 21 of them at shoulder
// elevation 0: the gimbal singularity, where the sets are computed in the moving coordinates) has
// no failed rows but the documented infeasible ones (the arm raised high with the elbow straight
// cannot be held against gravity); every force polytope computed is 3-D with a ball inside.
TEST(SweepRow, TheBundledGridHasNoErrorRows) {
  const cs::Sweep sweep(bundled("upper_limb_7dof.yaml"), force_at(5));
  const cs::PostureSet grid = cs::read_postures(
      capkit::testing::source_dir() / "data/datasets/upper_limb_7dof_grid.csv", sweep.evaluator());
  ASSERT_EQ(grid.postures.size(), 441u);
  cm::Workspace workspace(sweep.evaluator());
  int ok = 0, infeasible = 0;
  for (const cs::Posture& p : grid.postures) {
    const cs::SweepRow row = sweep.row(workspace, p);
    if (row.status == cs::PostureStatus::infeasible) {
      ++infeasible;
      EXPECT_GE(p.q(1), 1.5) << p.label << ": " << row.message;  // shoulder elevation ≥ 86°
      continue;
    }
    ASSERT_EQ(row.status, cs::PostureStatus::ok) << p.label << ": " << row.message;
    ++ok;
    EXPECT_GT(row.sets[0].volume, 0) << p.label;
    EXPECT_GT(row.sets[0].chebyshev_radius, 0) << p.label;
    EXPECT_GT(row.sets[0].ellipsoid_isotropy, 0) << p.label;
  }
  EXPECT_EQ(ok + infeasible, 441);
  EXPECT_LE(infeasible, 12);
}

// The arm at the side (shoulder elevation and elbow flexion 0): a large force polytope whose
// Chebyshev-ball LP CLP once answered with radius 0 ("optimal" after 0 iterations for its scaled
// problem, a facet normal holding a 3e-18 component). Oracle: capkit's own simplex on the same LP.
TEST(SweepRow, TheChebyshevRadiusAtTheArmsSideIsTheLargestBallInside) {
  const cs::Sweep sweep(bundled("upper_limb_7dof.yaml"), force_at(5));
  cm::Workspace workspace(sweep.evaluator());
  Eigen::VectorXd q = sweep.evaluator().posture("reference");
  q(1) = q(3) = 0;  // sh000_el000 of the grid
  const cs::SweepRow row = sweep.row(workspace, {"sh000_el000", q});
  ASSERT_EQ(row.status, cs::PostureStatus::ok) << row.message;
  const cm::HumanCapacity h = cm::human_capacity(sweep.evaluator(), q, {"hand_point"}, sweep.options().capacity);
  const capkit::Polytope& P = h.force_polytope->polytope;
  const Eigen::Index m = P.H().rows();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd A(m, 4);
  A << P.H(), Eigen::VectorXd::Ones(m);  // H c + r <= d (unit rows), r >= 0: maximise r
  Eigen::Vector4d lower = Eigen::Vector4d::Constant(-inf);
  lower(3) = 0;
  capkit::BoundedSimplex simplex(
      capkit::LinearProgram(A, Eigen::VectorXd::Constant(m, -inf), P.d(), lower, Eigen::Vector4d::Constant(inf)));
  const capkit::LpResult exact = simplex.maximize(Eigen::Vector4d::Unit(3));
  ASSERT_TRUE(exact.optimal()) << exact.message;
  EXPECT_GT(exact.objective, 50.0);  // N: the vertex centroid alone is 57 N inside every facet
  EXPECT_NEAR(row.sets[0].chebyshev_radius, exact.objective, 1e-6 * exact.objective);
  const capkit::ChebyshevBall ball = capkit::chebyshev_ball(P);
  EXPECT_GE((P.d() - P.H() * ball.center).minCoeff(), ball.radius * (1 - 1e-9));  // inside
}

// Named directions: each column is the LP's maximal hand force along it (the same as the library's
// hand_force_along at the row's posture), at least the inner polytope's maximum along the axis and
// within ICHM's tolerance of it; the singular value is J_r's smallest; bad names are refused.
TEST(SweepRow, NamedDirectionsAreTheExactMaximaAlongThem) {
  const double tolerance = 5;
  cs::SweepOptions o = force_at(tolerance);
  o.directions = {{"push", Eigen::Vector3d(2, 0, 0)}, {"lift", Eigen::Vector3d(0, 1, 0)}};
  const cs::Sweep sweep(bundled("upper_limb_7dof.yaml"), o);
  const std::vector<std::string>& c = sweep.columns();
  EXPECT_EQ(c[c.size() - 5], "force_along_push_N");
  EXPECT_EQ(c[c.size() - 4], "force_along_lift_N");
  cm::Workspace workspace(sweep.evaluator());
  const cs::Posture posture{"reference", sweep.evaluator().posture("reference")};
  const cs::SweepRow row = sweep.row(workspace, posture);
  ASSERT_EQ(row.status, cs::PostureStatus::ok) << row.message;
  ASSERT_EQ(row.force_along.size(), 2u);
  const cm::HandForceAlong push = cm::hand_force_along(sweep.evaluator(), posture.q, {"hand_point"}, Eigen::Vector3d::UnitX());
  EXPECT_EQ(row.force_along[0], push.force);
  EXPECT_GE(row.force_along[0], row.sets[0].max_along[0] - 1e-9 * push.force);
  EXPECT_LE(row.force_along[0], row.sets[0].max_along[0] + 3 * tolerance);
  EXPECT_GE(row.force_along[1], row.sets[0].max_along[2] - 1e-9 * std::abs(row.force_along[1]));
  EXPECT_EQ(row.smallest_singular_value, push.smallest_singular_value);
  EXPECT_GT(row.smallest_singular_value, 0.03);
  cs::SweepOptions twice = force_at(1);
  twice.directions = {{"a", Eigen::Vector3d::UnitX()}, {"a", Eigen::Vector3d::UnitY()}};
  EXPECT_THROW(cs::Sweep(bundled("planar_arm.yaml"), twice), capkit::InvalidArgument);
  cs::SweepOptions zero = force_at(1);
  zero.directions = {{"a", Eigen::Vector3d::Zero()}};
  EXPECT_THROW(cs::Sweep(bundled("planar_arm.yaml"), zero), capkit::InvalidArgument);
}
