#include "capkit/capacity/lp/bounded_simplex.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <sstream>

#include "capkit/capacity/lp/clp_solver.hpp"
#include "error_message.hpp"
#include "lp/lp_test_support.hpp"

namespace capkit {
namespace {

using testing::message_of;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Random LP families of the sweep against CLP.
enum class Family { generic, degenerate, infeasible, unbounded };

LinearProgram random_program(std::mt19937& rng, Family family, Eigen::Index n, Eigen::Index m) {
  switch (family) {
    case Family::generic: return testing::random_feasible_program(rng, n, m);
    case Family::degenerate: return testing::random_degenerate_program(rng, n, m);
    case Family::infeasible: {
      const LinearProgram base = testing::random_feasible_program(rng, n, m);
      // Row 0 asks for more than the box allows: a_0ᵀx ≥ max over the box + gap.
      const Eigen::VectorXd a = base.A().row(0).transpose();
      double reach = 0.0;
      for (Eigen::Index j = 0; j < n; ++j)
        reach += std::max(a(j) * base.col_lower()(j), a(j) * base.col_upper()(j));
      Eigen::VectorXd row_lower = base.row_lower(), row_upper = base.row_upper();
      std::uniform_real_distribution<double> gap(1e-3, 1.0);
      row_lower(0) = reach + gap(rng) * (1.0 + std::abs(reach));
      row_upper(0) = std::max(row_upper(0), row_lower(0));
      return LinearProgram(base.A(), row_lower, row_upper, base.col_lower(), base.col_upper());
    }
    case Family::unbounded: return testing::random_partly_free_program(rng, n, m);
  }
  return testing::random_feasible_program(rng, n, m);
}

Eigen::VectorXd random_objective(std::mt19937& rng, const LinearProgram& lp, Family family) {
  return family == Family::degenerate ? testing::random_degenerate_objective(rng, lp)
                                      : testing::random_direction(rng, lp.num_variables());
}

struct SweepCounts {
  int solved = 0, optimal = 0, infeasible = 0, unbounded = 0, disagreements = 0;
};

// Solves `programs` random LPs of `family`, `objectives` objectives each, by BoundedSimplex (cold,
// from phase 1's basis) and ClpSolver, and compares.
SweepCounts sweep_against_clp(Family family, int programs, int objectives, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<Eigen::Index> size_n(2, 60), size_m(1, 8);
  SweepCounts counts;
  for (int p = 0; p < programs; ++p) {
    const Eigen::Index n = size_n(rng), m = size_m(rng);
    const LinearProgram lp = random_program(rng, family, n, m);
    BoundedSimplex simplex(lp);
    ClpSolver clp(lp);
    for (int k = 0; k < objectives; ++k) {
      const Eigen::VectorXd c = random_objective(rng, lp, family);
      const bool maximize = k % 2 == 0;
      const LpResult ours = maximize ? simplex.maximize(c) : simplex.minimize(c);
      const LpResult oracle = maximize ? clp.maximize(c) : clp.minimize(c);
      ++counts.solved;
      std::ostringstream why;
      if (ours.status != oracle.status) {
        why << "status " << to_string(ours.status) << " vs CLP " << to_string(oracle.status)
            << " (" << ours.message << " | " << oracle.message << ")";
      } else if (ours.optimal()) {
        const double scale = 1.0 + testing::objective_scale(lp, c, oracle.x);
        if (std::abs(ours.objective - oracle.objective) > 1e-8 * scale)
          why << "objective " << ours.objective << " vs CLP " << oracle.objective;
        else if (testing::scaled_violation(lp, ours.x) > 1e-8)
          why << "x violates the constraints by " << testing::scaled_violation(lp, ours.x);
        else if (!testing::basis_matches_point(lp, ours.basis, ours.x))
          why << "the basis does not match x";
      }
      if (!why.str().empty()) {
        if (++counts.disagreements <= 5)
          ADD_FAILURE() << "program " << p << " (n " << n << ", m " << m << "), objective " << k
                        << ": " << why.str();
        continue;
      }
      counts.optimal += ours.status == LpStatus::optimal;
      counts.infeasible += ours.status == LpStatus::infeasible;
      counts.unbounded += ours.status == LpStatus::unbounded;
    }
  }
  return counts;
}

// One family of the sweep: how many programs, objectives each, the seed, and the least count of
// each status (10⁵ LPs in all over the four families, each a separate test of a few seconds).
struct Sweep {
  Family family;
  const char* name;
  int programs, objectives;
  unsigned seed;
  int min_optimal, min_infeasible, min_unbounded;
};

void PrintTo(const Sweep& sweep, std::ostream* os) { *os << sweep.name; }

class BoundedSimplexSweep : public ::testing::TestWithParam<Sweep> {};

TEST_P(BoundedSimplexSweep, AgreesWithClp) {
  const Sweep& s = GetParam();
  const SweepCounts counts = sweep_against_clp(s.family, s.programs, s.objectives, s.seed);
  EXPECT_EQ(counts.disagreements, 0);
  EXPECT_GE(counts.optimal, s.min_optimal);
  EXPECT_GE(counts.infeasible, s.min_infeasible);
  EXPECT_GE(counts.unbounded, s.min_unbounded);
}

INSTANTIATE_TEST_SUITE_P(
    Families, BoundedSimplexSweep,
    ::testing::Values(Sweep{Family::generic, "generic", 4000, 10, 1, 40000, 0, 0},
                      Sweep{Family::degenerate, "degenerate", 4000, 10, 2, 40000, 0, 0},
                      Sweep{Family::infeasible, "infeasible", 5000, 2, 3, 0, 10000, 0},
                      // both outcomes occur in numbers
                      Sweep{Family::unbounded, "unbounded_variables", 2500, 4, 4, 1001, 0, 1001}),
    [](const ::testing::TestParamInfo<Sweep>& sweep) { return std::string(sweep.param.name); });

// Phase 1 finds a feasible point (and its basis) of every feasible tiny program.
TEST(BoundedSimplex, PhaseOneFindsAFeasibleVertex) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Index n = 1 + trial % 5, m = trial % 4;
    const bool degenerate = trial % 2 == 1 && m > 0;
    const LinearProgram lp = degenerate ? testing::random_degenerate_program(rng, n, m)
                                        : testing::random_feasible_program(rng, n, m);
    const BoundedSimplex simplex(lp);
    ASSERT_TRUE(simplex.feasible()) << simplex.phase_one().message;
    EXPECT_LE(lp.max_relative_violation(simplex.phase_one().x), 1e-9);
    EXPECT_TRUE(testing::basis_matches_point(lp, simplex.phase_one().basis, simplex.phase_one().x))
        << "trial " << trial;
    EXPECT_EQ(simplex.phase_one().objective, 0.0);
  }
}

// Also: a solve from a warm start gives the answer of a fresh instance bit for bit, whatever was
// solved before (the factorisation of the last warm start is reused), and so does the form that
// writes into a reused LpResult.
TEST(BoundedSimplex, WarmStartFromAnyEarlierBasisGivesTheSameOptimum) {
  std::mt19937 rng(6);
  LpResult into;  // reused by every solve below, stale contents included
  for (int p = 0; p < 200; ++p) {
    const Family family = p % 2 == 0 ? Family::generic : Family::degenerate;
    const LinearProgram lp = random_program(rng, family, 2 + p % 50, 1 + p % 8);
    BoundedSimplex simplex(lp);
    std::vector<LpBasis> bases;
    for (int k = 0; k < 8; ++k) {
      const Eigen::VectorXd c = random_objective(rng, lp, family);
      const LpResult cold = simplex.maximize(c);
      ASSERT_TRUE(cold.optimal()) << cold.message;
      for (const LpBasis& start : bases) {
        const LpResult warm = simplex.maximize(c, &start);
        ASSERT_TRUE(warm.optimal()) << warm.message;
        EXPECT_NEAR(warm.objective, cold.objective,
                    1e-9 * (1.0 + testing::objective_scale(lp, c, cold.x)));
        const LpResult fresh = BoundedSimplex(lp).maximize(c, &start);
        simplex.minimize(-c, &start, into);  // the same warm start again
        // and with the program's own row bounds given for the solve
        const LpResult with_rows = simplex.maximize(c, lp.row_lower(), lp.row_upper(), &start);
        for (const LpResult* r : {&warm, static_cast<const LpResult*>(&into), &with_rows}) {
          EXPECT_EQ(r->x, fresh.x);
          EXPECT_EQ(r->iterations, fresh.iterations);
          EXPECT_EQ(r->basis.columns, fresh.basis.columns);
          EXPECT_EQ(r->basis.rows, fresh.basis.rows);
        }
        EXPECT_EQ(warm.message, fresh.message);
      }
      // From its own optimal basis: no pivot at all.
      const LpResult again = simplex.maximize(c, &cold.basis);
      EXPECT_EQ(again.iterations, 0);
      EXPECT_LE((again.x - cold.x).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + cold.x.cwiseAbs().maxCoeff()));
      bases.push_back(cold.basis);
    }
  }
}

TEST(BoundedSimplex, RepairsAForeignInfeasibleWarmStart) {
  // A basis optimal for other row bounds is usually infeasible here: phase 1 runs from it.
  std::mt19937 rng(13);
  int repaired = 0;
  for (int p = 0; p < 100; ++p) {
    const LinearProgram a = testing::random_feasible_program(rng, 20, 5);
    const Eigen::VectorXd shift = 0.5 * testing::random_direction(rng, 5);  // rows moved
    const LinearProgram b_on_a(a.A(), a.row_lower() + shift, a.row_upper() + shift, a.col_lower(),
                               a.col_upper());
    BoundedSimplex on_a(a), on_b(b_on_a);
    ClpSolver oracle(b_on_a);
    const Eigen::VectorXd c = testing::random_direction(rng, 20);
    const LpResult foreign = on_a.maximize(c);
    ASSERT_TRUE(foreign.optimal());
    const LpResult r = on_b.maximize(c, &foreign.basis);
    const LpResult expected = oracle.maximize(c);
    ASSERT_EQ(r.status, expected.status) << r.message;
    if (!r.optimal()) continue;
    EXPECT_NEAR(r.objective, expected.objective, 1e-8 * (1 + testing::objective_scale(b_on_a, c, r.x)));
    EXPECT_LE(testing::scaled_violation(b_on_a, r.x), 1e-8);
    repaired += b_on_a.max_relative_violation(foreign.x) > 1e-6;
  }
  EXPECT_GT(repaired, 20);  // the start was often infeasible for the new set
}

TEST(BoundedSimplex, DualSimplexRepairsDegenerateWarmStarts) {
  // Degenerate programs (integer data, rows through vertices, parallel rows): the optimal basis
  // for the objective, dual feasible for moved row bounds, is repaired by the dual simplex; the
  // answers equal CLP's, infeasible moves included.
  std::mt19937 rng(32);
  std::uniform_int_distribution<int> move(-1, 1);
  int compared = 0;
  for (int p = 0; p < 300; ++p) {
    const LinearProgram a = testing::random_degenerate_program(rng, 6, 4);
    Eigen::VectorXd shift(4);
    for (Eigen::Index i = 0; i < 4; ++i) shift(i) = move(rng);
    const Eigen::VectorXd lower = a.row_lower() + shift, upper = a.row_upper() + shift;
    const LinearProgram b(a.A(), lower, upper, a.col_lower(), a.col_upper());
    BoundedSimplex on_a(a);
    if (!on_a.feasible()) continue;
    ClpSolver oracle(b);
    const Eigen::VectorXd c = testing::random_direction(rng, 6);
    const LpResult own = on_a.maximize(c);
    if (!own.optimal()) continue;
    const LpResult r = on_a.maximize(c, lower, upper, &own.basis);
    const LpResult expected = oracle.maximize(c);
    ASSERT_EQ(r.status, expected.status) << p << ": " << r.message;
    ++compared;
    if (!r.optimal()) continue;
    EXPECT_NEAR(r.objective, expected.objective, 1e-8 * (1 + testing::objective_scale(b, c, r.x))) << p;
    EXPECT_LE(testing::scaled_violation(b, r.x), 1e-8) << p;
  }
  EXPECT_GT(compared, 150);
}

TEST(BoundedSimplex, HandlesRedundantAndInconsistentEqualityRows) {
  // Row 2 = row 0 + row 1: rank 2 of 3.
  Eigen::MatrixXd A_eq(3, 4);
  A_eq << 1, 1, 0, 0, 0, 1, 1, 1, 1, 2, 1, 1;
  const Eigen::Vector4d lo = Eigen::Vector4d::Zero(), hi = Eigen::Vector4d::Ones();
  const Eigen::MatrixXd none(0, 4);
  const LinearProgram consistent = LinearProgram::from_equalities_and_inequalities(
      A_eq, Eigen::Vector3d(1, 1.5, 2.5), none, Eigen::VectorXd(0), lo, hi);
  BoundedSimplex simplex(consistent);
  ASSERT_TRUE(simplex.feasible()) << simplex.phase_one().message;
  // max x3: x0 + x1 = 1, x1 + x2 + x3 = 1.5 → x3 = 1 (x1 = 0.5, x2 = 0).
  const LpResult r = simplex.maximize(Eigen::Vector4d(0, 0, 0, 1));
  ASSERT_TRUE(r.optimal()) << r.message;
  EXPECT_NEAR(r.objective, 1.0, 1e-12);
  EXPECT_LE(consistent.max_relative_violation(r.x), 1e-12);
  const LinearProgram inconsistent = LinearProgram::from_equalities_and_inequalities(
      A_eq, Eigen::Vector3d(1, 1.5, 2.4), none, Eigen::VectorXd(0), lo, hi);
  BoundedSimplex empty(inconsistent);
  EXPECT_FALSE(empty.feasible());
  EXPECT_EQ(empty.phase_one().status, LpStatus::infeasible);
  const LpResult e = empty.maximize(Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_EQ(e.status, LpStatus::infeasible);
  EXPECT_TRUE(std::isnan(e.objective));
  EXPECT_EQ(e.message.rfind("BoundedSimplex phase 1: the feasible set is empty", 0), 0u) << e.message;
}

TEST(BoundedSimplex, ReportsTheIterationLimitHonestly) {
  std::mt19937 rng(10);
  const LinearProgram lp = testing::random_feasible_program(rng, 50, 6);
  const Eigen::VectorXd c = testing::random_direction(rng, 50);
  // Rows that never bind: phase 1 has nothing to do, phase 2 flips bounds one pivot at a time.
  const LinearProgram loose(lp.A(), Eigen::VectorXd::Constant(6, -kInf),
                            Eigen::VectorXd::Constant(6, kInf), lp.col_lower(), lp.col_upper());
  LpOptions options;
  options.max_iterations = 2;
  BoundedSimplex limited(loose, options);
  ASSERT_TRUE(limited.feasible());
  EXPECT_EQ(limited.phase_one().iterations, 0);
  const LpResult r = limited.maximize(c);
  EXPECT_EQ(r.status, LpStatus::iteration_limit);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_FALSE(r.basis.empty());
  EXPECT_EQ(r.message,
            "BoundedSimplex: stopped at the iteration limit (2 iterations, "
            "LpOptions::max_iterations) before reaching an optimum");
  EXPECT_TRUE(BoundedSimplex(loose).maximize(c).optimal());
  // Phase 1 needing more than one pivot stops at the limit too, and every solve says so.
  ASSERT_GT(BoundedSimplex(lp).phase_one().iterations, 1);
  options.max_iterations = 1;
  BoundedSimplex phase_one_limited(lp, options);
  EXPECT_FALSE(phase_one_limited.feasible());
  EXPECT_EQ(phase_one_limited.phase_one().status, LpStatus::iteration_limit);
  EXPECT_EQ(phase_one_limited.phase_one().message,
            "BoundedSimplex phase 1: no feasible point within the iteration limit (1 iterations, "
            "LpOptions::max_iterations)");
  const LpResult p1 = phase_one_limited.maximize(c);
  EXPECT_EQ(p1.status, LpStatus::iteration_limit);
  EXPECT_EQ(p1.message, phase_one_limited.phase_one().message);
}

TEST(BoundedSimplex, ReplacesASingularWarmStart) {
  // Two equal columns cannot both be basic.
  Eigen::MatrixXd A(2, 3);
  A << 1, 1, 0, 2, 2, 1;
  const LinearProgram lp(A, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 3), Eigen::Vector3d::Zero(),
                         Eigen::Vector3d::Ones());
  BoundedSimplex simplex(lp);
  using S = VariableStatus;
  const LpBasis singular{{S::basic, S::basic, S::at_lower}, {S::at_lower, S::at_lower}};
  const LpResult r = simplex.maximize(Eigen::Vector3d(1, 0, 1), &singular);
  ASSERT_TRUE(r.optimal()) << r.message;
  EXPECT_NEAR(r.objective, 2.0, 1e-12);  // x0 + x1 ≤ 1 and x2 ≤ 1
  EXPECT_EQ(r.message.rfind("the warm start basis is singular, started from the phase 1 basis; ", 0),
            0u)
      << r.message;
}

TEST(BoundedSimplex, IsDeterministicAndCopyable) {
  std::mt19937 rng(12);
  const LinearProgram lp = testing::random_degenerate_program(rng, 30, 5);
  BoundedSimplex simplex(lp);
  const Eigen::VectorXd c1 = random_objective(rng, lp, Family::degenerate);
  const Eigen::VectorXd c2 = random_objective(rng, lp, Family::degenerate);
  const LpResult first = simplex.maximize(c1);
  (void)simplex.maximize(c2);
  BoundedSimplex copy = simplex;
  const LpResult later = simplex.maximize(c1);  // the same whatever came before
  EXPECT_EQ(later.x, first.x);
  EXPECT_EQ(later.basis.columns, first.basis.columns);
  EXPECT_EQ(copy.maximize(c1).x, first.x);
  BoundedSimplex moved = std::move(copy);
  EXPECT_EQ(moved.maximize(c1).x, first.x);
  copy = moved;
  EXPECT_EQ(copy.program().num_variables(), 30);
}

TEST(BoundedSimplex, ChecksTheRefactorizationInterval) {
  Eigen::MatrixXd A(1, 2);
  A << 1, 1;
  const LinearProgram lp(A, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1),
                         Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones());
  LpOptions options;
  options.refactorization_interval = 0;
  EXPECT_EQ(message_of([&] { BoundedSimplex s(lp, options); }),
            "BoundedSimplex: argument 'options.refactorization_interval' is 0, expected at least 1");
  EXPECT_EQ(BoundedSimplex(lp).options().refactorization_interval,
            LpOptions{}.refactorization_interval);
}

}  // namespace
}  // namespace capkit
