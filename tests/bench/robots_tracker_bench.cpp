// RobotCapacityTracker along a smooth Panda trajectory (tests/robots/smooth_joint_path.hpp: seed 20,
// amplitude 0.3 of each half range, 500 frames at 250 Hz); one iteration = the whole path, the
// counter frame_us = CPU µs a frame. Targets (issue 20): the force and velocity polytopes ≤ 5 µs a
// frame; the reachable space (ICHM, horizon 0.2 s, 1 mm) warm ≥ 3× faster than cold per frame,
// measured in one run over the same frames (BM_PandaReachableSpaceWarmVsCold: this thread's CPU
// time around each update, as the machine may be shared).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <ctime>
#include <vector>

#include "../robots/smooth_joint_path.hpp"
#include "capkit/robots/capacity_tracker.hpp"
#include "capkit/robots/urdf.hpp"

namespace {

using capkit::robots::RobotCapacityOptions;
using capkit::robots::RobotCapacityTracker;
using capkit::robots::RobotMetricSwitches;

constexpr Eigen::Index kFrames = 500;

const capkit::robots::Robot& panda() {
  static const capkit::robots::Robot robot =
      capkit::robots::load_urdf(std::string(CAPKIT_SOURCE_DIR) + "/data/robots/panda.urdf");
  return robot;
}

const Eigen::MatrixXd& path() {
  static const Eigen::MatrixXd q = capkit::testing::smooth_joint_path(panda(), kFrames);
  return q;
}

// The evaluation at every frame of the path (for the sets timed alone).
const std::vector<capkit::multibody::Evaluation>& evaluations() {
  static const std::vector<capkit::multibody::Evaluation> e = [] {
    std::vector<capkit::multibody::Evaluation> out;
    capkit::multibody::Workspace workspace(panda().evaluator());
    for (Eigen::Index k = 0; k < kFrames; ++k) out.push_back(evaluate(panda(), workspace, path().col(k)));
    return out;
  }();
  return e;
}

RobotCapacityOptions only(RobotMetricSwitches on) {
  RobotCapacityOptions o;
  o.compute = on;
  return o;
}

benchmark::Counter frame_time() {  // CPU seconds a frame (shown in the benchmark's unit of time)
  return benchmark::Counter(static_cast<double>(kFrames),
                            benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// This thread's CPU time, s.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The tracker's update per frame, with the sets `on` (all off: the evaluation alone).
void tracker_along_path(benchmark::State& state, RobotMetricSwitches on) {
  RobotCapacityTracker tracker(panda(), panda().end_effector(), only(on));
  for (auto _ : state)
    for (Eigen::Index k = 0; k < kFrames; ++k) benchmark::DoNotOptimize(tracker.update(path().col(k)));
  state.counters["frame"] = frame_time();
}
void BM_PandaTrackerEvaluationOnly(benchmark::State& state) {
  tracker_along_path(state, {false, false, false, false, false, false, false});
}
void BM_PandaTrackerForceAndVelocityPolytopes(benchmark::State& state) {
  tracker_along_path(state, {true, false, true, false, false, false, false});
}
void BM_PandaTrackerAllSets(benchmark::State& state) { tracker_along_path(state, RobotMetricSwitches{}); }
BENCHMARK(BM_PandaTrackerEvaluationOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaTrackerForceAndVelocityPolytopes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaTrackerAllSets)->Unit(benchmark::kMicrosecond);

// Each set alone on the frames' evaluations, as the tracker calls it per frame after the evaluation:
// written into the previous frame's result with one workspace. "ByValue": the functions returning a
// new result (their own scratch and matrices each call).
void BM_PandaVelocityPolytopeAlongPath(benchmark::State& state) {
  const capkit::robots::RobotLimits& l = panda().limits();
  capkit::metrics::robot::RobotPolytopeWorkspace workspace;
  capkit::CapacityPolytope<capkit::HpsmReport> out;
  for (auto _ : state)
    for (const auto& e : evaluations()) {
      capkit::metrics::robot::velocity_polytope(e.J, l.dq_min, l.dq_max, {}, workspace, out);
      benchmark::DoNotOptimize(out);
    }
  state.counters["frame"] = frame_time();
}
void BM_PandaForcePolytopeAlongPath(benchmark::State& state) {
  const capkit::robots::RobotLimits& l = panda().limits();
  capkit::metrics::robot::RobotPolytopeWorkspace workspace;
  capkit::CapacityPolytope<capkit::Vepoli2Report> out;
  for (auto _ : state)
    for (const auto& e : evaluations()) {
      capkit::metrics::robot::force_polytope(e.J, l.t_min, l.t_max, e.gravity, {}, workspace, out);
      benchmark::DoNotOptimize(out);
    }
  state.counters["frame"] = frame_time();
}
void BM_PandaVelocityPolytopeByValueAlongPath(benchmark::State& state) {
  const capkit::robots::RobotLimits& l = panda().limits();
  for (auto _ : state)
    for (const auto& e : evaluations())
      benchmark::DoNotOptimize(capkit::metrics::robot::velocity_polytope(e.J, l.dq_min, l.dq_max));
  state.counters["frame"] = frame_time();
}
void BM_PandaForcePolytopeByValueAlongPath(benchmark::State& state) {
  const capkit::robots::RobotLimits& l = panda().limits();
  for (auto _ : state)
    for (const auto& e : evaluations())
      benchmark::DoNotOptimize(capkit::metrics::robot::force_polytope(e.J, l.t_min, l.t_max, e.gravity));
  state.counters["frame"] = frame_time();
}
BENCHMARK(BM_PandaVelocityPolytopeAlongPath)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaForcePolytopeAlongPath)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaVelocityPolytopeByValueAlongPath)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PandaForcePolytopeByValueAlongPath)->Unit(benchmark::kMicrosecond);

// The reachable space alone over the same frames in one run, path by path: cold (robot_capacity),
// then warm (one tracker along the path, from a cold first frame). The iteration time is both
// paths; the counters are CPU µs a frame (the evaluation included in both) and their ratio.
// Arg: the horizon in ms — 200 (the default: the velocity box implies every torque row, ICHM's
// LPs are box corners) or 50 (the torque rows bind: LPs with bases; tolerance 0.5 mm).
void BM_PandaReachableSpaceWarmVsCold(benchmark::State& state) {
  RobotCapacityOptions options = only({false, false, false, false, false, false, true});
  options.horizon = static_cast<double>(state.range(0)) / 1000;
  if (state.range(0) < 200) options.reachable_space.tolerance = 5e-4;
  RobotCapacityTracker warm(panda(), panda().end_effector(), options);
  capkit::multibody::Workspace workspace(panda().evaluator());
  double warm_seconds = 0, cold_seconds = 0;
  long warm_lps = 0, cold_lps = 0, fallbacks = 0, from_bases = 0, by_bounds = 0;
  for (auto _ : state) {
    for (Eigen::Index k = 0; k < kFrames; ++k) {
      const double start = cpu_seconds();
      const capkit::robots::RobotCapacity c = capkit::robots::robot_capacity(panda(), workspace, path().col(k), options);
      cold_seconds += cpu_seconds() - start;
      cold_lps += c.reachable_space->report.lp_count;
    }
    warm.reset();
    for (Eigen::Index k = 0; k < kFrames; ++k) {
      const double start = cpu_seconds();
      const capkit::robots::RobotCapacity& w = warm.update(path().col(k));
      warm_seconds += cpu_seconds() - start;
      warm_lps += w.reachable_space->report.lp_count;
      fallbacks += w.reachable_space->report.start == capkit::IchmStart::cold_fallback;
      from_bases += w.reachable_space->report.vertices_from_bases;
      by_bounds += w.reachable_space->report.facets_certified_by_bounds;
    }
  }
  const double frames = static_cast<double>(kFrames) * static_cast<double>(state.iterations());
  state.counters["cold_us"] = cold_seconds * 1e6 / frames;
  state.counters["warm_us"] = warm_seconds * 1e6 / frames;
  state.counters["cold_over_warm"] = cold_seconds / warm_seconds;
  state.counters["cold_lps"] = static_cast<double>(cold_lps) / frames;
  state.counters["warm_lps"] = static_cast<double>(warm_lps) / frames;
  state.counters["warm_vertices_from_bases"] = static_cast<double>(from_bases) / frames;
  state.counters["warm_facets_by_bounds"] = static_cast<double>(by_bounds) / frames;
  state.counters["fallbacks"] = static_cast<double>(fallbacks) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PandaReachableSpaceWarmVsCold)->Arg(200)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
