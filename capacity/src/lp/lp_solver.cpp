#include "capkit/capacity/lp/lp_solver.hpp"

#include <string>
#include <utility>

#include "capkit/capacity/checks.hpp"

namespace capkit {

LpSolver::LpSolver(const char* solver, LinearProgram program, LpOptions options)
    : program_(std::move(program)), options_(options) {
  if (options.max_iterations < 1)
    checks::fail(solver, "options.max_iterations",
                 "is " + std::to_string(options.max_iterations) + ", expected at least 1");
  checks::non_negative(solver, "options.primal_tolerance", options.primal_tolerance, true);
  checks::non_negative(solver, "options.dual_tolerance", options.dual_tolerance, true);
}

LpSolver::~LpSolver() = default;

void LpSolver::maximize(const Eigen::Ref<const Eigen::VectorXd>& c, const LpBasis* warm_start,
                        LpResult& result) {
  solve(Sense::maximize, c, nullptr, warm_start, result);
}

void LpSolver::minimize(const Eigen::Ref<const Eigen::VectorXd>& c, const LpBasis* warm_start,
                        LpResult& result) {
  solve(Sense::minimize, c, nullptr, warm_start, result);
}

void LpSolver::maximize(const Eigen::Ref<const Eigen::VectorXd>& c,
                        const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                        const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                        const LpBasis* warm_start, LpResult& result) {
  const RowBounds rows{row_lower, row_upper};
  solve(Sense::maximize, c, &rows, warm_start, result);
}

void LpSolver::minimize(const Eigen::Ref<const Eigen::VectorXd>& c,
                        const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                        const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                        const LpBasis* warm_start, LpResult& result) {
  const RowBounds rows{row_lower, row_upper};
  solve(Sense::minimize, c, &rows, warm_start, result);
}

LpResult LpSolver::maximize(const Eigen::Ref<const Eigen::VectorXd>& c,
                            const LpBasis* warm_start) {
  return solved(Sense::maximize, c, nullptr, warm_start);
}

LpResult LpSolver::minimize(const Eigen::Ref<const Eigen::VectorXd>& c,
                            const LpBasis* warm_start) {
  return solved(Sense::minimize, c, nullptr, warm_start);
}

LpResult LpSolver::maximize(const Eigen::Ref<const Eigen::VectorXd>& c,
                            const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                            const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                            const LpBasis* warm_start) {
  const RowBounds rows{row_lower, row_upper};
  return solved(Sense::maximize, c, &rows, warm_start);
}

LpResult LpSolver::minimize(const Eigen::Ref<const Eigen::VectorXd>& c,
                            const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                            const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                            const LpBasis* warm_start) {
  const RowBounds rows{row_lower, row_upper};
  return solved(Sense::minimize, c, &rows, warm_start);
}

LpResult LpSolver::solved(Sense sense, const Eigen::Ref<const Eigen::VectorXd>& c,
                          const RowBounds* rows, const LpBasis* warm_start) {
  LpResult result;
  solve(sense, c, rows, warm_start, result);
  return result;
}

}  // namespace capkit
