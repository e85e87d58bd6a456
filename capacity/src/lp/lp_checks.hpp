#pragma once
// Private: the argument checks of a solve, shared by the LP solvers (not installed). Each throws
// InvalidArgument "<where>: argument '<name>' …" and, on valid arguments, builds no string: the
// checks run on every solve.

#include <Eigen/Core>

#include "capkit/capacity/lp/linear_program.hpp"

namespace capkit::detail {

/// `basis` fits `program`: n column and m row statuses, exactly m basic, at_lower / at_upper only
/// on a finite bound, at_zero only on a free variable. Names `name`.
void check_basis(const char* where, const char* name, const LinearProgram& program,
                 const LpBasis& basis);

/// The objective c has n finite entries. Names 'c'.
void check_objective(const char* where, const LinearProgram& program,
                     const Eigen::Ref<const Eigen::VectorXd>& c);

/// Row bounds replacing the program's for one solve: m entries each, finite exactly where the
/// program's are (and equal to them where they are infinite), so that every basis of the program
/// fits them; row_lower <= row_upper. Names 'row_lower' / 'row_upper'.
void check_row_bounds(const char* where, const LinearProgram& program,
                      const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                      const Eigen::Ref<const Eigen::VectorXd>& row_upper);

}  // namespace capkit::detail
