// human_capacity(): the polytopes' vertices satisfy the original constraints with their muscle
// forces / velocities, and the gravity bias shifts the force set; the planar arm's 2-D sets equal LP
// (CLP) and NLP (Ipopt) solves of the original 3-D constraints restricted to the plane; the
// ellipsoids equal their closed forms computed another way; task axes and singular postures are
// reported with clear messages.
#include "capkit/musculoskeletal/human_capacity.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <filesystem>
#include <random>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "capkit/capacity/algorithms/support_check.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "shared_data.hpp"

namespace cm = capkit::musculoskeletal;

namespace {

cm::Evaluator bundled(const std::string& name) {
  return cm::Evaluator(cm::load_model(capkit::testing::source_dir() / "data/models" / name));
}

// Seeded unit directions in dim dimensions.
Eigen::MatrixXd directions(Eigen::Index dim, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd C(dim, count);
  for (int k = 0; k < count; ++k) {
    for (Eigen::Index i = 0; i < dim; ++i) C(i, k) = g(rng);
    C.col(k).normalize();
  }
  return C;
}

// The sets `on` from an evaluation (human_capacity's evaluation overload).
cm::HumanCapacity sets(const cm::Evaluation& ev, const cm::TaskSpace& task, cm::HumanMetricSwitches on,
                       cm::HumanCapacityOptions options = {}) {
  options.compute = on;
  return cm::human_capacity(ev, task, options);
}
constexpr cm::HumanMetricSwitches kForcePolytope{true, false, false, false, false, false};
constexpr cm::HumanMetricSwitches kVelocityPolytope{false, true, false, false, false, false};
constexpr cm::HumanMetricSwitches kForceEllipsoid{false, false, false, true, false, false};
constexpr cm::HumanMetricSwitches kEllipsoids{false, false, false, true, true, true};

template <typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST(HumanCapacity, VerticesSatisfyTheConstraintsOfTheUpperLimb) {
  const cm::Evaluator e = bundled("upper_limb_7dof.yaml");
  cm::HumanCapacityOptions options;
  options.force.tolerance = 10.0;
  options.velocity.tolerance = 0.05;
  options.acceleration.tolerance = 1.0;
  const Eigen::VectorXd q = e.default_posture();
  const cm::HumanCapacity h = cm::human_capacity(e, q, {"hand_point"}, options);
  const cm::Evaluation& ev = h.evaluation;
  EXPECT_EQ(h.tau_bias, ev.gravity);
  EXPECT_EQ(h.task.axes, std::vector<int>({0, 1, 2}));  // a 3-D model keeps the three axes
  EXPECT_TRUE(h.task.automatic);
  EXPECT_TRUE(h.task.note.empty());
  ASSERT_TRUE(h.force_polytope && h.velocity_polytope && h.acceleration_polytope && h.force_ellipsoid && h.velocity_ellipsoid &&
              h.acceleration_ellipsoid);
  const double F_scale = ev.F_max.norm();
  // Force: J^T f = N F - g, F in its box.
  const Eigen::MatrixXd& f = h.force_polytope->polytope.vertices();
  ASSERT_GT(f.cols(), 3);
  for (Eigen::Index k = 0; k < f.cols(); ++k) {
    const Eigen::VectorXd F = h.force_polytope->inputs.muscle_forces.col(k);
    EXPECT_LT((ev.J.transpose() * f.col(k) - (ev.N * F - ev.gravity)).norm(), 1e-6 * F_scale);
    EXPECT_TRUE((F.array() >= ev.F_min.array() - 1e-9 * F_scale).all());
    EXPECT_TRUE((F.array() <= ev.F_max.array() + 1e-9 * F_scale).all());
  }
  EXPECT_TRUE(h.force_polytope->report.converged) << h.force_polytope->report.summary();
  // Velocity: x = J dq with -N^T dq = dl in its box.
  const Eigen::MatrixXd& v = h.velocity_polytope->polytope.vertices();
  for (Eigen::Index k = 0; k < v.cols(); ++k) {
    const Eigen::VectorXd dq = h.velocity_polytope->inputs.joint_velocities.col(k), dl = h.velocity_polytope->inputs.muscle_velocities.col(k);
    EXPECT_LT((v.col(k) - ev.J * dq).norm(), 1e-9 * std::max(1.0, v.col(k).norm()));
    EXPECT_LT((-ev.N.transpose() * dq - dl).norm(), 1e-9 * std::max(1.0, dl.norm()));
    EXPECT_TRUE((dl.array() >= ev.dl_min.array() - 1e-9).all() && (dl.array() <= ev.dl_max.array() + 1e-9).all());
  }
  // Acceleration: x = J ddq with M ddq = N F - g.
  const Eigen::MatrixXd& a = h.acceleration_polytope->polytope.vertices();
  for (Eigen::Index k = 0; k < a.cols(); ++k) {
    const Eigen::VectorXd ddq = h.acceleration_polytope->inputs.joint_accelerations.col(k), F = h.acceleration_polytope->inputs.muscle_forces.col(k);
    EXPECT_LT((a.col(k) - ev.J * ddq).norm(), 1e-9 * std::max(1.0, a.col(k).norm()));
    EXPECT_LT((ev.M * ddq - (ev.N * F - ev.gravity)).norm(), 1e-6 * F_scale);
  }
  // Without the bias the set differs (gravity costs force): the supports change.
  options.gravity_bias = false;
  options.compute = {true, false, false, false, false, false};
  const cm::HumanCapacity free = cm::human_capacity(e, q, {"hand_point"}, options);
  EXPECT_TRUE(free.tau_bias.isZero());
  const Eigen::Vector3d up(0, 1, 0);
  EXPECT_GT(capkit::support(free.force_polytope->polytope, up), capkit::support(h.force_polytope->polytope, up) + 1.0);
}

TEST(HumanCapacity, SwitchesComputeOnlyTheSetsAskedFor) {
  const cm::Evaluator e = bundled("planar_arm.yaml");
  cm::HumanCapacityOptions options;
  options.compute = {false, true, false, true, false, true};
  const cm::HumanCapacity h = cm::human_capacity(e, e.default_posture(), {"hand"}, options);
  EXPECT_FALSE(h.force_polytope);
  EXPECT_TRUE(h.velocity_polytope);
  EXPECT_FALSE(h.acceleration_polytope);
  EXPECT_TRUE(h.force_ellipsoid);
  EXPECT_FALSE(h.velocity_ellipsoid);
  EXPECT_TRUE(h.acceleration_ellipsoid);
}

// The force ellipsoid { f | J_tᵀ f = N F, ‖F / F_max‖ ≤ 1 }: its support equals
// √(cᵀ (J_t K⁻¹ J_tᵀ)⁻¹ c), K = N diag(F_max)² Nᵀ (the least-norm F; here by linear solves, not the
// eigen-decomposition the ellipsoid comes from); on the planar arm, where J_t is square and f = J_t⁻ᵀ N F,
// it also equals max over the F ball of cᵀ J_t⁻ᵀ N F = ‖diag(F_max) Nᵀ J_t⁻¹ c‖.
TEST(HumanCapacity, ForceEllipsoidSupportEqualsTheClosedFormFromJNAndTheForceBounds) {
  for (const char* model : {"upper_limb_7dof.yaml", "planar_arm.yaml"}) {
    const cm::Evaluator e = bundled(model);
    const cm::Evaluation ev = cm::evaluate(e, e.default_posture(), {e.model().end_effector});
    const cm::TaskSpace task = cm::task_space(e, {e.model().end_effector}, ev);
    const capkit::Ellipsoid E = *sets(ev, task, kForceEllipsoid).force_ellipsoid;
    ASSERT_EQ(E.dim(), task.J.rows()) << model;
    EXPECT_TRUE(E.center().isZero());
    const Eigen::MatrixXd K = ev.N * ev.F_max.array().square().matrix().asDiagonal() * ev.N.transpose();
    const Eigen::MatrixXd S = task.J * K.ldlt().solve(task.J.transpose());
    const Eigen::MatrixXd C = directions(task.J.rows(), 40, 7);
    for (Eigen::Index k = 0; k < C.cols(); ++k) {
      const Eigen::VectorXd c = C.col(k);
      const double closed = std::sqrt(c.dot(S.ldlt().solve(c)));
      EXPECT_NEAR(capkit::support(E, c), closed, 1e-9 * closed) << model;
      if (task.J.rows() == task.J.cols()) {
        const double image = (ev.F_max.asDiagonal() * ev.N.transpose() * task.J.lu().solve(c)).norm();
        EXPECT_NEAR(capkit::support(E, c), image, 1e-9 * image) << model;
      }
    }
  }
}

// A muscle with F_max = 0 (a fibre out of its force–length range) is held at F = 0: the closed form
// with the zero in diag(F_max) (K = N diag(F_max)² Nᵀ, and on the square planar J_t the image of the
// F ball) still gives the support.
TEST(HumanCapacity, ForceEllipsoidHoldsMusclesWithoutForceAtZero) {
  const cm::Evaluator e = bundled("planar_arm.yaml");
  cm::Evaluation ev = cm::evaluate(e, e.default_posture(), {"hand"});
  ev.F_max(1) = 0.0;
  ev.F_max(4) = 0.0;
  const cm::TaskSpace task = cm::task_space(e, {"hand"}, ev);
  const capkit::Ellipsoid E = *sets(ev, task, kForceEllipsoid).force_ellipsoid;
  const Eigen::MatrixXd K = ev.N * ev.F_max.array().square().matrix().asDiagonal() * ev.N.transpose();
  const Eigen::MatrixXd S = task.J * K.ldlt().solve(task.J.transpose());
  const Eigen::MatrixXd C = directions(2, 20, 5);
  for (Eigen::Index k = 0; k < C.cols(); ++k) {
    const Eigen::VectorXd c = C.col(k);
    const double image = (ev.F_max.asDiagonal() * ev.N.transpose() * task.J.lu().solve(c)).norm();
    EXPECT_NEAR(capkit::support(E, c), image, 1e-9 * image);
    EXPECT_NEAR(capkit::support(E, c), std::sqrt(c.dot(S.ldlt().solve(c))), 1e-9 * image);
  }
}

// The velocity ellipsoid { J_t q̇ | ‖diag(dl_max)⁻¹ Nᵀ q̇‖ ≤ 1 } is the image of the unit ball by
// J_t K^{-1/2}, K = N diag(dl_max)⁻² Nᵀ: radii its singular values, axes its left singular vectors;
// the acceleration ellipsoid's radii are the singular values of J_t M⁻¹ N diag(F_max).
TEST(HumanCapacity, VelocityAndAccelerationEllipsoidRadiiAreSingularValues) {
  for (const char* model : {"upper_limb_7dof.yaml", "planar_arm.yaml"}) {
    const cm::Evaluator e = bundled(model);
    const cm::Evaluation ev = cm::evaluate(e, e.default_posture(), {e.model().end_effector});
    const cm::TaskSpace task = cm::task_space(e, {e.model().end_effector}, ev);
    const Eigen::MatrixXd K = ev.N * ev.dl_max.array().square().inverse().matrix().asDiagonal() * ev.N.transpose();
    const Eigen::MatrixXd V = task.J * Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).operatorInverseSqrt();
    const Eigen::JacobiSVD<Eigen::MatrixXd> sv(V, Eigen::ComputeFullU);
    const cm::HumanCapacity ellipsoids = sets(ev, task, kEllipsoids);
    const capkit::Ellipsoid& Ev = *ellipsoids.velocity_ellipsoid;
    ASSERT_EQ(Ev.dim(), task.J.rows());
    for (Eigen::Index i = 0; i < Ev.dim(); ++i) {
      EXPECT_NEAR(Ev.radii()(i), sv.singularValues()(i), 1e-9 * sv.singularValues()(0)) << model;
      EXPECT_NEAR(std::abs(Ev.axes().col(i).dot(sv.matrixU().col(i))), 1.0, 1e-6) << model;
    }
    const Eigen::MatrixXd A = task.J * ev.M.ldlt().solve(ev.N * ev.F_max.asDiagonal());
    const Eigen::VectorXd sa = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
    const capkit::Ellipsoid& Ea = *ellipsoids.acceleration_ellipsoid;
    for (Eigen::Index i = 0; i < Ea.dim(); ++i) EXPECT_NEAR(Ea.radii()(i), sa(i), 1e-9 * sa(0)) << model;
  }
}

TEST(HumanCapacity, ThePlanarArmsAutomaticTaskSpaceIsItsPlane) {
  const cm::Evaluator e = bundled("planar_arm.yaml");
  const cm::Evaluation ev = cm::evaluate(e, e.default_posture(), {"hand"});
  EXPECT_EQ(ev.J.row(2).norm(), 0.0);
  const cm::TaskSpace t = cm::task_space(e, {"hand"}, ev);
  EXPECT_EQ(t.axes, std::vector<int>({0, 1}));
  EXPECT_EQ(t.basis, Eigen::MatrixXd::Identity(2, 3));
  EXPECT_TRUE(t.automatic);
  EXPECT_EQ(t.note, "the end effector moves along x,y only (J has rank 2 at the 67 postures sampled over the model's "
                    "coordinate ranges), so the task space is x,y");
  EXPECT_EQ(t.J, ev.J.topRows(2));
  const cm::TaskSpace given = cm::task_space(ev, std::vector<int>{2, 0});
  EXPECT_FALSE(given.automatic);
  EXPECT_EQ(given.J.row(0), ev.J.row(2));
  EXPECT_EQ(given.J.row(1), ev.J.row(0));
  EXPECT_EQ(cm::task_axes_name(given.axes), "z,x");
}

// The planar arm with everything fixed in ground (its joint frames, path points, pulleys, gravity)
// turned by R: the same arm moving in the plane R (x–y).
cm::Model turned(cm::Model model, const Eigen::Matrix3d& R) {
  const Eigen::Isometry3d X(R);
  model.gravity = R * model.gravity;
  for (capkit::multibody::Joint& j : model.joints)
    if (j.parent == "ground") j.parent_frame = X * j.parent_frame;
  for (cm::WrapObject& w : model.wrap_surfaces)
    if (w.body == "ground") w.pose = X * w.pose;
  for (cm::Muscle& m : model.muscles)
    for (cm::PathPoint& p : m.path)
      if (p.body == "ground") p.location = R * p.location;
  return model;
}

// The automatic task space follows a tilted plane of motion: its basis spans R (x–y), the sets are
// bounded (not with x, y, z: a hand force across the plane costs no torque) and are the planar
// arm's turned by R (the ellipsoids' supports agree, exactly; the force polytope's to its tolerance).
TEST(HumanCapacity, TheAutomaticTaskSpaceFollowsATiltedPlaneOfMotion) {
  const cm::Model planar_model = cm::load_model(capkit::testing::source_dir() / "data/models/planar_arm.yaml");
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY())).toRotationMatrix();
  const cm::Evaluator planar(planar_model), tilted(turned(planar_model, R));
  const cm::TaskSpace t = cm::hand_motion_task_space(tilted, {"hand"});
  ASSERT_EQ(t.basis.rows(), 2);
  EXPECT_TRUE(t.axes.empty());
  EXPECT_TRUE(t.automatic);
  EXPECT_LT((t.basis * t.basis.transpose() - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((t.basis * R.col(2)).norm(), 1e-9);  // the plane's normal is across the task space
  EXPECT_EQ(t.note.rfind("the end effector moves along 2 directions (J has rank 2 at the 67 postures sampled over "
                         "the model's coordinate ranges) tilted from the ground axes, so the task space is the "
                         "principal directions of its motion (its motion across them: ", 0), 0u) << t.note;
  EXPECT_EQ(cm::task_space_name(t).rfind("principal directions of the hand's motion over the model's ranges: (", 0), 0u);
  EXPECT_EQ(cm::task_coordinate_name(t, 1), "p2");

  cm::HumanCapacityOptions options;
  options.force.tolerance = 0.5;
  const Eigen::VectorXd q = planar.posture("reference");
  const cm::HumanCapacity flat = cm::human_capacity(planar, q, {"hand"}, options);
  const cm::HumanCapacity tilt = cm::human_capacity(tilted, q, {"hand"}, options);
  ASSERT_TRUE(tilt.failures.empty()) << tilt.failures.begin()->second;
  EXPECT_EQ(tilt.task.basis, t.basis);
  // A direction c of the tilted task space is the planar arm's (Rᵀ Pᵀ c)_xy.
  const Eigen::MatrixXd C = directions(2, 20, 3);
  for (Eigen::Index k = 0; k < C.cols(); ++k) {
    const Eigen::VectorXd c = C.col(k);
    const Eigen::VectorXd d = (R.transpose() * t.basis.transpose() * c).head(2);
    ASSERT_NEAR(d.norm(), 1.0, 1e-9);
    EXPECT_NEAR(capkit::support(*tilt.force_ellipsoid, c), capkit::support(*flat.force_ellipsoid, d), 1e-6);
    EXPECT_NEAR(capkit::support(*tilt.velocity_ellipsoid, c), capkit::support(*flat.velocity_ellipsoid, d), 1e-9);
    EXPECT_NEAR(capkit::support(tilt.force_polytope->polytope, c), capkit::support(flat.force_polytope->polytope, d),
                2 * options.force.tolerance);
  }
  // In x, y, z the force sets of the tilted arm are unbounded.
  options.task_axes = std::vector<int>{0, 1, 2};
  const cm::HumanCapacity xyz = cm::human_capacity(tilted, q, {"hand"}, options);
  EXPECT_EQ(xyz.failure_kinds.at("force_polytope").kind, capkit::metrics::FailureKind::unbounded_set);
  EXPECT_EQ(xyz.failure_kinds.at("force_ellipsoid").kind, capkit::metrics::FailureKind::unbounded_set);
}

// task_space(evaluation, directions) keeps the directions and recomputes J; a basis whose rows are
// not orthonormal is refused.
TEST(HumanCapacity, TaskSpaceDirectionsAreCheckedAndReprojected) {
  const cm::Evaluator e = bundled("upper_limb_7dof.yaml");
  const cm::Evaluation ev = cm::evaluate(e, e.default_posture(), {"hand_point"});
  cm::TaskSpace d = cm::task_space(ev, std::vector<int>{1});
  d.basis << 0.6, 0.8, 0;
  d.axes.clear();
  const cm::TaskSpace t = cm::task_space(ev, d);
  EXPECT_TRUE(t.J.isApprox(d.basis * ev.J));
  d.basis << 1, 1, 0;
  EXPECT_EQ(message_of([&] { (void)cm::task_space(ev, d); }),
            "task_space: argument 'directions' has a basis whose rows are not orthonormal (to 1e-9)");
}

// The 2-D force polytope of the planar arm (exact: ICHM tolerance 0) against the original 3-D
// constraints { f ∈ ℝ³ | Jᵀ f = N F − g, F_min ≤ F ≤ F_max } restricted to the plane f_z = 0, solved
// by CLP for each direction, and against Ipopt on the 2-D constraint set (check_support). The
// velocity and acceleration polytopes likewise against Ipopt, and the flat 3-D velocity polytope
// (bounded without a task space) has the same support in the plane.
TEST(HumanCapacity, PlanarArmPolytopesEqualSolvesOfTheOriginalConstraints) {
  const cm::Evaluator e = bundled("planar_arm.yaml");
  cm::HumanCapacityOptions options;
  options.force.tolerance = options.velocity.tolerance = options.acceleration.tolerance = 0.0;
  for (const char* posture : {"reference", "arm_horizontal_elbow_90"}) {
    const cm::HumanCapacity h = cm::human_capacity(e, e.posture(posture), {"hand"}, options);
    const cm::Evaluation& ev = h.evaluation;
    ASSERT_EQ(h.force_polytope->polytope.dim(), 2);
    const Eigen::Index n = ev.J.cols(), L = ev.N.cols();
    // Variables (f ∈ ℝ³, F ∈ ℝᴸ): Jᵀ f − N F = −g, f_z = 0.
    Eigen::MatrixXd A(n, 3 + L);
    A << ev.J.transpose(), -ev.N;
    Eigen::VectorXd lo(3 + L), hi(3 + L);
    const double inf = std::numeric_limits<double>::infinity();
    lo << -inf, -inf, 0.0, ev.F_min;
    hi << inf, inf, 0.0, ev.F_max;
    capkit::ClpSolver clp(capkit::LinearProgram(A, -ev.gravity, -ev.gravity, lo, hi));
    const Eigen::MatrixXd C = directions(2, 60, 11);
    const double scale = ev.F_max.maxCoeff() * ev.N.cwiseAbs().maxCoeff() / ev.J.norm();
    for (Eigen::Index k = 0; k < C.cols(); ++k) {
      Eigen::VectorXd c = Eigen::VectorXd::Zero(3 + L);
      c.head(2) = C.col(k);
      const capkit::LpResult r = clp.maximize(c);
      ASSERT_TRUE(r.optimal()) << r.message;
      EXPECT_NEAR(capkit::support(h.force_polytope->polytope, C.col(k)), r.objective, 1e-7 * scale) << posture;
    }
    const capkit::SupportCheckReport force = capkit::check_support(
        cm::force_polytope_problem(ev, h.task), h.force_polytope->polytope, capkit::SupportCheckOptions{40, 3, 40});
    EXPECT_EQ(force.ipopt_failures, 0);
    EXPECT_GE(force.directions, 40 + 4);
    EXPECT_LT(std::abs(force.max_inner_gap), 1e-6 * scale);
    EXPECT_LT(std::abs(force.max_outer_violation), 1e-6 * scale);
    for (const auto& [problem, polytope] :
         {std::pair{cm::velocity_polytope_problem(ev, h.task), h.velocity_polytope->polytope},
          std::pair{cm::acceleration_polytope_problem(ev, h.task), h.acceleration_polytope->polytope}}) {
      const capkit::SupportCheckReport check = capkit::check_support(problem, polytope, capkit::SupportCheckOptions{40, 5, 40});
      const double size = polytope.vertices().cwiseAbs().maxCoeff();
      EXPECT_LT(std::abs(check.max_inner_gap), 1e-6 * size) << posture;
      EXPECT_LT(std::abs(check.max_outer_violation), 1e-6 * size) << posture;
    }
    const capkit::CapacityPolytope<capkit::IchmReport> flat =
        *sets(ev, cm::task_space(ev, std::vector<int>{0, 1, 2}), kVelocityPolytope, options).velocity_polytope;
    EXPECT_EQ(flat.report.affine_dimension, 2);
    for (Eigen::Index k = 0; k < C.cols(); ++k) {
      const Eigen::Vector3d c(C(0, k), C(1, k), 0.0);
      const double h2 = capkit::support(h.velocity_polytope->polytope, C.col(k));
      EXPECT_NEAR(capkit::support(flat.polytope, c), h2, 1e-9 * std::max(1.0, std::abs(h2)));
    }
  }
}

TEST(HumanCapacity, SingularPosturesNameTheSingularity) {
  const cm::Evaluator e = bundled("planar_arm.yaml");
  // All three axes for a planar model: forces along z cost no torque.
  const cm::Evaluation ev = cm::evaluate(e, e.default_posture(), {"hand"});
  const cm::TaskSpace xyz = cm::task_space(ev, std::vector<int>{0, 1, 2});
  const cm::HumanCapacity singular = sets(ev, xyz, {true, true, true, true, true, true});
  const std::string m = singular.failures.at("force_polytope");
  EXPECT_NE(m.find("force_polytope: the posture q = (0.7854, 1.571) is singular in the task space x,y,z: J has "
                   "rank 2 < 3"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("a hand force along (0, 0, 1) needs no joint torque and the force set is unbounded"),
            std::string::npos)
      << m;
  EXPECT_FALSE(singular.force_polytope);
  EXPECT_FALSE(singular.force_ellipsoid);
  EXPECT_NE(singular.failures.at("force_ellipsoid").find("is singular in the task space x,y,z"), std::string::npos);
  EXPECT_EQ(singular.failures.size(), 2u);  // the velocity and acceleration sets are bounded (flat)
  EXPECT_TRUE(singular.velocity_polytope && singular.acceleration_polytope);
  cm::HumanCapacityOptions options;
  options.task_axes = std::vector<int>{0, 1, 2};
  EXPECT_EQ(cm::human_capacity(e, e.default_posture(), {"hand"}, options).failures.count("force_polytope"), 1u);
  // The stretched arm (elbow 0) is singular in its plane too; the velocity set stays bounded (flat).
  const Eigen::Vector2d straight(0.5, 0.0);
  const cm::Evaluation es = cm::evaluate(e, straight, {"hand"});
  const cm::TaskSpace xy = cm::task_space(e, {"hand"}, es);
  const cm::HumanCapacity stretched = sets(es, xy, {true, true, false, true, false, false});
  const std::string ms = stretched.failures.at("force_ellipsoid");
  EXPECT_NE(ms.find("force_ellipsoid: the posture q = (0.5, 0) is singular in the task space x,y: J has rank 1 < 2"),
            std::string::npos)
      << ms;
  EXPECT_NE(stretched.failures.at("force_polytope").find("is singular in the task space x,y"), std::string::npos);
  EXPECT_EQ(stretched.velocity_polytope->report.affine_dimension, 1);
}

TEST(HumanCapacity, RejectsBadTaskAxes) {
  const cm::Evaluator e = bundled("planar_arm.yaml");
  const cm::Evaluation ev = cm::evaluate(e, e.default_posture(), {"hand"});
  const auto axes = [&](std::vector<int> a) { return message_of([&] { (void)cm::task_space(ev, a); }); };
  EXPECT_EQ(axes({}), "task_space: argument 'task_axes' has 0 axes, expected 1 to 3 of 0 (x), 1 (y), 2 (z)");
  EXPECT_EQ(axes({0, 1, 2, 0}), "task_space: argument 'task_axes' has 4 axes, expected 1 to 3 of 0 (x), 1 (y), 2 (z)");
  EXPECT_EQ(axes({0, 3}), "task_space: argument 'task_axes' holds 3, expected 0 (x), 1 (y) or 2 (z)");
  EXPECT_EQ(axes({-1}), "task_space: argument 'task_axes' holds -1, expected 0 (x), 1 (y) or 2 (z)");
  EXPECT_EQ(axes({1, 0, 1}), "task_space: argument 'task_axes' holds axis y twice");
  EXPECT_THROW((void)cm::task_space(ev, std::vector<int>{}), capkit::InvalidArgument);
  cm::HumanCapacityOptions options;
  options.task_axes = std::vector<int>{0, 0};
  EXPECT_THROW((void)cm::human_capacity(e, e.default_posture(), {"hand"}, options), capkit::InvalidArgument);
  cm::TaskSpace flat = cm::task_space(e, {"hand"}, ev);
  flat.basis = Eigen::MatrixXd::Identity(2, 2);  // not k x 3
  EXPECT_EQ(message_of([&] { (void)cm::force_polytope_problem(ev, flat); }).rfind(
                "moving_coordinates: argument 'task_basis' is 2x2, expected 2x3", 0),
            0u);
}
