// Geometry core at the 3-D sizes of ../shared/bench-cases (8 to 3000 vertices): random polytopes
// whose vertices lie on the unit sphere (every point extreme), fixed seeds.
#include "capkit/capacity/geometry/hausdorff_distance.hpp"
#include "capkit/capacity/geometry/intersection.hpp"
#include "capkit/capacity/geometry/minkowski_sum.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/capacity/geometry/volume.hpp"

#include <benchmark/benchmark.h>

#include <random>

namespace {

Eigen::MatrixXd sphere_points(Eigen::Index n, unsigned seed, double radius = 1.0,
                              const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd P(3, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::Vector3d v(g(rng), g(rng), g(rng));
    P.col(j) = centre + radius * v.normalized();
  }
  return P;
}

void VerticesToHalfspaces(benchmark::State& state) {
  const Eigen::MatrixXd points = sphere_points(state.range(0), 1);
  for (auto _ : state) benchmark::DoNotOptimize(capkit::Polytope::from_vertices(points));
  const capkit::Polytope P = capkit::Polytope::from_vertices(points);
  state.counters["facets"] = static_cast<double>(P.H().rows());
}

void HalfspacesToVertices(benchmark::State& state) {
  const capkit::Polytope P = capkit::Polytope::from_vertices(sphere_points(state.range(0), 2));
  for (auto _ : state) benchmark::DoNotOptimize(capkit::Polytope::from_halfspaces(P.H(), P.d()));
  state.counters["facets"] = static_cast<double>(P.H().rows());
}

void MinkowskiSum(benchmark::State& state) {
  const capkit::Polytope P = capkit::Polytope::from_vertices(sphere_points(state.range(0), 3));
  const capkit::Polytope Q = capkit::Polytope::from_vertices(sphere_points(state.range(1), 4, 0.5));
  for (auto _ : state) benchmark::DoNotOptimize(capkit::minkowski_sum(P, Q));
  state.counters["vertices"] = static_cast<double>(capkit::minkowski_sum(P, Q).num_vertices());
}

void Intersection(benchmark::State& state) {
  const capkit::Polytope P = capkit::Polytope::from_vertices(sphere_points(state.range(0), 5));
  const capkit::Polytope Q =
      capkit::Polytope::from_vertices(sphere_points(state.range(1), 6, 1.0, Eigen::Vector3d(0.5, 0.2, 0)));
  for (auto _ : state) benchmark::DoNotOptimize(capkit::intersection(P, Q));
  state.counters["vertices"] = static_cast<double>(capkit::intersection(P, Q).num_vertices());
}

void HausdorffDistance(benchmark::State& state) {
  const capkit::Polytope P = capkit::Polytope::from_vertices(sphere_points(state.range(0), 7));
  const capkit::Polytope Q =
      capkit::Polytope::from_vertices(sphere_points(state.range(0), 8, 1.05, Eigen::Vector3d(0.01, 0, 0)));
  for (auto _ : state) benchmark::DoNotOptimize(capkit::hausdorff_distance(P, Q));
}

void Volume(benchmark::State& state) {
  const capkit::Polytope P = capkit::Polytope::from_vertices(sphere_points(state.range(0), 9));
  for (auto _ : state) benchmark::DoNotOptimize(capkit::volume(P));
}

}  // namespace

#define CAPKIT_SIZES Arg(8)->Arg(44)->Arg(132)->Arg(660)->Arg(2452)->Arg(3000)
BENCHMARK(VerticesToHalfspaces)->CAPKIT_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(HalfspacesToVertices)->CAPKIT_SIZES->Unit(benchmark::kMicrosecond);
BENCHMARK(MinkowskiSum)
    ->Args({8, 8})->Args({12, 12})->Args({44, 44})->Args({132, 132})->Args({660, 12})
    ->Args({660, 660})->Args({2452, 12})->Args({3000, 44})->Unit(benchmark::kMicrosecond);
BENCHMARK(Intersection)
    ->Args({8, 8})->Args({16, 16})->Args({44, 44})->Args({132, 132})->Args({660, 660})
    ->Args({2452, 2452})->Args({3000, 3000})->Unit(benchmark::kMicrosecond);
BENCHMARK(HausdorffDistance)->Arg(44)->Arg(132)->Arg(300)->Arg(660)->Arg(2452)->Unit(benchmark::kMicrosecond);
BENCHMARK(Volume)->Arg(44)->Arg(660)->Arg(3000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
