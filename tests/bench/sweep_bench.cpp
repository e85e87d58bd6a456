// A sweep of the bundled 7-DOF, 50-muscle arm (studies/, as `capkit sweep` runs it): 10 000
// postures of a grid over shoulder elevation x elbow flexion, force polytope with gravity at
// tolerance 5 N, on 1 and 2 threads, rows formatted and written in order to a file (target: <= 60 s
// on 2 threads). And the per-posture breakdown on one thread: the evaluation (J, M, gravity,
// muscles), the polytope and its ellipsoid (human_capacity: ICHM), the whole row (these plus the
// scalars: supports, volume, Chebyshev ball) and the output (formatting the CSV line).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "capkit/musculoskeletal/model_yaml.hpp"
#include "studies/sweep_runner.hpp"

namespace cm = capkit::musculoskeletal;
namespace cs = capkit::studies;

namespace {

const cs::Sweep& sweep() {
  static const cs::Sweep s = [] {
    cs::SweepOptions o;
    o.capacity.force.tolerance = 5;
    return cs::Sweep(cm::Evaluator(cm::load_model(CAPKIT_SOURCE_DIR "/data/models/upper_limb_7dof.yaml")), o);
  }();
  return s;
}

// n × n postures: shoulder elevation over [0.05, 2.05] rad, elbow flexion over [0.05, 2.2] rad, the
// other coordinates at the reference posture.
const std::vector<cs::Posture>& grid(int n) {
  static std::vector<cs::Posture> postures;
  if (postures.size() == static_cast<std::size_t>(n * n)) return postures;
  postures.clear();
  const Eigen::VectorXd reference = sweep().evaluator().posture("reference");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd q = reference;
      q(1) = 0.05 + 2.0 * i / (n - 1);
      q(3) = 0.05 + 2.15 * j / (n - 1);
      postures.push_back({"g" + std::to_string(i) + "_" + std::to_string(j), q});
    }
  return postures;
}

void BM_Sweep10000Postures(benchmark::State& state) {
  const std::vector<cs::Posture>& postures = grid(100);
  std::vector<const cs::Posture*> todo;
  for (const cs::Posture& p : postures) todo.push_back(&p);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "capkit_sweep_bench.csv";
  std::size_t bad = 0;
  for (auto _ : state) {
    std::ofstream out(file);
    out << sweep().csv_header("posture");
    cs::run_sweep(sweep(), todo, cs::SweepRunOptions{static_cast<int>(state.range(0)), 0, 1, 0},
                  [&](std::size_t, const cs::SweepRow& row, const std::string& line) {
                    out << line << std::flush;
                    bad += row.status != cs::PostureStatus::ok;
                  });
  }
  std::filesystem::remove(file);
  state.counters["postures"] = static_cast<double>(todo.size());
  state.counters["not_ok"] = static_cast<double>(bad);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * todo.size()));
}
BENCHMARK(BM_Sweep10000Postures)->Arg(1)->Arg(2)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

// The breakdown, cycling over a 20 x 20 grid.
void BM_PostureEvaluation(benchmark::State& state) {
  const std::vector<cs::Posture>& postures = grid(20);
  cm::Workspace workspace(sweep().evaluator());
  std::size_t k = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(cm::evaluate(sweep().evaluator(), workspace, postures[k++ % postures.size()].q,
                                          {sweep().options().frame}));
}
BENCHMARK(BM_PostureEvaluation)->Unit(benchmark::kMicrosecond);

void BM_PostureForcePolytope(benchmark::State& state) {
  const std::vector<cs::Posture>& postures = grid(20);
  std::vector<std::pair<cm::Evaluation, cm::TaskSpace>> evaluated;
  for (const cs::Posture& p : postures) {
    cm::Evaluation e = cm::evaluate(sweep().evaluator(), p.q, {sweep().options().frame});
    cm::TaskSpace t = cm::task_space(e, sweep().task_space());
    evaluated.emplace_back(std::move(e), std::move(t));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& [e, t] = evaluated[k++ % evaluated.size()];
    benchmark::DoNotOptimize(cm::human_capacity(e, t, sweep().options().capacity));
  }
}
BENCHMARK(BM_PostureForcePolytope)->Unit(benchmark::kMillisecond);

void BM_PostureRow(benchmark::State& state) {
  const std::vector<cs::Posture>& postures = grid(20);
  cm::Workspace workspace(sweep().evaluator());
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sweep().row(workspace, postures[k++ % postures.size()]));
}
BENCHMARK(BM_PostureRow)->Unit(benchmark::kMillisecond);

void BM_PostureOutput(benchmark::State& state) {
  cm::Workspace workspace(sweep().evaluator());
  const cs::SweepRow row = sweep().row(workspace, grid(20)[42]);
  for (auto _ : state) benchmark::DoNotOptimize(sweep().csv_row(row));
}
BENCHMARK(BM_PostureOutput)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
