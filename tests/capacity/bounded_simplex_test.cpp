#include "capkit/capacity/lp/bounded_simplex.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <sstream>

#include "capkit/capacity/lp/clp_solver.hpp"
#include "lp_test_support.hpp"

namespace capkit {
namespace {

using testing::invalid_argument_message;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The magnitude an objective value is compared against: Σ |c_j| · (|x_j| + finite |bounds|).
double objective_scale(const LinearProgram& lp, const Eigen::VectorXd& c, const Eigen::VectorXd& x) {
  double s = 0.0;
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    double b = std::abs(x(j));
    for (double v : {lp.col_lower()(j), lp.col_upper()(j)})
      if (std::isfinite(v)) b = std::max(b, std::abs(v));
    s += std::abs(c(j)) * b;
  }
  return s;
}

// Largest violation of any bound by x, relative to the magnitude of its terms: Σ_j |A_ij| m_j for
// row i, m_j for column j, where m_j = max(|x_j|, finite |bounds of x_j|). Scale-free.
double scaled_violation(const LinearProgram& lp, const Eigen::VectorXd& x) {
  Eigen::VectorXd size = x.cwiseAbs();
  for (Eigen::Index j = 0; j < x.size(); ++j)
    for (double b : {lp.col_lower()(j), lp.col_upper()(j)})
      if (std::isfinite(b)) size(j) = std::max(size(j), std::abs(b));
  double worst = 0.0;
  auto account = [&worst](double v, double lower, double upper, double magnitude) {
    if (magnitude == 0.0) magnitude = 1.0;
    if (v < lower) worst = std::max(worst, (lower - v) / magnitude);
    if (v > upper) worst = std::max(worst, (v - upper) / magnitude);
  };
  const Eigen::VectorXd activity = lp.A() * x;
  const Eigen::VectorXd magnitude = lp.A().cwiseAbs() * size;
  for (Eigen::Index i = 0; i < lp.num_rows(); ++i)
    account(activity(i), lp.row_lower()(i), lp.row_upper()(i), magnitude(i));
  for (Eigen::Index j = 0; j < lp.num_variables(); ++j)
    account(x(j), lp.col_lower()(j), lp.col_upper()(j), size(j));
  return worst;
}

// Random LP families of the sweep against CLP.
enum class Family { generic, degenerate, infeasible, unbounded };

LinearProgram degenerate_program(std::mt19937& rng, Eigen::Index n, Eigen::Index m) {
  std::uniform_int_distribution<int> entry(-1, 2), coin(0, 1), die(0, 9);
  Eigen::MatrixXd A(m, n);
  Eigen::VectorXd lower(n), upper(n), corner(n), row_lower(m), row_upper(m);
  for (Eigen::Index j = 0; j < n; ++j) {
    lower(j) = -coin(rng);
    const int kind = die(rng);
    upper(j) = kind < 2 ? lower(j) : (kind < 6 ? lower(j) + 1 : 1.0);  // some zero-width boxes
    corner(j) = coin(rng) ? upper(j) : lower(j);                        // a vertex of the box
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    const int kind = die(rng);
    if (i > 0 && kind < 3) {  // a duplicated (possibly scaled) row: rank-deficient rows
      std::uniform_int_distribution<Eigen::Index> pick(0, i - 1);
      const Eigen::Index k = pick(rng);
      const double f = coin(rng) ? 1.0 : 2.0;
      A.row(i) = f * A.row(k);
      row_lower(i) = f * row_lower(k);
      row_upper(i) = f * row_upper(k);
      continue;
    }
    for (Eigen::Index j = 0; j < n; ++j) A(i, j) = entry(rng) == 2 ? 0.0 : entry(rng);
    const double through = A.row(i).dot(corner);  // rows through the corner: degenerate vertex
    row_lower(i) = kind < 6 ? through : (kind < 8 ? -kInf : through - 1.0);
    row_upper(i) = kind < 6 ? through : (kind < 8 ? through : kInf);
  }
  return LinearProgram(A, row_lower, row_upper, lower, upper);
}

LinearProgram random_program(std::mt19937& rng, Family family, Eigen::Index n, Eigen::Index m) {
  switch (family) {
    case Family::generic: return testing::random_feasible_program(rng, n, m);
    case Family::degenerate: return degenerate_program(rng, n, m);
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
  std::uniform_int_distribution<int> die(0, 9), small(-1, 1);
  const Eigen::Index n = lp.num_variables();
  if (family == Family::degenerate) {
    const int kind = die(rng);
    if (kind < 3 && lp.num_rows() > 0) {  // parallel to a row normal: a whole face is optimal
      std::uniform_int_distribution<Eigen::Index> pick(0, lp.num_rows() - 1);
      return lp.A().row(pick(rng)).transpose();
    }
    if (kind < 6) {  // small integers: ties everywhere
      Eigen::VectorXd c(n);
      for (Eigen::Index j = 0; j < n; ++j) c(j) = small(rng);
      return c;
    }
  }
  return testing::random_direction(rng, n);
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
        const double scale = 1.0 + objective_scale(lp, c, oracle.x);
        if (std::abs(ours.objective - oracle.objective) > 1e-8 * scale)
          why << "objective " << ours.objective << " vs CLP " << oracle.objective;
        else if (scaled_violation(lp, ours.x) > 1e-8)
          why << "x violates the constraints by " << scaled_violation(lp, ours.x);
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

// 10⁵ LPs in all over the four families (each a separate test to keep each under a few seconds).
TEST(BoundedSimplex, AgreesWithClpOnRandomPrograms) {
  const SweepCounts counts = sweep_against_clp(Family::generic, 4000, 10, 1);
  EXPECT_EQ(counts.disagreements, 0);
  EXPECT_EQ(counts.optimal, 40000);
}

TEST(BoundedSimplex, AgreesWithClpOnDegeneratePrograms) {
  const SweepCounts counts = sweep_against_clp(Family::degenerate, 4000, 10, 2);
  EXPECT_EQ(counts.disagreements, 0);
  EXPECT_EQ(counts.optimal, 40000);
}

TEST(BoundedSimplex, AgreesWithClpOnInfeasiblePrograms) {
  const SweepCounts counts = sweep_against_clp(Family::infeasible, 5000, 2, 3);
  EXPECT_EQ(counts.disagreements, 0);
  EXPECT_EQ(counts.infeasible, 10000);
}

TEST(BoundedSimplex, AgreesWithClpOnProgramsWithUnboundedVariables) {
  const SweepCounts counts = sweep_against_clp(Family::unbounded, 2500, 4, 4);
  EXPECT_EQ(counts.disagreements, 0);
  EXPECT_GT(counts.unbounded, 1000);  // both outcomes occur in numbers
  EXPECT_GT(counts.optimal, 1000);
}

TEST(BoundedSimplex, MatchesBruteForceVerticesOnTinyPrograms) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Index n = 1 + trial % 5, m = trial % 4;
    const bool degenerate = trial % 2 == 1 && m > 0;
    const LinearProgram lp = degenerate ? degenerate_program(rng, n, m)
                                        : testing::random_feasible_program(rng, n, m);
    BoundedSimplex simplex(lp);
    ASSERT_TRUE(simplex.feasible()) << simplex.phase_one().message;
    EXPECT_LE(lp.max_relative_violation(simplex.phase_one().x), 1e-9);
    for (int k = 0; k < 4; ++k) {
      const Eigen::VectorXd c =
          random_objective(rng, lp, degenerate ? Family::degenerate : Family::generic);
      const auto oracle = testing::brute_force_maximum(lp, c);
      ASSERT_TRUE(oracle.has_value());
      const LpResult r = simplex.maximize(c);
      ASSERT_EQ(r.status, LpStatus::optimal) << r.message;
      EXPECT_NEAR(r.objective, *oracle, 1e-9 * (1.0 + std::abs(*oracle))) << "trial " << trial;
      EXPECT_LE(lp.max_relative_violation(r.x), 1e-9);
    }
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
                    1e-9 * (1.0 + objective_scale(lp, c, cold.x)));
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

TEST(BoundedSimplex, WarmStartsFromClpBasesAndClpFromOurs) {
  std::mt19937 rng(8);
  const LinearProgram lp = testing::random_feasible_program(rng, 40, 6);
  BoundedSimplex simplex(lp);
  ClpSolver clp(lp);
  const Eigen::VectorXd c = testing::random_direction(rng, 40);
  const LpResult from_clp = clp.maximize(c);
  const LpResult ours = simplex.maximize(c, &from_clp.basis);
  ASSERT_TRUE(ours.optimal()) << ours.message;
  EXPECT_EQ(ours.iterations, 0);
  EXPECT_NEAR(ours.objective, from_clp.objective, 1e-9 * (1 + std::abs(ours.objective)));
  const Eigen::VectorXd c2 = testing::random_direction(rng, 40);
  const LpResult ours2 = simplex.maximize(c2);
  const LpResult clp2 = clp.maximize(c2 + 1e-3 * c, &ours2.basis);
  ASSERT_TRUE(clp2.optimal()) << clp2.message;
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
    EXPECT_NEAR(r.objective, expected.objective, 1e-8 * (1 + objective_scale(b_on_a, c, r.x)));
    EXPECT_LE(scaled_violation(b_on_a, r.x), 1e-8);
    repaired += b_on_a.max_relative_violation(foreign.x) > 1e-6;
  }
  EXPECT_GT(repaired, 20);  // the start was often infeasible for the new set
}

TEST(BoundedSimplex, RowBoundsForOneSolveEqualAFreshProgram) {
  // maximize/minimize with row bounds replaced for one solve = CLP on the program with those
  // bounds, from a warm start of the old bounds or from none; the instance's own bounds return.
  std::mt19937 rng(31);
  int repaired = 0, empty = 0;
  for (int p = 0; p < 100; ++p) {
    const LinearProgram a = testing::random_feasible_program(rng, 20, 5);
    const Eigen::VectorXd shift = (p % 4 == 0 ? 3.0 : 0.5) * testing::random_direction(rng, 5);
    const Eigen::VectorXd lower = a.row_lower() + shift, upper = a.row_upper() + shift;
    const LinearProgram b(a.A(), lower, upper, a.col_lower(), a.col_upper());
    BoundedSimplex on_a(a);
    ClpSolver oracle(b), oracle_a(a);
    const Eigen::VectorXd c = testing::random_direction(rng, 20);
    const LpResult own = on_a.maximize(c);
    ASSERT_TRUE(own.optimal());
    const LpResult expected = oracle.maximize(c);
    for (const LpBasis* warm : {&own.basis, static_cast<const LpBasis*>(nullptr)}) {
      const LpResult r = on_a.maximize(c, lower, upper, warm);
      ASSERT_EQ(r.status, expected.status) << r.message;
      if (!r.optimal()) {
        EXPECT_NE(r.message.find("the feasible set is empty for these row bounds"), std::string::npos)
            << r.message;
        continue;
      }
      EXPECT_NEAR(r.objective, expected.objective, 1e-8 * (1 + objective_scale(b, c, r.x)));
      EXPECT_LE(scaled_violation(b, r.x), 1e-8);
      const LpResult low = on_a.minimize(c, lower, upper, warm);
      ASSERT_TRUE(low.optimal()) << low.message;
      EXPECT_NEAR(low.objective, oracle.minimize(c).objective, 1e-8 * (1 + objective_scale(b, c, low.x)));
    }
    empty += !expected.optimal();
    repaired += expected.optimal() && b.max_relative_violation(own.x) > 1e-6;
    // The instance's own bounds are back: the same optimum as before, for another objective too.
    const Eigen::VectorXd c2 = testing::random_direction(rng, 20);
    const LpResult again = on_a.maximize(c2, &own.basis);
    ASSERT_TRUE(again.optimal());
    EXPECT_NEAR(again.objective, oracle_a.maximize(c2).objective, 1e-8 * (1 + objective_scale(a, c2, again.x)));
    EXPECT_EQ(on_a.phase_one().status, LpStatus::optimal);
  }
  EXPECT_GT(repaired, 20);  // the warm start was often infeasible for the new bounds
  EXPECT_GT(empty, 3);      // and some new bounds leave the set empty
}

TEST(BoundedSimplex, DualSimplexRepairsDegenerateWarmStarts) {
  // Degenerate programs (integer data, rows through vertices, parallel rows): the optimal basis
  // for the objective, dual feasible for moved row bounds, is repaired by the dual simplex; the
  // answers equal CLP's, infeasible moves included.
  std::mt19937 rng(32);
  std::uniform_int_distribution<int> move(-1, 1);
  int compared = 0;
  for (int p = 0; p < 300; ++p) {
    const LinearProgram a = degenerate_program(rng, 6, 4);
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
    EXPECT_NEAR(r.objective, expected.objective, 1e-8 * (1 + objective_scale(b, c, r.x))) << p;
    EXPECT_LE(scaled_violation(b, r.x), 1e-8) << p;
  }
  EXPECT_GT(compared, 150);
}

TEST(BoundedSimplex, RowBoundsForOneSolveAreChecked) {
  Eigen::MatrixXd A(2, 2);
  A << 1, 1, 1, -1;
  const LinearProgram lp(A, Eigen::Vector2d(0, -kInf), Eigen::Vector2d(1, 1), Eigen::Vector2d::Zero(),
                         Eigen::Vector2d::Ones());
  BoundedSimplex simplex(lp);
  const Eigen::Vector2d c(1, 1);
  EXPECT_EQ(invalid_argument_message([&] {
              (void)simplex.maximize(c, Eigen::Vector3d(0, 0, 0), Eigen::Vector2d(1, 1));
            }),
            "BoundedSimplex::maximize: argument 'row_lower' has size 3, expected 2 (the rows of A)");
  EXPECT_EQ(invalid_argument_message([&] {
              (void)simplex.minimize(c, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
            }),
            "BoundedSimplex::minimize: argument 'row_lower' has entry 0 at 1, expected a finite "
            "number exactly where the program's row_lower is finite");
  EXPECT_EQ(invalid_argument_message([&] {
              (void)simplex.maximize(c, Eigen::Vector2d(0, -kInf), Eigen::Vector2d(std::nan(""), 1));
            }),
            "BoundedSimplex::maximize: argument 'row_upper' has entry nan at 0, expected a finite "
            "number exactly where the program's row_upper is finite");
  EXPECT_EQ(invalid_argument_message([&] {
              (void)simplex.maximize(c, Eigen::Vector2d(2, -kInf), Eigen::Vector2d(1, 1));
            }),
            "BoundedSimplex::maximize: argument 'row_upper' is 1 at index 0, below 'row_lower' = 2; "
            "expected row_lower <= row_upper (limits are never swapped)");
}

TEST(BoundedSimplex, ScaledDataGivesScaledAnswers) {
  std::mt19937 rng(9);
  for (int p = 0; p < 20; ++p) {
    const LinearProgram lp = testing::random_feasible_program(rng, 10 + p, 1 + p % 6);
    const Eigen::VectorXd c = testing::random_direction(rng, lp.num_variables());
    BoundedSimplex reference(lp);
    const LpResult base = reference.maximize(c);
    ASSERT_TRUE(base.optimal());
    for (double s : {1e-9, 1e-4, 1e4, 1e9}) {
      for (double a : {1e-9, 1e9}) {
        // x → s x, A → a A (row bounds a s), c → c / s: the objective is unchanged.
        const LinearProgram scaled(lp.A() * a, lp.row_lower() * (a * s), lp.row_upper() * (a * s),
                                   lp.col_lower() * s, lp.col_upper() * s);
        BoundedSimplex simplex(scaled);
        const LpResult r = simplex.maximize(c / s);
        ASSERT_TRUE(r.optimal()) << "scale " << s << ", " << a << ": " << r.message;
        EXPECT_NEAR(r.objective, base.objective, 1e-9 * (1 + objective_scale(lp, c, base.x)))
            << "scale " << s << ", " << a;
        EXPECT_LE(scaled_violation(scaled, r.x), 1e-9);
      }
    }
  }
}

TEST(BoundedSimplex, SolvesBealesCyclingExample) {
  // Beale (1955): Dantzig's rule with the smallest-index ratio tie-break cycles on it.
  // min −3/4 x0 + 20 x1 − 1/2 x2 + 6 x3  s.t.  1/4 x0 − 8 x1 − x2 + 9 x3 ≤ 0,
  // 1/2 x0 − 12 x1 − 1/2 x2 + 3 x3 ≤ 0,  x2 ≤ 1,  x ≥ 0.  Optimum −5/4 at (1, 0, 1, 0).
  Eigen::MatrixXd A(3, 4);
  A << 0.25, -8, -1, 9, 0.5, -12, -0.5, 3, 0, 0, 1, 0;
  const LinearProgram lp(A, Eigen::Vector3d::Constant(-kInf), Eigen::Vector3d(0, 0, 1),
                         Eigen::Vector4d::Zero(), Eigen::Vector4d::Constant(kInf));
  BoundedSimplex simplex(lp);
  const LpResult r = simplex.minimize(Eigen::Vector4d(-0.75, 20, -0.5, 6));
  ASSERT_TRUE(r.optimal()) << r.message;
  EXPECT_NEAR(r.objective, -1.25, 1e-12);
  EXPECT_NEAR((r.x - Eigen::Vector4d(1, 0, 1, 0)).norm(), 0.0, 1e-12);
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

TEST(BoundedSimplex, ReportsUnboundedness) {
  Eigen::MatrixXd A(1, 2);
  A << 1, -1;
  const LinearProgram open(A, Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Ones(1),
                           Eigen::Vector2d(0, -kInf), Eigen::Vector2d::Constant(kInf));
  BoundedSimplex simplex(open);
  const LpResult u = simplex.maximize(Eigen::Vector2d(1, 1));
  EXPECT_EQ(u.status, LpStatus::unbounded);
  EXPECT_EQ(u.objective, kInf);
  EXPECT_EQ(u.message, "BoundedSimplex: the objective is unbounded on the feasible set");
  EXPECT_EQ(simplex.minimize(Eigen::Vector2d(1, -1)).objective, -kInf);
  EXPECT_NEAR(simplex.minimize(Eigen::Vector2d(1, 1)).objective, -1.0, 1e-12);  // x1 ≥ x0 − 1
  const LpResult b = simplex.maximize(Eigen::Vector2d(1, -1));
  ASSERT_TRUE(b.optimal()) << b.message;
  EXPECT_NEAR(b.objective, 1.0, 1e-12);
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
  const LinearProgram lp = degenerate_program(rng, 30, 5);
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

TEST(BoundedSimplex, ChecksItsInputs) {
  Eigen::MatrixXd A(1, 2);
  A << 1, 1;
  const LinearProgram lp(A, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1),
                         Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones());
  BoundedSimplex simplex(lp);
  EXPECT_EQ(invalid_argument_message([&] { (void)simplex.maximize(Eigen::Vector3d(1, 1, 1)); }),
            "BoundedSimplex::maximize: argument 'c' has size 3, expected 2 (the variables of the "
            "LinearProgram)");
  EXPECT_EQ(invalid_argument_message([&] { (void)simplex.minimize(Eigen::Vector2d(kInf, 1)); }),
            "BoundedSimplex::minimize: argument 'c' has a non-finite entry inf at (0, 0), expected "
            "finite numbers");
  using S = VariableStatus;
  const LpBasis two_basic{{S::basic, S::basic}, {S::at_lower}};
  EXPECT_EQ(invalid_argument_message(
                [&] { (void)simplex.maximize(Eigen::Vector2d(1, 1), &two_basic); }),
            "BoundedSimplex::maximize: argument 'warm_start' has 2 basic entries, expected 1 (the "
            "rows of A)");
  auto with = [&](auto change) {
    LpOptions options;
    change(options);
    return invalid_argument_message([&] { BoundedSimplex s(lp, options); });
  };
  EXPECT_EQ(with([](LpOptions& o) { o.max_iterations = -3; }),
            "BoundedSimplex: argument 'options.max_iterations' is -3, expected at least 1");
  EXPECT_EQ(with([](LpOptions& o) { o.primal_tolerance = std::nan(""); }),
            "BoundedSimplex: argument 'options.primal_tolerance' is nan, expected a finite number > 0");
  EXPECT_EQ(with([](LpOptions& o) { o.dual_tolerance = 0; }),
            "BoundedSimplex: argument 'options.dual_tolerance' is 0, expected a finite number > 0");
  EXPECT_EQ(with([](LpOptions& o) { o.refactorization_interval = 0; }),
            "BoundedSimplex: argument 'options.refactorization_interval' is 0, expected at least 1");
  EXPECT_EQ(simplex.options().refactorization_interval, LpOptions{}.refactorization_interval);
}

}  // namespace
}  // namespace capkit
