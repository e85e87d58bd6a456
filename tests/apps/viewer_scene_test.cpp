// The viewer page's scene (cli/view/viewer_scene.hpp) and page (viewer_page.hpp), and the pages
// `capkit analyse`, `capkit compare` and `capkit view` write: the scene's geometry is result.json's
// mapped into ground (basis^T v), its numbers are result.json's, the arm is the skeleton at the
// posture (its hand is the evaluated end-effector point), a malformed result names its field, the
// page carries the scene and three.js, and a missing three.js is said clearly. (The pages in a real
// browser: viewer_browser_test.py.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis_results.hpp"
#include "cli/view/viewer_page.hpp"
#include "cli/view/viewer_scene.hpp"
#include "command_outcome.hpp"
#include "shared_data.hpp"

namespace {

using nlohmann::json;
using capkit::testing::run_command;

json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `capkit analyse` of the 7-DOF arm at its reference posture, written once by each test into its
// own directory (ctest runs the tests as processes side by side).
const std::filesystem::path& human_result_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path out = capkit::testing::analysis_dir(
        std::string("viewer_scene_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const auto model = capkit::testing::source_dir() / "data/models/upper_limb_7dof.yaml";
    EXPECT_EQ(run_command("analyse", {"--model", model.string(), "--posture", "reference", "--out", out.string()}).code, 0);
    return out;
  }();
  return dir;
}

// The scene's set called `name`.
const json& scene_set(const json& scene, const std::string& name) {
  for (const json& s : scene["sets"])
    if (s["name"] == name) return s;
  throw std::runtime_error("no set " + name);
}

// Sets CAPKIT_THREE_JS for the scope.
struct ThreeJsDirectory {
  explicit ThreeJsDirectory(const std::string& dir) { setenv("CAPKIT_THREE_JS", dir.c_str(), 1); }
  ~ThreeJsDirectory() { unsetenv("CAPKIT_THREE_JS"); }
};

}  // namespace

TEST(ViewerScene, HumanSetsAreTheResultsVerticesInGroundAndItsNumbers) {
  const json result = read_json(human_result_dir() / "result.json");
  const json scene = capkit::cli::viewer_scene(result, "result.json");
  const json& basis = result["task_space"]["basis"];
  for (const char* name : {"force_polytope", "velocity_polytope", "acceleration_polytope"}) {
    SCOPED_TRACE(name);
    const json& entry = result["metrics"][name];
    const json& set = scene_set(scene, name);
    const std::size_t dim = entry["vertices"].size(), count = entry["vertices"][0].size();
    ASSERT_EQ(set["values"].size(), count);
    ASSERT_EQ(set["points"].size(), count);
    for (std::size_t k = 0; k < count; ++k) {
      for (std::size_t i = 0; i < dim; ++i) EXPECT_EQ(set["values"][k][i], entry["vertices"][i][k]);  // the same numbers
      for (std::size_t axis = 0; axis < 3; ++axis) {  // ground = basis^T v
        double ground = 0;
        for (std::size_t i = 0; i < dim; ++i) ground += basis[i][axis].get<double>() * entry["vertices"][i][k].get<double>();
        EXPECT_NEAR(set["points"][k][axis].get<double>(), ground, 1e-9 * (1 + std::abs(ground)));
      }
    }
    EXPECT_EQ(set["faces"], entry["faces"]);
    // The edges join vertices of one face (sides of the triangles).
    for (const json& edge : set["edges"]) {
      bool on_a_face = false;
      for (const json& f : entry["faces"]) {
        int hits = 0;
        for (const json& v : f) hits += v == edge[0] || v == edge[1];
        on_a_face = on_a_face || hits == 2;
      }
      EXPECT_TRUE(on_a_face) << edge.dump();
    }
    EXPECT_EQ(set["unit"], std::string(name) == "force_polytope" ? "N" : std::string(name) == "velocity_polytope" ? "m/s" : "m/s^2");
    EXPECT_TRUE(set["at_hand"].get<bool>());
  }
  // One round scale per unit (1, 2 or 5 x 10^k), drawing the largest set of that unit within the arm's size.
  for (const json& set : scene["sets"]) {
    const double scale = set["scale"].get<double>();
    const double mantissa = scale / std::pow(10.0, std::floor(std::log10(scale) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9) << scale;
  }
  EXPECT_EQ(scene_set(scene, "force_polytope")["scale"], scene_set(scene, "force_ellipsoid")["scale"]);
  // The ellipsoid's matrix A: its columns are basis^T (radius_k axis_k).
  const json& e = result["metrics"]["force_ellipsoid"];
  const json& A = scene_set(scene, "force_ellipsoid")["matrix"];
  for (std::size_t axis = 0; axis < 3; ++axis)
    for (std::size_t k = 0; k < e["radii"].size(); ++k) {
      double expected = 0;
      for (std::size_t i = 0; i < e["radii"].size(); ++i)
        expected += basis[i][axis].get<double>() * e["rotation"][i][k].get<double>() * e["radii"][k].get<double>();
      EXPECT_NEAR(A[axis][k].get<double>(), expected, 1e-9 * (1 + std::abs(expected)));
    }
  EXPECT_EQ(scene_set(scene, "force_ellipsoid")["radii"], e["radii"]);
}

TEST(ViewerScene, TheArmIsTheSkeletonWhoseHandIsTheEvaluatedPoint) {
  const json result = read_json(human_result_dir() / "result.json");
  const json& skeleton = result["skeleton"];
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(skeleton["end_effector"][i].get<double>(), result["position"][i].get<double>(), 1e-12);
  // Each bone ends at a joint centre or the hand; the hand frame's axes are orthonormal.
  for (const json& bone : skeleton["bones"]) {
    bool at_joint = bone["to"] == skeleton["end_effector"];
    for (const json& j : skeleton["joints"]) at_joint = at_joint || bone["to"] == j;
    EXPECT_TRUE(at_joint) << bone.dump();
  }
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b) {
      double dot = 0;
      for (std::size_t i = 0; i < 3; ++i)
        dot += skeleton["end_effector_axes"][a][i].get<double>() * skeleton["end_effector_axes"][b][i].get<double>();
      EXPECT_NEAR(dot, a == b ? 1.0 : 0.0, 1e-9);
    }
  const json scene = capkit::cli::viewer_scene(result, "result.json");
  ASSERT_EQ(scene["arms"].size(), 1u);
  EXPECT_EQ(scene["arms"][0]["bones"], skeleton["bones"]);
  EXPECT_EQ(scene["anchor"], result["position"]);
}

TEST(ViewerScene, TheWordsNameTheModelPostureFrameAlgorithmsAndScale) {
  const json result = read_json(human_result_dir() / "result.json");
  const json scene = capkit::cli::viewer_scene(result, "result.json");
  std::string words;
  for (const json& line : scene["lines"]) words += line.get<std::string>() + "\n";
  EXPECT_NE(words.find("model upper_limb_7dof"), std::string::npos) << words;
  EXPECT_NE(words.find("posture reference"), std::string::npos) << words;
  EXPECT_NE(words.find("end effector " + result["frame"].get<std::string>()), std::string::npos) << words;
  EXPECT_NE(words.find("ICHM, tolerance"), std::string::npos) << words;
  EXPECT_NE(words.find("closed form"), std::string::npos) << words;
  std::ostringstream scale;
  scale << scene_set(scene, "force_polytope")["scale"].get<double>() << " N per m";
  EXPECT_NE(words.find(scale.str()), std::string::npos) << words;
}

TEST(ViewerScene, AResultWithoutSkeletonOrWithAFailedSetStillHasAScene) {
  json result = read_json(human_result_dir() / "result.json");
  result.erase("skeleton");
  result["metrics"]["velocity_polytope"] = {{"set", "{...} [m/s]"}, {"error", "posture 'x': singular"}};
  const json scene = capkit::cli::viewer_scene(result, "old.json");
  EXPECT_TRUE(scene["arms"].empty());
  std::string words;
  for (const json& line : scene["lines"]) words += line.get<std::string>() + "\n";
  EXPECT_NE(words.find("velocity polytope: not computed: posture 'x': singular"), std::string::npos) << words;
  EXPECT_NE(words.find("no 'skeleton'"), std::string::npos) << words;
  for (const json& s : scene["sets"]) EXPECT_NE(s["name"], "velocity_polytope");
}

TEST(ViewerScene, AMalformedResultNamesItsField) {
  const json good = read_json(human_result_dir() / "result.json");
  const auto message = [](const json& result) {
    try {
      (void)capkit::cli::viewer_scene(result, "r.json");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json r = good;
  r["format"] = "capkit-sweep/1";
  EXPECT_EQ(message(r), "r.json: field 'format' is 'capkit-sweep/1', expected capkit-analysis/1 or capkit-comparison/1");
  r = good;
  r["metrics"]["force_polytope"].erase("vertices");
  EXPECT_EQ(message(r), "r.json: field 'metrics.force_polytope.vertices' is missing");
  r = good;
  r["skeleton"]["end_effector"] = {1, 2};
  EXPECT_EQ(message(r), "r.json: field 'skeleton.end_effector' is not a list of 3 numbers (x, y, z)");
  r = good;
  r["metrics"]["force_polytope"]["faces"][0][0] = 100000;
  EXPECT_NE(message(r).find("r.json: field 'metrics.force_polytope' is not a polytope"), std::string::npos) << message(r);
  r = good;
  r["metrics"]["force_ellipsoid"]["radii"][0] = -1;
  EXPECT_NE(message(r).find("r.json: field 'metrics.force_ellipsoid' is not an ellipsoid"), std::string::npos) << message(r);
}

TEST(ViewerPage, CarriesTheSceneAndThreeJsInOneFile) {
  const std::filesystem::path page = human_result_dir() / "view.html";
  ASSERT_TRUE(std::filesystem::exists(page)) << "capkit analyse writes DIR/view.html";
  const std::string html = read_text(page);
  const capkit::cli::ViewerLibrary library = capkit::cli::find_viewer_library();
  EXPECT_NE(html.find(library.three), std::string::npos);
  EXPECT_NE(html.find(library.orbit_controls), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos) << "no network";
  const std::string open = "<script type=\"application/json\" id=\"capkit-scene\">";
  const std::size_t begin = html.find(open) + open.size();
  const std::string data = html.substr(begin, html.find("</script>", begin) - begin);
  const json result = read_json(human_result_dir() / "result.json");
  EXPECT_EQ(json::parse(data), capkit::cli::viewer_scene(result, (human_result_dir() / "result.json").string()));
}

TEST(ViewerPage, TextThatWouldEndTheScriptIsEscaped) {
  json scene = {{"title", "a </script><b>"}, {"lines", {"</script>"}}};
  capkit::cli::ViewerLibrary library;
  const std::string html = capkit::cli::viewer_page(scene, library);
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_NE(html.find("<title>a &lt;/script&gt;&lt;b&gt;</title>"), std::string::npos);
  const std::string open = "<script type=\"application/json\" id=\"capkit-scene\">";
  const std::size_t begin = html.find(open) + open.size();
  EXPECT_EQ(json::parse(html.substr(begin, html.find("</script>", begin) - begin)), scene);
}

TEST(ViewerPage, WithoutThreeJsViewFailsAndAnalyseSaysWhyItWroteNoPage) {
  const ThreeJsDirectory missing("/nonexistent/three");
  try {
    (void)capkit::cli::find_viewer_library();
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/three/three.min.js is missing (install Debian's libjs-three"),
              std::string::npos)
        << e.what();
  }
  const auto out = capkit::testing::analysis_dir("viewer_without_three");
  const auto model = capkit::testing::source_dir() / "data/models/planar_arm.yaml";
  const auto analysed = run_command("analyse", {"--model", model.string(), "--out", out.string()});
  EXPECT_EQ(analysed.code, 0);
  EXPECT_NE(analysed.err.find("view.html not written: the 3-D viewer needs three.js"), std::string::npos) << analysed.err;
  EXPECT_FALSE(std::filesystem::exists(out / "view.html"));
  const auto asked = run_command("analyse", {"--model", model.string(), "--html", (out / "page.html").string(),
                                             "--out", out.string()});
  EXPECT_EQ(asked.code, 1);
  EXPECT_NE(asked.err.find("libjs-three"), std::string::npos) << asked.err;
  const auto viewed = run_command("view", {(human_result_dir() / "result.json").string(), "--out", (out / "v.html").string()});
  EXPECT_EQ(viewed.code, 1);
  EXPECT_NE(viewed.err.find("capkit view: error: the 3-D viewer needs three.js"), std::string::npos) << viewed.err;
}

TEST(ViewCommand, WritesThePageOfAResultAndChecksItsArguments) {
  const auto out = capkit::testing::analysis_dir("viewer_command");
  const auto model = capkit::testing::source_dir() / "data/models/planar_arm.yaml";
  ASSERT_EQ(run_command("analyse", {"--model", model.string(), "--html", "off", "--out", out.string()}).code, 0);
  EXPECT_FALSE(std::filesystem::exists(out / "view.html")) << "--html off";
  const auto viewed = run_command("view", {(out / "result.json").string()});
  ASSERT_EQ(viewed.code, 0) << viewed.err;
  EXPECT_TRUE(std::filesystem::exists(out / "view.html")) << "beside the result";
  // The planar arm's sets are 2-D (its plane): a polygon with its boundary as edges.
  const json scene = capkit::cli::viewer_scene(read_json(out / "result.json"), "r");
  const json& force = scene_set(scene, "force_polytope");
  EXPECT_EQ(force["values"][0].size(), 2u);
  EXPECT_EQ(force["edges"].size(), force["values"].size());
  EXPECT_EQ(run_command("analyse", {"--model", model.string(), "--html", "page.txt", "--out", out.string()}).code, 2);
  EXPECT_EQ(run_command("view", {"--out", "x.html"}).code, 2);
  EXPECT_EQ(run_command("view", {(out / "result.json").string(), "--out", "x.txt"}).code, 2);
  const auto missing = run_command("view", {(out / "nothing.json").string()});
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("nothing.json: cannot be read"), std::string::npos) << missing.err;
}

TEST(ViewerScene, AComparisonShowsBothArmsMeetingAtTheHandTheThreePolytopesAndTheForces) {
  const auto out = std::filesystem::temp_directory_path() / "capkit_viewer_compare";  // not an analysis result
  std::filesystem::remove_all(out);
  const auto source = capkit::testing::source_dir();
  const auto compared = run_command(
      "compare", {"--human", (source / "data/models/upper_limb_7dof.yaml").string(), "--human-rotation",
                  "1 0 0 0 0 -1 0 1 0", "--robot", (source / "data/robots/panda.urdf").string(), "--robot-q",
                  "0 -0.785 0 -2.356 0 1.571 0.785", "--force", "0 0 40", "--force", "0 0 5000", "--out", out.string()});
  ASSERT_EQ(compared.code, 0) << compared.err;
  EXPECT_TRUE(std::filesystem::exists(out / "view.html"));
  const json result = read_json(out / "result.json");
  const json scene = capkit::cli::viewer_scene(result, "result.json");
  ASSERT_EQ(scene["arms"].size(), 2u);
  for (std::size_t i = 0; i < 3; ++i)  // the robot's tool is moved to the human's hand
    EXPECT_NEAR(scene["arms"][1]["end_effector"][i].get<double>(), scene["arms"][0]["end_effector"][i].get<double>(), 1e-9);
  EXPECT_EQ(scene["anchor"], scene["arms"][0]["end_effector"]);
  ASSERT_EQ(scene["sets"].size(), 3u);
  for (const char* who : {"human", "robot", "together"}) {
    const json& set = scene_set(scene, std::string(who) + "_force_polytope");
    EXPECT_EQ(set["values"].size(), result["polytopes"][who]["vertices"][0].size());
    EXPECT_EQ(set["scale"], scene["sets"][0]["scale"]) << "one scale for the one unit";
  }
  ASSERT_EQ(scene["arrows"].size(), 2u);
  EXPECT_EQ(scene["arrows"][0]["vector"], json::array({0.0, 0.0, 40.0}));
  EXPECT_EQ(scene["arrows"][0]["colour"], result["tasks"][0]["human_alone"].get<bool>() ? "#2ca02c" : "#ff7f0e");
  EXPECT_EQ(scene["arrows"][1]["colour"], "#d62728") << "5000 N up is beyond the pair";
}
