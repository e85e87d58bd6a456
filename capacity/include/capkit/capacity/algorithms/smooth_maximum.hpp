#pragma once
/// @file
/// A local maximum of a smooth function over a box, with smooth inequality constraints:
///
///     max f(x)   s.t.   lo ≤ x ≤ hi,   c(x) ≥ 0      (x ∈ ℝⁿ, c: ℝⁿ → ℝᵐ)
///
/// by Ipopt (interior point; the Hessian by limited-memory quasi-Newton, so only f, ∇f, c and its
/// Jacobian are asked for), from a start inside the box. For the model-layer searches that need it
/// (the strongest posture of a musculoskeletal model, strongest_posture.hpp): capacity/ knows
/// nothing of the model, the caller evaluates it. lo_i = hi_i fixes x_i. A callback that returns
/// false (the point cannot be evaluated) makes Ipopt step back. Ipopt's own output never reaches the
/// terminal: its status is the result's `status`, in words.

#include <Eigen/Core>
#include <functional>
#include <string>

namespace capkit {

struct SmoothMaximumProblem {
  Eigen::VectorXd lo, hi;  ///< n each, lo ≤ hi, finite
  /// f(x) → value; false when x cannot be evaluated.
  std::function<bool(const Eigen::VectorXd& x, double& value)> f;
  /// ∇f(x) → gradient (n); false when it cannot be evaluated.
  std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)> gradient;
  int constraints = 0;  ///< m
  /// c(x) → values (m), and its Jacobian (m × n); unused when m = 0.
  std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& values)> c;
  std::function<bool(const Eigen::VectorXd& x, Eigen::MatrixXd& jacobian)> c_jacobian;
};

struct SmoothMaximumOptions {
  double tolerance = 1e-6;   ///< Ipopt's `tol` (its scaled KKT error)
  int max_iterations = 200;  ///< Ipopt iterations
};

struct SmoothMaximum {
  Eigen::VectorXd x;  ///< the last iterate (the maximum when `converged`)
  double value = 0;   ///< f(x)
  int iterations = 0;
  bool converged = false;  ///< Ipopt's SUCCESS or STOP_AT_ACCEPTABLE_POINT
  std::string status;      ///< Ipopt's verdict, in words
};

/// @throws InvalidArgument naming 'problem.lo'/'problem.hi' (sizes, NaN/Inf, lo > hi), 'problem.f'
///         or 'problem.gradient' (empty), 'problem.c' (m < 0, or m > 0 without c and its Jacobian),
///         'start' (size, not finite); SolverError when f or ∇f cannot be evaluated at the start.
[[nodiscard]] SmoothMaximum smooth_maximum(const SmoothMaximumProblem& problem, const Eigen::VectorXd& start,
                                           const SmoothMaximumOptions& options = {});

}  // namespace capkit
