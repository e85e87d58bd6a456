#include "capkit/capacity/algorithms/hpsm.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "capkit/capacity/checks.hpp"
#include "algorithms/zonotope_oracles.hpp"
#include "random_matrix.hpp"
#include "geometry/polytope_test_util.hpp"

namespace capkit {
namespace {

using capkit::testing::random_matrix;
using testing::zonotope_support;


Eigen::VectorXd random_unit(std::mt19937& rng, Eigen::Index n) {
  std::normal_distribution<double> g;
  Eigen::VectorXd u(n);
  for (auto& x : u) x = g(rng);
  return u.normalized();
}

/// The properties that pin the zonotope down exactly: (i) every vertex is B y for the box corner
/// y in inputs, (ii) the forms agree and every facet is tight, (iii) in random directions the
/// support over the vertices equals the closed-form support of the zonotope, (iv) every mapped box
/// corner (brute force, small L) satisfies H x <= d, and (v) the vertices are those of the Qhull
/// hull of the mapped corners, with as many facets.
void expect_zonotope(const ZonotopeResult& z, const Eigen::MatrixXd& B, const Eigen::VectorXd& lo,
                     const Eigen::VectorXd& hi, std::mt19937& rng) {
  const Polytope& P = z.polytope;
  ASSERT_EQ(P.dim(), B.rows());
  ASSERT_EQ(z.inputs.rows(), B.cols());
  ASSERT_EQ(z.inputs.cols(), P.num_vertices());
  const double scale = std::max(1e-300, extent(P));
  for (Eigen::Index v = 0; v < P.num_vertices(); ++v) {
    for (Eigen::Index i = 0; i < B.cols(); ++i)
      EXPECT_TRUE(z.inputs(i, v) >= lo(i) && z.inputs(i, v) <= hi(i));
    EXPECT_LE((B * z.inputs.col(v) - P.vertices().col(v)).norm(), 1e-9 * scale) << "vertex " << v;
  }
  testing::expect_consistent_forms(P, 1e-9);
  for (int t = 0; t < 200; ++t) {
    const Eigen::VectorXd u = random_unit(rng, B.rows());
    EXPECT_NEAR(support(P, u), zonotope_support(B, lo, hi, u), 1e-9 * scale);
  }
  if (B.cols() <= 12) {
    const Eigen::MatrixXd corners = testing::mapped_corners(B, lo, hi);
    const Eigen::MatrixXd slack = (-(P.H() * corners)).colwise() + P.d();
    EXPECT_GE(slack.minCoeff(), -1e-9 * scale);
  }
  if (B.cols() <= (B.rows() <= 4 ? 9 : 7)) {  // and the vertex set is the Qhull hull of the mapped corners
    const Eigen::MatrixXd corners = testing::mapped_corners(B, lo, hi);
    const Polytope hull = Polytope::from_vertices(corners);
    testing::expect_same_point_sets(P.vertices(), hull.vertices(), 1e-9 * scale + 1e-300);
    EXPECT_EQ(P.H().rows(), hull.H().rows());
  }
}

TEST(Hpsm, RandomInstancesEqualBruteForceIn1To6Dimensions) {
  std::mt19937 rng(7);
  for (Eigen::Index dim = 1; dim <= 6; ++dim)
    for (Eigen::Index L : {dim, dim + 1, dim + 3, Eigen::Index{9}}) {
      if (L < dim) continue;
      for (int trial = 0; trial < 3; ++trial) {
        SCOPED_TRACE("dim " + std::to_string(dim) + " L " + std::to_string(L));
        const Eigen::MatrixXd B = random_matrix(rng, dim, L);
        const Eigen::VectorXd lo = -Eigen::VectorXd::Random(L).cwiseAbs() - Eigen::VectorXd::Constant(L, 0.1);
        const Eigen::VectorXd hi = Eigen::VectorXd::Random(L);
        const Eigen::VectorXd hi2 = hi.cwiseMax(lo + Eigen::VectorXd::Constant(L, 0.05));
        const ZonotopeResult z = hpsm(B, lo, hi2);
        expect_zonotope(z, B, lo, hi2, rng);
        // generic zonotope: 2·C(L, dim−1) facets, 2·Σ_{j<dim} C(L−1, j) vertices
        double facets = 2, vertices = 0, c = 1;
        for (Eigen::Index j = 0; j < dim - 1; ++j) facets *= double(L - j) / double(j + 1);
        for (Eigen::Index j = 0; j < dim; ++j) {
          vertices += 2 * c;
          c *= double(L - 1 - j) / double(j + 1);
        }
        if (dim == 1) facets = 2;
        EXPECT_EQ(z.polytope.H().rows(), Eigen::Index(std::llround(facets)));
        EXPECT_EQ(z.polytope.num_vertices(), Eigen::Index(std::llround(vertices)));
        EXPECT_EQ(z.report.rank, dim);
        if (dim == 3) testing::expect_closed_outward_mesh(z.polytope);
      }
    }
}

/// Every vertex is a vertex: the unique maximiser over all vertices of the sum of the outer normals
/// of the facets it lies on (a direction inside its normal cone).
void expect_every_vertex_extreme(const Polytope& P) {
  const double scale = extent(P);
  const Eigen::MatrixXd slack = (-(P.H() * P.vertices())).colwise() + P.d();
  for (Eigen::Index v = 0; v < P.num_vertices(); ++v) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(P.dim());
    for (Eigen::Index f = 0; f < P.H().rows(); ++f)
      if (slack(f, v) <= 1e-9 * scale) u += P.H().row(f).transpose();
    u.normalize();
    const Eigen::RowVectorXd heights = u.transpose() * P.vertices();
    for (Eigen::Index w = 0; w < P.num_vertices(); ++w) {
      if (w == v) continue;
      ASSERT_LT(heights(w), heights(v) - 1e-12 * scale) << "vertex " << v << " vs " << w;
    }
  }
}

// Sizes of the human models (3 joints, 40 muscles) and joint-torque-like structure: each facet
// polygon is walked from the facet centre, and the facet opposite is its mirror image.
TEST(Hpsm, ManyGeneratorsIn3DGiveEveryVertexAndFacetOnce) {
  std::mt19937 rng(17);
  const Eigen::Index L = 40;
  const Eigen::MatrixXd B = random_matrix(rng, 3, L);
  const Eigen::VectorXd lo = -Eigen::VectorXd::LinSpaced(L, 0.1, 2), hi = Eigen::VectorXd::LinSpaced(L, 3, 0.5);
  const ZonotopeResult z = hpsm(B, lo, hi);
  expect_zonotope(z, B, lo, hi, rng);
  EXPECT_EQ(z.polytope.H().rows(), L * (L - 1));                // 2·C(L, 2)
  EXPECT_EQ(z.polytope.num_vertices(), 2 + 2 * (L - 1) + (L - 1) * (L - 2));  // 2·(1 + C(L−1, 1) + C(L−1, 2))
  testing::expect_closed_outward_mesh(z.polytope);
  expect_every_vertex_extreme(z.polytope);
  // moment arms: a third of the muscles monoarticular (one non-zero row), the rest in pairs of
  // joints; many generators share a coordinate plane, so facets have 3 or more generators
  Eigen::MatrixXd N = random_matrix(rng, 3, L);
  for (Eigen::Index j = 0; j < L; ++j)
    for (Eigen::Index i = 0; i < 3; ++i)
      if (j % 3 == 0 ? i != (j / 3) % 3 : i == j % 3) N(i, j) = 0;
  const Eigen::VectorXd f0 = Eigen::VectorXd::Zero(L), f1 = Eigen::VectorXd::LinSpaced(L, 100, 1000);
  const ZonotopeResult zn = hpsm(N, f0, f1);
  expect_zonotope(zn, N, f0, f1, rng);
  testing::expect_closed_outward_mesh(zn.polytope);
  expect_every_vertex_extreme(zn.polytope);
  EXPECT_LT(zn.polytope.H().rows(), L * (L - 1));  // coplanar generators share facets
}

// A full-rank zonotope is built without the public factory's re-derivation of its affine hull and
// boundary: they must be what Polytope::from_vertices_and_halfspaces derives from the same parts.
TEST(Hpsm, FullDimensionalResultEqualsTheFactoryOfItsParts) {
  std::mt19937 rng(23);
  for (Eigen::Index dim = 1; dim <= 4; ++dim) {
    SCOPED_TRACE(dim);
    const Eigen::MatrixXd B = random_matrix(rng, dim, 7);
    const Polytope P = hpsm(B, -Eigen::VectorXd::Ones(7), Eigen::VectorXd::LinSpaced(7, 0.5, 2)).polytope;
    testing::expect_equals_factory_of_its_parts(P);
  }
}

TEST(Hpsm, OneDimensionalOutputIsTheInterval) {
  Eigen::MatrixXd B(1, 3);
  B << 2, -1, 0.5;
  const ZonotopeResult z = hpsm(B, Eigen::Vector3d(-1, 0, -2), Eigen::Vector3d(1, 3, 2));
  ASSERT_EQ(z.polytope.num_vertices(), 2);
  EXPECT_DOUBLE_EQ(z.polytope.vertices()(0, 0), -2 - 3 - 1);
  EXPECT_DOUBLE_EQ(z.polytope.vertices()(0, 1), 2 + 0 + 1);
  EXPECT_EQ(z.polytope.H(), (Eigen::MatrixXd(2, 1) << 1, -1).finished());
  EXPECT_DOUBLE_EQ(z.polytope.d()(0), 3);
  EXPECT_DOUBLE_EQ(z.polytope.d()(1), 6);
  EXPECT_EQ(z.inputs.col(0), Eigen::Vector3d(-1, 3, -2));
}

TEST(Hpsm, ParallelZeroAndCoplanarColumnsGiveTheExactZonotope) {
  std::mt19937 rng(3);
  // columns: a, 2a (parallel), -a (anti-parallel), 0 (zero), b, c, a+b (coplanar with a, b), e3
  Eigen::MatrixXd B(3, 8);
  const Eigen::Vector3d a(1, 0.2, -0.3), b(0.1, 1, 0.4), c(-0.5, 0.3, 1);
  B << a, 2 * a, -a, Eigen::Vector3d::Zero(), b, c, a + b, Eigen::Vector3d::UnitZ();
  const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(8), hi = 2 * Eigen::VectorXd::Ones(8);
  const ZonotopeResult z = hpsm(B, lo, hi);
  expect_zonotope(z, B, lo, hi, rng);
  EXPECT_EQ(z.report.generators, 5);  // a-class, b, c, a+b, e3
  testing::expect_closed_outward_mesh(z.polytope);
  // no duplicate facets despite 3 generators in the plane of a and b
  for (Eigen::Index i = 0; i < z.polytope.H().rows(); ++i)
    for (Eigen::Index j = i + 1; j < z.polytope.H().rows(); ++j)
      EXPECT_LT(z.polytope.H().row(i).dot(z.polytope.H().row(j)), 1 - 1e-9);
  // exact structure: joint-torque-like matrix with exact zeros (monoarticular muscles)
  Eigen::MatrixXd N(3, 6);
  N << 1, -1, 0, 0, 0.5, 0.2, 0, 0, 1, -2, 0.3, 0, 0, 0, 0, 0, 0.1, 0.7;
  const Eigen::VectorXd f0 = Eigen::VectorXd::Zero(6), f1 = Eigen::VectorXd::LinSpaced(6, 1, 6);
  const ZonotopeResult zn = hpsm(N, f0, f1);
  expect_zonotope(zn, N, f0, f1, rng);
  testing::expect_closed_outward_mesh(zn.polytope);
}

TEST(Hpsm, RankDeficientMatrixGivesTheFlatPolygonInItsAffineHull) {
  std::mt19937 rng(5);
  // rank-2 3×5 "Jacobian": every column in the plane spanned by u, w
  const Eigen::Vector3d u(1, 1, 0), w(0, 1, 1);
  Eigen::MatrixXd B(3, 5);
  B << u, w, u + 2 * w, u - w, 3 * u + w;
  const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(5), hi = Eigen::VectorXd::LinSpaced(5, 0.5, 2);
  const ZonotopeResult z = hpsm(B, lo, hi);
  EXPECT_EQ(z.report.rank, 2);
  EXPECT_EQ(z.polytope.affine_dim(), 2);
  EXPECT_EQ(z.polytope.num_vertices(), 10);  // a 2-D zonotope of 5 generators: a decagon
  expect_zonotope(z, B, lo, hi, rng);
  const Eigen::Vector3d normal = u.cross(w).normalized();
  for (Eigen::Index v = 0; v < z.polytope.num_vertices(); ++v)
    EXPECT_NEAR(normal.dot(z.polytope.vertices().col(v)), normal.dot(B * (lo + hi) / 2), 1e-12);
  // faces triangulate the polygon once: total area = polygon area (10 vertices → 8 triangles)
  EXPECT_EQ(z.polytope.faces().rows(), 8);
  // rank 1 (a segment in 3-D) and rank 0 (all columns zero → the point B·mid)
  Eigen::MatrixXd S(3, 2);
  S << u, -2 * u;
  const ZonotopeResult seg = hpsm(S, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  EXPECT_EQ(seg.polytope.num_vertices(), 2);
  EXPECT_EQ(seg.report.rank, 1);
  expect_zonotope(seg, S, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), rng);
  const ZonotopeResult point = hpsm(Eigen::MatrixXd::Zero(3, 4), -Eigen::Vector4d::Ones(),
                                    Eigen::Vector4d::Ones());
  EXPECT_EQ(point.polytope.num_vertices(), 1);
  EXPECT_EQ(point.polytope.vertices().col(0), Eigen::Vector3d::Zero());
}

/// Every facet of a full-dimensional 3-D polytope is tight on at least 3 affinely independent
/// vertices (the tight vertices, centred, have two singular values clearly above zero).
void expect_facets_on_three_independent_vertices(const Polytope& P) {
  const double scale = extent(P);
  for (Eigen::Index f = 0; f < P.H().rows(); ++f) {
    std::vector<Eigen::Index> on;
    for (Eigen::Index v = 0; v < P.num_vertices(); ++v)
      if (std::abs(P.H().row(f).dot(P.vertices().col(v)) - P.d()(f)) <= 1e-9 * scale) on.push_back(v);
    ASSERT_GE(on.size(), 3u) << "facet " << f;
    Eigen::MatrixXd X(3, static_cast<Eigen::Index>(on.size()));
    for (std::size_t j = 0; j < on.size(); ++j) X.col(static_cast<Eigen::Index>(j)) = P.vertices().col(on[j]);
    X = X.colwise() - X.rowwise().mean();
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues();
    EXPECT_GT(sv(1), 1e-6 * scale) << "facet " << f << " is tight on collinear vertices only";
  }
}

// The in-place overload (hpsm_3d at full rank, the general path otherwise) with one workspace and
// one result reused across inputs whose sizes grow, shrink and degenerate: each result equals the
// function returning a new one, matrix for matrix, and the brute force (every box corner mapped,
// Qhull's hull of them: expect_zonotope), each facet tight on 3 affinely independent vertices.
TEST(Hpsm, InPlaceWithOneWorkspaceEqualsTheBruteForceOnEveryInput) {
  std::mt19937 rng(20);
  struct Case {
    Eigen::MatrixXd B;
    Eigen::VectorXd lo, hi;
  };
  std::vector<Case> cases;
  const auto box = [](Eigen::Index L) {
    return std::make_pair(Eigen::VectorXd(-Eigen::VectorXd::LinSpaced(L, 0.5, 2)), Eigen::VectorXd(Eigen::VectorXd::LinSpaced(L, 1, 3)));
  };
  for (const Eigen::Index L : {7, 3, 9, 4}) {  // generic: the Panda's 7 joints, a parallelepiped, more, fewer
    const auto [lo, hi] = box(L);
    cases.push_back({random_matrix(rng, 3, L), lo, hi});
  }
  {  // parallel, anti-parallel, zero and coplanar columns
    const Eigen::Vector3d a(1, 0.2, -0.3), b(0.1, 1, 0.4), c(-0.5, 0.3, 1);
    Eigen::MatrixXd B(3, 8);
    B << a, 2 * a, -0.5 * a, Eigen::Vector3d::Zero(), b, c, a + b, b - 2 * a;
    const auto [lo, hi] = box(8);
    cases.push_back({B, lo, hi});
  }
  {  // zero-width generators (y_min = y_max) among generic ones
    auto [lo, hi] = box(7);
    lo(2) = hi(2) = 0.7;
    lo(5) = hi(5) = -1.2;
    cases.push_back({random_matrix(rng, 3, 7), lo, hi});
  }
  {  // rank-deficient J (rank 2: the flat polygon) and rank 1 (a segment)
    const Eigen::Vector3d u(1, 1, 0), w(0, 1, 1);
    Eigen::MatrixXd B(3, 7);
    B << u, w, u + 2 * w, u - w, 3 * u + w, -u, 0.5 * w;
    const auto [lo, hi] = box(7);
    cases.push_back({B, lo, hi});
    Eigen::MatrixXd S(3, 3);
    S << u, -2 * u, 0.1 * u;
    const auto [lo1, hi1] = box(3);
    cases.push_back({S, lo1, hi1});
  }
  {  // generators nearly in a plane (σ₃ small): the general path decides the rank
    Eigen::MatrixXd B = random_matrix(rng, 3, 6);
    B.row(2) = 1e-3 * B.row(0) + 1e-3 * B.row(1) + 1e-4 * B.row(2);
    const auto [lo, hi] = box(6);
    cases.push_back({B, lo, hi});
  }
  {  // extreme scale (computed at unit scale)
    const auto [lo, hi] = box(7);
    cases.push_back({1e120 * random_matrix(rng, 3, 7), lo, hi});
  }
  cases.push_back(cases.front());  // back to the first: the reused memory changes nothing
  HpsmWorkspace workspace;
  ZonotopeResult in_place;
  for (std::size_t t = 0; t < cases.size(); ++t) {
    SCOPED_TRACE("case " + std::to_string(t));
    const Case& c = cases[t];
    hpsm(c.B, c.lo, c.hi, {}, workspace, in_place);
    const ZonotopeResult fresh = hpsm(c.B, c.lo, c.hi);
    capkit::testing::expect_identical(in_place.polytope, fresh.polytope);
    EXPECT_EQ(in_place.inputs, fresh.inputs);
    EXPECT_EQ(in_place.report.rank, fresh.report.rank);
    EXPECT_EQ(in_place.report.generators, fresh.report.generators);
    if (c.B.cwiseAbs().maxCoeff() > 1e100) continue;  // (the oracles' products would overflow)
    expect_zonotope(in_place, c.B, c.lo, c.hi, rng);
    if (in_place.polytope.is_full_dimensional()) {
      expect_facets_on_three_independent_vertices(in_place.polytope);
      testing::expect_closed_outward_mesh(in_place.polytope);
    }
  }
  EXPECT_EQ(cases.front().B.cols(), 7);
  hpsm(cases.front().B, cases.front().lo, cases.front().hi, {}, workspace, in_place);
  EXPECT_EQ(in_place.polytope.num_vertices(), 7 * 6 + 2) << "7 generic generators: 2 Σ_{j<3} C(6, j) vertices";
  EXPECT_EQ(in_place.polytope.H().rows(), 2 * 21) << "and 2 C(7, 2) facets";
}

TEST(Hpsm, ZeroLimitsAndExtremeScales) {
  std::mt19937 rng(11);
  const Eigen::MatrixXd B = random_matrix(rng, 3, 6);
  Eigen::VectorXd lo = -Eigen::VectorXd::Ones(6), hi = Eigen::VectorXd::Ones(6);
  lo(2) = hi(2) = 0.5;  // a zero-width limit only moves the centre
  const ZonotopeResult z = hpsm(B, lo, hi);
  EXPECT_EQ(z.report.generators, 5);
  expect_zonotope(z, B, lo, hi, rng);
  const ZonotopeResult zero = hpsm(B, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
  EXPECT_EQ(zero.polytope.num_vertices(), 1);
  for (double s : {1e-9, 1e-3, 1e3, 1e9}) {
    SCOPED_TRACE(s);
    const ZonotopeResult zs = hpsm(B, s * lo, s * hi);
    ASSERT_EQ(zs.polytope.num_vertices(), z.polytope.num_vertices());
    EXPECT_LE((zs.polytope.vertices() - s * z.polytope.vertices()).norm(),
              1e-12 * s * z.polytope.vertices().norm());
    const ZonotopeResult zb = hpsm(s * B, lo, hi);
    EXPECT_LE((zb.polytope.vertices() - s * z.polytope.vertices()).norm(),
              1e-12 * s * z.polytope.vertices().norm());
  }
}

TEST(Hpsm, BadInputIsRejectedNamingTheArgument) {
  const Eigen::MatrixXd B = Eigen::MatrixXd::Identity(3, 4);
  const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(4), hi = Eigen::VectorXd::Ones(4);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  Eigen::MatrixXd bad = B;
  bad(1, 2) = std::nan("");
  EXPECT_EQ(message([&] { (void)hpsm(bad, lo, hi); }),
            "hpsm: argument 'B' has a non-finite entry nan at (1, 2), expected finite numbers");
  EXPECT_EQ(message([&] { (void)hpsm(B, Eigen::VectorXd::Zero(3), hi); }),
            "hpsm: argument 'y_min' has size 3, expected 4 (the columns of B)");
  Eigen::VectorXd inf = hi;
  inf(0) = INFINITY;
  EXPECT_EQ(message([&] { (void)hpsm(B, lo, inf); }),
            "hpsm: argument 'y_max' has a non-finite entry inf at (0, 0), expected finite numbers");
  EXPECT_EQ(message([&] { (void)hpsm(B, hi, lo); }),
            "hpsm: argument 'y_max' is -1 at index 0, below 'y_min' = 1; expected y_min <= y_max "
            "(limits are never swapped)");
  EXPECT_EQ(message([&] { (void)hpsm(Eigen::MatrixXd(0, 4), lo, hi); }),
            "hpsm: argument 'B' is 0x4, expected at least one row and one column");
  HpsmOptions o;
  o.tolerance = 0;
  EXPECT_EQ(message([&] { (void)hpsm(B, lo, hi, o); }),
            "hpsm: argument 'options.tolerance' is 0.000000, expected a number in (0, 1e-2)");
}

TEST(Hpsm, CombinatorialBlowUpIsRefusedWithTheCount) {
  std::mt19937 rng(1);
  const Eigen::MatrixXd B = random_matrix(rng, 6, 40);
  HpsmOptions o;
  o.max_facet_candidates = 100000;
  try {
    (void)hpsm(B, -Eigen::VectorXd::Ones(40), Eigen::VectorXd::Ones(40), o);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(),
                 "hpsm: argument 'B' has 40 distinct generator directions in 6 dimensions, giving "
                 "C(40, 5) = 658008 facet candidates, more than options.max_facet_candidates = "
                 "100000 (raise the limit, or use an approximation such as ICHM)");
  }
}

}  // namespace
}  // namespace capkit
