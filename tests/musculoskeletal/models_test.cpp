// Regression tests of the project's own models (data/models/): the planar arm against its closed
// forms (the published moment-arm matrix, two-link mass matrix, gravity and Jacobian), the 7-DOF
// upper limb against published moment arms and maximal isometric joint torques, and the bundled
// default's hand force polytope (bounded, containing the origin) by linear programming.
// Sources of every number: docs/models.md.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "capkit/capacity/lp/clp_solver.hpp"
#include "capkit/capacity/lp/linear_program.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "shared_data.hpp"

namespace cm = capkit::musculoskeletal;

namespace {

std::filesystem::path model_file(const std::string& name) {
  return capkit::testing::source_dir() / "data" / "models" / name;
}

Eigen::Index index_of(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Eigen::Index>(i);
  }
  ADD_FAILURE() << "no '" << name << "'";
  return 0;
}

// The largest isometric torque about coordinate j in direction sign (+1 or -1): the agonists (every
// muscle whose moment arm has that sign, or only those named in `agonists` if it is not empty)
// fully active (F_max), every other muscle passive (F_min).
double isometric_torque(const cm::Evaluation& e, const std::vector<std::string>& muscles,
                        Eigen::Index j, int sign, const std::vector<std::string>& agonists = {}) {
  double tau = 0.0;
  for (Eigen::Index k = 0; k < e.N.cols(); ++k) {
    const double r = e.N(j, k);
    bool active = sign * r > 0.0;
    if (active && !agonists.empty()) {
      active = std::find(agonists.begin(), agonists.end(), muscles[static_cast<std::size_t>(k)]) !=
               agonists.end();
    }
    tau += r * (active ? e.F_max(k) : e.F_min(k));
  }
  return tau;
}

// N = −∂l/∂q against central differences of the path lengths at seeded random postures of a
// bundled model (every wrap surface, via point and joint type of the data exercised).
void expect_moment_arms_are_minus_length_gradient(const cm::Evaluator& evaluator, int postures) {
  const Eigen::VectorXd lo = evaluator.q_min(), hi = evaluator.q_max();
  std::srand(3);
  for (int t = 0; t < postures; ++t) {
    const Eigen::VectorXd u = (Eigen::VectorXd::Random(lo.size()).array() + 1.0) / 2.0;
    const Eigen::VectorXd q = lo.array() + u.array() * (hi - lo).array();
    const cm::Evaluation e =
        cm::evaluate(evaluator, q, capkit::multibody::EndEffector{evaluator.model().end_effector, Eigen::Vector3d::Zero()});
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      constexpr double h = 1e-6;
      Eigen::VectorXd qp = q, qm = q;
      qp(i) += h;
      qm(i) -= h;
      const Eigen::VectorXd fd = -(cm::muscle_lengths(evaluator, qp) - cm::muscle_lengths(evaluator, qm)) / (2 * h);
      EXPECT_LT((fd.transpose() - e.N.row(i)).cwiseAbs().maxCoeff(), 1e-7)
          << evaluator.coordinate_names()[static_cast<std::size_t>(i)] << " at q = " << q.transpose();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// planar_arm.yaml: Table 1 of J Neurosci 29(40):12606 (2009) and the two-link closed forms.

constexpr double kL1 = 0.31, kL2 = 0.34, kM1 = 1.93, kM2 = 1.52, kI1 = 0.04, kI2 = 0.06;
constexpr double kC1 = 0.5772 * kL1, kC2 = 0.511 * kL2;
constexpr double kG = 9.80665;

Eigen::MatrixXd published_moment_arms() {  // n x L: shoulder, elbow rows; muscles in file order
  Eigen::MatrixXd D(2, 6);
  D << 0.0536, -0.0536, 0.0, 0.0, 0.0386, -0.0388,  //
      0.0, 0.0, 0.0316, -0.0267, 0.0427, -0.0300;
  return D;
}

class PlanarArm : public ::testing::Test {
 protected:
  PlanarArm() : evaluator_(cm::load_model(model_file("planar_arm.yaml"))) {}
  cm::Evaluation at(double q1, double q2) const {
    return cm::evaluate(evaluator_, Eigen::Vector2d(q1, q2), capkit::multibody::EndEffector{"hand", Eigen::Vector3d::Zero()});
  }
  cm::Evaluator evaluator_;
};

TEST_F(PlanarArm, CoordinatesMusclesAndDefault) {
  EXPECT_EQ(evaluator_.coordinate_names(), (std::vector<std::string>{"shoulder_flexion", "elbow_flexion"}));
  EXPECT_EQ(evaluator_.muscle_names(),
            (std::vector<std::string>{"shoulder_flexor", "shoulder_extensor", "elbow_flexor",
                                      "elbow_extensor", "biarticular_flexor", "biarticular_extensor"}));
  EXPECT_TRUE(evaluator_.default_posture().isApprox(evaluator_.posture("reference")));
}

TEST_F(PlanarArm, MomentArmsAreThePublishedMatrixOverTheWholeRange) {
  const Eigen::MatrixXd D = published_moment_arms();
  const Eigen::VectorXd lo = evaluator_.q_min(), hi = evaluator_.q_max();
  for (int a = 0; a <= 6; ++a) {
    for (int b = 0; b <= 6; ++b) {
      const double q1 = lo(0) + (hi(0) - lo(0)) * a / 6.0, q2 = lo(1) + (hi(1) - lo(1)) * b / 6.0;
      const cm::Evaluation e = at(q1, q2);
      EXPECT_LT((e.N - D).cwiseAbs().maxCoeff(), 1e-9) << "q = " << q1 << ", " << q2 << "\n" << e.N;
    }
  }
}

TEST_F(PlanarArm, MomentArmsAreMinusTheLengthGradient) {
  expect_moment_arms_are_minus_length_gradient(evaluator_, 50);
}

TEST_F(PlanarArm, LengthsAreLinearInTheAngles) {
  const Eigen::MatrixXd D = published_moment_arms();
  const Eigen::Vector2d q0 = evaluator_.posture("reference");
  const Eigen::VectorXd l0 = at(q0(0), q0(1)).l;
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(-0.3, 0.1), Eigen::Vector2d(2.2, 2.5),
                                  Eigen::Vector2d(1.0, 0.0)}) {
    const Eigen::VectorXd expected = l0 - D.transpose() * (q - q0);
    EXPECT_LT((at(q(0), q(1)).l - expected).cwiseAbs().maxCoeff(), 1e-9) << q.transpose();
  }
}

TEST_F(PlanarArm, FibresAtOptimalLengthInTheReferencePosture) {
  const Eigen::Vector2d q0 = evaluator_.posture("reference");
  const cm::Evaluation e = at(q0(0), q0(1));
  Eigen::VectorXd F0(6);
  F0 << 1663.2, 998.6, 1453.37, 1435.0, 841.9, 771.8;
  EXPECT_LT((e.F_max - F0).cwiseAbs().maxCoeff(), 1e-6 * F0.maxCoeff()) << e.F_max.transpose();
  EXPECT_LT(e.F_min.cwiseAbs().maxCoeff(), 1e-3);  // passive force of a fibre at l_opt (+ file rounding)
  // Isometric joint torques = moment arms x forces of the agonists (hand-computed from Table 1).
  EXPECT_NEAR(isometric_torque(e, evaluator_.muscle_names(), 0, +1), 0.0536 * 1663.2 + 0.0386 * 841.9, 1e-4);
  EXPECT_NEAR(isometric_torque(e, evaluator_.muscle_names(), 0, -1), -(0.0536 * 998.6 + 0.0388 * 771.8), 1e-4);
  EXPECT_NEAR(isometric_torque(e, evaluator_.muscle_names(), 1, +1), 0.0316 * 1453.37 + 0.0427 * 841.9, 1e-4);
  EXPECT_NEAR(isometric_torque(e, evaluator_.muscle_names(), 1, -1), -(0.0267 * 1435.0 + 0.0300 * 771.8), 1e-4);
}

TEST_F(PlanarArm, MassMatrixGravityAndJacobianAreTheTwoLinkClosedForms) {
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.7854, 1.5708), Eigen::Vector2d(-0.2, 0.3),
                                  Eigen::Vector2d(2.0, 2.4)}) {
    const cm::Evaluation e = at(q(0), q(1));
    const double c2 = std::cos(q(1));
    Eigen::Matrix2d M;
    M(0, 0) = kI1 + kM1 * kC1 * kC1 + kI2 + kM2 * (kL1 * kL1 + kC2 * kC2 + 2 * kL1 * kC2 * c2);
    M(0, 1) = M(1, 0) = kI2 + kM2 * (kC2 * kC2 + kL1 * kC2 * c2);
    M(1, 1) = kI2 + kM2 * kC2 * kC2;
    EXPECT_LT((e.M - M).cwiseAbs().maxCoeff(), 1e-9) << e.M;
    // Arm hanging at q = 0, flexion raises it forward (+x): heights y = -c cos(angle).
    const double s1 = std::sin(q(0)), s12 = std::sin(q(0) + q(1));
    Eigen::Vector2d g;
    g(0) = kG * (kM1 * kC1 * s1 + kM2 * (kL1 * s1 + kC2 * s12));
    g(1) = kG * kM2 * kC2 * s12;
    EXPECT_LT((e.gravity - g).cwiseAbs().maxCoeff(), 1e-9) << e.gravity.transpose();
    Eigen::Matrix<double, 3, 2> J;
    J << kL1 * std::cos(q(0)) + kL2 * std::cos(q(0) + q(1)), kL2 * std::cos(q(0) + q(1)),  //
        kL1 * s1 + kL2 * s12, kL2 * s12,                                                  //
        0.0, 0.0;
    EXPECT_LT((e.J - J).cwiseAbs().maxCoeff(), 1e-12) << e.J;
  }
}

// ---------------------------------------------------------------------------------------------
// upper_limb_7dof.yaml

class UpperLimb : public ::testing::Test {
 protected:
  UpperLimb() : evaluator_(cm::load_model(model_file("upper_limb_7dof.yaml"))) {}
  cm::Evaluation at(const std::string& posture) const {
    return cm::evaluate(evaluator_, evaluator_.posture(posture), capkit::multibody::EndEffector{"hand_point", Eigen::Vector3d::Zero()});
  }
  Eigen::Index coordinate(const std::string& name) const {
    return index_of(evaluator_.coordinate_names(), name);
  }
  Eigen::Index muscle(const std::string& name) const {
    return index_of(evaluator_.muscle_names(), name);
  }
  cm::Evaluator evaluator_;
};

TEST_F(UpperLimb, SevenCoordinatesFiftyMusclesAndTheReferenceDefault) {
  EXPECT_EQ(evaluator_.coordinate_names(),
            (std::vector<std::string>{"elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion",
                                      "pro_sup", "wrist_flex", "wrist_dev"}));
  EXPECT_EQ(evaluator_.muscle_names().size(), 50U);
  EXPECT_TRUE(evaluator_.default_posture().isApprox(evaluator_.posture("reference")));
  EXPECT_EQ(evaluator_.model().end_effector, "hand_point");
}

struct MomentArmRange {
  const char* muscle;
  const char* coordinate;
  const char* posture;
  double min_mm, max_mm;  // published range (docs/models.md, table 1)
};

TEST_F(UpperLimb, MomentArmsHaveThePublishedSignsAndMagnitudes) {
  const std::vector<MomentArmRange> table = {
      // elbow flexion, upper arm vertical, elbow 90 deg, forearm neutral
      {"BIClong", "elbow_flexion", "arm_at_side_elbow_90", 30, 55},
      {"BICshort", "elbow_flexion", "arm_at_side_elbow_90", 30, 55},
      {"BRA", "elbow_flexion", "arm_at_side_elbow_90", 10, 30},
      {"BRD", "elbow_flexion", "arm_at_side_elbow_90", 40, 90},
      {"TRIlong", "elbow_flexion", "arm_at_side_elbow_90", -30, -12},
      {"TRIlat", "elbow_flexion", "arm_at_side_elbow_90", -30, -12},
      {"TRImed", "elbow_flexion", "arm_at_side_elbow_90", -30, -12},
      // forearm rotation (+ pronation)
      {"PT", "pro_sup", "arm_at_side_elbow_90", 5, 20},
      {"PQ", "pro_sup", "arm_at_side_elbow_90", 3, 12},
      {"SUP", "pro_sup", "arm_at_side_elbow_90", -12, -2},
      {"BIClong", "pro_sup", "arm_at_side_elbow_90", -25, -5},
      // wrist flexion (+) and deviation (+ ulnar), wrist neutral
      {"FCR", "wrist_flex", "arm_at_side_elbow_90", 8, 25},
      {"FCU", "wrist_flex", "arm_at_side_elbow_90", 8, 25},
      {"ECRB", "wrist_flex", "arm_at_side_elbow_90", -20, -5},
      {"ECU", "wrist_flex", "arm_at_side_elbow_90", -15, -2},
      {"ECU", "wrist_dev", "arm_at_side_elbow_90", 10, 35},
      {"FCU", "wrist_dev", "arm_at_side_elbow_90", 5, 25},
      {"ECRL", "wrist_dev", "arm_at_side_elbow_90", -35, -10},
      {"APL", "wrist_dev", "arm_at_side_elbow_90", -45, -15},
      // shoulder, reference posture (elevated 40 deg, plane 60 deg)
      {"DELT2", "shoulder_elv", "reference", 15, 45},
      {"DELT1", "shoulder_elv", "reference", 15, 45},
      {"SUPSP", "shoulder_elv", "anatomical", 15, 35},
      {"LAT2", "shoulder_elv", "reference", -50, -15},
      {"INFSP", "shoulder_rot", "reference", -30, -8},
      {"TMIN", "shoulder_rot", "reference", -30, -8},
      {"SUBSC", "shoulder_rot", "reference", 8, 30},
  };
  for (const MomentArmRange& row : table) {
    const cm::Evaluation e = at(row.posture);
    const double r_mm = 1000.0 * e.N(coordinate(row.coordinate), muscle(row.muscle));
    EXPECT_GE(r_mm, row.min_mm) << row.muscle << " about " << row.coordinate << " at " << row.posture;
    EXPECT_LE(r_mm, row.max_mm) << row.muscle << " about " << row.coordinate << " at " << row.posture;
  }
}

struct TorqueRange {
  const char* coordinate;
  int sign;
  const char* posture;
  std::vector<std::string> agonists;  // empty: every muscle with a moment arm of that sign
  double min_Nm, max_Nm;              // published range of |torque| (docs/models.md, table 2)
};

TEST_F(UpperLimb, MaximalIsometricTorquesAreInThePublishedRanges) {
  const std::vector<TorqueRange> table = {
      {"elbow_flexion", +1, "arm_at_side_elbow_90", {"BIClong", "BICshort", "BRA", "BRD"}, 50, 90},
      {"elbow_flexion", -1, "arm_at_side_elbow_90", {}, 30, 75},
      {"pro_sup", +1, "arm_at_side_elbow_90", {}, 5, 20},
      {"pro_sup", -1, "arm_at_side_elbow_90", {}, 5, 25},
      {"wrist_flex", +1, "arm_at_side_elbow_90", {"FCR", "FCU", "PL"}, 7, 20},
      {"wrist_flex", -1, "arm_at_side_elbow_90", {"ECRL", "ECRB", "ECU"}, 5, 15},
      {"shoulder_elv", +1, "anatomical", {}, 40, 90},
      {"shoulder_rot", +1, "arm_at_side_elbow_90", {}, 30, 70},
      {"shoulder_rot", -1, "arm_at_side_elbow_90", {}, 20, 50},
  };
  for (const TorqueRange& row : table) {
    const cm::Evaluation e = at(row.posture);
    const double tau = row.sign * isometric_torque(e, evaluator_.muscle_names(),
                                                   coordinate(row.coordinate), row.sign, row.agonists);
    EXPECT_GE(tau, row.min_Nm) << row.coordinate << (row.sign > 0 ? " +" : " -") << " at " << row.posture;
    EXPECT_LE(tau, row.max_Nm) << row.coordinate << (row.sign > 0 ? " +" : " -") << " at " << row.posture;
  }
}

// No wrap switching: along every coordinate, from seeded random postures, the lengths change by no
// more than the largest moment arm of the model (0.12 m) times the step — a wrap surface changing
// side or a conditional point switching would show up as a jump.
TEST_F(UpperLimb, LengthsAreContinuousOverTheJointRanges) {
  const Eigen::VectorXd lo = evaluator_.q_min(), hi = evaluator_.q_max();
  std::srand(7);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd u = (Eigen::VectorXd::Random(lo.size()).array() + 1.0) / 2.0;
    const Eigen::VectorXd q0 = lo.array() + u.array() * (hi - lo).array();
    for (Eigen::Index i = 0; i < lo.size(); ++i) {
      constexpr int kSteps = 90;
      const double step = (hi(i) - lo(i)) / kSteps;
      Eigen::VectorXd q = q0;
      q(i) = lo(i);
      Eigen::VectorXd previous = cm::muscle_lengths(evaluator_, q);
      for (int s = 1; s <= kSteps; ++s) {
        q(i) = lo(i) + s * step;
        const Eigen::VectorXd l = cm::muscle_lengths(evaluator_, q);
        Eigen::Index k = 0;
        const double jump = (l - previous).cwiseAbs().maxCoeff(&k);
        EXPECT_LE(jump, 0.12 * step + 1e-9)
            << evaluator_.muscle_names()[static_cast<std::size_t>(k)] << " along "
            << evaluator_.coordinate_names()[static_cast<std::size_t>(i)] << " at q = " << q.transpose();
        previous = l;
      }
    }
  }
}

TEST_F(UpperLimb, MomentArmsAreMinusTheLengthGradient) {
  expect_moment_arms_are_minus_length_gradient(evaluator_, 50);
}

TEST_F(UpperLimb, EveryMuscleCanPullAtTheDefaultPosture) {
  const cm::Evaluation e = cm::evaluate(evaluator_, evaluator_.default_posture(),
                                        capkit::multibody::EndEffector{"hand_point", Eigen::Vector3d::Zero()});
  for (Eigen::Index k = 0; k < e.F_max.size(); ++k) {
    EXPECT_GT(e.F_max(k), 0.25 * evaluator_.model().muscles[static_cast<std::size_t>(k)].parameters.max_isometric_force)
        << evaluator_.muscle_names()[static_cast<std::size_t>(k)];
  }
}

// The bundled default: at the default posture, the hand force polytope
// { f | Jᵀ f = N F − g, F_min ≤ F ≤ F_max } is bounded and contains the origin with a margin in
// every direction (the arm holds itself against gravity and can push and pull everywhere).
TEST_F(UpperLimb, DefaultPostureHandForcePolytopeIsBoundedAroundTheOrigin) {
  const cm::Evaluation e = cm::evaluate(evaluator_, evaluator_.default_posture(),
                                        capkit::multibody::EndEffector{evaluator_.model().end_effector, Eigen::Vector3d::Zero()});
  ASSERT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(e.J).rank(), 3);
  ASSERT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(e.N).rank(), 7);
  const Eigen::Index n = e.N.rows(), m = e.N.cols();
  Eigen::MatrixXd A(n, 3 + m);  // x = (f, F):  Jᵀ f − N F = −g
  A << e.J.transpose(), -e.N;
  Eigen::VectorXd lower(3 + m), upper(3 + m);
  lower << Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity()), e.F_min;
  upper << Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), e.F_max;
  capkit::ClpSolver solver(capkit::LinearProgram(A, -e.gravity, -e.gravity, lower, upper));
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const Eigen::Vector3d u = Eigen::Vector3d(i, j, k).normalized();
        Eigen::VectorXd c = Eigen::VectorXd::Zero(3 + m);
        c.head<3>() = u;
        const capkit::LpResult r = solver.maximize(c);
        ASSERT_TRUE(r.optimal()) << capkit::to_string(r.status) << " for u = " << u.transpose();
        EXPECT_GT(r.objective, 20.0) << "u = " << u.transpose();    // N
        EXPECT_LT(r.objective, 2000.0) << "u = " << u.transpose();  // N
      }
    }
  }
}

}  // namespace
