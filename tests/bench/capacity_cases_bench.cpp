// The exact capacity metrics on the reference problems of ../shared/bench-cases (robot_*,
// human_joint_torques_*, human_acceleration_hpsm): one benchmark per case family, cycling through
// its instances, from the matrices to the polytope (or ellipsoid). The counter reference_ms is the
// reference peer's median time for the family; ratio = reference_ms / ours is what issue 3
// requires >= 50. Absent ../shared: every benchmark is skipped with the path it looked for.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <vector>

#include "capkit/capacity/metrics/human_metrics.hpp"
#include "capkit/capacity/metrics/robot_metrics.hpp"
#include "cli/cases/case_file.hpp"

namespace {
using capkit::cli::CaseFile;

std::filesystem::path cases_dir() {
  if (const char* env = std::getenv("CAPKIT_SHARED_DIR")) return std::filesystem::path(env) / "bench-cases";
  return std::filesystem::path(CAPKIT_DEFAULT_SHARED_DIR) / "bench-cases";
}

std::vector<CaseFile> load(const std::string& family) {
  std::vector<CaseFile> files;
  const auto dir = cases_dir() / family;
  if (!std::filesystem::is_directory(dir)) return files;
  std::vector<std::filesystem::path> paths;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) files.push_back(CaseFile::read(p));
  return files;
}

double reference_median(const std::vector<CaseFile>& files) {
  std::vector<double> t;
  for (const auto& f : files)
    if (f.reference().time_ms) t.push_back(*f.reference().time_ms);
  if (t.empty()) return 0;
  std::sort(t.begin(), t.end());
  return t.size() % 2 ? t[t.size() / 2] : 0.5 * (t[t.size() / 2 - 1] + t[t.size() / 2]);
}

/// Runs `compute` on the family's instances in turn; prepare() extracts the inputs once per
/// instance (outside the timing).
template <class Inputs>
void run_family(benchmark::State& state, const std::string& family,
                const std::function<Inputs(const CaseFile&)>& prepare,
                const std::function<void(const Inputs&)>& compute) {
  const std::vector<CaseFile> files = load(family);
  if (files.empty()) {
    state.SkipWithError(("absent: " + (cases_dir() / family).string()).c_str());
    return;
  }
  std::vector<Inputs> inputs;
  for (const auto& f : files) inputs.push_back(prepare(f));
  std::size_t i = 0;
  for (auto _ : state) {
    compute(inputs[i]);
    i = (i + 1) % inputs.size();
  }
  const double ref = reference_median(files);
  state.counters["reference_ms"] = ref;
  state.counters["instances"] = static_cast<double>(files.size());
}

struct Arm {
  Eigen::MatrixXd J, J2, M, N;
  Eigen::VectorXd lo, hi;
};

template <class F>
void keep(const F& value) {
  benchmark::DoNotOptimize(&value);
}

void robot_velocity(benchmark::State& s) {
  run_family<Arm>(s, "robot_velocity", [](const CaseFile& c) { return Arm{c.matrix("J"), {}, {}, {}, c.vector("dq_min"), c.vector("dq_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::robot::velocity_polytope(a.J, a.lo, a.hi)); });
}
void robot_acceleration(benchmark::State& s) {
  run_family<Arm>(s, "robot_acceleration", [](const CaseFile& c) { return Arm{c.matrix("J"), {}, c.matrix("M"), {}, c.vector("t_min"), c.vector("t_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::robot::acceleration_polytope(a.J, a.M, a.lo, a.hi)); });
}
void robot_force(benchmark::State& s) {
  run_family<Arm>(s, "robot_force", [](const CaseFile& c) { return Arm{c.matrix("J"), {}, {}, {}, c.vector("t_min"), c.vector("t_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::robot::force_polytope(a.J, a.lo, a.hi)); });
}
void robot_force_sum(benchmark::State& s) {
  run_family<Arm>(s, "robot_force_sum", [](const CaseFile& c) { return Arm{c.matrix("J"), c.matrix("J2"), {}, {}, c.vector("t_min"), c.vector("t_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::robot::force_polytope_sum(a.J, a.J2, a.lo, a.hi, a.lo, a.hi)); });
}
void robot_force_intersection(benchmark::State& s) {
  run_family<Arm>(s, "robot_force_intersection", [](const CaseFile& c) { return Arm{c.matrix("J"), c.matrix("J2"), {}, {}, c.vector("t_min"), c.vector("t_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::robot::force_polytope_intersection(a.J, a.J2, a.lo, a.hi, a.lo, a.hi)); });
}
void robot_velocity_ellipsoid(benchmark::State& s) {
  run_family<Arm>(s, "robot_velocity_ellipsoid", [](const CaseFile& c) { return Arm{c.matrix("J"), {}, {}, {}, {}, c.vector("dq_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::robot::velocity_ellipsoid(a.J, a.hi)); });
}
void robot_acceleration_ellipsoid(benchmark::State& s) {
  run_family<Arm>(s, "robot_acceleration_ellipsoid", [](const CaseFile& c) { return Arm{c.matrix("J"), {}, c.matrix("M"), {}, {}, c.vector("t_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::robot::acceleration_ellipsoid(a.J, a.M, a.hi)); });
}
void robot_force_ellipsoid(benchmark::State& s) {
  run_family<Arm>(s, "robot_force_ellipsoid", [](const CaseFile& c) { return Arm{c.matrix("J"), {}, {}, {}, {}, c.vector("t_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::robot::force_ellipsoid(a.J, a.hi)); });
}
void human_acceleration_hpsm(benchmark::State& s) {
  run_family<Arm>(s, "human_acceleration_hpsm", [](const CaseFile& c) { return Arm{c.matrix("J"), {}, c.matrix("M"), c.matrix("N"), c.vector("F_min"), c.vector("F_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::human::acceleration_polytope(a.J, a.N, a.M, a.lo, a.hi)); });
}
void human_joint_torques(benchmark::State& s, const std::string& family) {
  run_family<Arm>(s, family, [](const CaseFile& c) { return Arm{{}, {}, {}, c.matrix("N"), c.vector("F_min"), c.vector("F_max")}; },
                  [](const Arm& a) { keep(capkit::metrics::human::joint_torques_polytope(a.N, a.lo, a.hi)); });
}
void human_joint_torques_3dof(benchmark::State& s) { human_joint_torques(s, "human_joint_torques_3dof"); }
void human_joint_torques_4dof(benchmark::State& s) { human_joint_torques(s, "human_joint_torques_4dof"); }

}  // namespace

BENCHMARK(robot_velocity)->Unit(benchmark::kMicrosecond);
BENCHMARK(robot_acceleration)->Unit(benchmark::kMicrosecond);
BENCHMARK(robot_force)->Unit(benchmark::kMicrosecond);
BENCHMARK(robot_force_sum)->Unit(benchmark::kMicrosecond);
BENCHMARK(robot_force_intersection)->Unit(benchmark::kMicrosecond);
BENCHMARK(robot_velocity_ellipsoid)->Unit(benchmark::kMicrosecond);
BENCHMARK(robot_acceleration_ellipsoid)->Unit(benchmark::kMicrosecond);
BENCHMARK(robot_force_ellipsoid)->Unit(benchmark::kMicrosecond);
BENCHMARK(human_acceleration_hpsm)->Unit(benchmark::kMillisecond);
BENCHMARK(human_joint_torques_3dof)->Unit(benchmark::kMillisecond);
BENCHMARK(human_joint_torques_4dof)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
