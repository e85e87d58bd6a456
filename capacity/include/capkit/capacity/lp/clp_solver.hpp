#pragma once
/// @file
/// Many linear programmes over one feasible set, solved by COIN-OR CLP with warm starts.
///
///   maximize / minimize cᵀx  over  P = { x ∈ ℝⁿ | row_lower ≤ A x ≤ row_upper,
///                                              col_lower ≤ x ≤ col_upper }
///
/// Built once for P (see linear_program.hpp); each maximize()/minimize() changes only the
/// objective and starts CLP's primal simplex from the previous optimal basis (or from a basis the
/// caller passes), so a sequence of nearby objectives costs few pivots. CLP prints nothing: its
/// log level is 0 and its messages are captured into LpResult::message on failure.
///
/// Not thread-safe per instance (each solve updates the instance's CLP model): use one ClpSolver
/// per thread. Instances share no state. The general LP solver of capkit; for small dense LPs
/// solved thousands of times BoundedSimplex (bounded_simplex.hpp) is faster.

#include <Eigen/Core>
#include <memory>

#include "capkit/capacity/lp/linear_program.hpp"

namespace capkit {

class ClpSolver {
 public:
  /// Loads `program` into CLP. Options are checked (max_iterations ≥ 1, tolerances > 0).
  /// @throws InvalidArgument naming the option.
  explicit ClpSolver(LinearProgram program, LpOptions options = {});
  ~ClpSolver();
  ClpSolver(ClpSolver&&) noexcept;
  ClpSolver& operator=(ClpSolver&&) noexcept;
  ClpSolver(const ClpSolver&) = delete;
  ClpSolver& operator=(const ClpSolver&) = delete;

  /// max cᵀx over P. Warm-starts from `warm_start` if given (any basis returned for this
  /// feasible set by any capkit LP solver), else from the last basis this instance reached.
  /// @throws InvalidArgument if c has not n finite entries or warm_start does not fit P.
  [[nodiscard]] LpResult maximize(const Eigen::Ref<const Eigen::VectorXd>& c,
                                  const LpBasis* warm_start = nullptr);
  /// min cᵀx over P; as maximize().
  [[nodiscard]] LpResult minimize(const Eigen::Ref<const Eigen::VectorXd>& c,
                                  const LpBasis* warm_start = nullptr);

  [[nodiscard]] const LinearProgram& program() const;
  [[nodiscard]] const LpOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace capkit
