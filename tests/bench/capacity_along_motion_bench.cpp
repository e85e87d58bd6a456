// Capacity along a motion (ichm.hpp "Warm start", capacity_tracker.hpp): the bundled 7-DOF,
// 50-muscle arm along data/datasets/upper_limb_7dof_reach.mot (101 frames at 100 Hz) and the same
// motion resampled to 500 frames (a 250 Hz capture), each frame's polytope cold and warm-started
// from the frame before. The problems are built before the timing (ICHM only); "per_frame" is the
// time of one frame. The tracker benchmarks time whole updates (evaluation and sets).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "capkit/multibody/motion.hpp"
#include "capkit/musculoskeletal/capacity_tracker.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"

namespace cm = capkit::musculoskeletal;

namespace {

const cm::Evaluator& arm() {
  static const cm::Evaluator e(cm::load_model(CAPKIT_SOURCE_DIR "/data/models/upper_limb_7dof.yaml"));
  return e;
}

// The reach motion's postures, linearly resampled to `frames` frames.
std::vector<Eigen::VectorXd> reach(int frames) {
  const capkit::multibody::Motion m =
      capkit::multibody::read_motion(CAPKIT_SOURCE_DIR "/data/datasets/upper_limb_7dof_reach.mot", arm().model());
  std::vector<Eigen::VectorXd> out;
  const double last = static_cast<double>(m.q.cols() - 1);
  for (int k = 0; k < frames; ++k) {
    const double s = last * k / (frames - 1);
    const auto i = std::min(static_cast<Eigen::Index>(s), m.q.cols() - 2);
    const double w = s - static_cast<double>(i);
    out.push_back((1 - w) * m.q.col(i) + w * m.q.col(i + 1));
  }
  return out;
}

enum Set { force, velocity };

std::vector<capkit::IchmProblem> problems(Set set, int frames) {
  std::vector<capkit::IchmProblem> out;
  for (const Eigen::VectorXd& q : reach(frames)) {
    const cm::Evaluation ev = cm::evaluate(arm(), q, {arm().model().end_effector});
    const cm::TaskSpace task = cm::task_space(ev, std::vector<int>{0, 1, 2});
    out.push_back(set == force ? cm::force_polytope_problem(ev, task, true) : cm::velocity_polytope_problem(ev, task));
  }
  return out;
}

void BM_AlongReach(benchmark::State& state, Set set, int frames, double tolerance, bool warm) {
  const std::vector<capkit::IchmProblem> p = problems(set, frames);
  const capkit::IchmOptions options{tolerance};
  long lps = 0;
  for (auto _ : state) {
    capkit::IchmWarmStart start;
    lps = 0;
    for (const capkit::IchmProblem& frame : p) {
      const capkit::IchmResult r = warm ? capkit::ichm(frame, options, start) : capkit::ichm(frame, options);
      lps += r.report.lp_count;
      benchmark::DoNotOptimize(r.polytope.vertices().data());
    }
  }
  state.counters["per_frame"] = benchmark::Counter(static_cast<double>(p.size()),
                                                   benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["lps_per_frame"] = static_cast<double>(lps) / static_cast<double>(p.size());
}
BENCHMARK_CAPTURE(BM_AlongReach, force_1N_101_cold, force, 101, 1.0, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AlongReach, force_1N_101_warm, force, 101, 1.0, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AlongReach, force_1N_500_cold, force, 500, 1.0, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AlongReach, force_1N_500_warm, force, 500, 1.0, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AlongReach, force_5N_500_cold, force, 500, 5.0, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AlongReach, force_5N_500_warm, force, 500, 5.0, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AlongReach, velocity_0.01_500_cold, velocity, 500, 0.01, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AlongReach, velocity_0.01_500_warm, velocity, 500, 0.01, true)->Unit(benchmark::kMillisecond);

// A tracker's whole update at 250 Hz: the evaluation and the force polytope (1 N, gravity).
void BM_TrackerForce500(benchmark::State& state) {
  const std::vector<Eigen::VectorXd> q = reach(500);
  cm::HumanCapacityOptions options;
  options.task_axes = std::vector<int>{0, 1, 2};
  options.compute = {true, false, false, false, false, false};
  for (auto _ : state) {
    cm::CapacityTracker tracker(arm(), {arm().model().end_effector}, options);
    for (const Eigen::VectorXd& frame : q) benchmark::DoNotOptimize(tracker.update(frame).force_polytope->polytope.vertices().data());
  }
  state.counters["per_frame"] = benchmark::Counter(static_cast<double>(q.size()),
                                                   benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrackerForce500)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
