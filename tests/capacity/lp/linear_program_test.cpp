#include "capkit/capacity/lp/linear_program.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "error_message.hpp"

namespace capkit {
namespace {

using testing::message_of;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(LinearProgram, HoldsTheFeasibleSetAndMeasuresViolations) {
  Eigen::MatrixXd A(2, 3);
  A << 1, 1, 0, 0, 1, 1;
  const Eigen::Vector2d rl(1, -kInf), ru(1, 2);
  const Eigen::Vector3d cl(0, 0, -kInf), cu(1, 1, kInf);
  const LinearProgram lp(A, rl, ru, cl, cu);
  EXPECT_EQ(lp.num_variables(), 3);
  EXPECT_EQ(lp.num_rows(), 2);
  EXPECT_EQ(lp.A(), A);
  EXPECT_EQ(lp.row_upper()(1), 2.0);
  EXPECT_EQ(lp.col_upper()(2), kInf);
  EXPECT_EQ(lp.max_relative_violation(Eigen::Vector3d(0.5, 0.5, -100)), 0.0);
  // Row 0: activity 3 against the equality 1 → (3 − 1) / (1 + 1) = 1; column 1 above 1 by 1.5 →
  // 1.5 / 2 = 0.75; row 1: 2.5 − 1 = 1.5 ≤ 2.
  EXPECT_DOUBLE_EQ(lp.max_relative_violation(Eigen::Vector3d(0.5, 2.5, -1)), 1.0);
  EXPECT_EQ(message_of([&] { (void)lp.max_relative_violation(Eigen::Vector2d(0, 0)); }),
            "LinearProgram::max_relative_violation: argument 'x' has size 2, expected 3");
}

TEST(LinearProgram, StacksEqualitiesAndInequalities) {
  Eigen::MatrixXd A_eq(1, 2), G(2, 2);
  A_eq << 1, 1;
  G << 1, -1, 2, 0;
  const Eigen::VectorXd b_eq = Eigen::VectorXd::Constant(1, 3.0);
  const Eigen::Vector2d h(1, kInf), lo(0, 0), hi(5, 5);
  const LinearProgram lp = LinearProgram::from_equalities_and_inequalities(A_eq, b_eq, G, h, lo, hi);
  ASSERT_EQ(lp.num_rows(), 3);
  EXPECT_EQ(lp.A().row(0), A_eq.row(0));
  EXPECT_EQ(lp.A().row(2), G.row(1));
  EXPECT_EQ(lp.row_lower(), Eigen::Vector3d(3, -kInf, -kInf));
  EXPECT_EQ(lp.row_upper(), Eigen::Vector3d(3, 1, kInf));
  // Zero equality rows and zero inequality rows are both fine.
  const LinearProgram box = LinearProgram::from_equalities_and_inequalities(
      Eigen::MatrixXd(0, 2), Eigen::VectorXd(0), Eigen::MatrixXd(0, 2), Eigen::VectorXd(0), lo, hi);
  EXPECT_EQ(box.num_rows(), 0);
  const std::string where = "LinearProgram::from_equalities_and_inequalities: argument ";
  EXPECT_EQ(message_of([&] {
              (void)LinearProgram::from_equalities_and_inequalities(Eigen::MatrixXd::Ones(1, 3),
                                                                    b_eq, G, h, lo, hi);
            }),
            where + "'A_eq' is 1x3, expected 1x2 (the size of col_lower)");
  EXPECT_EQ(message_of([&] {
              (void)LinearProgram::from_equalities_and_inequalities(A_eq, b_eq, G.leftCols(1), h,
                                                                    lo, hi);
            }),
            where + "'G' is 2x1, expected 2x2 (the size of col_lower)");
  EXPECT_EQ(message_of([&] {
              (void)LinearProgram::from_equalities_and_inequalities(A_eq, Eigen::Vector2d(1, 1), G,
                                                                    h, lo, hi);
            }),
            where + "'b_eq' has size 2, expected 1 (the rows of A_eq)");
  EXPECT_EQ(message_of([&] {
              (void)LinearProgram::from_equalities_and_inequalities(
                  A_eq, b_eq, G, Eigen::VectorXd::Ones(3), lo, hi);
            }),
            where + "'h' has size 3, expected 2 (the rows of G)");
  EXPECT_EQ(message_of([&] {
              (void)LinearProgram::from_equalities_and_inequalities(
                  A_eq, Eigen::VectorXd::Constant(1, kInf), G, h, lo, hi);
            }),
            where + "'b_eq' has a non-finite entry inf at (0, 0), expected finite numbers");
  EXPECT_EQ(message_of([&] {
              (void)LinearProgram::from_equalities_and_inequalities(
                  A_eq, b_eq, G, Eigen::Vector2d(1, -kInf), lo, hi);
            }),
            where + "'h' is -inf at index 1, expected a finite number or +inf");
}

TEST(LinearProgram, RejectsMalformedDataNamingArgumentAndIndex) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Ones(2, 3);
  const Eigen::Vector2d rl(0, 0), ru(1, 1);
  const Eigen::Vector3d cl(0, 0, 0), cu(1, 1, 1);
  auto message = [](const Eigen::MatrixXd& a, const Eigen::VectorXd& r_lo, const Eigen::VectorXd& r_hi,
                    const Eigen::VectorXd& c_lo, const Eigen::VectorXd& c_hi) {
    return message_of([&] { LinearProgram(a, r_lo, r_hi, c_lo, c_hi); });
  };
  EXPECT_EQ(message(Eigen::MatrixXd(2, 0), rl, ru, Eigen::VectorXd(0), Eigen::VectorXd(0)),
            "LinearProgram: argument 'A' has 0 columns, expected at least one variable");
  Eigen::MatrixXd bad = A;
  bad(1, 2) = kNaN;
  EXPECT_EQ(message(bad, rl, ru, cl, cu),
            "LinearProgram: argument 'A' has a non-finite entry nan at (1, 2), expected finite "
            "numbers");
  EXPECT_EQ(message(A, Eigen::Vector3d(0, 0, 0), ru, cl, cu),
            "LinearProgram: argument 'row_lower' has size 3, expected 2 (the rows of A)");
  EXPECT_EQ(message(A, rl, Eigen::VectorXd(1), cl, cu),
            "LinearProgram: argument 'row_upper' has size 1, expected 2 (the rows of A)");
  EXPECT_EQ(message(A, rl, ru, rl, cu),
            "LinearProgram: argument 'col_lower' has size 2, expected 3 (the columns of A)");
  EXPECT_EQ(message(A, rl, ru, cl, Eigen::Vector4d::Ones()),
            "LinearProgram: argument 'col_upper' has size 4, expected 3 (the columns of A)");
  EXPECT_EQ(message(A, Eigen::Vector2d(0, kNaN), ru, cl, cu),
            "LinearProgram: argument 'row_lower' is nan at index 1, expected a finite number or "
            "-inf");
  EXPECT_EQ(message(A, Eigen::Vector2d(kInf, 0), Eigen::Vector2d(kInf, 1), cl, cu),
            "LinearProgram: argument 'row_lower' is inf at index 0, expected a finite number or "
            "-inf");
  EXPECT_EQ(message(A, rl, ru, cl, Eigen::Vector3d(1, -kInf, 1)),
            "LinearProgram: argument 'col_upper' is -inf at index 1, expected a finite number or "
            "+inf");
  EXPECT_EQ(message(A, rl, ru, cl, Eigen::Vector3d(1, 1, -0.5)),
            "LinearProgram: argument 'col_upper' is -0.5 at index 2, below 'col_lower' = 0; "
            "expected col_lower <= col_upper (limits are never swapped)");
  EXPECT_EQ(message(A, Eigen::Vector2d(0, 2), ru, cl, cu),
            "LinearProgram: argument 'row_upper' is 1 at index 1, below 'row_lower' = 2; expected "
            "row_lower <= row_upper (limits are never swapped)");
  // Zero-width boxes, equality rows, infinite bounds and zero rows are valid.
  EXPECT_NO_THROW(LinearProgram(A, Eigen::Vector2d(1, -kInf), Eigen::Vector2d(1, kInf), cl, cl));
  EXPECT_NO_THROW(LinearProgram(Eigen::MatrixXd(0, 3), Eigen::VectorXd(0), Eigen::VectorXd(0),
                                Eigen::Vector3d::Constant(-kInf), Eigen::Vector3d::Constant(kInf)));
}

TEST(LinearProgram, StatusesHaveNames) {
  EXPECT_EQ(to_string(LpStatus::optimal), "optimal");
  EXPECT_EQ(to_string(LpStatus::infeasible), "infeasible");
  EXPECT_EQ(to_string(LpStatus::unbounded), "unbounded");
  EXPECT_EQ(to_string(LpStatus::iteration_limit), "iteration_limit");
  EXPECT_EQ(to_string(LpStatus::numerical_failure), "numerical_failure");
}

}  // namespace
}  // namespace capkit
