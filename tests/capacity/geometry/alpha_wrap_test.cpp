// The alpha wrap against solids of known volume with a notch (an L-shaped block, a thick half-torus):
// the wrap's volume within 10 % of the true one where the convex hull is >= 20 % too large; every
// sample inside the mesh (winding number); the mesh closed, consistently and outward oriented; its
// vertices at the offset from the samples; a convex solid between its hull and the hull dilated by
// the offset; determinism; pycapacity's default alpha; every error message.
#include "capkit/capacity/geometry/alpha_wrap.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/capacity/geometry/volume.hpp"
#include "closed_mesh_oracles.hpp"
#include "error_message.hpp"

namespace capkit {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;

MatrixXd columns(const std::vector<Vector3d>& points) {
  MatrixXd P(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t j = 0; j < points.size(); ++j) P.col(static_cast<Eigen::Index>(j)) = points[j];
  return P;
}

// The grid of spacing 0.2 on the L-shaped block [0, 4]² × [0, 2] minus the notch (1, 4]² × [0, 2]:
// volume (16 − 9) · 2 = 14 m³, its convex hull (16 − 4.5) · 2 = 23 m³.
MatrixXd l_block() {
  std::vector<Vector3d> p;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      for (int k = 0; k <= 10; ++k)
        if (i <= 5 || j <= 5) p.emplace_back(0.2 * i, 0.2 * j, 0.2 * k);
  return columns(p);
}
constexpr double kLBlockVolume = 14;

// The surface of the half-torus y >= 0 of radii R = 2, r = 0.8 (the tube around the half-circle of
// radius R in the xy-plane, closed by its two end disks in y = 0): volume π² R r² (Pappus).
constexpr double kR = 2, kr = 0.8;
MatrixXd half_torus() {
  std::vector<Vector3d> p;
  const int n_theta = 60, n_phi = 40;
  for (int i = 0; i <= n_theta; ++i)
    for (int j = 0; j < n_phi; ++j) {
      const double theta = M_PI * i / n_theta, phi = 2 * M_PI * j / n_phi;
      const double rho = kR + kr * std::cos(phi);
      p.emplace_back(rho * std::cos(theta), rho * std::sin(theta), kr * std::sin(phi));
    }
  for (const double x0 : {-kR, kR})
    for (int ring = 1; ring < 6; ++ring)
      for (int j = 0; j < 6 * ring; ++j) {
        const double rad = kr * ring / 6, phi = 2 * M_PI * j / (6 * ring);
        p.emplace_back(x0 + rad * std::cos(phi), 0, rad * std::sin(phi));
      }
  return columns(p);
}
const double kHalfTorusVolume = M_PI * M_PI * kR * kr * kr;

void expect_closed_outward(const AlphaWrap& w) {
  EXPECT_EQ(testing::closed_oriented_sphere(w.mesh), "");
  EXPECT_GT(w.volume, 0);
  EXPECT_NEAR(testing::signed_volume(w.mesh), w.volume, 1e-9 * w.volume);
}

// Every sample strictly inside (winding number 1), every vertex at the offset from the samples.
void expect_wraps(const AlphaWrap& w, const MatrixXd& samples) {
  int outside = 0;
  for (Eigen::Index j = 0; j < samples.cols(); j += 3)
    if (testing::winding_number(w.mesh, samples.col(j)) < 0.5) ++outside;
  EXPECT_EQ(outside, 0);
  double nearest_min = std::numeric_limits<double>::infinity(), nearest_max = 0;
  for (Eigen::Index v = 0; v < w.mesh.vertices.cols(); ++v) {
    const double nearest = (samples.colwise() - w.mesh.vertices.col(v)).colwise().norm().minCoeff();
    nearest_min = std::min(nearest_min, nearest);
    nearest_max = std::max(nearest_max, nearest);
  }
  EXPECT_GT(nearest_min, 0.99 * w.offset);
  EXPECT_LT(nearest_max, 1.01 * w.offset);
}

TEST(AlphaWrap, LShapedBlockWithAGivenAlpha) {
  const MatrixXd samples = l_block();
  const double hull = volume(Polytope::from_vertices(samples));
  EXPECT_NEAR(hull, 23, 1e-9);
  EXPECT_GE(hull, 1.2 * kLBlockVolume);
  AlphaWrapOptions options;
  options.alpha = 0.6;  // the bounding-box diagonal / 10; the notch is 3 wide
  const AlphaWrap w = alpha_wrap(samples, options);
  EXPECT_EQ(w.alpha, 0.6);
  EXPECT_DOUBLE_EQ(w.offset, 0.01);  // pycapacity's
  EXPECT_NEAR(w.volume, kLBlockVolume, 0.1 * kLBlockVolume) << "hull " << hull;
  EXPECT_GT(w.volume, kLBlockVolume);  // it contains the block
  expect_closed_outward(w);
  expect_wraps(w, samples);
}

TEST(AlphaWrap, LShapedBlockWithPycapacitysDefaults) {
  // alpha = diagonal / 5 = 1.2 rounds the notch's inner edge more coarsely (measured +12 %) but
  // still removes most of what the hull adds (+64 %).
  const MatrixXd samples = l_block();
  const AlphaWrap w = alpha_wrap(samples);
  EXPECT_DOUBLE_EQ(w.alpha, std::sqrt(4 * 4 + 4 * 4 + 2 * 2) / 5);  // bounding-box diagonal / 5
  EXPECT_DOUBLE_EQ(w.offset, 0.01);
  EXPECT_GT(w.volume, kLBlockVolume);
  EXPECT_LT(w.volume - kLBlockVolume, 0.25 * (23 - kLBlockVolume));
  expect_closed_outward(w);
  expect_wraps(w, samples);
}

TEST(AlphaWrap, ThickHalfTorusWithAGivenAlpha) {
  const MatrixXd samples = half_torus();
  const double hull = volume(Polytope::from_vertices(samples));
  EXPECT_GE(hull, 1.2 * kHalfTorusVolume);
  AlphaWrapOptions options;
  options.alpha = 0.5;  // the hole is 2 (R − r) = 2.4 wide
  options.offset = 0.02;
  const AlphaWrap w = alpha_wrap(samples, options);
  EXPECT_EQ(w.alpha, 0.5);
  EXPECT_EQ(w.offset, 0.02);
  EXPECT_NEAR(w.volume, kHalfTorusVolume, 0.1 * kHalfTorusVolume) << "hull " << hull;
  expect_closed_outward(w);
  expect_wraps(w, samples);
}

TEST(AlphaWrap, ConvexSolidLiesBetweenItsHullAndTheHullDilatedByTheOffset) {
  // The surface grid of the unit cube: hull volume 1, the hull ⊕ ball(offset) volume
  // 1 + 6 o + 3 π o² + 4/3 π o³.
  std::vector<Vector3d> p;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j)
      for (int k = 0; k <= 10; ++k)
        if (i % 10 == 0 || j % 10 == 0 || k % 10 == 0) p.emplace_back(0.1 * i, 0.1 * j, 0.1 * k);
  const MatrixXd samples = columns(p);
  AlphaWrapOptions options;
  options.offset = 0.05;
  const AlphaWrap w = alpha_wrap(samples, options);
  const double o = options.offset;
  EXPECT_GT(w.volume, 1);
  EXPECT_LT(w.volume, 1 + 6 * o + 3 * M_PI * o * o + 4 * M_PI * o * o * o / 3);
  const Polytope cube = Polytope::from_vertices(samples);
  for (Eigen::Index v = 0; v < w.mesh.vertices.cols(); ++v)
    EXPECT_LE((cube.H() * w.mesh.vertices.col(v) - cube.d()).maxCoeff(), 1.01 * o);
  expect_closed_outward(w);
  expect_wraps(w, samples);
}

TEST(AlphaWrap, ItsMeshIsWrittenByTheMeshExporter) {
  AlphaWrapOptions options;
  options.alpha = 0.5;
  const AlphaWrap w = alpha_wrap(half_torus(), options);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("capkit_alpha_wrap_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* name : {"wrap.obj", "wrap.stl", "wrap.ply"}) write_mesh((dir / name).string(), w.mesh);
  EXPECT_EQ(std::filesystem::file_size(dir / "wrap.stl"), 84 + 50 * static_cast<std::uintmax_t>(w.mesh.faces.rows()));
  std::ifstream obj(dir / "wrap.obj");
  int v = 0, f = 0;
  for (std::string line; std::getline(obj, line);) v += line.rfind("v ", 0) == 0, f += line.rfind("f ", 0) == 0;
  EXPECT_EQ(v, w.mesh.vertices.cols());
  EXPECT_EQ(f, w.mesh.faces.rows());
  std::filesystem::remove_all(dir);
}

TEST(AlphaWrap, SameSamplesGiveTheSameMesh) {
  const MatrixXd samples = half_torus();
  const AlphaWrap a = alpha_wrap(samples), b = alpha_wrap(samples);
  ASSERT_EQ(a.mesh.vertices.cols(), b.mesh.vertices.cols());
  ASSERT_EQ(a.mesh.faces.rows(), b.mesh.faces.rows());
  EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
  EXPECT_EQ(a.mesh.faces, b.mesh.faces);
  EXPECT_EQ(a.volume, b.volume);
}

TEST(AlphaWrap, ASinglePointWithAGivenAlphaIsASmallClosedMesh) {
  AlphaWrapOptions options;
  options.alpha = 0.1;
  const AlphaWrap w = alpha_wrap(Vector3d(1, 2, 3), options);
  expect_closed_outward(w);
  EXPECT_LT(w.volume, 4 * M_PI * std::pow(options.offset, 3) / 3);
  expect_wraps(w, Vector3d(1, 2, 3));
}

TEST(AlphaWrap, ErrorMessages) {
  using capkit::testing::expect_message;
  const MatrixXd samples = l_block();
  expect_message<InvalidArgument>([] { (void)alpha_wrap(MatrixXd::Zero(2, 4)); },
                                  "alpha_wrap: argument 'points' has shape 2 x 4, expected 3 x n with n >= 1");
  expect_message<InvalidArgument>([] { (void)alpha_wrap(MatrixXd::Zero(3, 0)); }, "expected 3 x n with n >= 1");
  MatrixXd nan = samples;
  nan(1, 7) = std::nan("");
  expect_message<InvalidArgument>([&] { (void)alpha_wrap(nan); }, "alpha_wrap: argument 'points'");
  AlphaWrapOptions options;
  options.alpha = 0.0;
  expect_message<InvalidArgument>([&] { (void)alpha_wrap(samples, options); },
                                  "argument 'options.alpha' is 0, expected a finite number > 0");
  options.alpha = std::numeric_limits<double>::infinity();
  expect_message<InvalidArgument>([&] { (void)alpha_wrap(samples, options); }, "argument 'options.alpha' is inf");
  options.alpha = 1e-5;
  expect_message<InvalidArgument>([&] { (void)alpha_wrap(samples, options); },
                                  "argument 'options.alpha' is 1e-05, expected >= the points' bounding-box diagonal 6 / 10000");
  options.alpha.reset();
  options.offset = -0.01;
  expect_message<InvalidArgument>([&] { (void)alpha_wrap(samples, options); },
                                  "argument 'options.offset' is -0.01, expected a finite number > 0");
  options.offset = 1e-5;
  expect_message<InvalidArgument>([&] { (void)alpha_wrap(samples, options); }, "argument 'options.offset' is 1e-05");
  expect_message<InvalidArgument>([] { (void)alpha_wrap(MatrixXd::Ones(3, 5)); },
                                  "argument 'points' all coincide, expected a bounding box of positive diagonal "
                                  "(or set options.alpha)");
}

}  // namespace
}  // namespace capkit
