#pragma once
// Private (not installed): the one place capkit::capacity sets up Ipopt, beside the LpSolver
// interface (lp_solver.hpp). The support check, the QP muscle forces, static optimisation and
// smooth_maximum solve their own Ipopt::TNLP through it.

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <optional>

namespace capkit::detail {

/// What a problem tells Ipopt about itself, and how far to solve it.
struct IpoptSettings {
  double tolerance = 1e-8;           ///< Ipopt's `tol` (relative convergence tolerance)
  std::optional<int> max_iterations;  ///< `max_iter`; none: Ipopt's own default (3000)
  bool adaptive_mu = false;          ///< `mu_strategy adaptive` (else Ipopt's monotone default)
  bool constant_equality_jacobian = false;    ///< `jac_c_constant`: the equality constraints are linear
  bool constant_inequality_jacobian = false;  ///< `jac_d_constant`: the inequality constraints are linear
  bool constant_hessian = false;     ///< `hessian_constant`: the problem is a QP (or an LP)
  bool limited_memory_hessian = false;  ///< `hessian_approximation limited-memory`: no Hessian asked for
  /// `acceptable_tol`, `acceptable_iter`: stop after that many iterates within that tolerance
  /// (none: Ipopt's defaults), for a piecewise smooth objective whose KKT error stalls at a kink.
  std::optional<double> acceptable_tolerance;
  std::optional<int> acceptable_iterations;
};

/// One Ipopt application, set up once and reused for many solves: silent (print level 0 and no
/// banner, so no solver text reaches the terminal), with `settings`, initialised.
/// Not thread-safe: one session per thread.
class IpoptSession {
 public:
  /// @throws SolverError "<where>: Ipopt failed to initialise (status …)".
  IpoptSession(const char* where, const IpoptSettings& settings);

  /// Ipopt's `constr_viol_tol` (absolute, in the constraints' units) for the solves that follow.
  void set_constraint_tolerance(double tolerance);

  /// Solves `nlp`; Ipopt's status (the TNLP's finalize_solution has seen its solution).
  Ipopt::ApplicationReturnStatus solve(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp);

  /// The iterations of the last solve (0 when Ipopt kept no statistics).
  [[nodiscard]] int iterations() const;

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
};

}  // namespace capkit::detail
