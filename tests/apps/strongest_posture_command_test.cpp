// `capkit strongest-posture`: result.json holds the optima best first, each force the library's h
// at its posture (recomputed here), the fixed coordinate held, the picture written; bad usage named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "capkit/musculoskeletal/model_file.hpp"
#include "capkit/musculoskeletal/strongest_posture.hpp"
#include "command_outcome.hpp"
#include "shared_data.hpp"

namespace {

namespace fs = std::filesystem;
namespace msk = capkit::musculoskeletal;
using capkit::testing::run_command;

const fs::path kPlanar = capkit::testing::source_dir() / "data/models/planar_arm.yaml";

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("capkit_strongest_posture_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(StrongestPostureCommand, TheOptimaAreTheLibrarysForcesBestFirstWithTheFixedCoordinateHeld) {
  const fs::path dir = fresh("planar");
  const capkit::testing::Outcome o =
      run_command("strongest-posture", {"--model", kPlanar.string(), "--direction", "0 1 0", "--fix",
                                        "elbow_flexion=1.2", "--starts", "3", "--out", dir.string()});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("strongest posture along (0 1 0)"), std::string::npos) << o.out;
  std::ifstream in(dir / "result.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_EQ(r["format"], "capkit-strongest-posture/1");
  EXPECT_EQ(r["frame"], "hand");
  const msk::Evaluator e(msk::load_model(kPlanar));
  double previous = std::numeric_limits<double>::infinity();
  ASSERT_FALSE(r["optima"].empty());
  for (const nlohmann::json& optimum : r["optima"]) {
    EXPECT_EQ(optimum["q"]["elbow_flexion"].get<double>(), 1.2);
    const Eigen::Vector2d q(optimum["q"]["shoulder_flexion"].get<double>(), 1.2);
    const double force = optimum["force_N"].get<double>();
    EXPECT_NEAR(force, msk::hand_force_along(e, q, {"hand"}, Eigen::Vector3d::UnitY()).force, 1e-9 * std::abs(force));
    EXPECT_LE(force, previous);
    previous = force;
  }
  EXPECT_TRUE(fs::exists(dir / "picture.svg"));
}

TEST(StrongestPostureCommand, BadUsageIsNamed) {
  const fs::path dir = fresh("bad");
  const auto message = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {"--model", kPlanar.string()});
    args.insert(args.end(), {"--out", dir.string()});
    const capkit::testing::Outcome o = run_command("strongest-posture", args);
    EXPECT_NE(o.code, 0);
    return o.err;
  };
  EXPECT_NE(message({}).find("--direction is required"), std::string::npos);
  EXPECT_NE(message({"--direction", "1 0"}).find("--direction"), std::string::npos);
  EXPECT_NE(message({"--direction", "0 0 0"}).find("--direction must not be zero"), std::string::npos);
  EXPECT_NE(message({"--direction", "1 0 0", "--fix", "elbow_flexion"}).find("--fix takes COORD=VALUE"),
            std::string::npos);
  EXPECT_NE(message({"--direction", "1 0 0", "--bounds", "elbow_flexion=1"}).find("--bounds takes COORD=MIN:MAX"),
            std::string::npos);
  EXPECT_NE(message({"--direction", "1 0 0", "--fix", "knee=1"}).find("argument 'options.fixed' is 'knee'"),
            std::string::npos);
  EXPECT_NE(message({"--direction", "1 0 0", "--starts", "0"}).find("--starts takes a whole number"), std::string::npos);
}

}  // namespace
