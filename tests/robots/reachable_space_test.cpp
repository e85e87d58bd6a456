// The non-linear reachable space: exact on a Cartesian (linear) robot, on the circle for a pendulum,
// first-order equal to the linearisation for a short horizon on the Panda; sampling counts,
// determinism and every error message.
#include "capkit/robots/nonlinear_reachable_space.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "capkit/capacity/geometry/volume.hpp"
#include "capkit/robots/urdf.hpp"
#include "shared_data.hpp"
#include "error_message.hpp"

namespace capkit::robots {
namespace {

using Eigen::VectorXd;

const std::string kInertia = R"(<inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>)";

std::string link(const std::string& name) {
  return "<link name=\"" + name + "\"><inertial><mass value=\"1\"/>" + kInertia + "</inertial></link>";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& axis, const std::string& limit) {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><axis xyz=\"" + axis + "\"/>" + limit + "</joint>";
}

Robot cartesian() {
  return parse_urdf(
      "<robot name=\"xyz\"><link name=\"base\"/>" + link("x") + link("y") + link("z") +
      joint("jx", "prismatic", "base", "x", "1 0 0",
            R"(<limit lower="-0.1" upper="0.1" velocity="1" effort="1"/>)") +
      joint("jy", "prismatic", "x", "y", "0 1 0",
            R"(<limit lower="-1" upper="1" velocity="1" effort="1"/>)") +
      joint("jz", "prismatic", "y", "z", "0 0 1",
            R"(<limit lower="-1" upper="1" velocity="1" effort="1"/>)") +
      "</robot>");
}

using capkit::testing::expect_message;

TEST(NonlinearReachableSpace, CartesianRobotGivesTheExactBox) {
  // x = q: the reachable set is the joint box itself, [−0.1, 0.1] (position limit) × [−0.2, 0.2]²
  // (velocity 1 m/s over 0.2 s).
  NonlinearReachableOptions options;
  options.face_dim = 0;
  const NonlinearReachableSpace r = nonlinear_reachable_space(cartesian(), VectorXd::Zero(3), options);
  EXPECT_EQ(r.points.cols(), 8);
  EXPECT_EQ(r.polytope.num_vertices(), 8);
  EXPECT_NEAR(volume(r.polytope), 0.2 * 0.4 * 0.4, 1e-12);
  EXPECT_NEAR(r.q_upper(0), 0.1, 1e-15);
  EXPECT_NEAR(r.q_lower(1), -0.2, 1e-15);
  EXPECT_NEAR(support(r.polytope, Eigen::Vector3d(1, 1, 1)), 0.5, 1e-12);
}

TEST(NonlinearReachableSpace, PendulumSamplesTheArc) {
  // One pin about z, tool 1 m along x: angles q0 ± 1 rad/s · 0.5 s, on the unit circle.
  UrdfChainOptions chain;
  chain.tool_offset = Eigen::Vector3d(1, 0, 0);
  const Robot pendulum = parse_urdf(
      "<robot name=\"p\"><link name=\"base\"/>" + link("arm") +
          joint("j", "revolute", "base", "arm", "0 0 1",
                R"(<limit lower="-3" upper="3" velocity="1" effort="1"/>)") +
          "</robot>",
      chain);
  NonlinearReachableOptions options;
  options.horizon = 0.5;
  options.samples_per_dim = 11;
  const NonlinearReachableSpace r = nonlinear_reachable_space(pendulum, VectorXd::Zero(1), options);
  ASSERT_EQ(r.points.cols(), 11);  // 2 ends + 9 interior grid points
  for (Eigen::Index j = 0; j < r.points.cols(); ++j) {
    EXPECT_NEAR(r.points.col(j).head<2>().norm(), 1, 1e-12);
    EXPECT_NEAR(r.points(2, j), 0, 1e-12);
  }
  EXPECT_EQ(r.polytope.affine_dim(), 2);  // flat: the plane z = 0
  EXPECT_NEAR(support(r.polytope, Eigen::Vector3d(1, 0, 0)), 1, 1e-12);
  EXPECT_NEAR(support(r.polytope, Eigen::Vector3d(0, 1, 0)), std::sin(0.5), 1e-12);
  EXPECT_NEAR(support(r.polytope, Eigen::Vector3d(-1, 0, 0)), -std::cos(0.5), 1e-12);
}

TEST(NonlinearReachableSpace, ShortHorizonMatchesTheLinearisationOnPanda) {
  const Robot panda = load_urdf(capkit::testing::source_dir() / "data/robots/panda.urdf");
  VectorXd q0(7);
  q0 << 0.1, -0.7, 0.2, -2.2, 0.1, 1.6, 0.7;
  NonlinearReachableOptions options;
  options.horizon = 1e-4;
  options.samples_per_dim = 4;
  options.random_samples = 10;
  const NonlinearReachableSpace r = nonlinear_reachable_space(panda, q0, options);
  EXPECT_EQ(r.points.cols(), 128 + 7 * 64 * 2 + 10);
  const multibody::Evaluation e = panda.evaluate(q0);
  // Every sample is x(q) for q in the box; compare with x0 + J Δq, Δq ≤ 2.61e-4 rad: second order.
  const VectorXd half = 0.5 * (r.q_upper - r.q_lower), mid = 0.5 * (r.q_upper + r.q_lower);
  EXPECT_TRUE(((mid - q0).array().abs() < 1e-15).all());
  EXPECT_TRUE(half.isApprox(panda.limits().dq_max * 1e-4, 1e-12));
  // The box's image under the linearisation: support along c is cᵀx0 + Σ|cᵀJ_i| half_i; the hull of
  // the samples must agree to second order (≈ 1e-6 m here) in random directions.
  for (int t = 0; t < 20; ++t) {
    const Eigen::Vector3d c = Eigen::Vector3d::Random().normalized();
    const double linear = c.dot(e.position) + ((c.transpose() * e.J).array().abs() * half.transpose().array()).sum();
    EXPECT_NEAR(support(r.polytope, c), linear, 5e-6) << t;
  }
  // Deterministic: the same seed gives the same samples, another seed others.
  EXPECT_EQ(nonlinear_reachable_space(panda, q0, options).points, r.points);
  options.seed = 2;
  EXPECT_NE(nonlinear_reachable_space(panda, q0, options).points, r.points);
}

TEST(NonlinearReachableSpace, ArgumentsAreChecked) {
  const Robot robot = cartesian();
  const VectorXd q0 = VectorXd::Zero(3);
  VectorXd outside = q0;
  outside(0) = 0.2;
  expect_message([&] { (void)nonlinear_reachable_space(robot, outside); },
                 "nonlinear_reachable_space: q0 = 0.2 at joint 'jx' is outside its position limits [-0.1, 0.1]");
  EXPECT_THROW((void)nonlinear_reachable_space(robot, outside), EmptySet);
  expect_message([&] { (void)nonlinear_reachable_space(robot, VectorXd::Zero(2)); },
                 "nonlinear_reachable_space: argument 'q0' has size 2, expected 3");
  NonlinearReachableOptions o;
  o.horizon = 0;
  expect_message([&] { (void)nonlinear_reachable_space(robot, q0, o); },
                 "nonlinear_reachable_space: argument 'options.horizon' is 0, expected a finite number > 0");
  o = {};
  o.face_dim = 4;
  expect_message([&] { (void)nonlinear_reachable_space(robot, q0, o); },
                 "argument 'options.face_dim' is 4, expected 0 to 3");
  o = {};
  o.samples_per_dim = 1;
  expect_message([&] { (void)nonlinear_reachable_space(robot, q0, o); },
                 "argument 'options.samples_per_dim' is 1, expected >= 2");
  o = {};
  o.random_samples = -1;
  expect_message([&] { (void)nonlinear_reachable_space(robot, q0, o); },
                 "argument 'options.random_samples' is -1, expected >= 0");
  o = {};
  o.face_dim = 3;
  o.samples_per_dim = 200;
  expect_message([&] { (void)nonlinear_reachable_space(robot, q0, o); },
                 "argument 'options' asks for 8000000 samples (n = 3, face_dim = 3, samples_per_dim = "
                 "200), more than options.max_samples = 2000000");
  const Robot spinning = parse_urdf("<robot name=\"c\"><link name=\"base\"/>" + link("a") +
                                    joint("c", "continuous", "base", "a", "1 0 0", "") + "</robot>");
  expect_message([&] { (void)nonlinear_reachable_space(spinning, VectorXd::Zero(1)); },
                 "nonlinear_reachable_space: argument 'robot' has no finite velocity limit for joint 'c'");
}

}  // namespace
}  // namespace capkit::robots
