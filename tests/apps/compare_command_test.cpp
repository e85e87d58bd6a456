// `capkit compare`: result.json against the library's comparison of the same human and robot, the
// task-force verdicts, and usage errors with their messages.
#ifdef CAPKIT_WITH_ROBOTS
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "command_outcome.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "capkit/robots/comparison.hpp"
#include "capkit/robots/urdf.hpp"
#include "shared_data.hpp"

namespace capkit::cli {
namespace {

namespace msk = capkit::musculoskeletal;

const std::string kHuman = (capkit::testing::source_dir() / "data/models/upper_limb_7dof.yaml").string();
const std::string kPanda = (capkit::testing::source_dir() / "data/robots/panda.urdf").string();
const std::string kReady = "0 -0.785398 0 -2.356194 0 1.570796 0.785398";

using capkit::testing::Outcome;
Outcome compare(std::vector<std::string> args) { return capkit::testing::run_command("compare", std::move(args)); }

TEST(CompareCommand, WritesTheLibrarysComparison) {
  const auto dir = std::filesystem::temp_directory_path() / "capkit_compare_test";
  std::filesystem::remove_all(dir);
  const Outcome o = compare({"--human", kHuman, "--human-rotation", "1 0 0 0 0 -1 0 1 0", "--robot", kPanda,
                             "--robot-q", kReady, "--robot-rotation", "-1 0 0 0 -1 0 0 0 1", "--tolerance", "2",
                             "--force", "0 0 50", "--force", "0 0 5000", "--out", dir.string()});
  ASSERT_EQ(o.code, 0) << o.err;
  std::ifstream in(dir / "result.json");
  const nlohmann::json r = nlohmann::json::parse(in);

  const msk::Evaluator human(msk::load_model(kHuman));
  const robots::Robot panda = robots::load_urdf(kPanda);
  multibody::Workspace ws(panda.evaluator());
  robots::ComparisonOptions options;
  options.R_human = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  options.R_robot = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  options.human_polytope.tolerance = 2;
  options.required_forces = Eigen::MatrixXd(3, 2);
  options.required_forces << 0, 0, 0, 0, 50, 5000;
  Eigen::VectorXd q(7);
  q << 0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398;
  const msk::Evaluation hand = msk::evaluate(human, human.default_posture(), {"hand_point"});
  const robots::HumanRobotComparison c = robots::compare_human_and_robot(
      metrics::ArmForceModel(hand.J, hand.N, hand.F_min, hand.F_max, hand.gravity), panda, ws, q, options);

  EXPECT_EQ(r["format"], "capkit-comparison/1");
  ASSERT_EQ(r["max_forces"].size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(r["max_forces"][k]["name"], c.max_forces[k].name);
    EXPECT_NEAR(r["max_forces"][k]["human"].get<double>(), c.max_forces[k].human, 1e-9);
    EXPECT_NEAR(r["max_forces"][k]["robot"].get<double>(), c.max_forces[k].robot, 1e-9);
    EXPECT_NEAR(r["max_forces"][k]["together"].get<double>(), c.max_forces[k].together, 1e-9);
  }
  EXPECT_EQ(r["polytopes"]["together"]["vertices"][0].size(),
            static_cast<std::size_t>(c.polytopes.together.num_vertices()));
  EXPECT_EQ(r["polytopes"]["human"]["report"]["algorithm"], "ichm");
  EXPECT_NEAR(r["volumes"]["ratio"].get<double>(), c.polytopes.volume_ratio, 1e-9 * c.polytopes.volume_ratio);
  ASSERT_EQ(r["tasks"].size(), 2u);
  EXPECT_TRUE(r["tasks"][0]["human_alone"].get<bool>());
  EXPECT_FALSE(r["tasks"][1]["together"].get<bool>());
  EXPECT_TRUE(r["tasks"][1]["robot_force"][0].is_null());  // NaN: no robot share makes it feasible
  EXPECT_NE(o.out.find("the human alone can produce it"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("beyond the pair"), std::string::npos) << o.out;
  std::filesystem::remove_all(dir);
}

TEST(CompareCommand, UsageErrorsNameTheOption) {
  const auto expect_usage = [](const std::vector<std::string>& args, const std::string& text) {
    const Outcome o = compare(args);
    EXPECT_EQ(o.code, 2) << text;
    EXPECT_NE(o.err.find(text), std::string::npos) << o.err;
  };
  expect_usage({"--robot", kPanda, "--out", "x"}, "--human is required");
  expect_usage({"--human", kHuman, "--out", "x"}, "--robot is required");
  expect_usage({"--human", kHuman, "--robot", kPanda}, "--out is required");
  expect_usage({"--human", kHuman, "--robot", kPanda, "--out", "x", "--human-rotation", "1 0 0 0 1 0 0 0 2"},
               "--human-rotation: is not a rotation matrix");
  expect_usage({"--human", kHuman, "--robot", kPanda, "--out", "x", "--robot-rotation", "1 0 0"},
               "--robot-rotation takes 9 numbers, got 3");
  expect_usage({"--human", kHuman, "--robot", kPanda, "--out", "x", "--force", "1 2"}, "--force takes 3 numbers, got 2");
  expect_usage({"--human", kHuman, "--robot", kPanda, "--out", "x", "--gravity", "maybe"},
               "--gravity takes on or off, got 'maybe'");
  expect_usage({"--human", kHuman, "--robot", kPanda, "--out", "x", "--tolerance", "0"}, "--tolerance takes one force > 0");
  expect_usage({"--human", kHuman, "--robot", kPanda, "--out", "x", "--robot-q", "1 2"},
               "--robot-q has 2 values, the robot has 7 joints");
  expect_usage({"--human", kHuman, "--robot", kPanda, "--out", "x", "--q", "1 b"}, "--q: 'b' is not a number");
  expect_usage({"--human", kHuman, "--robot", kPanda, "--out", "x", "--bogus", "1"}, "unknown option '--bogus'");
}

}  // namespace
}  // namespace capkit::cli
#endif
