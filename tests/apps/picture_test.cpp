// The pictures of `capkit analyse` and `capkit compare`: the SVG writer, the sets' edges and the axes'
// names, and the pictures rendered to PNG (rsvg-convert) — the expected size, not blank, each view
// showing the force polytope; the meshes of the 3-D polytopes parsed back against result.json.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "capkit/capacity/errors.hpp"
#include "capkit/capacity/geometry/ellipsoid.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/musculoskeletal/human_capacity.hpp"
#include "cli/command.hpp"
#include "cli/pictures/arm_picture.hpp"
#include "command_outcome.hpp"
#include "cli/pictures/svg.hpp"
#include "analysis_results.hpp"
#include "rendered_picture.hpp"
#include "shared_data.hpp"

namespace {

namespace cm = capkit::musculoskeletal;

using capkit::testing::Picture;
namespace cli = capkit::cli;

const std::string kArm = (capkit::testing::source_dir() / "data/models/upper_limb_7dof.yaml").string();
const std::string kPlanar = (capkit::testing::source_dir() / "data/models/planar_arm.yaml").string();
const std::string kPanda = (capkit::testing::source_dir() / "data/robots/panda.urdf").string();

using capkit::testing::Outcome;
const auto run = capkit::testing::run_capkit;

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The three views' panels of an arm picture (arm_picture.cpp's layout).
constexpr int kPanelLeft[] = {75, 465, 855};
constexpr int kPanelTop = 62, kPanelSize = 340;

// Renders an arm picture and checks its size and that it is not blank.
Picture rendered_arm_picture(const std::filesystem::path& svg) {
  const std::optional<Picture> p = capkit::testing::render(svg);
  if (!p) ADD_FAILURE() << "rsvg-convert could not render " << svg;
  if (!p) return {};
  EXPECT_EQ(p->width, static_cast<int>(cli::kArmPictureWidth));
  EXPECT_EQ(p->height, static_cast<int>(cli::kArmPictureHeight));
  EXPECT_GT(p->drawn_fraction(), 0.04) << "a blank picture: " << svg;  // text alone: about 1 %
  return *p;
}

TEST(Svg, WritesEscapedTextAndItsSize) {
  cli::Svg svg(200, 100);
  svg.title("a < b & c");
  svg.text({10, 20}, "force \"max\" > 5 N");
  svg.line({0, 0}, {10, 10}, {"red", 2.0});
  const std::string s = svg.str();
  EXPECT_NE(s.find("width=\"200.00\" height=\"100.00\""), std::string::npos);
  EXPECT_NE(s.find("<title>a &lt; b &amp; c</title>"), std::string::npos);
  EXPECT_NE(s.find("force &quot;max&quot; &gt; 5 N"), std::string::npos);
  EXPECT_NE(s.find("stroke=\"red\" stroke-width=\"2.00\""), std::string::npos);
  EXPECT_THROW(cli::Svg(0, 10), std::invalid_argument);
}

TEST(ArmPicture, PolytopeEdgesAreTheSidesOfItsFacets) {
  Eigen::MatrixXd cube(3, 8);
  for (int k = 0; k < 8; ++k) cube.col(k) << (k & 1 ? 1 : -1), (k & 2 ? 1 : -1), (k & 4 ? 1 : -1);
  const cli::PictureSet s3 = cli::polytope_set("cube", "red", capkit::Polytope::from_vertices(cube),
                                                     Eigen::Matrix3d::Identity());
  EXPECT_EQ(s3.edges.size(), 12u);  // not the 18 sides of its 12 triangles
  for (const auto& [i, j] : s3.edges) EXPECT_EQ((s3.points.col(i) - s3.points.col(j)).cwiseAbs().sum(), 2.0);
  Eigen::MatrixXd square(2, 4);
  square << 0, 1, 1, 0, 0, 0, 2, 2;
  const cli::PictureSet s2 = cli::polytope_set("square", "red", capkit::Polytope::from_vertices(square),
                                                cm::ground_axes_basis({2, 0}));
  EXPECT_EQ(s2.edges.size(), 4u);
  EXPECT_EQ(s2.points.row(1).norm(), 0.0);  // the set's axes z, x: nothing along y
  EXPECT_EQ(s2.points.row(2).maxCoeff(), 1.0);
  EXPECT_EQ(s2.points.row(0).maxCoeff(), 2.0);
  EXPECT_THROW((void)cli::polytope_set("square", "red", capkit::Polytope::from_vertices(square),
                                       cm::ground_axes_basis({0})),
               capkit::InvalidArgument);
  EXPECT_THROW((void)cli::polytope_set("square", "red", capkit::Polytope::from_vertices(square),
                                       2 * cm::ground_axes_basis({0, 1})),
               capkit::InvalidArgument);
}

// A set of a tilted task space is drawn at Pᵀ x: its vertices lie in the plane of P's rows.
TEST(ArmPicture, TiltedTaskSpaceSetsAreMappedBackThroughTheBasis) {
  Eigen::MatrixXd P(2, 3);
  const double c = std::cos(0.3), s = std::sin(0.3);
  P << 1, 0, 0, 0, c, s;  // x, and y tilted towards z
  Eigen::MatrixXd square(2, 4);
  square << 0, 1, 1, 0, 0, 0, 2, 2;
  const capkit::Polytope polytope = capkit::Polytope::from_vertices(square);
  const cli::PictureSet set = cli::polytope_set("square", "red", polytope, P);
  const Eigen::Vector3d normal = Eigen::Vector3d(P.row(0)).cross(Eigen::Vector3d(P.row(1)));
  EXPECT_LT((normal.transpose() * set.points).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((P * set.points - polytope.vertices()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ArmPicture, EllipsoidShapeIsRotatedAndEmbedded) {
  const capkit::Ellipsoid e(Eigen::Vector2d(1, 0), Eigen::Matrix2d::Identity(), Eigen::Vector2d(3, 2));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const cli::PictureSet s = cli::ellipsoid_set("e", "red", e, cm::ground_axes_basis({0, 1}), R);
  EXPECT_TRUE(s.centre.isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(s.shape.isApprox(Eigen::Vector3d(4, 9, 0).asDiagonal().toDenseMatrix(), 1e-12));
}

TEST(ArmPicture, AxesNameTheAnatomicalDirections) {
  const cli::PictureAxes a = cli::PictureAxes::anatomical();
  EXPECT_EQ(a.name(Eigen::Vector3d::UnitX()), "anterior (+x)");
  EXPECT_EQ(a.name(-Eigen::Vector3d::UnitZ()), "medial (-z)");
  // The human's y up taken to the task frame's z (compare's --human-rotation "1 0 0 0 0 -1 0 1 0").
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const cli::PictureAxes t = a.rotated(R);
  EXPECT_EQ(t.name(Eigen::Vector3d::UnitZ()), "superior (+z)");
  EXPECT_EQ(t.name(Eigen::Vector3d::UnitY()), "medial (+y)");
  EXPECT_TRUE(t.up.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(cli::PictureAxes::robot_base().name(Eigen::Vector3d::UnitZ()), "up (+z)");
}

TEST(ArmPicture, AnalyseDrawsTheArmAndItsForcePolytopeInThreeViews) {
  if (!capkit::testing::have_rsvg_convert()) GTEST_SKIP() << "rsvg-convert is not installed (apt-get install librsvg2-bin)";
  const auto dir = capkit::testing::analysis_dir("picture_7dof");
  const Outcome o = run({"analyse", "--model", kArm, "--posture", "reference", "--svg-scale", "2000", "--out", dir.string()});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("picture.svg"), std::string::npos) << o.out;
  const std::string svg = read(dir / "picture.svg");
  for (const char* text : {"front view (seen from anterior (+x))", "side view (seen from lateral (+z))",
                           "top view (seen from superior (+y))", "anterior (+x) [m]", "2000 N per m",
                           "force polytope (ICHM, with gravity)", "force ellipsoid (without gravity)"})
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  const Picture p = rendered_arm_picture(dir / "picture.svg");
  const unsigned fill = capkit::testing::blend(0x1f77b4, 0.18, 0xfafafa);
  for (const int left : kPanelLeft)
    EXPECT_GT(p.count(fill, 6, left, kPanelTop, left + kPanelSize, kPanelTop + kPanelSize), 300)
        << "no force polytope in the view at x = " << left;
}

TEST(ArmPicture, PlanarArmPictureAndSwitchingItOff) {
  if (!capkit::testing::have_rsvg_convert()) GTEST_SKIP() << "rsvg-convert is not installed (apt-get install librsvg2-bin)";
  const auto dir = capkit::testing::analysis_dir("picture_planar");
  const std::filesystem::path named = dir / "planar.svg";
  ASSERT_EQ(run({"analyse", "--model", kPlanar, "--svg", named.string(), "--out", dir.string()}).code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "picture.svg"));
  const Picture p = rendered_arm_picture(named);
  // The 2-D polygon is seen in the front and side views (flat in the top view, seen edge on).
  const unsigned fill = capkit::testing::blend(0x1f77b4, 0.18, 0xfafafa);
  EXPECT_GT(p.count(fill, 6, kPanelLeft[1], kPanelTop, kPanelLeft[1] + kPanelSize, kPanelTop + kPanelSize), 300);

  const auto off = capkit::testing::analysis_dir("picture_off");
  ASSERT_EQ(run({"analyse", "--model", kPlanar, "--svg", "off", "--out", off.string()}).code, 0);
  EXPECT_FALSE(std::filesystem::exists(off / "picture.svg"));
  EXPECT_TRUE(std::filesystem::exists(off / "result.json"));
  const Outcome bad = run({"analyse", "--model", kPlanar, "--svg", "x.png", "--out", off.string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--svg takes a file name ending in .svg, or off"), std::string::npos) << bad.err;
  const Outcome scale = run({"analyse", "--model", kPlanar, "--svg-scale", "-3", "--out", off.string()});
  EXPECT_EQ(scale.code, 2);
  EXPECT_NE(scale.err.find("--svg-scale takes one number > 0"), std::string::npos) << scale.err;
}

#ifdef CAPKIT_WITH_ROBOTS
TEST(ArmPicture, RobotAnalysePicture) {
  if (!capkit::testing::have_rsvg_convert()) GTEST_SKIP() << "rsvg-convert is not installed (apt-get install librsvg2-bin)";
  const auto dir = capkit::testing::analysis_dir("picture_panda");
  const Outcome o = run({"analyse", "--model", kPanda, "--q", "0 -0.785398 0 -2.356194 0 1.570796 0.785398", "--out",
                         dir.string()});
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string svg = read(dir / "picture.svg");
  EXPECT_NE(svg.find("side view (seen from right (-y))"), std::string::npos);
  EXPECT_NE(svg.find("force polytope (VEPOLI²"), std::string::npos);
  const Picture p = rendered_arm_picture(dir / "picture.svg");
  const unsigned fill = capkit::testing::blend(0xd62728, 0.18, 0xfafafa);
  for (const int left : kPanelLeft)
    EXPECT_GT(p.count(fill, 6, left, kPanelTop, left + kPanelSize, kPanelTop + kPanelSize), 300) << left;
}

TEST(ArmPicture, CompareDrawsBothArmsAndThreePolytopes) {
  if (!capkit::testing::have_rsvg_convert()) GTEST_SKIP() << "rsvg-convert is not installed (apt-get install librsvg2-bin)";
  const auto dir = std::filesystem::temp_directory_path() / "capkit_compare_picture_test";
  std::filesystem::remove_all(dir);
  const Outcome o = run({"compare", "--human", kArm, "--human-rotation", "1 0 0 0 0 -1 0 1 0", "--robot", kPanda,
                         "--robot-q", "0 -0.785398 0 -2.356194 0 1.570796 0.785398", "--tolerance", "5", "--out",
                         dir.string()});
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string svg = read(dir / "picture.svg");
  for (const char* text : {"human force polytope (ICHM)", "robot force polytope (VEPOLI²)", "together (Minkowski sum)",
                           "superior (+z) [m]", "tool moved to the hand"})
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  const Picture p = rendered_arm_picture(dir / "picture.svg");
  const unsigned green = capkit::testing::blend(0x2ca02c, 0.18, 0xfafafa);
  const auto reddish = [](int r, int g, int b) { return r > g + 60 && r > b + 60; };
  const auto bluish = [](int r, int g, int b) { return b > r + 60 && b > g + 20; };
  for (const int left : kPanelLeft) {
    const int right = left + kPanelSize, bottom = kPanelTop + kPanelSize;
    EXPECT_GT(p.count(green, 6, left, kPanelTop, right, bottom), 300) << left;
    EXPECT_GT(p.count_if(reddish, left, kPanelTop, right, bottom), 50) << left;
    EXPECT_GT(p.count_if(bluish, left, kPanelTop, right, bottom), 50) << left;
  }
}
#endif

// The meshes of the 3-D polytopes, parsed back: as many vertices and triangles as result.json has.
TEST(Meshes, AnalyseWritesEveryThreeDimensionalPolytopeInEachFormat) {
  const auto dir = capkit::testing::analysis_dir("meshes_7dof");
  const std::filesystem::path meshes = dir / "meshes";
  for (const char* format : {"obj", "stl", "ply"}) {
    const Outcome o = run({"analyse", "--model", kArm, "--svg", "off", "--meshes", meshes.string(), "--mesh-format",
                           format, "--out", dir.string()});
    ASSERT_EQ(o.code, 0) << o.err;
  }
  std::ifstream in(dir / "result.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  for (const char* set : {"force_polytope", "velocity_polytope", "acceleration_polytope"}) {
    const std::size_t vertices = r["metrics"][set]["vertices"][0].size(), faces = r["metrics"][set]["faces"].size();
    ASSERT_GT(faces, 3u) << set;
    std::istringstream obj(read(meshes / (std::string(set) + ".obj")));
    std::size_t v = 0, f = 0;
    for (std::string line; std::getline(obj, line);) v += line.rfind("v ", 0) == 0, f += line.rfind("f ", 0) == 0;
    EXPECT_EQ(v, vertices) << set;
    EXPECT_EQ(f, faces) << set;
    EXPECT_EQ(std::filesystem::file_size(meshes / (std::string(set) + ".stl")), 84 + 50 * faces) << set;
    const std::string ply = read(meshes / (std::string(set) + ".ply"));
    EXPECT_NE(ply.find("element vertex " + std::to_string(vertices) + "\n"), std::string::npos) << set;
    EXPECT_NE(ply.find("element face " + std::to_string(faces) + "\n"), std::string::npos) << set;
  }
  const Outcome bad = run({"analyse", "--model", kArm, "--mesh-format", "obj", "--out", dir.string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--mesh-format needs --meshes DIR"), std::string::npos) << bad.err;
}

}  // namespace
