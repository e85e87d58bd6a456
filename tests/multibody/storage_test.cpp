// OpenSim Storage tables: OpenSim's own arm26 files read as OpenSim wrote them, a write → read round
// trip that gives back the same doubles bit for bit, the layouts OpenSim produces (tabs or spaces,
// CRLF, 4.x headers without a name line), and every malformed input rejected with its file, line,
// row and column.
#include "capkit/multibody/storage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "error_message.hpp"
#include "shared_data.hpp"

namespace capkit::multibody {
namespace {

using capkit::testing::expect_message;

std::filesystem::path scratch(const std::string& name) {
  // one folder per test: ctest runs the tests of this file in parallel processes
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("capkit_storage_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const std::filesystem::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

const std::string kValid =
    "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
    "time\ta\tb\n0.0\t1.5\t-2\n0.5\t3\t4e-3\n";

TEST(Storage, ReadsOpenSimsMotionFile) {
  CAPKIT_SHARED_FILE_OR_SKIP(path, "datasets/arm26_elbow_flex/arm26_InverseKinematics.mot");
  const Storage s = read_storage(path);
  EXPECT_EQ(s.name, "Coordinates");
  EXPECT_EQ(s.version, 1);
  EXPECT_TRUE(s.in_degrees);
  EXPECT_EQ(s.labels, (std::vector<std::string>{"time", "r_shoulder_elev", "r_elbow_flex"}));
  ASSERT_EQ(s.time.size(), 121);
  ASSERT_EQ(s.data.cols(), 2);
  EXPECT_EQ(s.time(0), 0.0);
  EXPECT_EQ(s.time(1), 0.00833333);
  EXPECT_EQ(s.data(0, 0), -0.03394423);
  EXPECT_EQ(s.data(0, 1), -0.05440752);
  EXPECT_EQ(s.column("r_elbow_flex"), 1);
  EXPECT_EQ(s.column("time"), -1);
  // the description lines are kept, blank ones included
  EXPECT_NE(std::find(s.header.begin(), s.header.end(), "Angles are in degrees."), s.header.end());
}

TEST(Storage, ReadsOpenSimsResultFiles) {
  CAPKIT_SHARED_FILE_OR_SKIP(id, "datasets/arm26_elbow_flex/arm26_InverseDynamics.sto");
  CAPKIT_SHARED_FILE_OR_SKIP(so, "datasets/arm26_elbow_flex/arm26_StaticOptimization_force.sto");
  const Storage a = read_storage(id), b = read_storage(so);
  EXPECT_EQ(a.name, "Inverse Dynamics");
  EXPECT_FALSE(a.in_degrees);
  EXPECT_EQ(a.labels, (std::vector<std::string>{"time", "r_shoulder_elev_moment", "r_elbow_flex_moment"}));
  EXPECT_EQ(a.time(0), -0.0000002);
  EXPECT_EQ(a.data(0, 0), 0.07203129);
  EXPECT_EQ(b.labels.size(), 7u);
  EXPECT_EQ(b.data.rows(), 121);
  EXPECT_EQ(b.data(0, 3), 4.45369466);  // BIClong
}

TEST(Storage, WriteThenReadGivesTheSameDoublesAndHeader) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Storage s;
  s.name = "Muscle analysis";
  s.version = 1;
  s.in_degrees = false;
  s.header = {"OpenSimVersion=4.1", "a description line", ""};
  s.labels = {"time", "l1", "/forceset/m2/activation", "x"};
  s.time.resize(6);
  s.data.resize(6, 3);
  for (Eigen::Index i = 0; i < 6; ++i) {
    s.time(i) = 0.1 * static_cast<double>(i) + 1e-17 * u(rng);
    for (Eigen::Index j = 0; j < 3; ++j) s.data(i, j) = std::pow(10.0, 30.0 * u(rng)) * u(rng);
  }
  s.data(2, 1) = std::numeric_limits<double>::quiet_NaN();
  s.data(3, 2) = -0.0;
  s.data(4, 0) = std::numeric_limits<double>::denorm_min();
  const std::filesystem::path p = scratch("round_trip.sto");
  write_storage(p, s);
  const Storage r = read_storage(p);
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.version, s.version);
  EXPECT_EQ(r.in_degrees, s.in_degrees);
  EXPECT_EQ(r.header, s.header);
  EXPECT_EQ(r.labels, s.labels);
  ASSERT_EQ(r.data.rows(), 6);
  for (Eigen::Index i = 0; i < 6; ++i) {
    EXPECT_EQ(r.time(i), s.time(i));
    for (Eigen::Index j = 0; j < 3; ++j) {
      if (std::isnan(s.data(i, j))) {
        EXPECT_TRUE(std::isnan(r.data(i, j)));
      } else {
        EXPECT_EQ(r.data(i, j), s.data(i, j)) << i << ", " << j;
      }
    }
  }
  EXPECT_TRUE(std::signbit(r.data(3, 2)));
  // written through a temporary file renamed onto the path: nothing else is left in the folder
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(p.parent_path()))
    files += entry.path().filename().string().rfind("round_trip.sto", 0) == 0;
  EXPECT_EQ(files, 1);
}

TEST(Storage, ReadsTheLayoutsOpenSimWrites) {
  // 4.x: no name line, spaces, CRLF line ends, blank lines around the labels and at the end
  const Storage s = read_storage(write_text(
      "layouts.sto",
      "version=1\r\nOpenSimVersion=4.1\r\nDataType=double\r\ninDegrees=no\r\nendheader\r\n\r\n"
      "time   /jointset/elbow/r_elbow_flex/value\r\n  0   +0.25\r\n 1e-1 -1.5E+2\r\n\r\n"));
  EXPECT_EQ(s.name, "");
  EXPECT_EQ(s.header, (std::vector<std::string>{"OpenSimVersion=4.1", "DataType=double"}));
  EXPECT_FALSE(s.in_degrees);
  ASSERT_EQ(s.data.rows(), 2);
  EXPECT_EQ(s.data(0, 0), 0.25);
  EXPECT_EQ(s.data(1, 0), -150.0);
  EXPECT_EQ(s.time(1), 0.1);
  // an OpenSim 3.x header: name, counts, no version; "Time" capitalised
  const Storage t = read_storage(write_text("old.mot", "arm\nnRows=1\nnColumns=2\nendheader\nTime q\n0 1\n"));
  EXPECT_EQ(t.name, "arm");
  EXPECT_EQ(t.version, 1);
  EXPECT_EQ(t.data(0, 0), 1.0);
}

TEST(Storage, RejectsMalformedFilesNamingFileLineRowAndColumn) {
  struct Case {
    const char* name;
    std::string text;
    std::string message;
  };
  const std::string head = "x\nversion=1\nendheader\ntime\ta\tb\n";
  const std::vector<Case> cases = {
      {"no_endheader", "x\nversion=1\ntime\ta\n0\t1\n", "bad.sto: has no 'endheader' line"},
      {"no_labels", "x\nendheader\n\n\n", "bad.sto: has no column labels after 'endheader'"},
      {"first_label", "x\nendheader\nframe\ta\n0\t1\n", "bad.sto:3: the first column label is 'frame', expected 'time'"},
      {"duplicate_label", "x\nendheader\ntime\ta\ta\n", "bad.sto:3: column label 'a' appears twice"},
      {"short_row", head + "0\t1\t2\n1\t2\n", "bad.sto:6: row 2 has 2 values, expected 3 (one per column label)"},
      {"long_row", head + "0\t1\t2\t3\n", "bad.sto:5: row 1 has 4 values, expected 3"},
      {"not_a_number", head + "0\t1\t2\n1\tabc\t2\n", "bad.sto:6: row 2, column 'a' (column 2): 'abc' is not a number"},
      {"trailing_garbage", head + "0\t1\t2x\n", "bad.sto:5: row 1, column 'b' (column 3): '2x' is not a number"},
      {"huge", head + "0\t1e400\t2\n", "row 1, column 'a' (column 2): '1e400' is beyond the range of a double"},
      {"infinite", head + "0\t1\t-inf\n", "'-inf' is infinite, expected a finite number"},
      {"nan_time", head + "nan\t1\t2\n", "bad.sto:5: row 1, column 'time' (column 1): 'nan', expected a finite time"},
      {"rows", "x\nnRows=3\nendheader\ntime\ta\n0\t1\n", "bad.sto: has 1 rows, but its header says nRows=3"},
      {"columns", "x\nnColumns=3\nendheader\ntime\ta\n0\t1\n", "bad.sto: has 2 columns, but its header says nColumns=3"},
      {"negative_rows", "x\nnRows=-1\nendheader\n", "bad.sto:2: 'nRows=-1' is not a count"},
      {"degrees", "x\ninDegrees=maybe\nendheader\n", "bad.sto:2: 'inDegrees=maybe', expected yes or no"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::filesystem::path p = write_text("bad.sto", c.text);
    expect_message<InvalidArgument>([&] { (void)read_storage(p); }, c.message);
  }
  expect_message<InvalidArgument>([&] { (void)read_storage(scratch("absent.sto")); }, "absent.sto: cannot be read");
}

TEST(Storage, WriteRejectsInvalidTables) {
  const Storage good = read_storage(write_text("good.sto", kValid));
  const std::filesystem::path p = scratch("never_written.sto");
  const auto rejects = [&](Storage s, const std::string& message) {
    expect_message<InvalidArgument>([&] { write_storage(p, s); }, message);
    EXPECT_FALSE(std::filesystem::exists(p));
  };
  Storage s = good;
  s.labels[0] = "t";
  rejects(s, "write_storage: argument 'storage' has no first label 'time'");
  s = good;
  s.labels[2] = "a";
  rejects(s, "has the label 'a' twice");
  s = good;
  s.labels[1] = "a b";
  rejects(s, "has the label 'a b', expected a non-empty label without whitespace");
  s = good;
  s.data.conservativeResize(2, 1);
  rejects(s, "has data of 2x1, expected 2x2");
  s = good;
  s.data(1, 1) = std::numeric_limits<double>::infinity();
  rejects(s, "has an infinite value in column 'b' at row 2");
  s = good;
  s.time(0) = std::numeric_limits<double>::quiet_NaN();
  rejects(s, "argument 'storage.time' has a non-finite entry");
  s = good;
  s.header.push_back("endheader");
  rejects(s, "has a header line 'endheader'");
  s = good;
  s.name = "two\nlines";
  rejects(s, "has a name with a line break");
  expect_message<InvalidArgument>([&] { write_storage(scratch("no_such_dir") / "x.sto", good); },
                                  "write_storage: argument 'path'");
}

}  // namespace
}  // namespace capkit::multibody
