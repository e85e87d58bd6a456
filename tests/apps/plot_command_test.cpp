// `capkit plot`: a heat map of a sweep-like CSV (written here: a grid over two coordinates, units in
// the column names, a failed row) rendered to PNG — its size, the colour bar's ends where the data's
// extremes are, grey for the missing value; the CSV reader's quoting and errors; the units.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "capkit/capacity/errors.hpp"
#include "cli/command.hpp"
#include "command_outcome.hpp"
#include "cli/output/csv_table.hpp"
#include "cli/pictures/heat_map.hpp"
#include "rendered_picture.hpp"

namespace {

namespace cli = capkit::cli;

using capkit::testing::Outcome;
const auto run = capkit::testing::run_capkit;

std::filesystem::path scratch(const std::string& name) {
  // one folder per test: ctest runs the tests of this file in parallel processes
  const auto dir = std::filesystem::temp_directory_path() /
                   ("capkit_plot_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

// A 6 × 5 grid over shoulder elevation and elbow flexion, force = 100 + 50 elv + 20 elbow N; the
// row (elv 0, elbow 0) failed (empty value, a message with a comma in quotes).
std::filesystem::path sweep_csv() {
  const std::filesystem::path file = scratch("sweep.csv");
  std::ofstream out(file);
  out << "posture,shoulder_elv_rad,elbow_flexion_rad,force_max_+x_N,status,message\r\n";
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j) {
      const double elv = 0.4 * i, elbow = 0.5 * j;
      out << "p" << i << "_" << j << "," << elv << "," << elbow << ",";
      if (i == 0 && j == 0) out << ",failed,\"unbounded, singular\"\r\n";
      else out << 100 + 50 * elv + 20 * elbow << ",ok,\r\n";
    }
  return file;
}

TEST(CsvTable, ReadsQuotedFieldsAndNumbers) {
  const cli::CsvTable t = cli::read_csv(sweep_csv());
  ASSERT_EQ(t.header.size(), 6u);
  ASSERT_EQ(t.rows.size(), 30u);
  EXPECT_EQ(t.rows[0][5], "unbounded, singular");
  const Eigen::VectorXd v = t.numbers("force_max_+x_N", true);
  EXPECT_TRUE(std::isnan(v(0)));
  EXPECT_DOUBLE_EQ(v(29), 100 + 50 * 2.0 + 20 * 2.0);
  try {
    (void)t.numbers("force_max_+x_N", false);
    ADD_FAILURE() << "a missing value is an error when not allowed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.csv:2: column 'force_max_+x_N': '' is not a number"), std::string::npos)
        << e.what();
  }
  try {
    (void)t.column("force");
    ADD_FAILURE() << "an unknown column is an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'force' (the columns: posture, shoulder_elv_rad"), std::string::npos);
  }
  const std::filesystem::path bad = scratch("bad.csv");
  std::ofstream(bad) << "a,b\n1,2\n3\n";
  EXPECT_THROW((void)cli::read_csv(bad), std::runtime_error);
}

TEST(CsvTable, UnitsFromColumnNames) {
  EXPECT_EQ(cli::unit_of_column("force_max_+x_N"), "N");
  EXPECT_EQ(cli::label_of_column("force_max_+x_N"), "force max +x");
  EXPECT_EQ(cli::unit_of_column("velocity_max_+y_m_s"), "m/s");
  EXPECT_EQ(cli::unit_of_column("elbow_flexion_rad"), "rad");
  EXPECT_EQ(cli::unit_of_column("volume [N^3]"), "N^3");
  EXPECT_EQ(cli::label_of_column("volume [N^3]"), "volume");
  EXPECT_EQ(cli::unit_of_column("status"), "");
}

TEST(PlotCommand, HeatMapWithColourBarUnitsAndMissingCells) {
  const std::filesystem::path svg = scratch("map.svg");
  std::filesystem::remove(svg);
  const Outcome o = run({"plot", sweep_csv().string(), "--x", "shoulder_elv_rad", "--y", "elbow_flexion_rad", "--value",
                         "force_max_+x_N", "--out", svg.string()});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("30 rows"), std::string::npos) << o.out;
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  for (const char* label : {"shoulder elv [rad]", "elbow flexion [rad]", "force max +x [N]"})
    EXPECT_NE(text.str().find(label), std::string::npos) << label;
  if (!capkit::testing::have_rsvg_convert()) GTEST_SKIP() << "rsvg-convert is not installed (apt-get install librsvg2-bin)";
  const std::optional<capkit::testing::Picture> p = capkit::testing::render(svg);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->width, static_cast<int>(cli::kHeatMapWidth));
  EXPECT_EQ(p->height, static_cast<int>(cli::kHeatMapHeight));
  EXPECT_GT(p->drawn_fraction(), 0.4);
  // The plot area is 90…650 × 60…520: 6 columns of 93 px, 5 rows of 92 px. The largest value
  // (elv 2.0, elbow 2.0: the top-right cell) is the top of the colour scale, the smallest present
  // (elv 0, elbow 0.5: first column, second row from the bottom) its bottom; the failed cell (bottom
  // left) is grey.
  const unsigned top = 0xfde725, bottom = 0x440154;
  EXPECT_GT(p->count(top, 4, 560, 62, 648, 150), 5000);
  EXPECT_GT(p->count(bottom, 4, 92, 338, 180, 426), 5000);
  EXPECT_GT(p->count(0xbbbbbb, 4, 92, 430, 180, 518), 5000);
  EXPECT_GT(p->count(top, 8, 692, 61, 711, 68), 80);       // the colour bar's top
  EXPECT_GT(p->count(bottom, 8, 692, 512, 711, 519), 80);   // and bottom
}

TEST(PlotCommand, ErrorsNameTheProblem) {
  const Outcome column = run({"plot", sweep_csv().string(), "--x", "elv", "--y", "elbow_flexion_rad", "--value",
                              "force_max_+x_N", "--out", scratch("x.svg").string()});
  EXPECT_EQ(column.code, 1);
  EXPECT_NE(column.err.find("no column 'elv'"), std::string::npos) << column.err;
  const Outcome out = run({"plot", sweep_csv().string(), "--x", "a", "--y", "b", "--value", "c", "--out", "x.png"});
  EXPECT_EQ(out.code, 2);
  EXPECT_NE(out.err.find("--out FILE.svg is required"), std::string::npos) << out.err;
  const Outcome first = run({"plot", "--x", "a"});
  EXPECT_EQ(first.code, 2);
  EXPECT_NE(first.err.find("the table SWEEP.csv comes first"), std::string::npos) << first.err;
}

TEST(HeatMap, Viridis) {
  EXPECT_EQ(cli::viridis(0.0), "#440154");
  EXPECT_EQ(cli::viridis(1.0), "#fde725");
  EXPECT_EQ(cli::viridis(2.0), "#fde725");
  cli::HeatMap m;
  m.x = Eigen::VectorXd::Zero(2);
  m.y = Eigen::VectorXd::Zero(3);
  m.value = Eigen::VectorXd::Zero(2);
  EXPECT_THROW((void)cli::heat_map(m), capkit::InvalidArgument);
}

}  // namespace
