// The motion page's scene (cli/view/motion_scene.hpp): a sweep over the bundled reach motion
// replayed — one frame per row, the hand where the arm's skeleton ends, each frame's polytope
// agreeing with the sweep's own scalar (its maximal force along +z), the plotted column the CSV's —
// and the sweeps it refuses (a shard, a changed model, an unknown column) named. (In a browser:
// viewer_browser_test.py.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/output/csv_table.hpp"
#include "cli/view/motion_scene.hpp"
#include "command_outcome.hpp"
#include "shared_data.hpp"

namespace {

using nlohmann::json;
using capkit::testing::run_command;

// `capkit sweep` over the reach motion, once by each test into its own temporary directory (ctest
// runs the tests as processes side by side).
const std::filesystem::path& reach_sweep() {
  static const std::filesystem::path sweep = [] {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      (std::string("capkit_motion_scene_") +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto source = capkit::testing::source_dir();
    const auto done = run_command("sweep", {"--model", (source / "data/models/upper_limb_7dof.yaml").string(), "--postures",
                                            (source / "data/datasets/upper_limb_7dof_reach.mot").string(), "--threads",
                                            "2", "--out", (dir / "reach.csv").string()});
    EXPECT_EQ(done.code, 0) << done.err;
    return dir / "reach.csv";
  }();
  return sweep;
}

std::string error_of(const std::filesystem::path& sweep, const std::string& column) {
  try {
    (void)capkit::cli::motion_scene(sweep, column);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(MotionScene, OneFramePerRowWhosePolytopeAgreesWithTheSweepsMaximalForce) {
  const json scene = capkit::cli::motion_scene(reach_sweep(), "force_max_+z_N");
  const capkit::cli::CsvTable table = capkit::cli::read_csv(reach_sweep());
  const Eigen::VectorXd fz = table.numbers("force_max_+z_N", true);
  const json& frames = scene["frames"];
  ASSERT_EQ(frames.size(), table.rows.size());
  const json& basis = scene["sets"][0]["basis"];
  for (std::size_t k = 0; k < frames.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const json& f = frames[k];
    EXPECT_DOUBLE_EQ(f["time"].get<double>(), std::stod(table.rows[k][0]));
    EXPECT_EQ(f["anchor"], f["arms"][0]["end_effector"]);
    EXPECT_DOUBLE_EQ(scene["plot"]["values"][k].get<double>(), fz(static_cast<Eigen::Index>(k)));
    ASSERT_TRUE(f["sets"].contains("force_polytope"));
    // max over the vertices of the ground z of basis^T v: the sweep's force_max_+z_N (to the page's 6 digits).
    double top = -1e300;
    for (const json& v : f["sets"]["force_polytope"]["values"]) {
      double z = 0;
      for (std::size_t i = 0; i < v.size(); ++i) z += basis[i][2].get<double>() * v[i].get<double>();
      top = std::max(top, z);
    }
    EXPECT_NEAR(top, fz(static_cast<Eigen::Index>(k)), 1e-5 * std::abs(fz(static_cast<Eigen::Index>(k))) + 1e-9);
  }
  // The hand moves: the reach carries it tens of centimetres.
  double moved = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double d = frames.back()["anchor"][i].get<double>() - frames.front()["anchor"][i].get<double>();
    moved += d * d;
  }
  EXPECT_GT(std::sqrt(moved), 0.1);
  EXPECT_EQ(scene["plot"]["unit"], "N");
}

TEST(MotionScene, RefusesAShardAChangedModelAndAnUnknownColumn) {
  EXPECT_NE(error_of(reach_sweep(), "no_such_column").find("no_such_column"), std::string::npos)
      << error_of(reach_sweep(), "no_such_column");
  const std::filesystem::path dir = reach_sweep().parent_path();
  // A copy whose manifest says it is a shard, or names a model whose bytes differ.
  std::ifstream in(reach_sweep().string() + ".json");
  const json manifest = json::parse(in);
  const auto variant = [&](const std::string& name, const json& changed) {
    std::filesystem::copy_file(reach_sweep(), dir / name, std::filesystem::copy_options::overwrite_existing);
    std::ofstream(dir / (name + ".json")) << changed.dump();
    return dir / name;
  };
  json shard = manifest;
  shard["shard"] = {{"index", 0}, {"count", 2}};
  EXPECT_NE(error_of(variant("shard.csv", shard), "").find("a shard of a sweep; join the shards first"), std::string::npos);
  json changed = manifest;
  changed["model"]["hash"] = "0000000000000000";
  EXPECT_NE(error_of(variant("changed.csv", changed), "").find("has changed since the sweep"), std::string::npos);
  const auto viewed = run_command("view", {reach_sweep().string(), "--column", "no_such_column"});
  EXPECT_EQ(viewed.code, 1);
  EXPECT_EQ(run_command("view", {(dir / "x.json").string(), "--column", "force_max_+z_N"}).code, 2)
      << "--column is for a sweep";
}
