// What only ClpSolver does; what every LpSolver does is proven for it in lp_solver_test.cpp.
#include "capkit/capacity/lp/clp_solver.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "lp/lp_test_support.hpp"

namespace capkit {
namespace {

TEST(ClpSolver, ReportsTheIterationLimit) {
  std::mt19937 rng(3);
  const LinearProgram lp = testing::random_feasible_program(rng, 40, 6);
  LpOptions options;
  options.max_iterations = 1;
  ClpSolver solver(lp, options);
  const LpResult r = solver.maximize(testing::random_direction(rng, 40));
  EXPECT_EQ(r.status, LpStatus::iteration_limit);
  EXPECT_FALSE(r.basis.empty());
  EXPECT_NE(r.message.find("CLP: stopped at the iteration limit (1 iterations"), std::string::npos)
      << r.message;
}

TEST(ClpSolver, IsMovable) {
  std::mt19937 rng(7);
  const LinearProgram lp = testing::random_feasible_program(rng, 30, 4);
  const Eigen::VectorXd c = testing::random_direction(rng, 30);
  ClpSolver solver(lp);
  const LpResult first = solver.maximize(c);
  ASSERT_TRUE(first.optimal()) << first.message;
  // A moved-from solver's successor keeps working, from the basis it had reached.
  ClpSolver moved = std::move(solver);
  const LpResult again = moved.maximize(c);
  ASSERT_TRUE(again.optimal()) << again.message;
  EXPECT_EQ(again.iterations, 0);
  EXPECT_EQ(moved.program().num_variables(), 30);
  ClpSolver assigned(testing::random_feasible_program(rng, 2, 1));
  assigned = std::move(moved);
  EXPECT_NEAR(assigned.maximize(c).objective, first.objective,
              1e-9 * (1 + std::abs(first.objective)));
}

}  // namespace
}  // namespace capkit
