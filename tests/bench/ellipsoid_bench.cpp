// The closed-form ellipsoids against a bare fixed-size computation of the same set, in one run.
// Target (issue 20): within 2× of the bare computation. The bare computation of a 3 × 7 velocity
// ellipsoid is S = J diag(q̇_max)² Jᵀ in fixed-size Eigen types and SelfAdjointEigenSolver's
// computeDirect (radii √λ, axes the eigenvectors): no checks, no accuracy repair, no allocation.
// capkit's velocity_ellipsoid checks its inputs, certifies computeDirect's axes on J diag(q̇_max)
// (W = Gᵀ J diag(q̇_max) with orthogonal rows: every radius to relative accuracy, not only the
// largest; one-sided Jacobi rotations where that fails, none on this arm) and returns an Ellipsoid,
// whose centre, axes and radii are one block inside the object up to dimension 6 (no allocation); the
// in-place overloads write into an existing Ellipsoid's block instead. Last measured (CPU-time
// medians of --benchmark_repetitions=5, load 2.3): bare 116 ns, velocity_ellipsoid 216 ns (1.86×),
// force_ellipsoid 225 ns (1.94×), in place 214 ns (1.84×) and 226 ns (1.95×); with the former three
// heap arrays the value functions read 241 and 252 ns (2.08×, 2.17×). docs/algorithms.md ("Against a
// bare fixed-size computation") has the history and callgrind's counts.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "capkit/capacity/metrics/robot_metrics.hpp"

namespace {

namespace robot = capkit::metrics::robot;

struct Arm {
  Eigen::Matrix<double, 3, 7> J;
  Eigen::Matrix<double, 7, 1> dq_max, t_max;
};

// A Panda-sized Jacobian (entries within ±0.6 m) and its limits, seeded.
Arm arm() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  Arm a;
  for (Eigen::Index i = 0; i < a.J.size(); ++i) a.J(i) = u(rng);
  a.dq_max << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61;
  a.t_max << 87, 87, 87, 87, 12, 12, 12;
  return a;
}

void BM_VelocityEllipsoidBare(benchmark::State& state) {
  const Arm a = arm();
  for (auto _ : state) {
    benchmark::DoNotOptimize(a.J.data());
    const Eigen::Matrix<double, 3, 7> JD = a.J * a.dq_max.asDiagonal();
    const Eigen::Matrix3d S = JD * JD.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(S);
    const Eigen::Vector3d radii = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    benchmark::DoNotOptimize(radii.data());
    benchmark::DoNotOptimize(eigen.eigenvectors().data());
  }
}
BENCHMARK(BM_VelocityEllipsoidBare);

/// Times metric(J, dq_max, t_max) on the arm's dynamic-size matrices, as the library takes them.
template <typename Metric>
void time_on_arm(benchmark::State& state, Metric metric) {
  const Arm a = arm();
  const Eigen::MatrixXd J = a.J;
  const Eigen::VectorXd dq_max = a.dq_max, t_max = a.t_max;
  for (auto _ : state) benchmark::DoNotOptimize(metric(J, dq_max, t_max));
}

void BM_VelocityEllipsoid(benchmark::State& state) {
  time_on_arm(state, [](const auto& J, const auto& dq_max, const auto&) { return robot::velocity_ellipsoid(J, dq_max); });
}
BENCHMARK(BM_VelocityEllipsoid);

void BM_ForceEllipsoid(benchmark::State& state) {
  time_on_arm(state, [](const auto& J, const auto&, const auto& t_max) { return robot::force_ellipsoid(J, t_max); });
}
BENCHMARK(BM_ForceEllipsoid);

/// Times metric(J, dq_max, t_max, out) writing into one Ellipsoid, as a loop over frames does (the
/// tracker): no allocation.
template <typename Metric>
void time_in_place(benchmark::State& state, Metric metric) {
  const Arm a = arm();
  const Eigen::MatrixXd J = a.J;
  const Eigen::VectorXd dq_max = a.dq_max, t_max = a.t_max;
  capkit::Ellipsoid out = robot::velocity_ellipsoid(J, dq_max);
  for (auto _ : state) {
    metric(J, dq_max, t_max, out);
    benchmark::DoNotOptimize(out.radii().data());
    benchmark::ClobberMemory();
  }
}

void BM_VelocityEllipsoidInPlace(benchmark::State& state) {
  time_in_place(state, [](const auto& J, const auto& dq_max, const auto&, auto& out) {
    robot::velocity_ellipsoid(J, dq_max, out);
  });
}
BENCHMARK(BM_VelocityEllipsoidInPlace);

void BM_ForceEllipsoidInPlace(benchmark::State& state) {
  time_in_place(state, [](const auto& J, const auto&, const auto& t_max, auto& out) {
    robot::force_ellipsoid(J, t_max, out);
  });
}
BENCHMARK(BM_ForceEllipsoidInPlace);

}  // namespace

BENCHMARK_MAIN();
