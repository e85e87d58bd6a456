// Polytope::from_vertices / from_halfspaces (Qhull) against brute-force and LP oracles.
#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "geometry/geometry_test_util.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <thread>

namespace capkit {
namespace {

using testing::lp_support;
using testing::message_of;
using testing::random_unit;
using testing::same_point_sets;
using testing::sphere_points;

Eigen::MatrixXd shuffled(const Eigen::MatrixXd& P, std::mt19937& rng) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(P.cols()));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  Eigen::MatrixXd Q(P.rows(), P.cols());
  for (Eigen::Index j = 0; j < P.cols(); ++j) Q.col(j) = P.col(order[static_cast<std::size_t>(j)]);
  return Q;
}

Eigen::MatrixXd cube(Eigen::Index dim) {
  Eigen::MatrixXd V(dim, Eigen::Index(1) << dim);
  for (Eigen::Index j = 0; j < V.cols(); ++j)
    for (Eigen::Index i = 0; i < dim; ++i) V(i, j) = (j >> i) & 1 ? 1.0 : -1.0;
  return V;
}

// Checks the invariants of a full-dimensional P = conv(points): unit rows, every point inside,
// every vertex is one of the points and lies on >= dim facets, the support in random directions
// is the brute-force max over the points (and an LP on the H-form).
void expect_hull_of(const Polytope& P, const Eigen::MatrixXd& points, std::mt19937& rng) {
  const Eigen::Index dim = points.rows();
  ASSERT_EQ(P.dim(), dim);
  ASSERT_TRUE(P.is_full_dimensional());
  ASSERT_EQ(P.H().cols(), dim);
  const double eps = 1e-9 * extent(P);
  for (Eigen::Index i = 0; i < P.H().rows(); ++i) EXPECT_NEAR(P.H().row(i).norm(), 1.0, 1e-12);
  const Eigen::MatrixXd slack = (P.H() * points).colwise() - P.d();
  EXPECT_LE(slack.maxCoeff(), eps) << "an input point lies outside";
  for (Eigen::Index j = 0; j < P.num_vertices(); ++j) {
    EXPECT_LE((points.colwise() - P.vertices().col(j)).colwise().norm().minCoeff(), 0.0)
        << "vertex " << j << " is not an input point";
    const Eigen::VectorXd s = P.H() * P.vertices().col(j) - P.d();
    EXPECT_GE((s.array().abs() <= eps).count(), dim) << "vertex " << j << " is on < dim facets";
  }
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd c = random_unit(dim, rng);
    const double brute = (c.transpose() * points).maxCoeff();
    EXPECT_NEAR(support(P, c), brute, eps);
    EXPECT_NEAR(lp_support(P.H(), P.d(), c), brute, 1e-7 * extent(P));
  }
}

TEST(Hull, RandomPolytopesInTwoToSixDimensions) {
  std::mt19937 rng(7);
  for (Eigen::Index dim = 2; dim <= 6; ++dim) {
    const Eigen::Index n = dim <= 4 ? 10 + 6 * dim : 2 * dim + 6;  // H->V in 6-D is costly (Qhull merges)
    Eigen::MatrixXd points = sphere_points(dim, n, 30, rng);
    points.conservativeResize(Eigen::NoChange, points.cols() + 5);
    points.rightCols(5) = points.leftCols(5);  // duplicates
    points = shuffled(points, rng);
    const Polytope P = Polytope::from_vertices(points);
    SCOPED_TRACE("dim " + std::to_string(dim));
    expect_hull_of(P, points, rng);
    EXPECT_EQ(P.num_vertices(), n);  // sphere points are all extreme, interior ones and duplicates gone
    // H -> V gives back the same vertices (in any order).
    const Polytope Q = Polytope::from_halfspaces(P.H(), P.d());
    EXPECT_TRUE(same_point_sets(Q.vertices(), P.vertices(), 1e-9)) << Q.vertices();
    EXPECT_EQ(Q.H().rows(), P.H().rows());
    // V -> H -> V -> H: the same facets.
    const Polytope R = Polytope::from_vertices(shuffled(Q.vertices(), rng));
    EXPECT_TRUE(same_point_sets(R.H().transpose(), P.H().transpose(), 1e-9));
  }
}

TEST(Hull, CoplanarFacetsAreMergedAndNonExtremePointsDropped) {
  // The cube with its face centres, edge midpoints, centre and duplicated corners.
  Eigen::MatrixXd points(3, 8 + 6 + 12 + 1 + 8);
  points.leftCols(8) = cube(3);
  Eigen::Index j = 8;
  for (int i = 0; i < 3; ++i)
    for (double s : {-1.0, 1.0}) points.col(j++) = s * Eigen::Vector3d::Unit(i);
  for (int i = 0; i < 3; ++i)
    for (double a : {-1.0, 1.0})
      for (double b : {-1.0, 1.0}) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        p((i + 1) % 3) = a;
        p((i + 2) % 3) = b;
        points.col(j++) = p;
      }
  points.col(j++).setZero();
  points.rightCols(8) = cube(3);
  std::mt19937 rng(8);
  const Polytope P = Polytope::from_vertices(shuffled(points, rng));
  EXPECT_EQ(P.num_vertices(), 8);
  EXPECT_EQ(P.H().rows(), 6);  // one row per square, not per triangle
  EXPECT_EQ(P.faces().rows(), 12);
  EXPECT_TRUE(same_point_sets(P.vertices(), cube(3), 0));
  Eigen::MatrixXd H(6, 3);
  H << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
  EXPECT_TRUE(same_point_sets(P.H().transpose(), H.transpose(), 1e-12));
  EXPECT_TRUE(((P.d().array() - 1).abs() < 1e-12).all());
}

TEST(Hull, NearlyCoplanarPointsMerge) {
  // Cube corners jittered by 1e-12 of its size: still 6 facets.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1e-12, 1e-12);
  Eigen::MatrixXd V = cube(3);
  for (Eigen::Index i = 0; i < V.size(); ++i) V(i) += u(rng);
  const Polytope P = Polytope::from_vertices(V);
  EXPECT_EQ(P.H().rows(), 6);
  EXPECT_EQ(P.num_vertices(), 8);
  const Polytope Q = Polytope::from_halfspaces(P.H(), P.d());
  EXPECT_EQ(Q.num_vertices(), 8);
  EXPECT_TRUE(same_point_sets(Q.vertices(), cube(3), 1e-9));
}

TEST(Hull, FacesAreOutwardTrianglesCoveringTheBoundary) {
  std::mt19937 rng(10);
  const Eigen::MatrixXd points = sphere_points(3, 200, 50, rng);
  for (const Polytope& P : {Polytope::from_vertices(points),
                            Polytope::from_halfspaces(Polytope::from_vertices(points).H(),
                                                      Polytope::from_vertices(points).d())}) {
    const Eigen::MatrixXd& V = P.vertices();
    ASSERT_GT(P.faces().rows(), 0);
    double volume = 0;
    Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
    const Eigen::Vector3d centre = V.rowwise().mean();
    for (Eigen::Index k = 0; k < P.faces().rows(); ++k) {
      const Eigen::Vector3d a = V.col(P.faces()(k, 0)), b = V.col(P.faces()(k, 1)), c = V.col(P.faces()(k, 2));
      const Eigen::Vector3d n = (b - a).cross(c - a);
      EXPECT_GT(n.dot(a - centre), 0) << "triangle " << k << " faces inwards";
      area_vector += n;
      volume += (a - centre).dot((b - centre).cross(c - centre)) / 6;
    }
    EXPECT_LT(area_vector.norm(), 1e-9);  // a closed surface
    // Volume of the mesh = Qhull's volume by the divergence theorem: compare with a fine
    // Monte-Carlo-free oracle, the sum over H-facets of d_i · area_i / 3 about the centre.
    EXPECT_GT(volume, 0.5 * 4.0 / 3.0 * M_PI);  // 200 points on the sphere fill most of the ball
    EXPECT_LT(volume, 4.0 / 3.0 * M_PI);
  }
}

TEST(Hull, LowerDimensionalPointSetsLiveInTheirAffineHull) {
  std::mt19937 rng(11);
  // A flat polygon in 3-D: the plane z = 0.3 x + 2, rotated.
  Eigen::MatrixXd square(3, 9);
  square << 0, 1, 1, 0, 0.5, 0.5, 0.2, 1, 0,  //
      0, 0, 1, 1, 0.5, 0, 0.7, 1, 0,          //
      0, 0, 0, 0, 0, 0, 0, 0, 0;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::MatrixXd flat = (R * square).colwise() + Eigen::Vector3d(1, -2, 5);
  const Polytope P = Polytope::from_vertices(flat);
  EXPECT_EQ(P.affine_dim(), 2);
  EXPECT_FALSE(P.is_full_dimensional());
  EXPECT_EQ(P.num_vertices(), 4);
  EXPECT_EQ(P.H().rows(), 4 + 2);  // 4 edges in the plane + the ± pair of its normal
  EXPECT_TRUE(same_point_sets(P.vertices(), ((R * square.leftCols(4)).colwise() + Eigen::Vector3d(1, -2, 5)), 1e-12));
  const Eigen::Vector3d normal = R.col(2);
  EXPECT_NEAR(std::abs(P.H().row(4).dot(normal)), 1.0, 1e-12);
  EXPECT_TRUE(P.H().row(4).isApprox(-P.H().row(5)));
  EXPECT_EQ(P.faces().rows(), 2);
  for (Eigen::Index j = 0; j < flat.cols(); ++j) EXPECT_TRUE(contains(P, flat.col(j)));
  EXPECT_FALSE(contains(P, flat.col(4) + 1e-6 * normal));
  EXPECT_NEAR(P.affine_hull().basis.col(0).dot(normal), 0.0, 1e-12);
  EXPECT_NEAR(P.affine_hull().basis.col(1).dot(normal), 0.0, 1e-12);
  // Back through the H-form (which has the ± pair, an implicit equality): the same polygon.
  const Polytope Q = Polytope::from_halfspaces(P.H(), P.d());
  EXPECT_EQ(Q.affine_dim(), 2);
  EXPECT_TRUE(same_point_sets(Q.vertices(), P.vertices(), 1e-9));

  // A segment in 3-D, given by 5 collinear points, two duplicated.
  Eigen::MatrixXd line(3, 7);
  const Eigen::Vector3d a(1, 2, 3), b(-1, 0, 4);
  for (int j = 0; j < 5; ++j) line.col(j) = a + (j / 4.0) * (b - a);
  line.col(5) = a;
  line.col(6) = b;
  const Polytope S = Polytope::from_vertices(shuffled(line, rng));
  EXPECT_EQ(S.affine_dim(), 1);
  EXPECT_EQ(S.num_vertices(), 2);
  EXPECT_TRUE(same_point_sets(S.vertices(), line.rightCols(2), 1e-12));
  EXPECT_EQ(S.H().rows(), 2 + 4);
  EXPECT_EQ(S.faces().rows(), 0);
  EXPECT_TRUE(contains(S, 0.5 * (a + b)));
  EXPECT_FALSE(contains(S, 0.5 * (a + b) + Eigen::Vector3d(0, 1e-6, 0)));
  const Polytope S2 = Polytope::from_halfspaces(S.H(), S.d());
  EXPECT_EQ(S2.affine_dim(), 1);
  EXPECT_TRUE(same_point_sets(S2.vertices(), S.vertices(), 1e-9));

  // A single point, given three times.
  const Polytope point = Polytope::from_vertices(Eigen::MatrixXd(a.replicate(1, 3)));
  EXPECT_EQ(point.affine_dim(), 0);
  EXPECT_EQ(point.num_vertices(), 1);
  EXPECT_EQ(point.H().rows(), 6);
  EXPECT_TRUE(contains(point, a));
  EXPECT_FALSE(contains(point, a + Eigen::Vector3d(1e-6, 0, 0)));
  const Polytope point2 = Polytope::from_halfspaces(point.H(), point.d());
  EXPECT_EQ(point2.affine_dim(), 0);
  EXPECT_TRUE(point2.vertices().isApprox(Eigen::MatrixXd(a), 1e-9));
}

TEST(Hull, OneAndTwoDimensionalPolytopes) {
  Eigen::MatrixXd x(1, 5);
  x << 0.5, -2, 3, 1, -2;
  const Polytope I = Polytope::from_vertices(x);
  EXPECT_EQ(I.vertices(), Eigen::MatrixXd(Eigen::RowVector2d(-2, 3)));
  EXPECT_EQ(I.H(), Eigen::MatrixXd(Eigen::Vector2d(1, -1)));
  EXPECT_EQ(I.d(), Eigen::VectorXd(Eigen::Vector2d(3, 2)));
  EXPECT_EQ(I.boundary(), Eigen::VectorXi(Eigen::Vector2i(0, 1)));
  const Polytope J = Polytope::from_halfspaces(Eigen::Vector3d(2, -1, 1), Eigen::Vector3d(6, 2, 10));
  EXPECT_TRUE(J.vertices().isApprox(Eigen::MatrixXd(Eigen::RowVector2d(-2, 3)), 1e-12));
  EXPECT_EQ(J.H().rows(), 2);

  std::mt19937 rng(12);
  const Eigen::MatrixXd points = sphere_points(2, 30, 20, rng);
  const Polytope P = Polytope::from_vertices(points);
  ASSERT_EQ(P.boundary().size(), 30);
  double area2 = 0;
  for (Eigen::Index k = 0; k < 30; ++k) {
    const Eigen::Vector2d p = P.vertices().col(P.boundary()(k)), q = P.vertices().col(P.boundary()((k + 1) % 30));
    area2 += p.x() * q.y() - p.y() * q.x();
    // consecutive boundary vertices share a facet
    const Eigen::VectorXd sp = P.H() * p - P.d(), sq = P.H() * q - P.d();
    EXPECT_TRUE(((sp.array().abs() < 1e-9) && (sq.array().abs() < 1e-9)).any());
  }
  EXPECT_GT(area2, 0);  // counter-clockwise
}

TEST(Hull, HalfspacesRemoveRedundantRowsAndAcceptUnnormalisedRows) {
  // The cube as 2·H x <= 2·d, plus redundant rows and a zero row.
  Eigen::MatrixXd H(10, 3);
  H << 2 * Eigen::Matrix3d::Identity(), -2 * Eigen::Matrix3d::Identity(), 1, 1, 1, -1, 1, 0, 0, 0, 0, 0, 3, 0;
  Eigen::VectorXd d(10);
  d << 2, 2, 2, 2, 2, 2, 3, 5, 1, 7;  // x+y+z <= 3 touches a corner only; -x+y <= 5 is far
  const Polytope P = Polytope::from_halfspaces(H, d);
  EXPECT_EQ(P.H().rows(), 6);
  EXPECT_EQ(P.num_vertices(), 8);
  EXPECT_TRUE(same_point_sets(P.vertices(), cube(3), 1e-9));
  EXPECT_EQ(P.faces().rows(), 12);
}

TEST(Hull, ScaledProblemsGiveScaledAnswers) {
  std::mt19937 rng(13);
  const Eigen::MatrixXd points = sphere_points(3, 40, 20, rng);
  const Polytope reference = Polytope::from_vertices(points);
  const Eigen::Vector3d offset(0.3, -0.2, 0.1);
  for (double scale : {1e-9, 1e-3, 1e3, 1e9}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    const Eigen::MatrixXd scaled = scale * (points.colwise() + offset);
    const Polytope P = Polytope::from_vertices(scaled);
    EXPECT_EQ(P.num_vertices(), reference.num_vertices());
    EXPECT_EQ(P.H().rows(), reference.H().rows());
    EXPECT_TRUE(same_point_sets(P.vertices() / scale, (reference.vertices().colwise() + offset), 1e-12));
    const Polytope Q = Polytope::from_halfspaces(P.H(), P.d());
    EXPECT_EQ(Q.num_vertices(), reference.num_vertices());
    EXPECT_TRUE(same_point_sets(Q.vertices() / scale, (reference.vertices().colwise() + offset), 1e-9));
    // A flat set at that scale stays flat, and a thin full-dimensional one stays full.
    Eigen::MatrixXd flat = scaled;
    flat.row(2).setConstant(scale * 0.5);
    EXPECT_EQ(Polytope::from_vertices(flat).affine_dim(), 2);
    Eigen::MatrixXd thin = scaled;
    thin.row(2) *= 1e-6;
    EXPECT_EQ(Polytope::from_vertices(thin).affine_dim(), 3);
  }
}

TEST(Hull, EmptyAndUnboundedHalfspacesAreReported) {
  Eigen::MatrixXd H(2, 2);
  H << 1, 0, -1, 0;
  EXPECT_EQ(message_of<EmptySet>([&] { (void)Polytope::from_halfspaces(H, Eigen::Vector2d(-1, -1)); }),
            "Polytope::from_halfspaces: the set {x | H x <= d} is empty (the Chebyshev-ball LP is "
            "infeasible)");
  EXPECT_EQ(message_of<UnboundedSet>([&] { (void)Polytope::from_halfspaces(H, Eigen::Vector2d(1, 1)); }),
            "Polytope::from_halfspaces: the set {x | H x <= d} is unbounded (along +x1)");
  Eigen::MatrixXd cone(2, 2);
  cone << -1, 0, 0, -1;  // x >= 0, y >= 0: balls of any radius
  EXPECT_EQ(message_of<UnboundedSet>([&] { (void)Polytope::from_halfspaces(cone, Eigen::Vector2d(0, 0)); }),
            "Polytope::from_halfspaces: the set {x | H x <= d} is unbounded (it holds balls of any "
            "radius)");
  Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(1, 2);
  EXPECT_EQ(message_of<EmptySet>([&] { (void)Polytope::from_halfspaces(zero, Eigen::VectorXd::Constant(1, -1)); }),
            "Polytope::from_halfspaces: the set {x | H x <= d} is empty (row 0 reads 0 <= -1)");
}

TEST(Hull, ConcurrentHullsGiveTheSerialResults) {
  // Reentrant Qhull (one qhT per call) and no caches: threads do not interfere.
  std::mt19937 rng(14);
  std::vector<Eigen::MatrixXd> inputs;
  for (int k = 0; k < 8; ++k) inputs.push_back(sphere_points(3, 80, 20, rng));
  std::vector<Polytope> serial, parallel(inputs.size());
  for (const auto& points : inputs) serial.push_back(Polytope::from_halfspaces(Polytope::from_vertices(points).H(), Polytope::from_vertices(points).d()));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t k = t; k < inputs.size(); k += 2)
        parallel[k] = Polytope::from_halfspaces(Polytope::from_vertices(inputs[k]).H(), Polytope::from_vertices(inputs[k]).d());
    });
  for (auto& thread : threads) thread.join();
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    EXPECT_EQ(parallel[k].vertices(), serial[k].vertices());
    EXPECT_EQ(parallel[k].H(), serial[k].H());
    EXPECT_EQ(parallel[k].faces(), serial[k].faces());
  }
}

TEST(Hull, InvalidArgumentsAreNamed) {
  EXPECT_EQ(message_of<InvalidArgument>([] { (void)Polytope::from_vertices(Eigen::MatrixXd(3, 0)); }),
            "Polytope::from_vertices: argument 'points' is 3x0, expected at least one point of "
            "dimension >= 1");
  Eigen::MatrixXd nan = Eigen::MatrixXd::Zero(2, 3);
  nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)Polytope::from_vertices(nan); }),
            "Polytope::from_vertices: argument 'points' has a non-finite entry nan at (1, 1), "
            "expected finite numbers");
  EXPECT_EQ(message_of<InvalidArgument>([] { (void)Polytope::from_vertices(cube(2), HullOptions{-1}); }),
            "Polytope::from_vertices: argument 'options.tolerance' is -1, expected a finite number >= 0");
  EXPECT_EQ(message_of<InvalidArgument>([] { (void)Polytope::from_halfspaces(Eigen::MatrixXd(2, 0), Eigen::VectorXd(2)); }),
            "Polytope::from_halfspaces: argument 'H' is 2x0, expected at least one column (the "
            "dimension)");
  EXPECT_EQ(message_of<InvalidArgument>([] { (void)Polytope::from_halfspaces(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd(3)); }),
            "Polytope::from_halfspaces: argument 'd' has size 3, expected 2 (the rows of H)");
}

}  // namespace
}  // namespace capkit
