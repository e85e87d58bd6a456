#include "capkit/capacity/algorithms/vepoli2.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/lp/linear_program.hpp"
#include "algorithms/zonotope_oracles.hpp"
#include "random_matrix.hpp"
#include "error_message.hpp"
#include "geometry/polytope_test_util.hpp"

namespace capkit {
namespace {

using capkit::testing::random_matrix;
using capkit::testing::message_of;



/// Vertices equal the brute-force active-set enumeration; b = A x within the limits; the support
/// in random directions equals CLP's maximum over the original constraints.
void expect_section(const Vepoli2Result& r, const Eigen::MatrixXd& A, const Eigen::VectorXd& lo,
                    const Eigen::VectorXd& hi, std::mt19937& rng) {
  const Polytope& P = r.polytope;
  const double scale = extent(P);
  testing::expect_same_point_sets(P.vertices(), testing::section_vertices_brute_force(A, lo, hi),
                                  1e-9 * scale);
  ASSERT_EQ(r.inputs.cols(), P.num_vertices());
  EXPECT_LE((r.inputs - A * P.vertices()).norm(), 1e-12 * (1 + r.inputs.norm()));
  const double size = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  EXPECT_GE(((r.inputs.colwise() - lo).minCoeff()), -1e-9 * size);
  EXPECT_GE(((-r.inputs).colwise() + hi).minCoeff(), -1e-9 * size);
  testing::expect_consistent_forms(P, 1e-9);
  const Eigen::Index m = A.cols();
  ClpSolver clp(LinearProgram(A, lo, hi, Eigen::VectorXd::Constant(m, -INFINITY),
                              Eigen::VectorXd::Constant(m, INFINITY)));
  std::normal_distribution<double> g;
  for (int t = 0; t < 50; ++t) {
    Eigen::VectorXd c(m);
    for (auto& x : c) x = g(rng);
    const LpResult lp = clp.maximize(c);
    ASSERT_EQ(lp.status, LpStatus::optimal);
    EXPECT_NEAR(support(P, c), lp.objective, 1e-7 * (1 + std::abs(lp.objective)));
  }
}

TEST(Vepoli2, RandomInstancesEqualBruteForceAndClp) {
  std::mt19937 rng(17);
  for (Eigen::Index m = 1; m <= 4; ++m)
    for (Eigen::Index n : {m, m + 1, m + 3, Eigen::Index{8}}) {
      if (n < m) continue;
      for (int trial = 0; trial < 3; ++trial) {
        SCOPED_TRACE("n " + std::to_string(n) + " m " + std::to_string(m));
        const Eigen::MatrixXd A = random_matrix(rng, n, m);
        const Eigen::VectorXd lo = -Eigen::VectorXd::Random(n).cwiseAbs() - Eigen::VectorXd::Constant(n, 0.2);
        const Eigen::VectorXd hi = Eigen::VectorXd::Random(n).cwiseAbs() + Eigen::VectorXd::Constant(n, 0.2);
        const Vepoli2Result r = vepoli2(A, lo, hi);
        expect_section(r, A, lo, hi, rng);
        if (m == 3) testing::expect_closed_outward_mesh(r.polytope);
        EXPECT_EQ(r.report.feasible, r.polytope.num_vertices());  // generic: each vertex once
      }
    }
}

TEST(Vepoli2, SquareInvertibleCaseEqualsTheZonotopeOfTheInverse) {
  // {x | lo <= A x <= hi} with A square invertible is the zonotope {A⁻¹ b | b in box}: HPSM.
  std::mt19937 rng(4);
  for (Eigen::Index m = 2; m <= 4; ++m) {
    const Eigen::MatrixXd A = random_matrix(rng, m, m) + 2 * Eigen::MatrixXd::Identity(m, m);
    const Eigen::VectorXd lo = -Eigen::VectorXd::LinSpaced(m, 1, 2), hi = Eigen::VectorXd::LinSpaced(m, 0.5, 3);
    const Vepoli2Result r = vepoli2(A, lo, hi);
    const ZonotopeResult z = hpsm(A.inverse(), lo, hi);
    testing::expect_same_point_sets(r.polytope.vertices(), z.polytope.vertices(), 1e-10);
    EXPECT_EQ(r.polytope.H().rows(), z.polytope.H().rows());
    // the torques at a vertex are the box corner HPSM found for it
    for (Eigen::Index v = 0; v < r.polytope.num_vertices(); ++v) {
      Eigen::Index match = 0;
      for (Eigen::Index w = 1; w < z.polytope.num_vertices(); ++w)
        if ((z.polytope.vertices().col(w) - r.polytope.vertices().col(v)).norm() <
            (z.polytope.vertices().col(match) - r.polytope.vertices().col(v)).norm())
          match = w;
      EXPECT_LE((r.inputs.col(v) - z.inputs.col(match)).norm(), 1e-10);
    }
  }
}

TEST(Vepoli2, ParallelRowsZeroRowsAndDegenerateVertices) {
  std::mt19937 rng(9);
  // rows: e1, 2 e1 (parallel, tighter), e2, e3, e1+e2+e3 through a vertex of the box, zero row
  Eigen::MatrixXd A(6, 3);
  A << 1, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 0, 0, 0;
  const Eigen::VectorXd lo = (Eigen::VectorXd(6) << -1, -1, -1, -1, -3, -1).finished();
  const Eigen::VectorXd hi = (Eigen::VectorXd(6) << 1, 1, 1, 1, 3, 1).finished();
  const Vepoli2Result r = vepoli2(A, lo, hi);
  // |x1| <= 0.5, |x2|, |x3| <= 1, |x1+x2+x3| <= 3 redundant: a box 1 × 2 × 2
  EXPECT_EQ(r.polytope.num_vertices(), 8);
  EXPECT_EQ(r.polytope.H().rows(), 6);
  EXPECT_NEAR(r.polytope.vertices().row(0).cwiseAbs().maxCoeff(), 0.5, 1e-15);
  testing::expect_closed_outward_mesh(r.polytope);
  testing::expect_consistent_forms(r.polytope, 1e-12);
  // a zero row whose limits exclude 0: empty
  Eigen::VectorXd lo2 = lo;
  lo2(5) = 0.5;
  EXPECT_EQ(message_of<EmptySet>([&] { (void)vepoli2(A, lo2, hi); }),
            "vepoli2: the set {x | b_min <= A x <= b_max} is empty: row 5 of 'A' is zero, so b_5 = 0, "
            "outside [0.5, 1]");
  (void)rng;
}

// The full-dimensional section is built without the public factory's re-derivation of its affine
// hull and boundary: they must be what Polytope::from_vertices_and_halfspaces derives from its parts.
TEST(Vepoli2, FullDimensionalResultEqualsTheFactoryOfItsParts) {
  std::mt19937 rng(25);
  for (Eigen::Index m = 2; m <= 4; ++m) {
    SCOPED_TRACE(m);
    const Eigen::MatrixXd A = random_matrix(rng, 7, m);
    const Polytope P = vepoli2(A, -Eigen::VectorXd::Ones(7), Eigen::VectorXd::LinSpaced(7, 0.5, 2)).polytope;
    testing::expect_equals_factory_of_its_parts(P);
  }
}

TEST(Vepoli2, LimitsTouchingOnlyALowerFaceGiveNoFacet) {
  std::mt19937 rng(21);
  // the box |x_i| <= 1 in 4-D; |x1 + x2| <= 2 touches it on two squares (4 vertices each, affine
  // dimension 2, as many vertices as a facet of a simplex would need), |x1 + x2 + x3| <= 3 on two
  // edges: the set is the box, 8 facets
  Eigen::MatrixXd A(6, 4);
  A << Eigen::MatrixXd::Identity(4, 4), (Eigen::MatrixXd(2, 4) << 1, 1, 0, 0, 1, 1, 1, 0).finished();
  const Eigen::VectorXd hi = (Eigen::VectorXd(6) << 1, 1, 1, 1, 2, 3).finished(), lo = -hi;
  const Vepoli2Result r = vepoli2(A, lo, hi);
  expect_section(r, A, lo, hi, rng);
  EXPECT_EQ(r.polytope.num_vertices(), 16);
  EXPECT_EQ(r.polytope.H().rows(), 8);
  for (Eigen::Index f = 0; f < r.polytope.H().rows(); ++f)  // each facet is a side of the box: ±e_i
    EXPECT_NEAR(r.polytope.H().row(f).cwiseAbs().maxCoeff(), 1.0, 1e-12) << "facet " << f;
}

TEST(Vepoli2, ZeroWidthLimitsGiveALowerDimensionalSet) {
  Eigen::MatrixXd A(4, 3);
  A << 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0;
  const Eigen::Vector4d lo(-1, -1, 0, -5), hi(1, 1, 0, 5);
  const Vepoli2Result r = vepoli2(A, lo, hi);  // the square |x1|, |x2| <= 1 in the plane x3 = 0
  EXPECT_EQ(r.polytope.affine_dim(), 2);
  EXPECT_EQ(r.polytope.num_vertices(), 4);
  EXPECT_LE((r.inputs - A * r.polytope.vertices()).norm(), 1e-15);
  const Vepoli2Result point = vepoli2(A, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero());
  EXPECT_EQ(point.polytope.num_vertices(), 1);
  EXPECT_LE(point.polytope.vertices().norm(), 1e-15);
}

// The in-place overload with one workspace and one result reused across inputs whose sizes grow,
// shrink and degenerate (a force polytope's 7 × 3 Jᵀ with a bias, parallel and zero rows, a planar
// set, zero-width limits, an extreme scale): each result equals the function returning a new one,
// matrix for matrix, and the brute force and CLP (expect_section); each 3-D facet is tight on 3
// affinely independent vertices.
TEST(Vepoli2, InPlaceWithOneWorkspaceEqualsTheBruteForceOnEveryInput) {
  std::mt19937 rng(20);
  struct Case {
    Eigen::MatrixXd A;
    Eigen::VectorXd lo, hi;
  };
  std::vector<Case> cases;
  for (const Eigen::Index n : {7, 4, 9}) {  // a Panda-like Jᵀ, fewer and more joints, biased limits
    const Eigen::VectorXd bias = 0.3 * Eigen::VectorXd::LinSpaced(n, -1, 1);
    cases.push_back({random_matrix(rng, n, 3), -Eigen::VectorXd::Ones(n) - bias, Eigen::VectorXd::LinSpaced(n, 0.5, 2) - bias});
  }
  {  // parallel rows, a zero row, a redundant row through a vertex
    Eigen::MatrixXd A(6, 3);
    A << 1, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 0, 0, 0;
    const Eigen::VectorXd hi = (Eigen::VectorXd(6) << 1, 1, 1, 1, 3, 1).finished();
    cases.push_back({A, -hi, hi});
  }
  cases.push_back({random_matrix(rng, 5, 2), -Eigen::VectorXd::Ones(5), Eigen::VectorXd::Ones(5)});  // planar
  {  // zero-width limits: a lower-dimensional set
    Eigen::MatrixXd A(4, 3);
    A << 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0;
    cases.push_back({A, Eigen::Vector4d(-1, -1, 0, -5), Eigen::Vector4d(1, 1, 0, 5)});
  }
  cases.push_back({1e-130 * random_matrix(rng, 7, 3), -Eigen::VectorXd::Ones(7), Eigen::VectorXd::Ones(7)});
  cases.push_back(cases.front());  // back to the first: the reused memory changes nothing
  Vepoli2Workspace workspace;
  Vepoli2Result in_place;
  for (std::size_t t = 0; t < cases.size(); ++t) {
    SCOPED_TRACE("case " + std::to_string(t));
    const Case& c = cases[t];
    vepoli2(c.A, c.lo, c.hi, {}, workspace, in_place);
    const Vepoli2Result fresh = vepoli2(c.A, c.lo, c.hi);
    capkit::testing::expect_identical(in_place.polytope, fresh.polytope);
    EXPECT_EQ(in_place.inputs, fresh.inputs);
    EXPECT_EQ(in_place.report.candidates, fresh.report.candidates);
    EXPECT_EQ(in_place.report.feasible, fresh.report.feasible);
    if (c.A.cwiseAbs().maxCoeff() < 1e-100) continue;  // (the oracles' products would underflow)
    if (in_place.polytope.is_full_dimensional()) expect_section(in_place, c.A, c.lo, c.hi, rng);
    if (in_place.polytope.is_full_dimensional() && c.A.cols() == 3) {
      const Polytope& P = in_place.polytope;
      testing::expect_closed_outward_mesh(P);
      const double scale = extent(P);
      for (Eigen::Index f = 0; f < P.H().rows(); ++f) {  // tight on 3 affinely independent vertices
        std::vector<Eigen::Vector3d> on;
        for (Eigen::Index v = 0; v < P.num_vertices(); ++v)
          if (std::abs(P.H().row(f).dot(P.vertices().col(v)) - P.d()(f)) <= 1e-9 * scale) on.push_back(P.vertices().col(v));
        ASSERT_GE(on.size(), 3u) << "facet " << f;
        double widest = 0;
        for (std::size_t j = 1; j < on.size(); ++j)
          for (std::size_t k = j + 1; k < on.size(); ++k) widest = std::max(widest, (on[j] - on[0]).cross(on[k] - on[0]).norm());
        EXPECT_GT(widest, 1e-9 * scale * scale) << "facet " << f << " is tight on collinear vertices only";
      }
    }
  }
}

TEST(Vepoli2, ExtremeScalesGiveTheScaledAnswer) {
  std::mt19937 rng(21);
  const Eigen::MatrixXd A = random_matrix(rng, 7, 3);
  const Eigen::VectorXd lo = -Eigen::VectorXd::LinSpaced(7, 1, 3), hi = Eigen::VectorXd::LinSpaced(7, 2, 4);
  const Vepoli2Result r = vepoli2(A, lo, hi);
  for (double s : {1e-9, 1e9}) {
    const Vepoli2Result rs = vepoli2(A, s * lo, s * hi);
    ASSERT_EQ(rs.polytope.num_vertices(), r.polytope.num_vertices());
    EXPECT_LE((rs.polytope.vertices() - s * r.polytope.vertices()).norm(),
              1e-12 * s * r.polytope.vertices().norm());
    const Vepoli2Result ra = vepoli2(s * A, lo, hi);
    ASSERT_EQ(ra.polytope.num_vertices(), r.polytope.num_vertices());
    EXPECT_LE((ra.polytope.vertices() - r.polytope.vertices() / s).norm(),
              1e-12 * r.polytope.vertices().norm() / s);
  }
}

TEST(Vepoli2, UnboundedEmptyAndBadInputAreReportedNamingTheArgument) {
  Eigen::MatrixXd A(4, 3);
  A << 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, -1, 0;  // rank 2: x3 is free
  const Eigen::Vector4d lo = -Eigen::Vector4d::Ones(), hi = Eigen::Vector4d::Ones();
  EXPECT_EQ(message_of<UnboundedSet>([&] { (void)vepoli2(A, lo, hi); }),
            "vepoli2: the set {x | b_min <= A x <= b_max} is unbounded: argument 'A' (4x3) has rank "
            "2 < 3, so x can grow without bound along its null space without changing b");
  EXPECT_THROW((void)vepoli2(A, lo, hi), UnboundedSet);
  EXPECT_THROW((void)vepoli2(Eigen::MatrixXd::Identity(2, 3), Eigen::Vector2d::Zero(),
                             Eigen::Vector2d::Ones()),
               UnboundedSet);  // n < m
  // empty: x1 >= 1 and x1 <= -1 through two rows
  Eigen::MatrixXd E(3, 2);
  E << 1, 0, -1, 0, 0, 1;
  EXPECT_EQ(message_of<EmptySet>([&] {
              (void)vepoli2(E, Eigen::Vector3d(1, 1, -1), Eigen::Vector3d(2, 2, 1));
            }),
            "vepoli2: the set {x | b_min <= A x <= b_max} is empty: no x satisfies all 3 limits at "
            "once (the box [b_min, b_max] misses the range of A)");
  EXPECT_THROW((void)vepoli2(E, Eigen::Vector3d(1, 1, -1), Eigen::Vector3d(2, 2, 1)), EmptySet);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Identity(3, 3);
  bad(0, 1) = INFINITY;
  EXPECT_EQ(message_of([&] { (void)vepoli2(bad, -Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones()); }),
            "vepoli2: argument 'A' has a non-finite entry inf at (0, 1), expected finite numbers");
  EXPECT_EQ(message_of([&] {
              (void)vepoli2(Eigen::MatrixXd::Identity(3, 3), -Eigen::Vector2d::Ones(), Eigen::Vector3d::Ones());
            }),
            "vepoli2: argument 'b_min' has size 2, expected 3 (the rows of A)");
  EXPECT_EQ(message_of([&] {
              (void)vepoli2(Eigen::MatrixXd::Identity(3, 3), Eigen::Vector3d(0, 2, 0), Eigen::Vector3d::Ones());
            }),
            "vepoli2: argument 'b_max' is 1 at index 1, below 'b_min' = 2; expected b_min <= b_max "
            "(limits are never swapped)");
  EXPECT_EQ(message_of([&] {
              (void)vepoli2(Eigen::MatrixXd(0, 3), Eigen::VectorXd(0), Eigen::VectorXd(0));
            }),
            "vepoli2: argument 'A' is 0x3, expected at least one row and one column");
  std::mt19937 rng(2);
  const Eigen::MatrixXd big = random_matrix(rng, 60, 6);
  Vepoli2Options o;
  o.max_candidates = 1000000;
  EXPECT_EQ(message_of([&] {
              (void)vepoli2(big, -Eigen::VectorXd::Ones(60), Eigen::VectorXd::Ones(60), o);
            }),
            "vepoli2: argument 'A' has 60 non-zero rows and 6 columns, giving C(60, 6)·2^6 = "
            "3204087040 candidate vertices, more than options.max_candidates = 1000000 (raise the "
            "limit, or use an approximation such as ICHM)");
}

}  // namespace
}  // namespace capkit
