// LP re-solve times on the human force polytope's LP (issue 3, "Performance"):
//   max uᵀf  over  { (f, F) | Jᵀ f = N F,  0 ≤ F ≤ 1000 N,  f free }
// with 50 muscles (F), 4 joints (rows), a 3-D hand force f: 53 variables, 4 equality rows.
// Each benchmark solves for a new direction u: CLP warm-started from the previous basis, our
// BoundedSimplex from phase 1's basis ("cold"), from an unrelated direction's optimal basis, and
// from a nearby direction's optimal basis (what ICHM does per facet). Counter `pivots`: average
// simplex iterations per solve.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "capkit/capacity/lp/bounded_simplex.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"

namespace {

using capkit::LinearProgram;
using capkit::LpBasis;
using capkit::LpResult;

constexpr int kMuscles = 50, kJoints = 4, kDim = 3, kDirections = 256;

struct ForceLp {
  LinearProgram program;
  std::vector<Eigen::VectorXd> objectives, nearby;  // c for u, and for u perturbed by ~3°
  std::vector<LpBasis> bases;                       // optimal basis of each objective
};

const ForceLp& force_lp() {
  static const ForceLp lp = [] {
    std::mt19937 rng(42);
    std::normal_distribution<double> normal;
    Eigen::MatrixXd J(kDim, kJoints), N(kJoints, kMuscles);
    for (int i = 0; i < kDim; ++i)
      for (int j = 0; j < kJoints; ++j) J(i, j) = 0.3 * normal(rng);  // m
    for (int i = 0; i < kJoints; ++i)
      for (int j = 0; j < kMuscles; ++j) N(i, j) = 0.03 * normal(rng);  // moment arms, m
    const int n = kDim + kMuscles;
    Eigen::MatrixXd A(kJoints, n);
    A << J.transpose(), -N;  // Jᵀ f − N F = 0
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::VectorXd lower(n), upper(n);
    lower << Eigen::VectorXd::Constant(kDim, -inf), Eigen::VectorXd::Zero(kMuscles);
    upper << Eigen::VectorXd::Constant(kDim, inf), Eigen::VectorXd::Constant(kMuscles, 1000.0);
    ForceLp out{LinearProgram(A, Eigen::VectorXd::Zero(kJoints), Eigen::VectorXd::Zero(kJoints),
                              lower, upper),
                {}, {}, {}};
    capkit::BoundedSimplex simplex(out.program);
    for (int k = 0; k < kDirections; ++k) {
      Eigen::VectorXd u(kDim), du(kDim);
      for (int i = 0; i < kDim; ++i) u(i) = normal(rng), du(i) = normal(rng);
      u.normalize();
      const Eigen::VectorXd v = (u + 0.05 * du.normalized()).normalized();
      Eigen::VectorXd c = Eigen::VectorXd::Zero(n), c_near = Eigen::VectorXd::Zero(n);
      c.head(kDim) = u;
      c_near.head(kDim) = v;
      const LpResult r = simplex.maximize(c);
      if (!r.optimal()) throw std::runtime_error("lp_bench: " + r.message);
      out.objectives.push_back(c);
      out.nearby.push_back(c_near);
      out.bases.push_back(r.basis);
    }
    return out;
  }();
  return lp;
}

void report(benchmark::State& state, long pivots) {
  state.counters["pivots"] =
      benchmark::Counter(static_cast<double>(pivots), benchmark::Counter::kAvgIterations);
}

/// Re-solves the LP for direction after direction with one solver: pick(lp, i) gives the i-th
/// objective and warm start (nullptr: the solver's own choice).
template <class Solver, class Pick>
void resolve(benchmark::State& state, Pick pick) {
  const ForceLp& lp = force_lp();
  Solver solver(lp.program);
  long pivots = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto [c, basis] = pick(lp, k++ % kDirections);
    const LpResult r = solver.maximize(*c, basis);
    pivots += r.iterations;
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, pivots);
}

using Objective = std::pair<const Eigen::VectorXd*, const LpBasis*>;

void BM_ClpWarmFromPreviousBasis(benchmark::State& state) {
  resolve<capkit::ClpSolver>(state, [](const ForceLp& lp, std::size_t i) {
    return Objective{&lp.objectives[i], nullptr};
  });
}
BENCHMARK(BM_ClpWarmFromPreviousBasis);

void BM_BoundedSimplexBuildAndSolve(benchmark::State& state) {  // phase 1 included
  const ForceLp& lp = force_lp();
  long pivots = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    capkit::BoundedSimplex simplex(lp.program);
    const LpResult r = simplex.maximize(lp.objectives[k++ % kDirections]);
    pivots += r.iterations + simplex.phase_one().iterations;
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, pivots);
}
BENCHMARK(BM_BoundedSimplexBuildAndSolve);

void BM_BoundedSimplexFromPhaseOneBasis(benchmark::State& state) {
  resolve<capkit::BoundedSimplex>(state, [](const ForceLp& lp, std::size_t i) {
    return Objective{&lp.objectives[i], nullptr};
  });
}
BENCHMARK(BM_BoundedSimplexFromPhaseOneBasis);

void BM_BoundedSimplexFromUnrelatedBasis(benchmark::State& state) {
  resolve<capkit::BoundedSimplex>(state, [](const ForceLp& lp, std::size_t i) {
    return Objective{&lp.objectives[i], &lp.bases[(i * 97 + 31) % kDirections]};  // unrelated to i
  });
}
BENCHMARK(BM_BoundedSimplexFromUnrelatedBasis);

void BM_BoundedSimplexFromNearbyBasis(benchmark::State& state) {
  resolve<capkit::BoundedSimplex>(state, [](const ForceLp& lp, std::size_t i) {
    return Objective{&lp.nearby[i], &lp.bases[i]};
  });
}
BENCHMARK(BM_BoundedSimplexFromNearbyBasis);

// ICHM's pattern: runs of solves from one basis (the facets around a new vertex), each written
// into one reused LpResult: the basis of direction i for its own and its nearby objective, so
// every second solve finds the warm start already loaded and factorised.
void BM_BoundedSimplexRunsFromOneBasisIntoOneResult(benchmark::State& state) {
  const ForceLp& lp = force_lp();
  capkit::BoundedSimplex solver(lp.program);
  LpResult r;
  long pivots = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = (k / 2) % kDirections;
    solver.maximize(k++ % 2 == 0 ? lp.nearby[i] : lp.objectives[i], &lp.bases[i], r);
    pivots += r.iterations;
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, pivots);
}
BENCHMARK(BM_BoundedSimplexRunsFromOneBasisIntoOneResult);

void BM_ClpFromNearbyBasis(benchmark::State& state) {
  resolve<capkit::ClpSolver>(state, [](const ForceLp& lp, std::size_t i) {
    return Objective{&lp.nearby[i], &lp.bases[i]};
  });
}
BENCHMARK(BM_ClpFromNearbyBasis);

}  // namespace

BENCHMARK_MAIN();
