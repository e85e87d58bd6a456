// `capkit strength-curves`: the Storage file reads back (OpenSim's layout: time = the angle in
// degrees, inDegrees=yes) with the library's moments and muscle shares at every angle; the chart
// renders with both curves; what it prints names the peaks; bad usage is named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "capkit/multibody/storage.hpp"
#include "capkit/musculoskeletal/model_file.hpp"
#include "capkit/musculoskeletal/strength_curve.hpp"
#include "command_outcome.hpp"
#include "rendered_picture.hpp"
#include "shared_data.hpp"

namespace {

namespace fs = std::filesystem;
namespace msk = capkit::musculoskeletal;
using capkit::testing::run_command;

const fs::path kArm = capkit::testing::source_dir() / "data/models/upper_limb_7dof.yaml";

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("capkit_strength_curves_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(StrengthCurvesCommand, TheStorageFileHoldsTheLibrarysCurveInDegrees) {
  const fs::path dir = fresh("elbow");
  const capkit::testing::Outcome o = run_command(
      "strength-curves", {"--model", kArm.string(), "--coordinate", "elbow_flexion", "--posture", "arm_at_side_elbow_90",
                          "--samples", "11", "--out", dir.string()});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("positive sense: peak "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("every muscle at full activation at once"), std::string::npos) << o.out;
  const capkit::multibody::Storage s =
      capkit::multibody::read_storage(dir / "upper_limb_7dof_StrengthCurve_elbow_flexion.sto");
  EXPECT_TRUE(s.in_degrees);
  const msk::Evaluator e(msk::load_model(kArm));
  msk::StrengthCurveOptions options;
  options.samples = 11;
  const msk::StrengthCurve curve = msk::strength_curve(e, "elbow_flexion", e.posture("arm_at_side_elbow_90"), options);
  ASSERT_EQ(s.time.size(), 11);
  const Eigen::Index positive = s.column("positive_moment"), negative = s.column("negative_moment");
  const Eigen::Index bic = s.column("BIClong_positive"), tri = s.column("TRIlong_negative");
  ASSERT_TRUE(positive >= 0 && negative >= 0 && bic >= 0 && tri >= 0);
  const auto index_of = [&](const std::string& m) {
    return static_cast<Eigen::Index>(std::find(curve.muscles.begin(), curve.muscles.end(), m) - curve.muscles.begin());
  };
  const Eigen::Index k_bic = index_of("BIClong"), k_tri = index_of("TRIlong");
  for (Eigen::Index i = 0; i < 11; ++i) {
    EXPECT_NEAR(s.time(i), curve.angle(i) * 180 / M_PI, 1e-12);
    EXPECT_EQ(s.data(i, s.column("elbow_flexion")), s.time(i));
    EXPECT_EQ(s.data(i, positive), curve.positive(i));  // written in the shortest form that reads back
    EXPECT_EQ(s.data(i, negative), curve.negative(i));
    EXPECT_EQ(s.data(i, bic), curve.positive_by_muscle(i, k_bic));
    EXPECT_EQ(s.data(i, tri), curve.negative_by_muscle(i, k_tri));
  }
  const std::optional<capkit::testing::Picture> p =
      capkit::testing::render(dir / "upper_limb_7dof_StrengthCurve_elbow_flexion.svg");
  if (!p) GTEST_SKIP() << "skipped the picture: rsvg-convert (librsvg2-bin) is not installed";
  EXPECT_EQ(p->width, 760);
  EXPECT_GT(p->count(0x1f77b4, 40, 0, 0, p->width, p->height), 300);  // the positive curve
  EXPECT_GT(p->count(0xd62728, 40, 0, 0, p->width, p->height), 150);  // the negative one, dashed
}

TEST(StrengthCurvesCommand, BadUsageIsNamed) {
  const fs::path dir = fresh("bad");
  const auto message = [&](std::vector<std::string> args) {
    args.insert(args.end(), {"--out", dir.string()});
    const capkit::testing::Outcome o = run_command("strength-curves", args);
    EXPECT_NE(o.code, 0);
    return o.err;
  };
  EXPECT_NE(message({"--model", kArm.string()}).find("--coordinate is required"), std::string::npos);
  EXPECT_NE(message({"--model", kArm.string(), "--coordinate", "knee"})
                .find("argument 'coordinate' is 'knee', expected an independent coordinate of model 'upper_limb_7dof'"),
            std::string::npos);
  EXPECT_NE(message({"--model", kArm.string(), "--coordinate", "elbow_flexion", "--samples", "1"})
                .find("--samples takes a whole number from 2 to 100000"),
            std::string::npos);
  EXPECT_NE(message({"--model", kArm.string(), "--coordinate", "elbow_flexion", "--activation-max", "2"})
                .find("--activation-max takes a number from 0 to 1"),
            std::string::npos);
}

}  // namespace
