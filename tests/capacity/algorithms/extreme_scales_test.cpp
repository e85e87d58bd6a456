// Scale invariance at the ends of the doubles' range: the hull factories, HPSM, VEPOLI² and ICHM give
// the set of the unit-scale problem multiplied by the scale (squares and products of inputs near
// 1e±300 would under- or overflow; the algorithms work at unit scale and scale back).
#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/algorithms/vepoli2.hpp"
#include "capkit/capacity/geometry/polytope.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "random_matrix.hpp"

namespace capkit {
namespace {

using capkit::testing::random_matrix;

constexpr double kScales[] = {1e-300, 1e-150, 1e-30, 1e30, 1e150, 1e300};

// The vertices of P / s equal those of `unit` (same order: every algorithm is deterministic and
// works on the same unit-scale numbers), and so do the normals and offsets / s.
void expect_scaled(const Polytope& P, const Polytope& unit, double s) {
  ASSERT_EQ(P.num_vertices(), unit.num_vertices()) << "scale " << s;
  ASSERT_EQ(P.H().rows(), unit.H().rows()) << "scale " << s;
  const double size = unit.vertices().cwiseAbs().maxCoeff();
  EXPECT_LE((P.vertices() / s - unit.vertices()).cwiseAbs().maxCoeff(), 1e-12 * size) << "scale " << s;
  EXPECT_LE((P.H() - unit.H()).cwiseAbs().maxCoeff(), 1e-12) << "scale " << s;
  EXPECT_LE((P.d() / s - unit.d()).cwiseAbs().maxCoeff(), 1e-12 * size) << "scale " << s;
  EXPECT_EQ(P.faces(), unit.faces()) << "scale " << s;
}

TEST(ExtremeScales, HullFactories) {
  std::mt19937 rng(61);
  const Eigen::MatrixXd points = random_matrix(rng, 3, 30);
  const Polytope unit = Polytope::from_vertices(points);
  const Polytope unit_h = Polytope::from_halfspaces(unit.H(), unit.d());
  for (const double s : kScales) {
    expect_scaled(Polytope::from_vertices(points * s), unit, s);
    expect_scaled(Polytope::from_halfspaces(unit.H(), unit.d() * s), unit_h, s);
  }
}

TEST(ExtremeScales, HpsmAndVepoli2) {
  std::mt19937 rng(62);
  const Eigen::MatrixXd B = random_matrix(rng, 3, 7);
  const Eigen::VectorXd lo = -Eigen::VectorXd::LinSpaced(7, 1, 3), hi = Eigen::VectorXd::LinSpaced(7, 0.5, 2);
  const ZonotopeResult zonotope = hpsm(B, lo, hi);
  const Vepoli2Result section = vepoli2(B.transpose(), lo, hi);
  for (const double s : kScales) {
    // the limits scaled, and the matrix scaled (with the limits scaled back to keep the set)
    const ZonotopeResult z = hpsm(B, lo * s, hi * s);
    expect_scaled(z.polytope, zonotope.polytope, s);
    EXPECT_LE((z.inputs / s - zonotope.inputs).cwiseAbs().maxCoeff(), 1e-12 * 3);
    expect_scaled(hpsm(B * s, lo, hi).polytope, zonotope.polytope, s);
    const Vepoli2Result v = vepoli2(B.transpose(), lo * s, hi * s);
    expect_scaled(v.polytope, section.polytope, s);
    EXPECT_LE((v.inputs / s - section.inputs).cwiseAbs().maxCoeff(), 1e-12 * 3);
    expect_scaled(vepoli2(B.transpose() * s, lo, hi).polytope, section.polytope, 1 / s);
  }
}

TEST(ExtremeScales, Ichm) {
  // a human-like force set {f | Jᵀ f = N F, 0 <= F <= F_max}: A = Jᵀ, B = N, limits and tolerance
  // scaled together
  std::mt19937 rng(63);
  IchmProblem p;
  p.A = random_matrix(rng, 4, 3);
  p.B = random_matrix(rng, 4, 10);
  p.y_min = Eigen::VectorXd::Zero(10);
  p.y_max = Eigen::VectorXd::LinSpaced(10, 50, 300);
  IchmOptions options;
  options.tolerance = 1.0;
  const IchmResult unit = ichm(p, options);
  for (const double s : kScales) {
    IchmProblem q = p;
    q.y_max *= s;
    IchmOptions o = options;
    o.tolerance *= s;
    const IchmResult r = ichm(q, o);
    expect_scaled(r.polytope, unit.polytope, s);
    EXPECT_EQ(r.report.lp_count, unit.report.lp_count) << s;
    EXPECT_NEAR(r.report.tolerance_reached / s, unit.report.tolerance_reached, 1e-12 * 300) << s;
    EXPECT_EQ(r.report.tolerance_requested, o.tolerance) << s;
  }
}

}  // namespace
}  // namespace capkit
