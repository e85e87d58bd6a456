// A muscle through a torus (OpenSim's WrapTorus) at model level: the torus gradients are not unit
// vectors (the contact point moves with the path), so the reaction on the torus's body must use them;
// the moment arms equal central finite differences of l(q).
#include "capkit/musculoskeletal/evaluator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "evaluator_test_util.hpp"

namespace cm = capkit::musculoskeletal;

namespace {

// test_arm with a torus at the elbow on the forearm (axis along the forearm, tube 10 mm around a
// 25 mm circle, turned off the coordinate axes) and a muscle from the upper arm through it to the
// forearm.
cm::Model torus_arm(cm::WrapQuadrant quadrant) {
  cm::Model m = capkit::testing::test_arm();
  cm::WrapObject t;
  t.name = "elbow_torus";
  t.body = "fore";
  t.surface = cm::WrapSurface::torus(0.01, 0.025, quadrant);
  t.pose.linear() = (Eigen::AngleAxisd(-1.5, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))
                        .toRotationMatrix();
  t.pose.translation() = Eigen::Vector3d(0.004, -0.03, 0.002);
  m.wrap_surfaces.push_back(t);
  m.muscles.push_back(capkit::testing::wrapping_muscle(
      "through_torus", 300, 0.1, 0.1, "upper", Eigen::Vector3d(0.03, -0.18, 0.01), "fore",
      Eigen::Vector3d(0.03, -0.12, -0.005), "elbow_torus"));
  return m;
}

TEST(EvaluatorTorus, MomentArmsMatchFiniteDifferencesOfLengths) {
  for (const cm::WrapQuadrant quadrant : {cm::WrapQuadrant::all, cm::WrapQuadrant::positive_x}) {
    const cm::Model model = torus_arm(quadrant);
    cm::Model straight_model = model;
    straight_model.muscles.back().wraps.clear();
    const cm::Evaluator e(model), straight(straight_model);
    const Eigen::Index k = static_cast<Eigen::Index>(model.muscles.size()) - 1;
    cm::Workspace w(e);
    int wrapped = 0;
    for (const Eigen::VectorXd& q : capkit::testing::random_postures(e, 40, 5)) {
      const cm::Evaluation ev = cm::evaluate(e, w, q, {"hand_point"});
      const Eigen::RowVectorXd D = capkit::testing::central_difference(
          [&](const Eigen::VectorXd& x) { return cm::muscle_lengths(e, x); }, q, 1e-6).row(k);
      EXPECT_LT((ev.L.row(k) - D).norm(), 1e-6 * std::max(1e-12, D.norm()))
          << cm::to_string(quadrant) << " at q = " << q.transpose() << "\nL  = " << ev.L.row(k) << "\nFD = " << D;
      if (ev.l(k) > cm::muscle_lengths(straight, q)(k) + 1e-9) ++wrapped;
    }
    EXPECT_GT(wrapped, 10) << cm::to_string(quadrant);
  }
}

}  // namespace
