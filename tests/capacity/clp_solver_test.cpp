#include "capkit/capacity/lp/clp_solver.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "lp_test_support.hpp"

namespace capkit {
namespace {

using testing::invalid_argument_message;
constexpr double kInf = std::numeric_limits<double>::infinity();

// max x + y  s.t.  x + 2y ≤ 4,  3x + y ≤ 6,  x, y ≥ 0  →  (8/5, 6/5), value 14/5.
LinearProgram textbook_program() {
  Eigen::MatrixXd A(2, 2);
  A << 1, 2, 3, 1;
  return LinearProgram(A, Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d(4, 6),
                       Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(kInf));
}

TEST(ClpSolver, SolvesTheTextbookProgram) {
  ClpSolver solver(textbook_program());
  const LpResult max = solver.maximize(Eigen::Vector2d(1, 1));
  ASSERT_EQ(max.status, LpStatus::optimal) << max.message;
  EXPECT_TRUE(max.optimal());
  EXPECT_NEAR(max.x(0), 1.6, 1e-12);
  EXPECT_NEAR(max.x(1), 1.2, 1e-12);
  EXPECT_NEAR(max.objective, 2.8, 1e-12);
  using S = VariableStatus;
  EXPECT_EQ(max.basis.columns, (std::vector<S>{S::basic, S::basic}));
  EXPECT_EQ(max.basis.rows, (std::vector<S>{S::at_upper, S::at_upper}));
  const LpResult min = solver.minimize(Eigen::Vector2d(1, 1));
  ASSERT_EQ(min.status, LpStatus::optimal) << min.message;
  EXPECT_NEAR(min.objective, 0.0, 1e-12);
  EXPECT_EQ(min.basis.columns, (std::vector<S>{S::at_lower, S::at_lower}));
  EXPECT_EQ(min.basis.rows, (std::vector<S>{S::basic, S::basic}));
}

TEST(ClpSolver, MatchesBruteForceVerticesOnSmallRandomPrograms) {
  std::mt19937 rng(20261213);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Index n = 1 + trial % 5, m = trial % 4;
    const LinearProgram lp = testing::random_feasible_program(rng, n, m);
    ClpSolver solver(lp);
    for (int k = 0; k < 4; ++k) {  // several objectives per instance: warm starts in sequence
      const Eigen::VectorXd c = testing::random_direction(rng, n);
      const auto oracle = testing::brute_force_maximum(lp, c);
      ASSERT_TRUE(oracle.has_value());
      const LpResult max = solver.maximize(c);
      ASSERT_EQ(max.status, LpStatus::optimal) << max.message;
      EXPECT_NEAR(max.objective, *oracle, 1e-9 * (1.0 + std::abs(*oracle)));
      EXPECT_LE(lp.max_relative_violation(max.x), 1e-9);
      EXPECT_TRUE(testing::basis_matches_point(lp, max.basis, max.x)) << "trial " << trial;
      const LpResult min = solver.minimize(c);
      const auto min_oracle = testing::brute_force_maximum(lp, -c);
      ASSERT_EQ(min.status, LpStatus::optimal) << min.message;
      EXPECT_NEAR(min.objective, -*min_oracle, 1e-9 * (1.0 + std::abs(*min_oracle)));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1200);
}

TEST(ClpSolver, WarmStartFromAnOptimalBasisNeedsNoPivots) {
  std::mt19937 rng(7);
  const LinearProgram lp = testing::random_feasible_program(rng, 30, 4);
  ClpSolver solver(lp);
  const Eigen::VectorXd c1 = testing::random_direction(rng, 30);
  const Eigen::VectorXd c2 = testing::random_direction(rng, 30);
  const LpResult first = solver.maximize(c1);
  ASSERT_TRUE(first.optimal());
  EXPECT_GT(first.iterations, 0);
  const LpResult second = solver.maximize(c2);
  ASSERT_TRUE(second.optimal());
  // From the basis of c1, c1 is already optimal.
  const LpResult again = solver.maximize(c1, &first.basis);
  ASSERT_TRUE(again.optimal());
  EXPECT_EQ(again.iterations, 0);
  EXPECT_NEAR(again.objective, first.objective, 1e-9 * (1 + std::abs(first.objective)));
  // A fresh solver agrees on c2 whatever its start.
  ClpSolver fresh(lp);
  const LpResult cold = fresh.maximize(c2);
  EXPECT_NEAR(cold.objective, second.objective, 1e-9 * (1 + std::abs(cold.objective)));
}

TEST(ClpSolver, ReportsInfeasibleAndUnbounded) {
  // x0 + x1 = 5 with both in [0, 1]: empty.
  const LinearProgram empty(Eigen::MatrixXd::Ones(1, 2), Eigen::VectorXd::Constant(1, 5),
                            Eigen::VectorXd::Constant(1, 5), Eigen::Vector2d::Zero(),
                            Eigen::Vector2d::Ones());
  ClpSolver infeasible(empty);
  const LpResult r = infeasible.maximize(Eigen::Vector2d(1, 0));
  EXPECT_EQ(r.status, LpStatus::infeasible);
  EXPECT_FALSE(r.optimal());
  EXPECT_TRUE(std::isnan(r.objective));
  EXPECT_NE(r.message.find("CLP: the feasible set is empty"), std::string::npos) << r.message;

  // x0 − x1 ≤ 1, x free: unbounded along (1, 1).
  Eigen::MatrixXd A(1, 2);
  A << 1, -1;
  const LinearProgram open(A, Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Ones(1),
                           Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d::Constant(kInf));
  ClpSolver unbounded(open);
  const LpResult u = unbounded.maximize(Eigen::Vector2d(1, 1));
  EXPECT_EQ(u.status, LpStatus::unbounded);
  EXPECT_EQ(u.objective, kInf);
  EXPECT_NE(u.message.find("unbounded"), std::string::npos) << u.message;
  const LpResult u_min = unbounded.minimize(Eigen::Vector2d(1, 1));
  EXPECT_EQ(u_min.status, LpStatus::unbounded);
  EXPECT_EQ(u_min.objective, -kInf);
  // Bounded in this direction: the ray is orthogonal to it.
  const LpResult bounded = unbounded.maximize(Eigen::Vector2d(1, -1));
  ASSERT_TRUE(bounded.optimal()) << bounded.message;
  EXPECT_NEAR(bounded.objective, 1.0, 1e-12);

  // Empty and with an unbounded direction: reported as infeasible, not unbounded.
  Eigen::MatrixXd B(2, 2);
  B << 1, 1, 1, 1;
  const LinearProgram empty_open(B, Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 3),
                                 Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d::Constant(kInf));
  ClpSolver both(empty_open);
  EXPECT_EQ(both.maximize(Eigen::Vector2d(1, 0)).status, LpStatus::infeasible);
  EXPECT_EQ(both.maximize(Eigen::Vector2d(0, 1)).status, LpStatus::infeasible);
}

TEST(ClpSolver, NeverCallsAFeasibleProgramWithFreeVariablesInfeasible) {
  // Feasible by construction; CLP's dual simplex alone calls some of these (unbounded ones)
  // primal infeasible, which ClpSolver must correct.
  std::mt19937 rng(4);
  int unbounded = 0, optimal = 0;
  for (int p = 0; p < 1500; ++p) {
    const Eigen::Index n = 2 + p % 45, m = 1 + p % 3;
    const LinearProgram lp = testing::random_partly_free_program(rng, n, m);
    ClpSolver solver(lp);
    const Eigen::VectorXd c = testing::random_direction(rng, n);
    const LpResult r = solver.maximize(c);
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

TEST(ClpSolver, ReportsTheIterationLimit) {
  std::mt19937 rng(3);
  const LinearProgram lp = testing::random_feasible_program(rng, 40, 6);
  LpOptions options;
  options.max_iterations = 1;
  ClpSolver solver(lp, options);
  const LpResult r = solver.maximize(testing::random_direction(rng, 40));
  EXPECT_EQ(r.status, LpStatus::iteration_limit);
  EXPECT_NE(r.message.find("stopped at the iteration limit (1 iterations"), std::string::npos)
      << r.message;
}

TEST(ClpSolver, ScaledDataGivesScaledAnswers) {
  std::mt19937 rng(11);
  const LinearProgram lp = testing::random_feasible_program(rng, 12, 4);
  const Eigen::VectorXd c = testing::random_direction(rng, 12);
  ClpSolver reference(lp);
  const LpResult base = reference.maximize(c);
  ASSERT_TRUE(base.optimal());
  for (double s : {1e-9, 1e-3, 1e3, 1e9}) {
    // x → s x (every bound times s), A → A / s, c → c · s: the objective scales by s².
    const LinearProgram scaled(lp.A() * 7.0, lp.row_lower() * 7.0 * s, lp.row_upper() * 7.0 * s,
                               lp.col_lower() * s, lp.col_upper() * s);
    ClpSolver solver(scaled);
    const LpResult r = solver.maximize(c * s);
    ASSERT_TRUE(r.optimal()) << "scale " << s << ": " << r.message;
    EXPECT_NEAR(r.objective / (s * s), base.objective, 1e-9 * (1 + std::abs(base.objective)))
        << "scale " << s;
    EXPECT_LE(scaled.max_relative_violation(r.x), 1e-9);
    EXPECT_LE((r.x / s - base.x).norm(), 1e-6 * (1 + base.x.norm())) << "scale " << s;
  }
}

TEST(ClpSolver, ChecksItsInputs) {
  ClpSolver solver(textbook_program());
  EXPECT_EQ(invalid_argument_message([&] { (void)solver.maximize(Eigen::Vector3d(1, 1, 1)); }),
            "ClpSolver::maximize: argument 'c' has size 3, expected 2 (the variables of the "
            "LinearProgram)");
  EXPECT_EQ(invalid_argument_message(
                [&] { (void)solver.minimize(Eigen::Vector2d(1, std::nan(""))); }),
            "ClpSolver::minimize: argument 'c' has a non-finite entry nan at (1, 0), expected "
            "finite numbers");
  const LpBasis wrong{{VariableStatus::basic}, {}};
  EXPECT_EQ(invalid_argument_message([&] { (void)solver.maximize(Eigen::Vector2d(1, 1), &wrong); }),
            "ClpSolver::maximize: argument 'warm_start' has 1 column and 0 row statuses, expected "
            "2 and 2 (the size of the LinearProgram)");
  LpOptions options;
  options.max_iterations = 0;
  EXPECT_EQ(invalid_argument_message([&] { ClpSolver s(textbook_program(), options); }),
            "ClpSolver: argument 'options.max_iterations' is 0, expected at least 1");
  options = LpOptions{};
  options.primal_tolerance = 0.0;
  EXPECT_EQ(invalid_argument_message([&] { ClpSolver s(textbook_program(), options); }),
            "ClpSolver: argument 'options.primal_tolerance' is 0, expected a finite number > 0");
  options = LpOptions{};
  options.dual_tolerance = -1.0;
  EXPECT_EQ(invalid_argument_message([&] { ClpSolver s(textbook_program(), options); }),
            "ClpSolver: argument 'options.dual_tolerance' is -1, expected a finite number > 0");
  // A moved-from solver's successor keeps working.
  ClpSolver moved = std::move(solver);
  EXPECT_TRUE(moved.maximize(Eigen::Vector2d(1, 1)).optimal());
  EXPECT_EQ(moved.program().num_variables(), 2);
  EXPECT_EQ(moved.options().max_iterations, LpOptions{}.max_iterations);
}

}  // namespace
}  // namespace capkit
