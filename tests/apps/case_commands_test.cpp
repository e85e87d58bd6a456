// capkit-case/1 reading, the metric registry, and `capkit solve` / `capkit cases` end to end on
// small generated case files (JSON in, JSON out, fields checked against independent computations).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/metrics/robot_metrics.hpp"
#include "cli/cases/case_file.hpp"
#include "cli/cases/case_metrics.hpp"
#include "cli/command.hpp"
#include "command_outcome.hpp"
#include "shared_data.hpp"
#include "error_message.hpp"

namespace capkit::cli {
namespace {

using capkit::testing::message_of;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("capkit_case_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const nlohmann::json& j) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << j.dump();
}

nlohmann::json force_case(int index) {
  Eigen::MatrixXd J(3, 4);
  J << 1, 0.2, -0.3, 0.5, 0.1, 1, 0.4, -0.2, 0.3, -0.1, 1, 0.6;
  J *= 1 + 0.1 * index;
  const Eigen::Vector4d t_min(-1, -2, -1, -3), t_max(1, 2, 1.5, 3);
  nlohmann::json c = {{"format", "capkit-case/1"}, {"case", "tiny_force"}, {"index", index},
                      {"metric", "robot.force_polytope"}, {"options", nlohmann::json::object()}};
  c["inputs"] = {{"J", matrix_to_json(J)}, {"t_min", vector_to_json(t_min)}, {"t_max", vector_to_json(t_max)}};
  // the reference: our own answer, scaled by 1.01 → relative Hausdorff ≈ 0.01·|v|/diagonal
  const Polytope P = metrics::robot::force_polytope(J, t_min, t_max).polytope;
  c["reference"] = {{"time_ms", 2.0 + index}, {"vertices", matrix_to_json(1.01 * P.vertices())}};
  return c;
}

/// Runs `capkit <args>` capturing stdout.
int run_capturing(const std::vector<std::string>& args, std::string& out) {
  const capkit::testing::Outcome o = capkit::testing::run_capkit(args);
  out = o.out;
  return o.code;
}

TEST(CaseFile, ErrorsNameTheFileAndTheField) {
  const fs::path dir = scratch("errors");
  nlohmann::json c = force_case(0);
  c["inputs"]["J"][1] = {1, 2, 3};
  write(dir / "a.json", c);
  EXPECT_EQ(message_of<CaseError>([&] { (void)CaseFile::read(dir / "a.json"); }),
            (dir / "a.json").string() + ": field 'inputs.J' row 1 has 3 entries, expected 4");
  c = force_case(0);
  c["inputs"]["t_min"][2] = "x";
  write(dir / "b.json", c);
  EXPECT_EQ(message_of<CaseError>([&] { (void)CaseFile::read(dir / "b.json"); }),
            (dir / "b.json").string() + ": field 'inputs.t_min' entry 2 is a string, expected a number");
  c = force_case(0);
  c["format"] = "capkit-case/2";
  write(dir / "c.json", c);
  EXPECT_EQ(message_of<CaseError>([&] { (void)CaseFile::read(dir / "c.json"); }),
            (dir / "c.json").string() + ": field 'format' is 'capkit-case/2', expected 'capkit-case/1'");
  std::ofstream(dir / "d.json") << "{\"format\": \n \"capkit-case/1\",, }";
  const std::string syntax = message_of<CaseError>([&] { (void)CaseFile::read(dir / "d.json"); });
  EXPECT_NE(syntax.find((dir / "d.json").string() + ": not valid JSON: "), std::string::npos) << syntax;
  EXPECT_NE(syntax.find("line 2"), std::string::npos) << syntax;
  c = force_case(0);
  c["inputs"].erase("t_max");
  write(dir / "e.json", c);
  EXPECT_EQ(message_of<CaseError>([&] { (void)solve_case(CaseFile::read(dir / "e.json")); }),
            (dir / "e.json").string() + ": field 'inputs.t_max' is missing (metric robot.force_polytope)");
  c = force_case(0);
  c["metric"] = "robot.nonsense";
  write(dir / "f.json", c);
  EXPECT_NE(message_of<CaseError>([&] { (void)solve_case(CaseFile::read(dir / "f.json")); })
                .find(": field 'metric' is 'robot.nonsense', which capkit does not know; known metrics: hpsm"),
            std::string::npos);
  EXPECT_EQ(message_of<CaseError>([&] { (void)CaseFile::read(dir / "missing.json"); }),
            (dir / "missing.json").string() + ": cannot open the file");
  // A number beyond double: nlohmann's out_of_range (406), not a parse_error (found by fuzzing).
  std::ofstream(dir / "g.json") << "{\"format\": \"capkit-case/1\", \"index\": 1e309}";
  EXPECT_NE(message_of<CaseError>([&] { (void)CaseFile::read(dir / "g.json"); })
                .find((dir / "g.json").string() + ": not valid JSON: [json.exception.out_of_range.406] number overflow"),
            std::string::npos);
}

// The table lists each metric once, sorted (the order of the "known metrics" list in errors), and
// the metrics of every case family of ../shared are in it.
TEST(CaseMetrics, TheTableIsSortedAndKnowsTheSharedFamilies) {
  const std::vector<std::string> names = case_metric_names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
  for (const char* name : {"hpsm", "vepoli2", "ichm", "robot.force_polytope", "robot.force_ellipsoid",
                           "robot.reachable_space_approximation", "human.force_polytope",
                           "human.acceleration_polytope", "human.joint_torques_polytope"})
    EXPECT_TRUE(has_case_metric(name)) << name;
  EXPECT_FALSE(has_case_metric("human.acceleration_polytope.ichm"));  // an option of the metric, not a metric
}

TEST(Commands, HelpListsEveryCommandWithItsUsage) {
  std::string out;
  ASSERT_EQ(run_capturing({"--help"}, out), 0);
  for (const char* usage : {"  analyse --model ", "  cases DIR... ", "  solve FILE.json "})
    EXPECT_NE(out.find(usage), std::string::npos) << usage << " in " << out;
#ifdef CAPKIT_WITH_ROBOTS
  EXPECT_NE(out.find("  compare --human "), std::string::npos) << out;
#endif
  EXPECT_EQ(run_main({"nonsense"}), 2);
}

TEST(CaseCommands, SolveWritesTheResultJson) {
  const fs::path dir = scratch("solve");
  write(dir / "0.json", force_case(0));
  std::string out;
  ASSERT_EQ(run_capturing({"solve", (dir / "0.json").string(), "--out", (dir / "r.json").string()}, out), 0);
  nlohmann::json r;
  std::ifstream(dir / "r.json") >> r;
  const CaseFile file = CaseFile::read(dir / "0.json");
  const Polytope P = metrics::robot::force_polytope(file.matrix("J"), file.vector("t_min"), file.vector("t_max")).polytope;
  bool is_vector = false;
  const Eigen::MatrixXd V = json_to_matrix(r["vertices"], "r", "vertices", is_vector);
  EXPECT_EQ(V.rows(), 3);
  EXPECT_LE((V - P.vertices()).norm(), 1e-12);
  EXPECT_EQ(r["H"].size(), static_cast<std::size_t>(P.H().rows()));
  EXPECT_EQ(r["d"].size(), static_cast<std::size_t>(P.H().rows()));
  EXPECT_EQ(r["faces"].size(), static_cast<std::size_t>(P.faces().rows()));
  EXPECT_EQ(r["faces"][0].size(), 3u);
  EXPECT_EQ(r["affine_dimension"], 3);
  EXPECT_EQ(r["metric"], "robot.force_polytope");
  EXPECT_EQ(r["report"]["algorithm"], "vepoli2");
  EXPECT_TRUE(r["report"]["time_ms"].is_number());
  // stdout without --out; ellipsoids give radii and rotation
  nlohmann::json e = force_case(0);
  e["metric"] = "robot.force_ellipsoid";
  e["inputs"].erase("t_min");
  write(dir / "e.json", e);
  ASSERT_EQ(run_capturing({"solve", (dir / "e.json").string()}, out), 0);
  const nlohmann::json re = nlohmann::json::parse(out);
  const Ellipsoid E = metrics::robot::force_ellipsoid(file.matrix("J"), file.vector("t_max"));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(re["radii"][i].get<double>(), E.radii()(i), 1e-12);
  EXPECT_EQ(re["rotation"].size(), 3u);
  EXPECT_EQ(run_main({"solve"}), 2);  // usage error
}

// A flat zonotope in 3-D, {B y | -1 <= y <= 1} with B of rank k < 3: the result says it is
// k-dimensional, its vertices lie in the plane (line) of B's columns, and the last 2 (3 - k) rows
// of H are the ± pairs of the normals of that hull (Bᵀ n = 0) with d = ± n·o = 0.
TEST(CaseCommands, SolveStatesTheAffineDimensionOfAFlatSet) {
  const fs::path dir = scratch("flat");
  Eigen::MatrixXd plane(3, 4);
  plane << 1, 0, 2, -1, 0, 1, 1, 3, 1, 1, 3, 2;  // row 3 = row 1 + row 2: rank 2
  const Eigen::MatrixXd line = Eigen::Vector3d(1, -2, 0.5) * Eigen::RowVector3d(1, 0.3, -2);
  for (const auto& [B, k] : {std::pair{plane, 2}, std::pair{line, 1}}) {
    const Eigen::Index n = B.cols();
    nlohmann::json c = {{"format", "capkit-case/1"}, {"case", "flat"}, {"metric", "hpsm"},
                        {"inputs", {{"B", matrix_to_json(B)},
                                    {"y_min", vector_to_json(-Eigen::VectorXd::Ones(n))},
                                    {"y_max", vector_to_json(Eigen::VectorXd::Ones(n))}}}};
    write(dir / "flat.json", c);
    std::string out;
    ASSERT_EQ(run_capturing({"solve", (dir / "flat.json").string()}, out), 0);
    const nlohmann::json r = nlohmann::json::parse(out);
    EXPECT_EQ(r["affine_dimension"], k);
    bool is_vector = false;
    const Eigen::MatrixXd H = json_to_matrix(r["H"], "r", "H", is_vector);
    const Eigen::MatrixXd d = json_to_matrix(r["d"], "r", "d", is_vector);
    const Eigen::Index pairs = 3 - k, m = H.rows();
    ASSERT_GE(m, 2 * pairs);
    for (Eigen::Index p = 0; p < pairs; ++p) {
      const Eigen::Index row = m - 2 * pairs + 2 * p;
      EXPECT_LE((H.row(row) * B).norm(), 1e-12) << "row " << row << " is not a normal of the hull";
      EXPECT_LE((H.row(row) + H.row(row + 1)).norm(), 1e-15);
      EXPECT_LE(std::abs(d(row, 0)), 1e-12);
      EXPECT_LE(std::abs(d(row + 1, 0)), 1e-12);
    }
    const Eigen::MatrixXd V = json_to_matrix(r["vertices"], "r", "vertices", is_vector);
    EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(V).rank(), k);
  }
}

TEST(CaseCommands, CasesTablesTimesRatiosAndDistances) {
  const fs::path dir = scratch("cases");
  for (int i = 0; i < 3; ++i) write(dir / "tiny_force" / (std::to_string(i) + ".json"), force_case(i));
  std::string out;
  ASSERT_EQ(run_capturing({"cases", dir.string(), "--json", "--repeat", "3"}, out), 0);
  const nlohmann::json table = nlohmann::json::parse(out);
  ASSERT_EQ(table.size(), 1u);
  const nlohmann::json& row = table[0];
  EXPECT_EQ(row["case"], "tiny_force");
  EXPECT_EQ(row["instances"], 3);
  EXPECT_DOUBLE_EQ(row["reference_median_ms"].get<double>(), 3.0);
  EXPECT_GT(row["median_ms"].get<double>(), 0);
  EXPECT_NEAR(row["ratio"].get<double>(), 3.0 / row["median_ms"].get<double>(), 1e-9);
  // the reference is our polytope scaled by 1.01 about 0: distance = 0.01 · max ‖v‖ / diagonal
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    const CaseFile f = CaseFile::read(dir / "tiny_force" / (std::to_string(i) + ".json"));
    const Eigen::MatrixXd& R = *f.reference().vertices;
    const double diagonal = (R.rowwise().maxCoeff() - R.rowwise().minCoeff()).norm();
    worst = std::max(worst, 0.01 / 1.01 * R.colwise().norm().maxCoeff() / diagonal);
  }
  EXPECT_NEAR(row["max_hausdorff_rel"].get<double>(), worst, 0.02 * worst);
  ASSERT_EQ(run_capturing({"cases", dir.string()}, out), 0);
  EXPECT_NE(out.find("tiny_force"), std::string::npos);
  EXPECT_EQ(run_main({"cases", dir.string(), "--repeat", "0"}), 2);
}

TEST(CaseCommands, ExactFamiliesMatchTheSharedReferences) {
  CAPKIT_SHARED_FILE_OR_SKIP(cases, "bench-cases/robot_force/000.json");
  const fs::path root = cases.parent_path().parent_path();
  for (const std::string family : {"robot_velocity", "robot_acceleration", "robot_force", "robot_force_sum",
                                   "robot_force_intersection", "human_joint_torques_3dof", "human_acceleration_hpsm",
                                   "robot_velocity_ellipsoid", "robot_acceleration_ellipsoid", "robot_force_ellipsoid"}) {
    for (int i = 0; i < 3; ++i) {
      const fs::path path = root / family / ("00" + std::to_string(i) + ".json");
      if (!fs::exists(path)) continue;
      SCOPED_TRACE(path.string());
      const CaseFile file = CaseFile::read(path);
      const CaseResult result = solve_case(file);
      const auto d = relative_distance_to_reference(file, result);
      ASSERT_TRUE(d.has_value());
      EXPECT_LE(*d, 1e-6);
    }
  }
}

}  // namespace
}  // namespace capkit::cli
