// `capkit analyse`: result.json holds the evaluator's quantities at the asked posture and the human
// metrics (polytopes and ellipsoids) in the task space; the planar arm is analysed in its plane; a
// singular posture is reported per metric; bad command lines are usage errors naming the option.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <functional>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "command_outcome.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/human_capacity.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "analysis_results.hpp"
#include "shared_data.hpp"

namespace cm = capkit::musculoskeletal;

namespace {

const char* const kMetrics[] = {"force_polytope",  "velocity_polytope",  "acceleration_polytope",
                                "force_ellipsoid", "velocity_ellipsoid", "acceleration_ellipsoid"};

// Runs `capkit analyse ARGS` and returns (exit code, stdout, stderr).
using capkit::testing::Outcome;
Outcome analyse(std::vector<std::string> args) { return capkit::testing::run_command("analyse", std::move(args)); }

Eigen::MatrixXd rows(const nlohmann::json& j) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), j.empty() ? 0 : static_cast<Eigen::Index>(j[0].size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k) m(i, k) = j[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
  return m;
}
Eigen::VectorXd numbers(const nlohmann::json& j) {
  const std::vector<double> v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

TEST(AnalyseCommand, WritesTheEvaluationAtTheGivenPosture) {
  const auto model = capkit::testing::source_dir() / "tests/musculoskeletal/data/test_arm.yaml";
  const auto out = capkit::testing::analysis_dir("analyse_test");
  ASSERT_EQ(capkit::cli::run_main({"analyse", "--model", model.string(), "--q", "0.2 -0.1 1.1 0.3", "--frame", "palm",
                                   "--out", out.string()}),
            0);
  std::ifstream in(out / "result.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  const cm::Evaluator e(cm::load_model(model));
  const Eigen::Vector4d q(0.2, -0.1, 1.1, 0.3);
  const cm::Evaluation ev = cm::evaluate(e, q, {"palm"});
  EXPECT_EQ(r["posture"]["coordinates"].get<std::vector<std::string>>(), e.coordinate_names());
  EXPECT_EQ(r["posture"]["q"].get<std::vector<double>>(), std::vector<double>({0.2, -0.1, 1.1, 0.3}));
  ASSERT_EQ(r["J"].size(), 3u);
  ASSERT_EQ(r["J6"].size(), 6u);
  ASSERT_EQ(r["N"].size(), 4u);
  ASSERT_EQ(r["N"][0].size(), 5u);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(r["J"][i][j].get<double>(), ev.J(i, j));
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(r["gravity"][i].get<double>(), ev.gravity(i));
    for (int j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(r["M"][i][j].get<double>(), ev.M(i, j));
    for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(r["N"][i][k].get<double>(), ev.N(i, k));
  }
  for (int k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(r["l"][k].get<double>(), ev.l(k));
    EXPECT_DOUBLE_EQ(r["F_max"][k].get<double>(), ev.F_max(k));
    EXPECT_DOUBLE_EQ(r["dl_min"][k].get<double>(), ev.dl_min(k));
  }
  EXPECT_EQ(r["muscles"][1], "triceps");
  EXPECT_EQ(r["q_max"][2].get<double>(), 2.4);
  // Every metric, each a set or an error; the 4-DOF test arm moves in 3-D: ellipsoids are 3-D.
  EXPECT_EQ(r["task_space"]["axes"], nlohmann::json({"x", "y", "z"}));
  EXPECT_EQ(rows(r["task_space"]["basis"]), Eigen::MatrixXd::Identity(3, 3));
  EXPECT_EQ(r["task_space"]["coordinates"], nlohmann::json({"x", "y", "z"}));
  for (const char* name : kMetrics) {
    ASSERT_TRUE(r["metrics"].contains(name)) << name;
    const auto& m = r["metrics"][name];
    EXPECT_TRUE(m.contains("set")) << name;
    if (std::string(name).find("ellipsoid") != std::string::npos)
      EXPECT_TRUE(m.contains("error") || (m["center"].size() == 3u && m["radii"].size() == 3u &&
                                          rows(m["rotation"]).rows() == 3 && rows(m["rotation"]).cols() == 3))
          << name;
    else
      EXPECT_TRUE(m.contains("error") || (m.contains("vertices") && m.contains("H") && m.contains("d") &&
                                          m.contains("faces") && m.contains("report")))
          << name;
  }
  // The velocity set is bounded whatever the posture: its vertices are J dq at feasible dq.
  EXPECT_TRUE(r["metrics"]["velocity_polytope"].contains("vertices"));
  // The ellipsoids are the library's at that posture.
  cm::HumanCapacityOptions ellipsoid;
  ellipsoid.compute = {false, false, false, false, true, false};
  const capkit::Ellipsoid E = *cm::human_capacity(ev, cm::task_space(e, {"palm"}, ev), ellipsoid).velocity_ellipsoid;
  const auto& j = r["metrics"]["velocity_ellipsoid"];
  ASSERT_FALSE(j.contains("error")) << j["error"];
  EXPECT_TRUE(numbers(j["radii"]).isApprox(E.radii(), 1e-12));
  EXPECT_TRUE(rows(j["rotation"]).isApprox(E.axes(), 1e-12));
}

// The bundled planar arm: the automatic task space is its x-y plane, every set is bounded and 2-D,
// the polytopes' vertices satisfy the original constraints with J's x-y rows, and the ellipsoids are
// the closed forms of human_capacity.hpp (sizes 2, 2, 2 × 2).
TEST(AnalyseCommand, AnalysesThePlanarArmInItsPlane) {
  const auto model = capkit::testing::source_dir() / "data/models/planar_arm.yaml";
  const auto out = capkit::testing::analysis_dir("analyse_test_planar");
  const Outcome run = analyse({"--model", model.string(), "--out", out.string()});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("task space x,y (automatic: the end effector moves along x,y only (J has rank 2 at the 67 "
                         "postures sampled over the model's coordinate ranges)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("human.force_ellipsoid: radii "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("human.force_polytope: "), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("error"), std::string::npos) << run.out;
  const nlohmann::json r = nlohmann::json::parse(std::ifstream(out / "result.json"));
  EXPECT_EQ(r["task_space"]["axes"], nlohmann::json({"x", "y"}));
  EXPECT_EQ(r["task_space"]["automatic"], true);
  const cm::Evaluator e(cm::load_model(model));
  const cm::Evaluation ev = cm::evaluate(e, e.default_posture(), {"hand"});
  const Eigen::MatrixXd Jt = ev.J.topRows(2);
  for (const char* name : kMetrics) {
    const auto& m = r["metrics"][name];
    ASSERT_FALSE(m.contains("error")) << name << ": " << m["error"];
    if (std::string(name).find("ellipsoid") != std::string::npos) {
      EXPECT_EQ(m["center"].size(), 2u) << name;
      EXPECT_EQ(m["radii"].size(), 2u) << name;
      EXPECT_EQ(rows(m["rotation"]).rows(), 2) << name;
      EXPECT_EQ(rows(m["rotation"]).cols(), 2) << name;
    } else {
      EXPECT_EQ(m["vertices"].size(), 2u) << name;  // dim × k
      EXPECT_GE(m["vertices"][0].size(), 4u) << name;
      EXPECT_EQ(m["H"][0].size(), 2u) << name;
      EXPECT_TRUE(m["report"]["converged"].get<bool>()) << name;
    }
  }
  // Force polytope vertices need the joint torque J_tᵀ f + g, which must lie within the maximal
  // isometric torque range of each joint (a necessary condition; the library test has the LP oracle).
  const Eigen::MatrixXd f = rows(r["metrics"]["force_polytope"]["vertices"]);
  const Eigen::MatrixXd lo = ev.N.array().rowwise() * ev.F_min.transpose().array();
  const Eigen::MatrixXd hi = ev.N.array().rowwise() * ev.F_max.transpose().array();
  const Eigen::VectorXd tau_min = lo.cwiseMin(hi).rowwise().sum(), tau_max = lo.cwiseMax(hi).rowwise().sum();
  for (Eigen::Index k = 0; k < f.cols(); ++k) {
    const Eigen::VectorXd tau = Jt.transpose() * f.col(k) + ev.gravity;
    EXPECT_TRUE((tau.array() >= tau_min.array() - 1e-6).all() && (tau.array() <= tau_max.array() + 1e-6).all());
  }
  // The force ellipsoid read back from the file: J_t is square, so the set is the image J_t⁻ᵀ N of
  // the F ball and h(c) = ‖diag(F_max) Nᵀ J_t⁻¹ c‖.
  const auto& fe = r["metrics"]["force_ellipsoid"];
  const capkit::Ellipsoid E(numbers(fe["center"]), rows(fe["rotation"]), numbers(fe["radii"]));
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0.6, -0.8)}) {
    const double image = (ev.F_max.asDiagonal() * ev.N.transpose() * Jt.lu().solve(c)).norm();
    EXPECT_NEAR(capkit::support(E, c), image, 1e-9 * image);
  }
}

// Task axes that make the planar arm singular (x, z: J's z row is zero) and a stretched elbow give
// per-metric errors naming the posture and the singularity; the other sets are still written.
TEST(AnalyseCommand, ReportsSingularPosturesPerMetric) {
  const auto model = (capkit::testing::source_dir() / "data/models/planar_arm.yaml").string();
  const auto out = capkit::testing::analysis_dir("analyse_test_singular");
  Outcome run = analyse({"--model", model, "--task-axes", "x, z", "--out", out.string()});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("task space x,z (--task-axes)"), std::string::npos) << run.out;
  nlohmann::json r = nlohmann::json::parse(std::ifstream(out / "result.json"));
  EXPECT_EQ(r["task_space"]["axes"], nlohmann::json({"x", "z"}));
  EXPECT_EQ(r["task_space"]["automatic"], false);
  for (const std::string name : {"force_polytope", "force_ellipsoid"}) {
    const std::string error = r["metrics"][name]["error"];
    EXPECT_EQ(error.find("posture 'default': force_"), 0u) << error;
    EXPECT_NE(error.find("is singular in the task space x,z: J has rank 1 < 2"), std::string::npos) << error;
    EXPECT_NE(run.out.find("human." + name + ": error: posture 'default'"), std::string::npos) << run.out;
  }
  EXPECT_TRUE(r["metrics"]["velocity_polytope"].contains("vertices"));

  const auto stretched = capkit::testing::analysis_dir("analyse_test_stretched");
  run = analyse({"--model", model, "--q", "0.3 0", "--out", stretched.string()});
  ASSERT_EQ(run.code, 0) << run.err;
  r = nlohmann::json::parse(std::ifstream(stretched / "result.json"));
  const std::string error = r["metrics"]["force_polytope"]["error"];
  EXPECT_NE(error.find("posture 'q': force_polytope: the posture q = (0.3, 0) is singular in the task space x,y: "
                       "J has rank 1 < 2"),
            std::string::npos)
      << error;
  EXPECT_EQ(r["metrics"]["velocity_polytope"]["vertices"].size(), 2u);
  // The singularity measure: 0 here (the elbow straight), said with the posture.
  EXPECT_LT(r["hand_smallest_singular_value_m"].get<double>(), 1e-9);
  EXPECT_NE(run.out.find("hand's smallest singular value: "), std::string::npos) << run.out;
  const auto bent = capkit::testing::analysis_dir("analyse_test_bent");
  ASSERT_EQ(analyse({"--model", model, "--q", "0.3 1.5", "--out", bent.string()}).code, 0);
  r = nlohmann::json::parse(std::ifstream(bent / "result.json"));
  const cm::Evaluator e(cm::load_model(model));
  const cm::Evaluation ev = cm::evaluate(e, Eigen::Vector2d(0.3, 1.5), {e.model().end_effector});
  const Eigen::MatrixXd J_plane = ev.J.topRows(2);  // the planar arm's task space: x, y
  EXPECT_NEAR(r["hand_smallest_singular_value_m"].get<double>(),
              Eigen::JacobiSVD<Eigen::MatrixXd>(J_plane).singularValues().minCoeff(), 1e-12);
}

TEST(AnalyseCommand, RejectsBadTaskAxesNamingTheOption) {
  const std::string model = (capkit::testing::source_dir() / "data/models/planar_arm.yaml").string();
  const std::string expected = "expected ground axis names x, y, z separated by commas (e.g. x,y)";
  const std::pair<const char*, std::string> cases[] = {
      {"", "--task-axes: is empty; " + expected},
      {" ", "--task-axes: is empty; " + expected},
      {"x,w", "--task-axes: unknown axis 'w'; " + expected},
      {"X", "--task-axes: unknown axis 'X'; " + expected},
      {"x,y,x", "--task-axes: axis 'x' is given twice"},
      {"x,,y", "--task-axes: 'x,,y' has an empty axis name; " + expected},
      {"x,", "--task-axes: 'x,' has an empty axis name; " + expected}};
  for (const auto& [value, message] : cases) {
    const Outcome run = analyse({"--model", model, "--task-axes", value, "--out", "/tmp/x"});
    EXPECT_EQ(run.code, 2) << value;
    EXPECT_EQ(run.err.rfind("capkit analyse: " + message + "\n", 0), 0u) << value << ": " << run.err;
  }
}

TEST(AnalyseCommand, UsesNamedAndDefaultPostures) {
  const auto model = capkit::testing::source_dir() / "tests/musculoskeletal/data/test_arm.yaml";
  const auto out = capkit::testing::analysis_dir("analyse_test_posture");
  ASSERT_EQ(capkit::cli::run_main({"analyse", "--model", model.string(), "--posture", "reference", "--out", out.string()}), 0);
  nlohmann::json r = nlohmann::json::parse(std::ifstream(out / "result.json"));
  EXPECT_EQ(r["posture"]["q"].get<std::vector<double>>(), std::vector<double>({0.3, -0.2, 1.2, 0.0}));
  EXPECT_EQ(r["frame"], "hand_point");
  const auto default_out = capkit::testing::analysis_dir("analyse_test_default_posture");
  ASSERT_EQ(capkit::cli::run_main({"analyse", "--model", model.string(), "--out", default_out.string()}), 0);
  r = nlohmann::json::parse(std::ifstream(default_out / "result.json"));
  EXPECT_EQ(r["posture"]["q"].get<std::vector<double>>(), std::vector<double>({0.1, -0.2, 0.6, 0.0}));
}

TEST(AnalyseCommand, RejectsBadCommandLines) {
  const std::string model = (capkit::testing::source_dir() / "tests/musculoskeletal/data/test_arm.yaml").string();
  EXPECT_EQ(capkit::cli::run_main({"analyse", "--out", "/tmp/x"}), 2);
  EXPECT_EQ(capkit::cli::run_main({"analyse", "--model", model}), 2);
  EXPECT_EQ(capkit::cli::run_main({"analyse", "--model", model, "--q", "1 2", "--out", "/tmp/x"}), 2);
  EXPECT_EQ(capkit::cli::run_main({"analyse", "--model", model, "--q", "1 a 2 3", "--out", "/tmp/x"}), 2);
  EXPECT_EQ(capkit::cli::run_main({"analyse", "--model", model, "--q", "0 0 0 0", "--posture", "reference", "--out", "/tmp/x"}), 2);
  EXPECT_EQ(capkit::cli::run_main({"analyse", "--model", "arm.mat", "--out", "/tmp/x"}), 2);
  EXPECT_EQ(capkit::cli::run_main({"analyse", "--model", "absent.osim", "--out", "/tmp/x"}), 1);  // a model error
  EXPECT_EQ(capkit::cli::run_main({"analyse", "--model", model, "--frame", "elbow", "--out", "/tmp/x"}), 1);
  EXPECT_EQ(capkit::cli::run_main({"analyse", "--model", model, "--posture", "nope", "--out", "/tmp/x"}), 1);
}

#ifdef CAPKIT_WITH_ROBOTS
// The URDF branch writes its ellipsoids with the same writer and fields as the human branch: the
// velocity ellipsoid's radii are the singular values of J diag(dq_max), the force ellipsoid's the
// inverses of those of diag(t_max)⁻¹ Jᵀ (from the file's own J and limits).
TEST(AnalyseCommand, RobotEllipsoidsHaveTheHumanBranchFields) {
  const auto model = (capkit::testing::source_dir() / "data/robots/panda.urdf").string();
  const auto out = capkit::testing::analysis_dir("analyse_test_robot");
  const Outcome run = analyse({"--model", model, "--q", "0 -0.785398 0 -2.356194 0 1.570796 0.785398", "--out", out.string()});
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(std::ifstream(out / "result.json"));
  const Eigen::MatrixXd J = rows(r["J"]);
  for (const char* name : {"velocity_ellipsoid", "acceleration_ellipsoid", "force_ellipsoid"}) {
    const auto& m = r["metrics"][name];
    ASSERT_FALSE(m.contains("error")) << name << ": " << m["error"];
    EXPECT_EQ(m["center"].size(), 3u) << name;
    EXPECT_EQ(m["radii"].size(), 3u) << name;
    EXPECT_EQ(rows(m["rotation"]).rows(), 3) << name;
    EXPECT_EQ(rows(m["rotation"]).cols(), 3) << name;
    EXPECT_TRUE(m.contains("set") && m.contains("report")) << name;
  }
  Eigen::VectorXd v = numbers(r["metrics"]["velocity_ellipsoid"]["radii"]);
  std::sort(v.data(), v.data() + v.size(), std::greater<>());
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(J * numbers(r["dq_max"]).asDiagonal()).singularValues();
  EXPECT_TRUE(v.isApprox(sv, 1e-9)) << v.transpose() << " vs " << sv.transpose();
  Eigen::VectorXd f = numbers(r["metrics"]["force_ellipsoid"]["radii"]);
  std::sort(f.data(), f.data() + f.size());
  const Eigen::VectorXd sf =
      Eigen::JacobiSVD<Eigen::MatrixXd>(numbers(r["t_max"]).cwiseInverse().asDiagonal() * J.transpose()).singularValues();
  EXPECT_TRUE(f.isApprox(sf.cwiseInverse(), 1e-9)) << f.transpose() << " vs " << sf.cwiseInverse().transpose();
}

// One result layout for both kinds: the shared fields and the six metrics under the same names, each
// with its set in words and the set's own fields; only the kind-specific fields differ.
TEST(AnalyseCommand, HumanAndRobotResultsShareTheirLayout) {
  const auto human_out = capkit::testing::analysis_dir("analyse_test_layout_human");
  const auto robot_out = capkit::testing::analysis_dir("analyse_test_layout_robot");
  const std::string human = (capkit::testing::source_dir() / "data/models/planar_arm.yaml").string();
  const std::string robot = (capkit::testing::source_dir() / "data/robots/panda.urdf").string();
  ASSERT_EQ(analyse({"--model", human, "--out", human_out.string()}).code, 0);
  ASSERT_EQ(analyse({"--model", robot, "--out", robot_out.string()}).code, 0);
  const nlohmann::json h = nlohmann::json::parse(std::ifstream(human_out / "result.json"));
  const nlohmann::json r = nlohmann::json::parse(std::ifstream(robot_out / "result.json"));
  EXPECT_EQ(h["model"]["kind"], "musculoskeletal");
  EXPECT_EQ(r["model"]["kind"], "robot");
  for (const nlohmann::json* result : {&h, &r}) {
    const nlohmann::json& x = *result;
    EXPECT_EQ(x["format"], "capkit-analysis/1");
    for (const char* field : {"model", "posture", "frame", "position", "J", "J6", "M", "gravity", "q_min", "q_max",
                              "conventions", "metrics"})
      EXPECT_TRUE(x.contains(field)) << x["model"]["kind"] << " lacks " << field;
    EXPECT_EQ(x["posture"]["name"], "default");
    EXPECT_EQ(x["posture"]["coordinates"].size(), x["posture"]["q"].size());
    for (const char* name : kMetrics) {
      const nlohmann::json& m = x["metrics"][name];
      EXPECT_TRUE(m["set"].is_string()) << name;
      const bool ellipsoid = std::string(name).find("ellipsoid") != std::string::npos;
      EXPECT_TRUE(m.contains("error") || m.contains(ellipsoid ? "radii" : "vertices")) << name;
      EXPECT_TRUE(m.contains("error") || m["report"]["algorithm"].is_string()) << name;
    }
  }
  for (const char* field : {"muscles", "l", "N", "F_min", "F_max", "dl_min", "dl_max", "task_space"}) {
    EXPECT_TRUE(h.contains(field)) << field;
    EXPECT_FALSE(r.contains(field)) << field;
  }
  for (const char* field : {"dq_min", "dq_max", "t_min", "t_max", "tool_offset"}) {
    EXPECT_TRUE(r.contains(field)) << field;
    EXPECT_FALSE(h.contains(field)) << field;
  }
  EXPECT_TRUE(r["metrics"].contains("reachable_space") && r["metrics"].contains("nonlinear_reachable_space"));
  EXPECT_FALSE(h["metrics"].contains("reachable_space"));
}
#endif
