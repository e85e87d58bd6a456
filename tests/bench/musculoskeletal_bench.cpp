// Musculoskeletal evaluation: model loading and the whole evaluation (J, J6, M, gravity, l, L, N,
// force and velocity bounds) at a posture of the bundled 7-DOF, 50-muscle upper limb, a joint
// strength curve of 100 angles (issue: ≤ 20 ms) and the strongest-posture search.
#include <benchmark/benchmark.h>

#include <random>

#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "capkit/musculoskeletal/strength_curve.hpp"
#include "capkit/musculoskeletal/strongest_posture.hpp"

namespace cm = capkit::musculoskeletal;

namespace {
const std::string upper_limb = CAPKIT_SOURCE_DIR "/data/models/upper_limb_7dof.yaml";

std::vector<Eigen::VectorXd> postures(const cm::Evaluator& e, int count) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd q(e.dof());
    for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = e.q_min()(i) + u(rng) * (e.q_max()(i) - e.q_min()(i));
    out.push_back(q);
  }
  return out;
}

void BM_LoadUpperLimb(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(cm::load_model(upper_limb));
}
BENCHMARK(BM_LoadUpperLimb)->Unit(benchmark::kMillisecond);

void BM_LoadAndBuildUpperLimb(benchmark::State& state) {
  for (auto _ : state) {
    const cm::Evaluator e(cm::load_model(upper_limb));
    benchmark::DoNotOptimize(e.dof());
  }
}
BENCHMARK(BM_LoadAndBuildUpperLimb)->Unit(benchmark::kMillisecond);

// Argument 1: with the test for a coordinate singularity (EvaluationOptions::singular_limit, the
// default), 0: without (its cost at regular postures, in the same run).
void BM_EvaluateUpperLimb(benchmark::State& state) {
  const cm::Evaluator e(cm::load_model(upper_limb));
  cm::Workspace w(e);
  const auto qs = postures(e, 64);
  cm::EvaluationOptions options;
  options.singular_limit = state.range(0) != 0;
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cm::evaluate(e, w, qs[k++ % qs.size()], {e.model().end_effector}, options));
  state.counters["muscles"] = static_cast<double>(e.model().muscles.size());
}
BENCHMARK(BM_EvaluateUpperLimb)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_EvaluateUpperLimbKinematicsOnly(benchmark::State& state) {
  const cm::Evaluator e(cm::load_model(upper_limb));
  cm::Workspace w(e);
  const auto qs = postures(e, 64);
  cm::EvaluationOptions options;
  options.muscles = false;
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cm::evaluate(e, w, qs[k++ % qs.size()], {e.model().end_effector}, options));
}
BENCHMARK(BM_EvaluateUpperLimbKinematicsOnly)->Unit(benchmark::kMicrosecond);

void BM_ElbowStrengthCurve100(benchmark::State& state) {
  const cm::Evaluator e(cm::load_model(upper_limb));
  const Eigen::VectorXd q = e.posture("arm_at_side_elbow_90");
  for (auto _ : state) benchmark::DoNotOptimize(cm::strength_curve(e, "elbow_flexion", q));
}
BENCHMARK(BM_ElbowStrengthCurve100)->Unit(benchmark::kMillisecond);

// The strongest forward push of the bundled arm from 8 starts (issue: ≤ 2 s on one core).
void BM_StrongestPostureForward8Starts(benchmark::State& state) {
  const cm::Evaluator e(cm::load_model(upper_limb));
  for (auto _ : state)
    benchmark::DoNotOptimize(cm::strongest_posture(e, {e.model().end_effector}, Eigen::Vector3d::UnitX()));
}
BENCHMARK(BM_StrongestPostureForward8Starts)->Unit(benchmark::kMillisecond)->Iterations(2);
}  // namespace
BENCHMARK_MAIN();
