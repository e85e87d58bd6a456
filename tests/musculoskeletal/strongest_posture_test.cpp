// The strongest and weakest postures for a hand force along a direction: h(q) and its gradient by
// the LP's multipliers against central differences of h; on the planar arm the search beats a
// dense grid of h over the ranges (and a finer grid around its answer does not beat it); on the
// 7-DOF arm, with the forearm and wrist fixed, it beats a grid over the shoulder and the elbow and
// keeps the fixed coordinates; the same answer every run; bad input named.
#include "capkit/musculoskeletal/strongest_posture.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "capkit/capacity/errors.hpp"
#include "capkit/musculoskeletal/model_file.hpp"
#include "error_message.hpp"
#include "shared_data.hpp"

namespace capkit::musculoskeletal {
namespace {

Evaluator model(const char* file) { return Evaluator(load_model(capkit::testing::source_dir() / "data/models" / file)); }

// h where it is finite and σ_min ≥ margin (the search's feasible set), else NaN.
double admissible(const Evaluator& e, const Eigen::VectorXd& q, const char* frame, const Eigen::Vector3d& u,
                  double margin) {
  const HandForceAlong h = hand_force_along(e, q, {frame}, u);
  if (!h.feasible || !h.bounded || h.smallest_singular_value < margin) return std::nan("");
  return h.force;
}

TEST(StrongestPosture, TheGradientByMultipliersIsTheForcesDifferences) {
  const Evaluator e = model("upper_limb_7dof.yaml");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int compared = 0;
  for (int k = 0; k < 12; ++k) {
    Eigen::VectorXd q(e.dof());
    for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = e.q_min()(i) + (0.1 + 0.8 * uniform(rng)) * (e.q_max()(i) - e.q_min()(i));
    const Eigen::Vector3d u = Eigen::Vector3d(uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5).normalized();
    const HandForceAlong h = hand_force_along(e, q, {"hand_point"}, u);
    if (!h.feasible || !h.bounded) continue;
    const Eigen::VectorXd g = hand_force_gradient(e, q, {"hand_point"}, u);
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const double step = 1e-5;
      Eigen::VectorXd a = q, b = q;
      a(i) += step, b(i) -= step;
      const double fa = hand_force_along(e, a, {"hand_point"}, u).force, fb = hand_force_along(e, b, {"hand_point"}, u).force;
      const double forward = (fa - h.force) / step, backward = (h.force - fb) / step;
      if (std::abs(forward - backward) > 1e-3 * (1 + std::abs(forward))) continue;  // a kink: the basis changes
      EXPECT_NEAR(g(i), (fa - fb) / (2 * step), 1e-4 * (1 + std::abs(g(i)))) << "posture " << k << ", coordinate " << i;
      ++compared;
    }
  }
  EXPECT_GT(compared, 40);
}

TEST(StrongestPosture, ThePlanarArmBeatsADenseGridAndAFinerOneAroundItsAnswer) {
  const Evaluator e = model("planar_arm.yaml");
  const Eigen::Vector3d u(1, 0, 0);
  StrongestPostureOptions options;
  for (const bool weakest : {false, true}) {
    options.weakest = weakest;
    const StrongestPosture s = strongest_posture(e, {"hand"}, u, options);
    ASSERT_FALSE(s.optima.empty());
    const PostureOptimum& best = s.best();
    EXPECT_GE(best.force.smallest_singular_value, options.singularity_margin - 1e-6);
    const double sign = weakest ? -1.0 : 1.0;
    const double found = sign * best.force.force;
    const auto beaten_by = [&](Eigen::Vector2d from, Eigen::Vector2d to, int count) {
      double best_grid = -std::numeric_limits<double>::infinity();
      from = from.cwiseMax(e.q_min()), to = to.cwiseMin(e.q_max());
      for (int i = 0; i < count; ++i)
        for (int j = 0; j < count; ++j) {
          const Eigen::Vector2d q(from(0) + (to(0) - from(0)) * i / (count - 1), from(1) + (to(1) - from(1)) * j / (count - 1));
          const double h = admissible(e, q, "hand", u, options.singularity_margin);
          if (std::isfinite(h)) best_grid = std::max(best_grid, sign * h);
        }
      return best_grid;
    };
    const double grid = beaten_by(e.q_min(), e.q_max(), 80);
    EXPECT_GE(found, grid - 1e-6 * std::abs(grid)) << (weakest ? "weakest" : "strongest") << ": grid " << sign * grid;
    const Eigen::Vector2d around = best.q;
    const double finer = beaten_by(around.array() - 0.02, around.array() + 0.02, 41);
    EXPECT_LE(finer, found + 1e-4 * std::abs(found) + 1e-6) << (weakest ? "weakest" : "strongest");
    EXPECT_EQ(s.best().q, strongest_posture(e, {"hand"}, u, options).best().q);  // the same every run
  }
}

TEST(StrongestPosture, TheSevenDofArmWithItsForearmFixedBeatsAGridAndKeepsTheFixedCoordinates) {
  const Evaluator e = model("upper_limb_7dof.yaml");
  const Eigen::Vector3d u(1, 0, 0);  // push forward
  StrongestPostureOptions options;
  options.fixed = {{"elv_angle", 1.0472}, {"pro_sup", 0.0}, {"wrist_flex", 0.0}, {"wrist_dev", 0.0}};
  options.starts = 4;
  const StrongestPosture s = strongest_posture(e, {"hand_point"}, u, options);
  const PostureOptimum& best = s.best();
  const std::vector<std::string>& names = e.coordinate_names();
  for (Eigen::Index i = 0; i < best.q.size(); ++i) {
    const auto it = options.fixed.find(names[static_cast<std::size_t>(i)]);
    if (it != options.fixed.end()) {
      EXPECT_EQ(best.q(i), it->second) << it->first;
    }
  }
  EXPECT_FALSE(best.active_muscles.empty());
  EXPECT_LT(best.force.force, 2000.0);
  double grid = -std::numeric_limits<double>::infinity();
  const int count = 14;
  Eigen::VectorXd q = best.q;
  for (int a = 0; a < count; ++a)
    for (int b = 0; b < count; ++b)
      for (int c = 0; c < count; ++c) {
        q(1) = e.q_min()(1) + (e.q_max()(1) - e.q_min()(1)) * a / (count - 1);
        q(2) = e.q_min()(2) + (e.q_max()(2) - e.q_min()(2)) * b / (count - 1);
        q(3) = e.q_min()(3) + (e.q_max()(3) - e.q_min()(3)) * c / (count - 1);
        const double h = admissible(e, q, "hand_point", u, options.singularity_margin);
        if (std::isfinite(h)) grid = std::max(grid, h);
      }
  EXPECT_GE(best.force.force, grid - 1e-6 * grid) << "grid " << grid;
}

TEST(StrongestPosture, BadInputIsNamed) {
  const Evaluator e = model("planar_arm.yaml");
  using capkit::testing::expect_message;
  expect_message<InvalidArgument>([&] { (void)strongest_posture(e, {"hand"}, Eigen::Vector3d::Zero()); },
                                  "strongest_posture: argument 'direction' is zero");
  StrongestPostureOptions o;
  o.fixed = {{"knee", 0.0}};
  expect_message<InvalidArgument>([&] { (void)strongest_posture(e, {"hand"}, Eigen::Vector3d::UnitX(), o); },
                                  "strongest_posture: argument 'options.fixed' is 'knee', expected an independent "
                                  "coordinate of model 'planar_arm' (shoulder_flexion, elbow_flexion)");
  o = {};
  o.bounds = {{"elbow_flexion", {1.0, 0.5}}};
  expect_message<InvalidArgument>([&] { (void)strongest_posture(e, {"hand"}, Eigen::Vector3d::UnitX(), o); },
                                  "expected min <= max");
  o = {};
  o.fixed = {{"elbow_flexion", 4.0}};
  expect_message<InvalidArgument>([&] { (void)strongest_posture(e, {"hand"}, Eigen::Vector3d::UnitX(), o); },
                                  "gives elbow_flexion = 4, outside its range");
  o = {};
  o.starts = 0;
  expect_message<InvalidArgument>([&] { (void)strongest_posture(e, {"hand"}, Eigen::Vector3d::UnitX(), o); },
                                  "argument 'options.starts' is 0");
  o = {};
  o.start = Eigen::VectorXd::Zero(3);
  expect_message<InvalidArgument>([&] { (void)strongest_posture(e, {"hand"}, Eigen::Vector3d::UnitX(), o); },
                                  "argument 'options.start' has size 3");
}

}  // namespace
}  // namespace capkit::musculoskeletal
