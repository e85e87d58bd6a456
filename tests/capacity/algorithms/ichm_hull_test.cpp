// ICHM's inner hull (capacity/src/algorithms/ichm_hull.cpp): in 3-D the cold path keeps it as a
// triangle hull whose coplanar triangles are merged into facets as Qhull merges them. Checked
// against Qhull (Polytope::from_vertices) on seeded random and degenerate point sets — coplanar
// points on a box's faces and edges, duplicates, near-flat sets — built at once and point by
// point: the same vertex set, the same number of facets, the same volume, every ring a facet's.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "algorithms/ichm_steps.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/capacity/geometry/volume.hpp"
#include "random_matrix.hpp"

namespace capkit::detail::ichm_steps {
namespace {

using capkit::testing::gaussian_points;

constexpr double kRelative = 1e-9;  // IchmOptions::relative_tolerance

double diagonal(const Eigen::MatrixXd& P) { return (P.rowwise().maxCoeff() - P.rowwise().minCoeff()).norm(); }

// Qhull's vertices of P as column numbers.
std::set<int> qhull_vertices(const Eigen::MatrixXd& P, const Polytope& q) {
  std::set<int> out;
  for (Eigen::Index k = 0; k < q.vertices().cols(); ++k) {
    Eigen::Index nearest = 0;
    (P.colwise() - q.vertices().col(k)).colwise().squaredNorm().minCoeff(&nearest);
    out.insert(static_cast<int>(nearest));
  }
  return out;
}

// The volume of the facets' rings (fans), by the divergence theorem, outward from the normals.
double ring_volume(const Eigen::MatrixXd& P, const std::vector<FacetPlane>& facets, const IndexLists& rings) {
  double v = 0;
  for (std::size_t f = 0; f < facets.size(); ++f)
    for (std::size_t i = 1; i + 1 < rings[f].size(); ++i) {
      const IndexSpan ring = rings[f];
      const Eigen::Vector3d a = P.col(ring[0]), b = P.col(ring[i]), c = P.col(ring[i + 1]);
      const double signed_volume = a.dot(b.cross(c)) / 6;
      const Eigen::Vector3d n = facets[f].normal.head<3>();
      v += (b - a).cross(c - a).dot(n) >= 0 ? signed_volume : -signed_volume;
    }
  return v;
}

// The cold hull of P (all at once when `incremental` is false, else its first 6 columns and then
// one point after another), against Qhull; built in `hull` (whatever it held before).
void expect_as_qhull(const Eigen::MatrixXd& P, bool incremental, IncrementalHull& hull) {
  const double scale = diagonal(P), eps = kRelative * scale;
  const Eigen::Index first = incremental ? 6 : P.cols();
  std::vector<int> ids(static_cast<std::size_t>(first));
  for (std::size_t j = 0; j < ids.size(); ++j) ids[j] = static_cast<int>(j);
  hull.build(P.leftCols(first), ids, eps, scale);
  for (Eigen::Index j = first; j < P.cols(); ++j) hull.add(P.col(j), static_cast<int>(j));
  EXPECT_TRUE(hull.triangle_hull());  // not Qhull's fallback
  const Polytope q = Polytope::from_vertices(P);
  const std::vector<int> v = hull.vertices();
  EXPECT_EQ(std::set<int>(v.begin(), v.end()), qhull_vertices(P, q));
  std::vector<FacetPlane> facets;
  IndexLists rings;
  hull.planes(facets);
  hull.rings(rings);
  ASSERT_EQ(rings.size(), facets.size());
  EXPECT_EQ(static_cast<Eigen::Index>(facets.size()), q.H().rows());
  EXPECT_NEAR(ring_volume(P, facets, rings), volume(q), 1e-9 * volume(q));
  for (std::size_t f = 0; f < facets.size(); ++f) {  // every ring on its plane, every point below it
    for (int c : rings[f]) EXPECT_NEAR(facets[f].normal.dot(P.col(c)), facets[f].offset, 2 * eps);
    EXPECT_LE((facets[f].normal.transpose() * P).maxCoeff() - facets[f].offset, 2 * eps);
  }
}

void expect_as_qhull(const Eigen::MatrixXd& P, bool incremental) {
  IncrementalHull hull;
  expect_as_qhull(P, incremental, hull);
}

// Points of a box's lattice: its corners, points inside its faces and on its edges (coplanar and
// collinear with the vertices), the interior, each once or twice.
Eigen::MatrixXd box_lattice(unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 3; ++j)
      for (int k = 0; k <= 2; ++k) points.emplace_back(1.5 * i - 1.5, 0.7 * j - 1.05, 0.4 * k - 0.4);
  std::shuffle(points.begin(), points.end(), rng);
  std::vector<Eigen::Vector3d> extreme;  // the corners first, so that 6 of them span the box
  for (const Eigen::Vector3d& p : points)
    if (std::abs(std::abs(p.x()) - 1.5) < 1e-12 && std::abs(std::abs(p.y()) - 1.05) < 1e-12 &&
        std::abs(std::abs(p.z()) - 0.4) < 1e-12)
      extreme.push_back(p);
  for (const Eigen::Vector3d& p : points) extreme.push_back(p);
  for (int d = 0; d < 10; ++d) extreme.push_back(points[static_cast<std::size_t>(d)]);  // duplicates
  Eigen::MatrixXd P(3, static_cast<Eigen::Index>(extreme.size()));
  for (std::size_t j = 0; j < extreme.size(); ++j) P.col(static_cast<Eigen::Index>(j)) = extreme[j];
  return P;
}

TEST(IchmHull, ColdTriangleHullHasQhullsVerticesAndFacetsOnRandomSets) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    expect_as_qhull(gaussian_points(12 + 10 * static_cast<int>(seed), seed), false);
    expect_as_qhull(gaussian_points(12 + 10 * static_cast<int>(seed), 100 + seed), true);
  }
}

TEST(IchmHull, ColdTriangleHullMergesCoplanarPointsAsQhullDoes) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Eigen::MatrixXd P = box_lattice(seed);
    expect_as_qhull(P, false);
    expect_as_qhull(P, true);
    // a box: 8 vertices and 6 facets, whatever the points inside its faces and edges
    const std::vector<int> ids = [&] {
      std::vector<int> out(static_cast<std::size_t>(P.cols()));
      for (std::size_t j = 0; j < out.size(); ++j) out[j] = static_cast<int>(j);
      return out;
    }();
    IncrementalHull hull;
    hull.build(P, ids, kRelative * diagonal(P), diagonal(P));
    EXPECT_EQ(hull.vertices().size(), 8U);
    std::vector<FacetPlane> facets;
    hull.planes(facets);
    EXPECT_EQ(facets.size(), 6U);
  }
}

// One hull object built again and again (as ICHM's workspace keeps it from solve to solve): each
// build is that of a new hull, whatever the one before was (another size, incremental or not,
// coplanar merges or a sphere).
TEST(IchmHull, AHullBuiltAgainIsANewHull) {
  IncrementalHull reused;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    expect_as_qhull(box_lattice(seed), seed % 2 == 0, reused);
    expect_as_qhull(gaussian_points(40 + 10 * static_cast<int>(seed), 400 + seed), seed % 2 == 1, reused);
  }
}

TEST(IchmHull, ColdTriangleHullOnNearFlatAndRoundedSets) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Eigen::MatrixXd thin = gaussian_points(60, 200 + seed);
    thin.row(2) *= 1e-4;  // near-flat, far above the merge distance
    expect_as_qhull(thin, seed % 2 == 0);
    // points on a sphere
    Eigen::MatrixXd round = gaussian_points(80, 300 + seed);
    for (Eigen::Index j = 0; j < round.cols(); ++j) round.col(j).normalize();
    expect_as_qhull(round, seed % 2 == 1);
  }
}

}  // namespace
}  // namespace capkit::detail::ichm_steps
