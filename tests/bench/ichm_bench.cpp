// ICHM-based metrics on the bench-case families of ../shared/bench-cases (human force, velocity,
// ICHM acceleration, robot reachable space): one benchmark per instance, with the reference
// peer's time for that instance as the counter reference_ms. Instances absent: nothing registered.
#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "capkit/capacity/metrics/human_metrics_ichm.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/capacity/metrics/reachable_space.hpp"

namespace {

using nlohmann::json;

Eigen::MatrixXd matrix(const json& j) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j.at(0).size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k)
      m(i, k) = j.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(k)).get<double>();
  return m;
}
Eigen::VectorXd vector(const json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = j.at(static_cast<std::size_t>(i)).get<double>();
  return v;
}

capkit::metrics::robot::ReachableSpaceProblem reachable_space_problem(const json& c) {
  const json& in = c.at("inputs");
  capkit::metrics::robot::ReachableSpaceProblem p;
  p.J = matrix(in.at("J"));
  p.M = matrix(in.at("M"));
  p.q0 = vector(in.at("q0"));
  p.t_min = vector(in.at("t_min"));
  p.t_max = vector(in.at("t_max"));
  if (in.contains("dq_min")) p.dq_min = vector(in.at("dq_min")), p.dq_max = vector(in.at("dq_max"));
  if (in.contains("q_min")) p.q_min = vector(in.at("q_min")), p.q_max = vector(in.at("q_max"));
  if (in.contains("A_x")) p.A_x = matrix(in.at("A_x")), p.b_x = vector(in.at("b_x"));
  if (in.contains("x0")) p.x0 = vector(in.at("x0"));
  p.horizon = c.at("options").at("horizon");
  return p;
}

std::function<int()> solver_for(const json& c) {
  const json& in = c.at("inputs");
  const std::string metric = c.at("metric");
  capkit::IchmOptions options;
  options.tolerance = c.at("options").at("tolerance");
  if (metric == "human.force_polytope") {
    const Eigen::MatrixXd J = matrix(in.at("J")), N = matrix(in.at("N"));
    const Eigen::VectorXd lo = vector(in.at("F_min")), hi = vector(in.at("F_max"));
    return [=] {
      return capkit::metrics::human::force_polytope(J, N, lo, hi, Eigen::VectorXd(), options).report.lp_count;
    };
  }
  if (metric == "human.velocity_polytope") {
    const Eigen::MatrixXd J = matrix(in.at("J")), N = matrix(in.at("N"));
    const Eigen::VectorXd lo = vector(in.at("dl_min")), hi = vector(in.at("dl_max"));
    return [=] { return capkit::metrics::human::velocity_polytope(J, N, lo, hi, options).report.lp_count; };
  }
  if (metric == "human.acceleration_polytope") {
    const Eigen::MatrixXd J = matrix(in.at("J")), N = matrix(in.at("N")), M = matrix(in.at("M"));
    const Eigen::VectorXd lo = vector(in.at("F_min")), hi = vector(in.at("F_max"));
    return [=] {
      return capkit::metrics::human::acceleration_polytope_ichm(J, N, M, lo, hi, Eigen::VectorXd(), options).report.lp_count;
    };
  }
  const capkit::metrics::robot::ReachableSpaceProblem p = reachable_space_problem(c);
  return [=] { return capkit::metrics::robot::reachable_space_approximation(p, options).report.lp_count; };
}

// What Qhull alone costs on a reachable space: the hull of the result's vertices built in one go
// (Polytope::from_vertices). ICHM adds the same vertices to its hull one by one, so this is about
// the Qhull part of its time (docs/ichm.md, "What bounds robot_reachable_space").
void register_hull_of_result(const json& c, const char* family, const char* file) {
  capkit::IchmOptions options;
  options.tolerance = c.at("options").at("tolerance");
  const Eigen::MatrixXd V =
      capkit::metrics::robot::reachable_space_approximation(reachable_space_problem(c), options).polytope.vertices();
  benchmark::RegisterBenchmark((std::string(family) + "/" + file + "/hull_of_the_result").c_str(),
                               [V](benchmark::State& state) {
                                 for (auto _ : state) benchmark::DoNotOptimize(capkit::Polytope::from_vertices(V));
                                 state.counters["vertices"] = static_cast<double>(V.cols());
                               })
      ->Unit(benchmark::kMicrosecond);
}

void register_cases() {
  const char* env = std::getenv("CAPKIT_SHARED_DIR");
  const std::filesystem::path root =
      std::filesystem::path(env ? env : CAPKIT_DEFAULT_SHARED_DIR) / "bench-cases";
  for (const char* family : {"human_force_tol10", "human_force_tol1", "human_velocity_tol0.1",
                             "human_velocity_tol0.01", "human_acceleration_ichm_tol1",
                             "robot_reachable_space"}) {
    const std::filesystem::path dir = root / family;
    if (!std::filesystem::is_directory(dir)) continue;
    for (int index = 0; index < 100; ++index) {
      char file[16];
      std::snprintf(file, sizeof file, "%03d.json", index);
      if (!std::filesystem::exists(dir / file)) break;
      std::ifstream in(dir / file);
      const json c = json::parse(in);
      const double reference_ms = c.at("reference").at("time_ms");
      const std::function<int()> solve = solver_for(c);
      benchmark::RegisterBenchmark((std::string(family) + "/" + file).c_str(),
                                   [solve, reference_ms](benchmark::State& state) {
                                     int lps = 0;
                                     for (auto _ : state) benchmark::DoNotOptimize(lps = solve());
                                     state.counters["reference_ms"] = reference_ms;
                                     state.counters["lps"] = lps;
                                   })
          ->Unit(benchmark::kMillisecond);
      if (std::string(family) == "robot_reachable_space") register_hull_of_result(c, family, file);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_cases();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
