// What every LpSolver does, proven once for both solvers (ClpSolver, BoundedSimplex) through the
// interface: optima against brute-force vertex enumeration, statuses, warm starts, row bounds for
// one solve, scaling, and every argument check with its message.
#include "capkit/capacity/lp/lp_solver.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <memory>
#include <ostream>
#include <random>
#include <string>

#include "capkit/capacity/lp/bounded_simplex.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "error_message.hpp"
#include "lp/lp_test_support.hpp"

namespace capkit {
namespace {

using testing::message_of;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One solver under test: its class name (as argument checks name it), how its result messages
// begin, and how to build one.
struct Solver {
  std::string name;
  std::string says;
  std::function<std::unique_ptr<LpSolver>(const LinearProgram&, const LpOptions&)> build;
};

void PrintTo(const Solver& solver, std::ostream* os) { *os << solver.name; }

template <class S>
Solver solver_of(const char* name, const char* says) {
  return {name, says, [](const LinearProgram& lp, const LpOptions& options) {
            return std::unique_ptr<LpSolver>(std::make_unique<S>(lp, options));
          }};
}

class LpSolverTest : public ::testing::TestWithParam<Solver> {
 protected:
  [[nodiscard]] std::unique_ptr<LpSolver> make(const LinearProgram& lp,
                                               const LpOptions& options = {}) const {
    return GetParam().build(lp, options);
  }
  // "<solver>::<method>: argument "
  [[nodiscard]] std::string argument(const char* method) const {
    return GetParam().name + "::" + method + ": argument ";
  }
};

INSTANTIATE_TEST_SUITE_P(Solvers, LpSolverTest,
                         ::testing::Values(solver_of<ClpSolver>("ClpSolver", "CLP: "),
                                           solver_of<BoundedSimplex>("BoundedSimplex",
                                                                     "BoundedSimplex: ")),
                         [](const ::testing::TestParamInfo<Solver>& solver) { return solver.param.name; });

// max x + y  s.t.  x + 2y ≤ 4,  3x + y ≤ 6,  x, y ≥ 0  →  (8/5, 6/5), value 14/5.
LinearProgram textbook_program() {
  Eigen::MatrixXd A(2, 2);
  A << 1, 2, 3, 1;
  return LinearProgram(A, Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d(4, 6),
                       Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(kInf));
}

TEST_P(LpSolverTest, SolvesTheTextbookProgram) {
  const auto solver = make(textbook_program());
  const LpResult max = solver->maximize(Eigen::Vector2d(1, 1));
  ASSERT_EQ(max.status, LpStatus::optimal) << max.message;
  EXPECT_TRUE(max.optimal());
  EXPECT_NEAR(max.x(0), 1.6, 1e-12);
  EXPECT_NEAR(max.x(1), 1.2, 1e-12);
  EXPECT_NEAR(max.objective, 2.8, 1e-12);
  EXPECT_EQ(max.message.rfind(GetParam().says + "optimal after ", 0), 0u) << max.message;
  using S = VariableStatus;
  EXPECT_EQ(max.basis.columns, (std::vector<S>{S::basic, S::basic}));
  EXPECT_EQ(max.basis.rows, (std::vector<S>{S::at_upper, S::at_upper}));
  const LpResult min = solver->minimize(Eigen::Vector2d(1, 1));
  ASSERT_EQ(min.status, LpStatus::optimal) << min.message;
  EXPECT_NEAR(min.objective, 0.0, 1e-12);
  EXPECT_EQ(min.basis.columns, (std::vector<S>{S::at_lower, S::at_lower}));
  EXPECT_EQ(min.basis.rows, (std::vector<S>{S::basic, S::basic}));
  EXPECT_EQ(solver->program().num_variables(), 2);
  EXPECT_EQ(solver->options().max_iterations, LpOptions{}.max_iterations);
}

// Several objectives per instance (warm starts in sequence), random and degenerate programs, both
// senses; the optimum's basis matches its point.
TEST_P(LpSolverTest, MatchesBruteForceVerticesOnTinyPrograms) {
  std::mt19937 rng(5);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Index n = 1 + trial % 5, m = trial % 4;
    const bool degenerate = trial % 2 == 1 && m > 0;
    const LinearProgram lp = degenerate ? testing::random_degenerate_program(rng, n, m)
                                        : testing::random_feasible_program(rng, n, m);
    const auto solver = make(lp);
    for (int k = 0; k < 4; ++k) {
      const Eigen::VectorXd c = degenerate ? testing::random_degenerate_objective(rng, lp)
                                           : testing::random_direction(rng, n);
      const auto oracle = testing::brute_force_maximum(lp, c);
      ASSERT_TRUE(oracle.has_value());
      const LpResult max = solver->maximize(c);
      ASSERT_EQ(max.status, LpStatus::optimal) << max.message;
      EXPECT_NEAR(max.objective, *oracle, 1e-9 * (1.0 + std::abs(*oracle))) << "trial " << trial;
      EXPECT_LE(lp.max_relative_violation(max.x), 1e-9);
      EXPECT_TRUE(testing::basis_matches_point(lp, max.basis, max.x)) << "trial " << trial;
      const auto min_oracle = testing::brute_force_maximum(lp, -c);
      const LpResult min = solver->minimize(c);
      ASSERT_EQ(min.status, LpStatus::optimal) << min.message;
      EXPECT_NEAR(min.objective, -*min_oracle, 1e-9 * (1.0 + std::abs(*min_oracle)))
          << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1200);
}

TEST_P(LpSolverTest, WarmStartFromAnOptimalBasisNeedsNoPivots) {
  std::mt19937 rng(7);
  const LinearProgram lp = testing::random_feasible_program(rng, 30, 4);
  const auto solver = make(lp);
  const Eigen::VectorXd c1 = testing::random_direction(rng, 30);
  const Eigen::VectorXd c2 = testing::random_direction(rng, 30);
  const LpResult first = solver->maximize(c1);
  ASSERT_TRUE(first.optimal());
  EXPECT_GT(first.iterations, 0);
  const LpResult second = solver->maximize(c2);
  ASSERT_TRUE(second.optimal());
  // From the basis of c1, c1 is already optimal.
  const LpResult again = solver->maximize(c1, &first.basis);
  ASSERT_TRUE(again.optimal());
  EXPECT_EQ(again.iterations, 0);
  EXPECT_NEAR(again.objective, first.objective, 1e-9 * (1 + std::abs(first.objective)));
  // A fresh solver agrees on c2 whatever its start.
  const LpResult cold = make(lp)->maximize(c2);
  EXPECT_NEAR(cold.objective, second.objective, 1e-9 * (1 + std::abs(cold.objective)));
  // The form writing into a kept result gives the same answer.
  LpResult into;
  solver->maximize(c1, &first.basis, into);
  EXPECT_EQ(into.x, again.x);
  EXPECT_EQ(into.message, again.message);
}

TEST_P(LpSolverTest, ReportsInfeasibleAndUnbounded) {
  // x0 + x1 = 5 with both in [0, 1]: empty.
  const LinearProgram empty(Eigen::MatrixXd::Ones(1, 2), Eigen::VectorXd::Constant(1, 5),
                            Eigen::VectorXd::Constant(1, 5), Eigen::Vector2d::Zero(),
                            Eigen::Vector2d::Ones());
  const LpResult r = make(empty)->maximize(Eigen::Vector2d(1, 0));
  EXPECT_EQ(r.status, LpStatus::infeasible);
  EXPECT_FALSE(r.optimal());
  EXPECT_TRUE(std::isnan(r.objective));
  EXPECT_TRUE(r.basis.empty());
  EXPECT_NE(r.message.find("the feasible set is empty"), std::string::npos) << r.message;

  // x0 − x1 ≤ 1 with x0 ≥ 0, x1 free: unbounded along (1, 1) and (0, −1), bounded along (1, −1).
  Eigen::MatrixXd A(1, 2);
  A << 1, -1;
  const LinearProgram open(A, Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Ones(1),
                           Eigen::Vector2d(0, -kInf), Eigen::Vector2d::Constant(kInf));
  const auto solver = make(open);
  const LpResult u = solver->maximize(Eigen::Vector2d(1, 1));
  EXPECT_EQ(u.status, LpStatus::unbounded);
  EXPECT_EQ(u.objective, kInf);
  EXPECT_FALSE(u.basis.empty());
  EXPECT_EQ(u.message.rfind(GetParam().says + "the objective is unbounded on the feasible set", 0),
            0u)
      << u.message;
  EXPECT_EQ(solver->minimize(Eigen::Vector2d(1, -1)).objective, -kInf);
  EXPECT_NEAR(solver->minimize(Eigen::Vector2d(1, 1)).objective, -1.0, 1e-12);  // x1 ≥ x0 − 1
  const LpResult b = solver->maximize(Eigen::Vector2d(1, -1));
  ASSERT_TRUE(b.optimal()) << b.message;
  EXPECT_NEAR(b.objective, 1.0, 1e-12);
  // Both variables free: unbounded below along (1, 1) too.
  const LinearProgram both_free(A, Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Ones(1),
                           Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d::Constant(kInf));
  const LpResult u_min = make(both_free)->minimize(Eigen::Vector2d(1, 1));
  EXPECT_EQ(u_min.status, LpStatus::unbounded);
  EXPECT_EQ(u_min.objective, -kInf);

  // Empty and with an unbounded direction: reported as infeasible, not unbounded.
  Eigen::MatrixXd B(2, 2);
  B << 1, 1, 1, 1;
  const LinearProgram empty_open(B, Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 3),
                                 Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d::Constant(kInf));
  const auto both = make(empty_open);
  EXPECT_EQ(both->maximize(Eigen::Vector2d(1, 0)).status, LpStatus::infeasible);
  EXPECT_EQ(both->maximize(Eigen::Vector2d(0, 1)).status, LpStatus::infeasible);
}

TEST_P(LpSolverTest, NeverCallsAFeasibleProgramWithFreeVariablesInfeasible) {
  // Feasible by construction; CLP's dual simplex alone calls some of these (unbounded ones)
  // primal infeasible, which ClpSolver must correct.
  std::mt19937 rng(4);
  int unbounded = 0, optimal = 0;
  for (int p = 0; p < 1500; ++p) {
    const Eigen::Index n = 2 + p % 45, m = 1 + p % 3;
    const LinearProgram lp = testing::random_partly_free_program(rng, n, m);
    const Eigen::VectorXd c = testing::random_direction(rng, n);
    const LpResult r = make(lp)->maximize(c);
    ASSERT_NE(r.status, LpStatus::infeasible) << "program " << p << ": " << r.message;
    unbounded += r.status == LpStatus::unbounded;
    optimal += r.optimal();
    if (r.optimal()) {
      EXPECT_LE(lp.max_relative_violation(r.x), 1e-9);
    }
  }
  EXPECT_EQ(unbounded + optimal, 1500);
  EXPECT_GT(unbounded, 300);
  EXPECT_GT(optimal, 100);
}

TEST_P(LpSolverTest, SolvesBealesCyclingExample) {
  // Beale (1955): Dantzig's rule with the smallest-index ratio tie-break cycles on it.
  // min −3/4 x0 + 20 x1 − 1/2 x2 + 6 x3  s.t.  1/4 x0 − 8 x1 − x2 + 9 x3 ≤ 0,
  // 1/2 x0 − 12 x1 − 1/2 x2 + 3 x3 ≤ 0,  x2 ≤ 1,  x ≥ 0.  Optimum −5/4 at (1, 0, 1, 0).
  Eigen::MatrixXd A(3, 4);
  A << 0.25, -8, -1, 9, 0.5, -12, -0.5, 3, 0, 0, 1, 0;
  const LinearProgram lp(A, Eigen::Vector3d::Constant(-kInf), Eigen::Vector3d(0, 0, 1),
                         Eigen::Vector4d::Zero(), Eigen::Vector4d::Constant(kInf));
  const LpResult r = make(lp)->minimize(Eigen::Vector4d(-0.75, 20, -0.5, 6));
  ASSERT_TRUE(r.optimal()) << r.message;
  EXPECT_NEAR(r.objective, -1.25, 1e-9);  // the tolerances of LpOptions
  EXPECT_NEAR((r.x - Eigen::Vector4d(1, 0, 1, 0)).norm(), 0.0, 1e-9);
}

TEST_P(LpSolverTest, ScaledDataGivesScaledAnswers) {
  std::mt19937 rng(9);
  for (int p = 0; p < 20; ++p) {
    const LinearProgram lp = testing::random_feasible_program(rng, 10 + p, 1 + p % 6);
    const Eigen::VectorXd c = testing::random_direction(rng, lp.num_variables());
    const LpResult base = make(lp)->maximize(c);
    ASSERT_TRUE(base.optimal());
    for (double s : {1e-9, 1e-4, 1e4, 1e9}) {
      for (double a : {1e-9, 1e9}) {
        // x → s x, A → a A (row bounds a s), c → c / s: the objective is unchanged.
        const LinearProgram scaled(lp.A() * a, lp.row_lower() * (a * s), lp.row_upper() * (a * s),
                                   lp.col_lower() * s, lp.col_upper() * s);
        const LpResult r = make(scaled)->maximize(c / s);
        ASSERT_TRUE(r.optimal()) << "scale " << s << ", " << a << ": " << r.message;
        EXPECT_NEAR(r.objective, base.objective,
                    1e-9 * (1 + testing::objective_scale(lp, c, base.x)))
            << "scale " << s << ", " << a;
        EXPECT_LE(testing::scaled_violation(scaled, r.x), 1e-9);
        EXPECT_LE((r.x / s - base.x).norm(), 1e-6 * (1 + base.x.norm())) << "scale " << s;
      }
    }
  }
}

// maximize/minimize with row bounds replaced for one solve = CLP on the program with those bounds,
// from a warm start of the old bounds or from none; the instance's own bounds return.
TEST_P(LpSolverTest, RowBoundsForOneSolveEqualAFreshProgram) {
  std::mt19937 rng(31);
  int repaired = 0, empty = 0;
  LpResult into;
  for (int p = 0; p < 100; ++p) {
    const LinearProgram a = testing::random_feasible_program(rng, 20, 5);
    const Eigen::VectorXd shift = (p % 4 == 0 ? 3.0 : 0.5) * testing::random_direction(rng, 5);
    const Eigen::VectorXd lower = a.row_lower() + shift, upper = a.row_upper() + shift;
    const LinearProgram b(a.A(), lower, upper, a.col_lower(), a.col_upper());
    const auto on_a = make(a);
    ClpSolver oracle(b), oracle_a(a);
    const Eigen::VectorXd c = testing::random_direction(rng, 20);
    const LpResult own = on_a->maximize(c);
    ASSERT_TRUE(own.optimal());
    const LpResult expected = oracle.maximize(c);
    for (const LpBasis* warm : {&own.basis, static_cast<const LpBasis*>(nullptr)}) {
      const LpResult r = on_a->maximize(c, lower, upper, warm);
      ASSERT_EQ(r.status, expected.status) << r.message;
      if (!r.optimal()) {
        EXPECT_NE(r.message.find("the feasible set is empty"), std::string::npos) << r.message;
        continue;
      }
      EXPECT_NEAR(r.objective, expected.objective,
                  1e-8 * (1 + testing::objective_scale(b, c, r.x)));
      EXPECT_LE(testing::scaled_violation(b, r.x), 1e-8);
      EXPECT_TRUE(testing::basis_matches_point(b, r.basis, r.x));
      on_a->minimize(c, lower, upper, warm, into);
      ASSERT_TRUE(into.optimal()) << into.message;
      EXPECT_NEAR(into.objective, oracle.minimize(c).objective,
                  1e-8 * (1 + testing::objective_scale(b, c, into.x)));
    }
    empty += !expected.optimal();
    repaired += expected.optimal() && b.max_relative_violation(own.x) > 1e-6;
    // The instance's own bounds are back: the same optimum as before, for another objective too.
    const Eigen::VectorXd c2 = testing::random_direction(rng, 20);
    const LpResult again = on_a->maximize(c2, &own.basis);
    ASSERT_TRUE(again.optimal());
    EXPECT_NEAR(again.objective, oracle_a.maximize(c2).objective,
                1e-8 * (1 + testing::objective_scale(a, c2, again.x)));
  }
  EXPECT_GT(repaired, 20);  // the warm start was often infeasible for the new bounds
  EXPECT_GT(empty, 3);      // and some new bounds leave the set empty
}

TEST_P(LpSolverTest, RowBoundsForOneSolveAreChecked) {
  Eigen::MatrixXd A(2, 2);
  A << 1, 1, 1, -1;
  const LinearProgram lp(A, Eigen::Vector2d(0, -kInf), Eigen::Vector2d(1, 1), Eigen::Vector2d::Zero(),
                         Eigen::Vector2d::Ones());
  const auto solver = make(lp);
  const Eigen::Vector2d c(1, 1);
  EXPECT_EQ(message_of([&] {
              (void)solver->maximize(c, Eigen::Vector3d(0, 0, 0), Eigen::Vector2d(1, 1));
            }),
            argument("maximize") + "'row_lower' has size 3, expected 2 (the rows of A)");
  EXPECT_EQ(message_of([&] {
              (void)solver->minimize(c, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
            }),
            argument("minimize") + "'row_lower' has entry 0 at 1, expected a finite number "
                                   "exactly where the program's row_lower is finite");
  EXPECT_EQ(message_of([&] {
              (void)solver->maximize(c, Eigen::Vector2d(0, -kInf), Eigen::Vector2d(std::nan(""), 1));
            }),
            argument("maximize") + "'row_upper' has entry nan at 0, expected a finite number "
                                   "exactly where the program's row_upper is finite");
  EXPECT_EQ(message_of([&] {
              (void)solver->maximize(c, Eigen::Vector2d(2, -kInf), Eigen::Vector2d(1, 1));
            }),
            argument("maximize") + "'row_upper' is 1 at index 0, below 'row_lower' = 2; "
                                   "expected row_lower <= row_upper (limits are never swapped)");
  EXPECT_TRUE(solver->maximize(c, Eigen::Vector2d(0.5, -kInf), Eigen::Vector2d(1, 1)).optimal());
}

TEST_P(LpSolverTest, ChecksItsInputs) {
  // x0 + x1 ∈ [0, 1], x0 ∈ [0, 1], x1 free.
  Eigen::MatrixXd A(1, 2);
  A << 1, 1;
  const LinearProgram lp(A, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1),
                         Eigen::Vector2d(0, -kInf), Eigen::Vector2d(1, kInf));
  const auto solver = make(lp);
  EXPECT_EQ(message_of([&] { (void)solver->maximize(Eigen::Vector3d(1, 1, 1)); }),
            argument("maximize") + "'c' has size 3, expected 2 (the variables of the LinearProgram)");
  EXPECT_EQ(message_of([&] { (void)solver->minimize(Eigen::Vector2d(1, std::nan(""))); }),
            argument("minimize") + "'c' has a non-finite entry nan at (1, 0), expected finite "
                                   "numbers");
  using S = VariableStatus;
  auto warm_start = [&](const LpBasis& basis) {
    return message_of([&] {
      const LpResult r = solver->maximize(Eigen::Vector2d(1, 1), &basis);
      if (!r.optimal() || std::abs(r.objective - 1.0) > 1e-12) ADD_FAILURE() << r.message;
    });
  };
  EXPECT_EQ(warm_start(LpBasis{{S::basic, S::at_zero}, {S::at_lower}}), "(no exception)");
  EXPECT_EQ(warm_start(LpBasis{{S::at_lower, S::at_zero}, {S::basic}}), "(no exception)");
  EXPECT_EQ(warm_start(LpBasis{{S::basic}, {S::at_lower}}),
            argument("maximize") + "'warm_start' has 1 column and 1 row statuses, expected 2 and 1 "
                                   "(the size of the LinearProgram)");
  EXPECT_EQ(warm_start(LpBasis{{S::basic, S::at_upper}, {S::at_lower}}),
            argument("maximize") + "'warm_start' puts column 1 at a bound it does not have (lower "
                                   "-inf, upper inf)");
  EXPECT_EQ(warm_start(LpBasis{{S::at_zero, S::basic}, {S::at_lower}}),
            argument("maximize") + "'warm_start' puts column 0 at a bound it does not have (lower "
                                   "0, upper 1)");
  EXPECT_EQ(warm_start(LpBasis{{S::basic, S::basic}, {S::at_upper}}),
            argument("maximize") + "'warm_start' has 2 basic entries, expected 1 (the rows of A)");
  auto with = [&](auto change) {
    LpOptions options;
    change(options);
    return message_of([&] { (void)make(lp, options); });
  };
  const std::string prefix = GetParam().name + ": argument 'options.";
  EXPECT_EQ(with([](LpOptions& o) { o.max_iterations = 0; }),
            prefix + "max_iterations' is 0, expected at least 1");
  EXPECT_EQ(with([](LpOptions& o) { o.primal_tolerance = std::nan(""); }),
            prefix + "primal_tolerance' is nan, expected a finite number > 0");
  EXPECT_EQ(with([](LpOptions& o) { o.dual_tolerance = -1.0; }),
            prefix + "dual_tolerance' is -1, expected a finite number > 0");
}

TEST(LpSolvers, WarmStartFromEachOthersBases) {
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

}  // namespace
}  // namespace capkit
