// The validation checks (validation.hpp) pass on a sound evaluation and fail on one made wrong on
// purpose: a moment arm of the wrong sign, gravity torques of the wrong sign, a non-positive-definite
// mass matrix, a polytope that sticks out of its set or misses part of it.
#include <gtest/gtest.h>

#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/human_capacity.hpp"
#include "capkit/musculoskeletal/model_file.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "capkit/musculoskeletal/validation.hpp"
#include "evaluator_test_util.hpp"
#include "shared_data.hpp"

namespace {

namespace cm = capkit::musculoskeletal;

struct Fixture : ::testing::Test {
  const cm::Evaluator evaluator{capkit::testing::test_arm()};
  const Eigen::VectorXd q = evaluator.posture("reference");
  const cm::Evaluation ev = cm::evaluate(evaluator, q, {"hand_point"});
};

using Validation = Fixture;

TEST_F(Validation, MomentArmsOfTheWrongSignFail) {
  const cm::ValidationCheck sound = cm::check_moment_arms(evaluator, ev);
  EXPECT_TRUE(sound.passed) << sound.detail;
  EXPECT_LT(sound.figure, 1e-7);
  cm::Evaluation wrong = ev;
  Eigen::Index coordinate = 0;
  wrong.N.col(1).cwiseAbs().maxCoeff(&coordinate);
  wrong.N(coordinate, 1) = -wrong.N(coordinate, 1);  // the triceps' largest moment arm, flipped
  const cm::ValidationCheck check = cm::check_moment_arms(evaluator, wrong);
  EXPECT_FALSE(check.passed);
  EXPECT_NEAR(check.figure, 2 * std::abs(ev.N(coordinate, 1)), 1e-6);
  EXPECT_NE(check.detail.find("muscle 'triceps' about coordinate '" + evaluator.coordinate_names()[static_cast<std::size_t>(coordinate)] + "'"),
            std::string::npos)
      << check.detail;
}

TEST_F(Validation, GravityTorquesOfTheWrongSignFail) {
  EXPECT_TRUE(cm::check_gravity_torques(evaluator, ev).passed);
  cm::Evaluation wrong = ev;
  wrong.gravity = -ev.gravity;
  const cm::ValidationCheck check = cm::check_gravity_torques(evaluator, wrong);
  EXPECT_FALSE(check.passed);
  EXPECT_GT(check.figure, 0.1);
}

TEST_F(Validation, MassMatrixMustBePositiveDefinite) {
  EXPECT_TRUE(cm::check_mass_matrix(evaluator, ev).passed);
  cm::Evaluation wrong = ev;
  wrong.M.row(0).setZero();
  wrong.M.col(0).setZero();
  const cm::ValidationCheck check = cm::check_mass_matrix(evaluator, wrong);
  EXPECT_FALSE(check.passed);
  EXPECT_NE(check.detail.find("is not positive definite"), std::string::npos) << check.detail;
  EXPECT_NE(check.detail.find("which moves body"), std::string::npos) << check.detail;
}

// The 7-DOF arm at shoulder elevation 0: M is singular along elv_angle, which moves no body there (a
// coordinate singularity): reported, not failed (validate_command_test: every check at the model's
// named postures passes).
TEST(ValidationAtASingularity, ACoordinateSingularityIsReportedNotFailed) {
  const cm::Evaluator arm(cm::load_model(capkit::testing::source_dir() / "data/models/upper_limb_7dof.yaml"));
  const cm::Evaluation at_side = cm::evaluate(arm, arm.posture("arm_at_side_elbow_90"), {"hand_point"});
  const cm::ValidationCheck mass = cm::check_mass_matrix(arm, at_side);
  EXPECT_TRUE(mass.passed) << mass.detail;
  EXPECT_TRUE(mass.reported_only);
  EXPECT_NE(mass.detail.find("a coordinate singularity: M is singular along 1 direction(s) of q that move no body, (elv_angle"),
            std::string::npos) << mass.detail;
  EXPECT_GT(mass.figure, 1e-6);  // λ_min / λ_max over the other directions
}

// The force polytope against Ipopt: as computed it passes; 1.2 times larger it sticks out of the set;
// 0.8 times as large its facets miss more than the tolerance.
TEST_F(Validation, PolytopeSupportFailsOutsideOrShortOfTheSet) {
  const cm::HumanCapacity h = cm::human_capacity(evaluator, q, {"hand_point"});
  ASSERT_TRUE(h.force_polytope);
  const capkit::IchmProblem problem = cm::force_polytope_problem(h.evaluation, h.task);
  cm::ValidationOptions options;
  options.support = {12, 3, 12};
  const auto check = [&](double factor) {
    const Eigen::MatrixXd V = h.force_polytope->polytope.vertices();
    const Eigen::VectorXd c = V.rowwise().mean();
    const Eigen::MatrixXd scaled = (factor * (V.colwise() - c)).colwise() + c;
    return cm::check_polytope_support("force_polytope", problem, capkit::Polytope::from_vertices(scaled), 1.0, "N", options);
  };
  const cm::ValidationCheck as_computed = check(1.0), larger = check(1.2), smaller = check(0.8);
  EXPECT_TRUE(as_computed.passed) << as_computed.detail;
  EXPECT_LE(as_computed.figure, 1.0 + 1e-6);
  EXPECT_FALSE(larger.passed) << larger.detail;
  EXPECT_FALSE(smaller.passed) << smaller.detail;
  EXPECT_GT(smaller.figure, 1.0);
}

TEST_F(Validation, TheTestArmPassesEveryCheck) {
  cm::ValidationOptions options;
  options.support = {8, 1, 8};
  const cm::ModelValidation v = cm::validate(evaluator, {{"reference", q}}, {"hand_point"}, options);
  for (const cm::ValidationCheck& c : v.checks) EXPECT_TRUE(c.passed || c.reported_only) << c.name << ": " << c.detail;
  EXPECT_TRUE(v.passed());
}

}  // namespace
