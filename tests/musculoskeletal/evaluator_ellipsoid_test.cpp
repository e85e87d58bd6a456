// A muscle wrapping an ellipsoid, at model level: its length is continuous along fine posture
// sweeps (no branch jumps: each step agrees with the trapezoid rule of the analytic moment arms),
// it covers wrapped and lifted-off postures, and its moment arms equal central finite differences
// of l(q).
#include "capkit/musculoskeletal/evaluator.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "capkit/musculoskeletal/model_yaml.hpp"
#include "evaluator_test_util.hpp"
#include "shared_data.hpp"

namespace cm = capkit::musculoskeletal;

namespace {

// test_arm with one more muscle, from the ground over the humeral-head ellipsoid (radii 0.035,
// 0.02, 0.025 on the upper arm) down to the upper arm. The head is rotated off the coordinate
// axes so that the path meets the ellipsoid's three radii in general position.
cm::Model ellipsoid_arm(cm::WrapQuadrant quadrant) {
  cm::Model m = capkit::testing::test_arm();
  for (cm::WrapObject& o : m.wrap_surfaces)
    if (o.name == "head_ellipsoid") {
      o.surface = cm::WrapSurface::ellipsoid(o.surface.radii(), quadrant);
      o.pose.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
    }
  m.muscles.push_back(capkit::testing::wrapping_muscle(
      "over_head", 500, 0.1, 0.08, "ground", Eigen::Vector3d(0.0, 0.07, 0.035), "upper",
      Eigen::Vector3d(0.03, -0.09, -0.01), "head_ellipsoid"));
  return m;
}

// The arm, its evaluator, the wrapping muscle's index, and the evaluator of the same arm with
// that muscle straight (no wrap): where the wrapped length exceeds the straight one, it wraps.
cm::Model without_wrap(cm::Model m) {
  m.muscles.back().wraps.clear();
  return m;
}
struct EllipsoidArm {
  explicit EllipsoidArm(cm::WrapQuadrant quadrant)
      : model(ellipsoid_arm(quadrant)), e(model), straight(without_wrap(model)),
        k(static_cast<Eigen::Index>(model.muscles.size()) - 1) {}
  cm::Model model;
  cm::Evaluator e;
  cm::Evaluator straight;
  Eigen::Index k;
};

using capkit::testing::random_postures;

}  // namespace

// Sweeps q(t) = a + t (b − a) in 2000 steps between random postures. Over a step h the length
// change must match the trapezoid rule of the analytic derivative: |Δl − h (l'(t) + l'(t+h))/2|
// ≤ 1e-6 m + h |l'(t+h) − l'(t)| (the smooth error is ~|l''| h³/12 ≈ 1e-10 m; the second term
// allows a kink, where the shortest of two geodesics changes; a jump between geodesic branches of
// more than a micrometre fails), and |Δl| ≤ 2 h max|l'| (Lipschitz). Quadrant "all": with a side
// constraint the length jumps where the allowed side switches (documented in wrapping.hpp).
TEST(EvaluatorEllipsoid, LengthsAreContinuousAlongPostureSweeps) {
  const cm::WrapQuadrant quadrant = cm::WrapQuadrant::all;
  const EllipsoidArm arm(quadrant);
  const cm::Evaluator& e = arm.e;
  const cm::Evaluator& e_straight = arm.straight;
  const Eigen::Index k = arm.k;
  cm::Workspace w(e), w_straight(e_straight);
  const std::vector<Eigen::VectorXd> ends = random_postures(e, 12, 31);
  int wrapped = 0, lifted = 0, steps = 0, kinks = 0;
  double worst = 0.0;
  for (std::size_t s = 0; s + 1 < ends.size(); s += 2) {
    const Eigen::VectorXd& a = ends[s];
    const Eigen::VectorXd d = ends[s + 1] - a;
    constexpr int n = 2000;
    const double h = 1.0 / n;
    cm::Evaluation prev = cm::evaluate(e, w, a, {"hand_point"});
    for (int i = 1; i <= n; ++i) {
      const Eigen::VectorXd q = a + (i * h) * d;
      const cm::Evaluation ev = cm::evaluate(e, w, q, {"hand_point"});
      const double slope_prev = prev.L.row(k).dot(d), slope = ev.L.row(k).dot(d);
      const double dl = ev.l(k) - prev.l(k);
      const double defect = std::abs(dl - 0.5 * h * (slope_prev + slope));
      worst = std::max(worst, defect);
      if (defect > 1e-6) ++kinks;
      EXPECT_LE(defect, 1e-6 + h * std::abs(slope - slope_prev))
          << "quadrant " << cm::to_string(quadrant) << ", step " << i << " of sweep " << s / 2 << ": l "
          << prev.l(k) << " -> " << ev.l(k) << ", slopes " << slope_prev << ", " << slope;
      EXPECT_LE(std::abs(dl), 2.0 * h * std::max(std::abs(slope_prev), std::abs(slope)) + 1e-12);
      const double l_straight = cm::evaluate(e_straight, w_straight, q, {"hand_point"}).l(k);
      (ev.l(k) > l_straight + 1e-9 ? wrapped : lifted) += 1;
      ++steps;
      prev = ev;
    }
  }
  // The sweeps cross between wrapped and lifted-off postures, both well represented.
  EXPECT_GT(wrapped, steps / 10) << cm::to_string(quadrant);
  EXPECT_GT(lifted, steps / 10) << cm::to_string(quadrant);
  EXPECT_LT(kinks, 10);  // kinks are isolated (a kink costs one step)
  RecordProperty("worst_trapezoid_defect", std::to_string(worst));
}

TEST(EvaluatorEllipsoid, MomentArmsMatchFiniteDifferencesOfLengths) {
  for (const cm::WrapQuadrant quadrant : {cm::WrapQuadrant::all, cm::WrapQuadrant::positive_x}) {
    const EllipsoidArm arm(quadrant);
    const cm::Evaluator& e = arm.e;
    const cm::Evaluator& e_straight = arm.straight;
    const Eigen::Index k = arm.k;
    cm::Workspace w(e);
    int wrapped = 0;
    for (const Eigen::VectorXd& q : random_postures(e, 40, 8)) {
      const cm::Evaluation ev = cm::evaluate(e, w, q, {"hand_point"});
      const Eigen::RowVectorXd D = capkit::testing::central_difference(
          [&](const Eigen::VectorXd& x) { return cm::muscle_lengths(e, x); }, q, 1e-6).row(k);
      EXPECT_LT((ev.L.row(k) - D).norm(), 1e-6 * std::max(1e-12, D.norm()))
          << cm::to_string(quadrant) << " at q = " << q.transpose() << "\nL  = " << ev.L.row(k) << "\nFD = " << D;
      EXPECT_EQ(ev.N.col(k), -ev.L.row(k).transpose());
      if (ev.l(k) > cm::muscle_lengths(e_straight, q)(k) + 1e-9) ++wrapped;
    }
    EXPECT_GT(wrapped, 5) << cm::to_string(quadrant);
  }
}

TEST(EvaluatorEllipsoid, ParallelEvaluationEqualsSerialBitForBit) {
  const cm::Evaluator e(ellipsoid_arm(cm::WrapQuadrant::all));
  capkit::testing::expect_parallel_equals_serial(e, random_postures(e, 32, 41), 3, "hand_point");
}
