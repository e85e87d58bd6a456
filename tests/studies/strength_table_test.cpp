// Strength tables: the bundled arm's table reads and every check passes where the table expects
// (each value the library's: joint_strength at the posture, hand_force_along); a table that
// expects otherwise fails, naming the reference and where the model is; malformed files are
// reported with their line and column.
#include "studies/strength_table.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "capkit/capacity/errors.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "capkit/musculoskeletal/strength_curve.hpp"
#include "capkit/musculoskeletal/strongest_posture.hpp"
#include "error_message.hpp"
#include "shared_data.hpp"

namespace {

namespace cs = capkit::studies;
namespace cm = capkit::musculoskeletal;
namespace fs = std::filesystem;

cm::Evaluator arm() { return cm::Evaluator(cm::load_model(capkit::testing::source_dir() / "data/models/upper_limb_7dof.yaml")); }

fs::path table_file(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / ("capkit_strength_table_" + name + ".csv");
  std::ofstream(file) << text;
  return file;
}

const std::string kHeader = "name,measure,posture,target,low,high,expect,source\n";

TEST(StrengthTable, TheBundledArmIsWhereItsTableSays) {
  const cm::Evaluator e = arm();
  const std::vector<cs::StrengthReference> table =
      cs::read_strength_table(capkit::testing::source_dir() / "data/strength/upper_limb_7dof.csv");
  ASSERT_GE(table.size(), 15u);
  const std::vector<cm::ValidationCheck> checks = cs::check_strength(e, {"hand_point"}, table);
  ASSERT_EQ(checks.size(), table.size());
  for (std::size_t k = 0; k < table.size(); ++k) {
    const cs::StrengthReference& r = table[k];
    const cm::ValidationCheck& c = checks[k];
    EXPECT_TRUE(c.passed) << c.name << ": " << c.detail;
    EXPECT_EQ(c.name, "strength: " + r.name);
    const Eigen::VectorXd q = e.posture(r.posture);
    if (r.measure == cs::StrengthMeasure::hand_force) {
      EXPECT_EQ(c.figure, cm::hand_force_along(e, q, {"hand_point"}, r.direction).force) << r.name;
      EXPECT_LT(c.figure, 2000.0) << r.name;
    } else {
      const auto& names = e.coordinate_names();
      const Eigen::Index i = std::find(names.begin(), names.end(), r.coordinate) - names.begin();
      cm::StrengthCurveOptions one;
      one.from = one.to = q(i);
      const cm::StrengthCurve s = cm::strength_curve(e, r.coordinate, q, one);
      EXPECT_NEAR(c.figure, r.measure == cs::StrengthMeasure::moment_positive ? s.positive(0) : -s.negative(0), 1e-9)
          << r.name;
    }
  }
}

TEST(StrengthTable, AnExpectationTheModelDoesNotMeetFails) {
  const cm::Evaluator e = arm();
  const fs::path file = table_file("wrong", kHeader +
      "elbow flexion,moment_positive,arm_at_side_elbow_90,elbow_flexion,50,90,in_range,test\n"
      "push up,hand_force,reference,0 1 0,50,330,above,test\n"
      "weak wrist,moment_negative,arm_at_side_elbow_90,wrist_flex,100,200,below,test\n");
  const std::vector<cm::ValidationCheck> c = cs::check_strength(e, {"hand_point"}, cs::read_strength_table(file));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_FALSE(c[0].passed);
  EXPECT_NE(c[0].detail.find("above the range, where the table expects within the range"), std::string::npos) << c[0].detail;
  EXPECT_FALSE(c[1].passed);
  EXPECT_NE(c[1].detail.find("within the range, where the table expects above the range"), std::string::npos) << c[1].detail;
  EXPECT_TRUE(c[2].passed) << c[2].detail;  // 18.8 N m: below 100 N m, as this table says
  EXPECT_EQ(c[2].threshold, 90.0);          // the low end widened by 10 %
  const fs::path unknown = table_file("unknown", kHeader + "knee,moment_positive,reference,knee_angle,1,2,in_range,x\n");
  capkit::testing::expect_message<capkit::InvalidArgument>(
      [&] { (void)cs::check_strength(e, {"hand_point"}, cs::read_strength_table(unknown)); },
      "names coordinate 'knee_angle' (reference 'knee')");
}

TEST(StrengthTable, MalformedFilesNameTheirLineAndColumn) {
  using capkit::testing::expect_message;
  const auto fails = [](const std::string& name, const std::string& text, const std::string& message) {
    const fs::path file = table_file(name, text);
    expect_message<capkit::InvalidArgument>([&] { (void)cs::read_strength_table(file); }, file.string() + message);
  };
  fails("header", "name,measure\n", ":1: expected the header name,measure,posture,target,low,high,expect,source");
  fails("measure", kHeader + "# c\na,moment,reference,elbow_flexion,1,2,in_range,x\n",
        ":3: column 'measure': 'moment', expected moment_positive, moment_negative or hand_force");
  fails("number", kHeader + "a,moment_positive,reference,elbow_flexion,one,2,in_range,x\n",
        ":2: column 'low': 'one' is not a number >= 0");
  fails("order", kHeader + "a,moment_positive,reference,elbow_flexion,3,2,in_range,x\n", ":2: column 'low': 3 is above 'high' = 2");
  fails("direction", kHeader + "a,hand_force,reference,1 0,1,2,in_range,x\n",
        ":2: column 'target': '1 0', expected a direction \"x y z\" (not zero)");
  fails("expect", kHeader + "a,hand_force,reference,1 0 0,1,2,inside,x\n",
        ":2: column 'expect': 'inside', expected in_range, above or below");
  fails("fields", kHeader + "a,hand_force,reference\n", ":2: expected 8 fields");
  fails("empty", kHeader, ": no reference after the header");
}

}  // namespace
