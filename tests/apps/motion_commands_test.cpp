// `capkit muscle-analysis`, `inverse-dynamics` and `static-optimization` end to end on the planar
// arm (data/models/planar_arm.yaml) and a .mot written here: the files OpenSim's tools write (names,
// columns, one row per frame), their values those of the library functions, the motion's warnings,
// and the usage errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "capkit/multibody/inverse_dynamics.hpp"
#include "capkit/multibody/storage.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "capkit/musculoskeletal/muscle_analysis.hpp"
#include "cli/command.hpp"
#include "command_outcome.hpp"
#include "shared_data.hpp"

namespace capkit::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

const fs::path kModel = capkit::testing::source_dir() / "data/models/planar_arm.yaml";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("capkit_motion_commands_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// An elbow flexion in degrees over 1 s at 100 Hz, with a column the model does not have.
fs::path write_motion(const fs::path& dir) {
  multibody::Storage s;
  s.name = "Coordinates";
  s.in_degrees = true;
  s.labels = {"time", "shoulder_flexion", "elbow_flexion", "pelvis_tilt"};
  s.time = Eigen::VectorXd::LinSpaced(101, 0.0, 1.0);
  s.data.resize(101, 3);
  for (Eigen::Index k = 0; k < 101; ++k) {
    const double t = s.time(k);
    s.data(k, 0) = 30.0 + 10.0 * t;
    s.data(k, 1) = 20.0 + 70.0 * (1.0 - std::cos(kPi * t)) / 2.0;
    s.data(k, 2) = 0.0;
  }
  const fs::path p = dir / "flexion.mot";
  multibody::write_storage(p, s);
  return p;
}

int run(const std::vector<std::string>& args, std::string& err) {
  const capkit::testing::Outcome o = capkit::testing::run_capkit(args);
  err = o.err;
  return o.code;
}

TEST(MotionCommands, MuscleAnalysisWritesOpenSimsFiles) {
  const fs::path dir = scratch("ma"), motion = write_motion(dir);
  std::string err;
  ASSERT_EQ(run({"muscle-analysis", "--model", kModel.string(), "--motion", motion.string(), "--out",
                 (dir / "out").string()}, err), 0) << err;
  EXPECT_NE(err.find("1 column names nothing of model 'planar_arm': pelvis_tilt"), std::string::npos) << err;
  const musculoskeletal::Evaluator e(musculoskeletal::load_model(kModel));
  const multibody::Motion m = multibody::read_motion(motion, e.model());
  const musculoskeletal::MuscleAnalysis a = musculoskeletal::muscle_analysis(e, m);
  const multibody::Storage length = multibody::read_storage(dir / "out/planar_arm_Length.sto");
  std::vector<std::string> labels = {"time"};
  labels.insert(labels.end(), a.muscles.begin(), a.muscles.end());
  EXPECT_EQ(length.labels, labels);
  EXPECT_EQ(length.time, m.time);
  EXPECT_EQ(length.data, a.lengths);  // the shortest round-trip form: the same doubles
  for (const std::string c : {"shoulder_flexion", "elbow_flexion"}) {
    const multibody::Storage arm = multibody::read_storage(dir / ("out/planar_arm_MomentArm_" + c + ".sto"));
    EXPECT_EQ(arm.labels, labels);
    EXPECT_EQ(arm.data.rows(), 101);
  }
}

TEST(MotionCommands, InverseDynamicsWritesMomentsPerCoordinate) {
  const fs::path dir = scratch("id"), motion = write_motion(dir);
  std::string err;
  ASSERT_EQ(run({"inverse-dynamics", "--model", kModel.string(), "--motion", motion.string(), "--lowpass", "6",
                 "--out", (dir / "out").string()}, err), 0) << err;
  const multibody::Storage id = multibody::read_storage(dir / "out/planar_arm_InverseDynamics.sto");
  EXPECT_EQ(id.labels, (std::vector<std::string>{"time", "shoulder_flexion_moment", "elbow_flexion_moment"}));
  const musculoskeletal::Evaluator e(musculoskeletal::load_model(kModel));
  multibody::MotionKinematicsOptions options;
  options.lowpass = true;
  const Eigen::MatrixXd tau = multibody::inverse_dynamics(
      e, multibody::motion_kinematics(multibody::read_motion(motion, e.model()), options));
  EXPECT_EQ(id.data, tau.transpose());
}

TEST(MotionCommands, StaticOptimizationWritesForcesAndActivations) {
  const fs::path dir = scratch("so"), motion = write_motion(dir);
  std::string err;
  ASSERT_EQ(run({"static-optimization", "--model", kModel.string(), "--motion", motion.string(), "--out",
                 (dir / "out").string()}, err), 0) << err;
  const multibody::Storage force = multibody::read_storage(dir / "out/planar_arm_StaticOptimization_force.sto");
  const multibody::Storage activation =
      multibody::read_storage(dir / "out/planar_arm_StaticOptimization_activation.sto");
  ASSERT_EQ(force.data.rows(), 101);
  ASSERT_EQ(force.data.cols(), 6);
  EXPECT_GE(activation.data.minCoeff(), 0.0);
  EXPECT_LE(activation.data.maxCoeff(), 1.0);
  EXPECT_FALSE(force.data.array().isNaN().any());
  // the forces produce the inverse dynamics through the moment arms
  const musculoskeletal::Evaluator e(musculoskeletal::load_model(kModel));
  const multibody::MotionKinematics k = multibody::motion_kinematics(multibody::read_motion(motion, e.model()));
  const Eigen::MatrixXd tau = multibody::inverse_dynamics(e, k);
  for (Eigen::Index f = 0; f < 101; f += 20) {
    const musculoskeletal::Evaluation ev = musculoskeletal::evaluate(e, k.q.col(f), {multibody::ground_body});
    EXPECT_LT((ev.N * force.data.row(f).transpose() - tau.col(f)).norm(), 1e-6 * (1 + tau.col(f).norm()));
  }
}

// OpenSim's static optimisation of arm26 (../shared/datasets/arm26_elbow_flex: 6 Hz low-pass, no
// reserve actuators) ignores the muscles' passive forces; the command with --passive-forces exclude
// reproduces its forces (per-muscle RMS <= 5 % of the largest peak), with them included it does not
// give the same forces.
TEST(MotionCommands, StaticOptimizationWithoutPassiveForcesReproducesOpenSimsOnArm26) {
  CAPKIT_SHARED_FILE_OR_SKIP(model, "models/arm26/arm26.osim");
  CAPKIT_SHARED_FILE_OR_SKIP(data, "datasets/arm26_elbow_flex");
  const fs::path dir = scratch("so_arm26");
  const multibody::Storage theirs = multibody::read_storage(data / "arm26_StaticOptimization_force.sto");
  std::map<std::string, multibody::Storage> ours;
  for (const std::string passive : {"exclude", "include"}) {
    std::string err;
    ASSERT_EQ(run({"static-optimization", "--model", model.string(), "--motion",
                   (data / "arm26_InverseKinematics.mot").string(), "--lowpass", "6", "--passive-forces", passive,
                   "--out", (dir / passive).string()}, err), 0) << err;
    ours[passive] = multibody::read_storage(dir / passive / "arm26_StaticOptimization_force.sto");
    ASSERT_EQ(ours[passive].time.size(), theirs.time.size());
    EXPECT_LT((ours[passive].time - theirs.time).cwiseAbs().maxCoeff(), 1e-6);
  }
  const double largest = theirs.data.cwiseAbs().maxCoeff();
  double worst = 0.0, passive_effect = 0.0;
  for (std::size_t j = 1; j < theirs.labels.size(); ++j) {
    const std::string& muscle = theirs.labels[j];
    const Eigen::Index c = ours["exclude"].column(muscle);
    ASSERT_GE(c, 0) << muscle;
    const Eigen::VectorXd d = ours["exclude"].data.col(c) - theirs.data.col(static_cast<Eigen::Index>(j) - 1);
    worst = std::max(worst, std::sqrt(d.squaredNorm() / static_cast<double>(d.size())));
    passive_effect = std::max(passive_effect, (ours["include"].data.col(c) - ours["exclude"].data.col(c)).cwiseAbs().maxCoeff());
  }
  std::cout << "capkit static-optimization --passive-forces exclude on arm26: worst per-muscle RMS " << worst
            << " N = " << 100 * worst / largest << " % of OpenSim's largest peak force " << largest
            << " N; including the passive forces changes a force by up to " << passive_effect << " N\n";
  EXPECT_LE(worst, 0.05 * largest);
  EXPECT_GT(passive_effect, 0.01 * largest);
}

TEST(MotionCommands, UsageErrors) {
  std::string err;
  EXPECT_EQ(run({"muscle-analysis", "--model", kModel.string(), "--out", "x"}, err), 2);
  EXPECT_NE(err.find("--motion is required"), std::string::npos) << err;
  EXPECT_EQ(run({"muscle-analysis", "--model", kModel.string(), "--motion", "m.mot", "--lowpass", "6", "--out", "x"}, err), 2);
  EXPECT_NE(err.find("unknown option '--lowpass'"), std::string::npos) << err;
  EXPECT_EQ(run({"static-optimization", "--model", kModel.string(), "--motion", "m.mot", "--exponent", "0.5", "--out",
                 "x"}, err), 2);
  EXPECT_NE(err.find("--exponent: expected an exponent >= 1"), std::string::npos) << err;
  EXPECT_EQ(run({"static-optimization", "--model", kModel.string(), "--motion", "m.mot", "--passive-forces", "no",
                 "--out", "x"}, err), 2);
  EXPECT_NE(err.find("--passive-forces: expected 'include' or 'exclude', got 'no'"), std::string::npos) << err;
  EXPECT_EQ(run({"inverse-dynamics", "--model", kModel.string(), "--motion", "m.mot", "--passive-forces", "exclude",
                 "--out", "x"}, err), 2);
  EXPECT_NE(err.find("unknown option '--passive-forces'"), std::string::npos) << err;
  EXPECT_EQ(run({"inverse-dynamics", "--model", kModel.string(), "--motion", "absent.mot", "--out", "x"}, err), 1);
  EXPECT_NE(err.find("absent.mot: cannot be read"), std::string::npos) << err;
}

}  // namespace
}  // namespace capkit::cli
