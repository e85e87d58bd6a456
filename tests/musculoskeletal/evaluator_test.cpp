// Evaluator against oracles: finite differences of l(q), of the marker position and of the
// potential energy; Simbody's kinetic energy for M; coupled projections; threads.
#include "capkit/musculoskeletal/evaluator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <filesystem>
#include <random>

#include "capkit/musculoskeletal/model_yaml.hpp"
#include "error_message.hpp"
#include "evaluator_test_util.hpp"
#include "shared_data.hpp"

namespace cm = capkit::musculoskeletal;

namespace {

using capkit::testing::central_difference;
using capkit::testing::random_postures;
using capkit::testing::test_arm;

double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1e-12, b.norm());
}

}  // namespace

TEST(Evaluator, IndependentCoordinatesSkipLockedAndCoupled) {
  const cm::Evaluator e(test_arm());
  EXPECT_EQ(e.coordinate_names(), (std::vector<std::string>{"sh_x", "sh_y", "elbow_flex", "wrist_flex"}));
  EXPECT_EQ(e.mobilities(), 7);  // 3 ball + 2 custom elbow + 2 wrist
  const Eigen::VectorXd q = e.default_posture();
  EXPECT_DOUBLE_EQ(q(0), 0.1);
  EXPECT_DOUBLE_EQ(q(2), 0.6);
  const Eigen::VectorXd all = e.all_coordinates(q);
  EXPECT_DOUBLE_EQ(all(2), 0.2);              // locked sh_z at its default
  EXPECT_DOUBLE_EQ(all(5), 0.3 * q(3) + 0.1);  // coupled wrist_dev
  const Eigen::VectorXd ref = e.posture("reference");
  EXPECT_DOUBLE_EQ(ref(0), 0.3);
  EXPECT_DOUBLE_EQ(ref(1), -0.2);
  EXPECT_DOUBLE_EQ(ref(2), 1.2);
  EXPECT_THROW(
      {
        try {
          (void)e.posture("nope");
        } catch (const capkit::InvalidArgument& ex) {
          EXPECT_STREQ(ex.what(),
                       "Evaluator::posture: argument 'name' is 'nope', which is no posture of model "
                       "'test_arm' (postures: reference)");
          throw;
        }
      },
      capkit::InvalidArgument);
}

TEST(Evaluator, MomentArmsMatchFiniteDifferencesOfLengthsWithWrapping) {
  const cm::Model model = test_arm();
  const cm::Evaluator e(model);
  cm::Model straight = model;
  for (auto& m : straight.muscles) m.wraps.clear();
  const cm::Evaluator e_straight(straight);
  cm::Workspace w(e);
  std::vector<int> wrapped(model.muscles.size(), 0);
  for (const Eigen::VectorXd& q : random_postures(e, 40, 7)) {
    const cm::Evaluation ev = cm::evaluate(e, w, q, {"hand_point"});
    const Eigen::MatrixXd D = central_difference([&](const Eigen::VectorXd& x) { return cm::muscle_lengths(e, x); }, q, 1e-6);
    const Eigen::VectorXd l_straight = cm::muscle_lengths(e_straight, q);
    for (Eigen::Index k = 0; k < ev.l.size(); ++k) {
      if (ev.l(k) > l_straight(k) + 1e-9) ++wrapped[static_cast<std::size_t>(k)];
      EXPECT_LT(relative_error(ev.L.row(k), D.row(k)), 1e-6)
          << model.muscles[static_cast<std::size_t>(k)].name << " at q = " << q.transpose() << "\nL  = " << ev.L.row(k)
          << "\nFD = " << D.row(k);
    }
    EXPECT_TRUE(ev.N.isApprox(-ev.L.transpose()));
    EXPECT_TRUE(ev.l.isApprox(cm::muscle_lengths(e, q)));
  }
  // The wrapped muscles did wrap at some postures (and not at all): the test covers both.
  for (const char* name : {"triceps", "deltoid"}) {
    const auto k = static_cast<std::size_t>(
        std::find_if(model.muscles.begin(), model.muscles.end(), [&](const cm::Muscle& m) { return m.name == name; }) -
        model.muscles.begin());
    EXPECT_GT(wrapped[k], 0) << name;
  }
}

TEST(Evaluator, JacobianMatchesFiniteDifferencesOfTheMarker) {
  const cm::Evaluator e(test_arm());
  for (const capkit::multibody::EndEffector& ee : {capkit::multibody::EndEffector{"hand_point"}, capkit::multibody::EndEffector{"palm", {0.01, 0.02, -0.03}},
                                   capkit::multibody::EndEffector{"fore", {0.0, -0.1, 0.0}}}) {
    for (const Eigen::VectorXd& q : random_postures(e, 10, 3)) {
      const cm::Evaluation ev = cm::evaluate(e, q, ee);
      const Eigen::MatrixXd D = central_difference(
          [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return capkit::multibody::end_effector_pose(e, x, ee).translation(); }, q, 1e-6);
      EXPECT_LT(relative_error(ev.J, D), 1e-7) << ee.frame;
      EXPECT_TRUE(ev.J.isApprox(ev.J6.bottomRows<3>()));
      EXPECT_TRUE(ev.position.isApprox(capkit::multibody::end_effector_pose(e, q, ee).translation()));
      // Angular rows: ω× = Ṙ Rᵀ, by finite differences of the frame rotation.
      for (Eigen::Index i = 0; i < q.size(); ++i) {
        Eigen::VectorXd a = q, b = q;
        a(i) += 1e-6;
        b(i) -= 1e-6;
        const Eigen::Matrix3d W = (capkit::multibody::end_effector_pose(e, a, ee).linear() - capkit::multibody::end_effector_pose(e, b, ee).linear()) /
                                  2e-6 * ev.pose.linear().transpose();
        const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
        EXPECT_LT((omega - ev.J6.col(i).head<3>()).norm(), 1e-7 * std::max(1.0, omega.norm()));
      }
    }
  }
}

TEST(Evaluator, MassMatrixGivesSimbodysKineticEnergy) {
  const cm::Evaluator e(test_arm());
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  for (const Eigen::VectorXd& q : random_postures(e, 10, 5)) {
    const cm::Evaluation ev = cm::evaluate(e, q, {"hand_point"});
    EXPECT_TRUE(ev.M.isApprox(ev.M.transpose(), 1e-12));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(ev.M).eigenvalues().minCoeff(), 0.0);
    for (int k = 0; k < 3; ++k) {
      Eigen::VectorXd u(e.dof());
      for (Eigen::Index i = 0; i < u.size(); ++i) u(i) = n01(rng);
      const double T = capkit::multibody::kinetic_energy(e, q, u);
      EXPECT_NEAR(0.5 * u.dot(ev.M * u), T, 1e-12 * std::max(1.0, T));
    }
  }
}

TEST(Evaluator, GravityIsTheGradientOfThePotentialEnergy) {
  const cm::Evaluator e(test_arm());
  for (const Eigen::VectorXd& q : random_postures(e, 10, 9)) {
    const cm::Evaluation ev = cm::evaluate(e, q, {"hand_point"});
    const Eigen::MatrixXd D = central_difference(
        [&](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, capkit::multibody::potential_energy(e, x)); }, q, 1e-6);
    EXPECT_LT(relative_error(ev.gravity.transpose(), D), 1e-7) << ev.gravity.transpose() << "\n" << D;
  }
}

TEST(Evaluator, ParallelEvaluationEqualsSerialBitForBit) {
  const cm::Evaluator e(test_arm());
  capkit::testing::expect_parallel_equals_serial(e, random_postures(e, 64, 21), 4, "hand_point");
}

TEST(Evaluator, BundledModelsMomentArmsMatchFiniteDifferences) {
  for (const char* file : {"data/models/planar_arm.yaml", "data/models/upper_limb_7dof.yaml"}) {
    const auto path = capkit::testing::source_dir() / file;
    if (!std::filesystem::exists(path)) continue;  // the models land separately
    const cm::Evaluator e(cm::load_model(path));
    for (const Eigen::VectorXd& q : random_postures(e, 5, 13)) {
      const cm::Evaluation ev = cm::evaluate(e, q, {e.model().end_effector});
      const Eigen::MatrixXd D =
          central_difference([&](const Eigen::VectorXd& x) { return cm::muscle_lengths(e, x); }, q, 1e-6);
      for (Eigen::Index k = 0; k < ev.l.size(); ++k)
        EXPECT_LT(relative_error(ev.L.row(k), D.row(k)), 1e-6)
            << file << " " << e.muscle_names()[static_cast<std::size_t>(k)] << " at " << q.transpose();
    }
  }
}

// A model that validates but whose muscle is absurdly long (a path point 1e18 m away, found by
// fuzzing) is refused at evaluation with the muscle's name.
TEST(Evaluator, AnAbsurdMuscleLengthNamesTheMuscle) {
  cm::Model m = capkit::testing::test_arm();
  m.muscles[0].path[0].location = Eigen::Vector3d(0, 0, 1e18);
  const cm::Evaluator e(m);
  capkit::testing::expect_message<capkit::InvalidArgument>(
      [&] { (void)cm::evaluate(e, e.default_posture(), {"hand_point"}); },
      "evaluate: muscle '" + m.muscles[0].name + "': muscle_force_bounds: argument 'musculotendon_length' is 1e+18 m");
}

// An absurd centre of mass (1e308 m, found by fuzzing) overflowed Simbody's shift of the inertia to
// the body origin: the model's validation refuses it, naming the body and the field, before Simbody
// sees it.
TEST(Evaluator, MassPropertiesSimbodyCannotTakeAreAModelErrorNamingTheBody) {
  cm::Model m = capkit::testing::test_arm();
  m.bodies[0].com = Eigen::Vector3d(-1e308, -0.12, 0.005);
  capkit::testing::expect_message<capkit::ModelError>(
      [&] { const cm::Evaluator e(m); },
      "bodies[0].com: body 'upper' com is 1e+308 m from the body origin, beyond 1000000 m (what the dynamics can "
      "take)");
}
