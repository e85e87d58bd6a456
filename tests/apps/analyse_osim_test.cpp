// `capkit analyse --model X.osim` works like a YAML model: OpenSim's arm26 (../shared) analysed at a
// posture gives the evaluator's quantities of the model read_osim reads, every metric, and says on
// stderr what the reading ignored.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis_results.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/model_osim.hpp"
#include "cli/command.hpp"
#include "command_outcome.hpp"
#include "shared_data.hpp"

namespace cm = capkit::musculoskeletal;

TEST(AnalyseOsim, Arm26IsAnalysedLikeAYamlModel) {
  CAPKIT_SHARED_FILE_OR_SKIP(model, "models/arm26/arm26.osim");
  const auto out = capkit::testing::analysis_dir("analyse_osim_arm26");
  const auto [code, stdout_text, stderr_text] = capkit::testing::run_command(
      "analyse", {"--model", model.string(), "--q", "0.3 1.2", "--frame", "r_radius_styloid", "--task-axes", "x,y",
                  "--out", out.string()});
  ASSERT_EQ(code, 0) << stderr_text;
  EXPECT_NE(stdout_text.find("model arm26 (2 coordinates, 6 muscles)"), std::string::npos) << stdout_text;
  EXPECT_NE(stderr_text.find("ignored (no muscle force, no effect on capacity):"), std::string::npos) << stderr_text;
  std::ifstream in(out / "result.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  const cm::Evaluator e(cm::read_osim(model));
  const cm::Evaluation ev = cm::evaluate(e, Eigen::Vector2d(0.3, 1.2), {"r_radius_styloid"});
  EXPECT_EQ(r["muscles"].get<std::vector<std::string>>(), e.muscle_names());
  ASSERT_EQ(r["N"].size(), 2u);
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(r["N"][i][k].get<double>(), ev.N(i, k));
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(r["F_max"][k].get<double>(), ev.F_max(k));
  EXPECT_EQ(r["task_space"]["axes"], nlohmann::json({"x", "y"}));
  for (const char* name : {"force_polytope", "velocity_polytope", "acceleration_polytope", "force_ellipsoid"}) {
    ASSERT_TRUE(r["metrics"].contains(name)) << name;
    EXPECT_FALSE(r["metrics"][name].contains("error")) << name << ": " << r["metrics"][name].dump();
  }
}
