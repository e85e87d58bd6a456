// A local maximum of a smooth function over a box, by Ipopt (smooth_maximum.hpp).
#include "capkit/capacity/algorithms/smooth_maximum.hpp"

#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/errors.hpp"
#include "lp/ipopt_session.hpp"

namespace capkit {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr const char* kWhere = "smooth_maximum";

// min −f(x) over the box with c(x) ≥ 0, as Ipopt poses it.
class MaximumNlp : public Ipopt::TNLP {
 public:
  MaximumNlp(const SmoothMaximumProblem& p, const Eigen::VectorXd& start) : p_(p), start_(start) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = static_cast<Index>(p_.lo.size());
    m = p_.constraints;
    nnz_jac = n * m;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) x_l[i] = p_.lo(i), x_u[i] = p_.hi(i);
    for (Index j = 0; j < m; ++j) g_l[j] = 0.0, g_u[j] = std::numeric_limits<double>::infinity();
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = start_(i);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    double f = 0;
    if (!p_.f(at(n, x), f) || !std::isfinite(f)) return false;
    value = -f;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    if (!p_.gradient(at(n, x), gradient_) || gradient_.size() != n || !gradient_.allFinite()) return false;
    for (Index i = 0; i < n; ++i) grad[i] = -gradient_(i);
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (m == 0) return true;
    if (!p_.c(at(n, x), values_) || values_.size() != m || !values_.allFinite()) return false;
    for (Index j = 0; j < m; ++j) g[j] = values_(j);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    if (m == 0) return true;
    if (!values) {
      for (Index j = 0, k = 0; j < m; ++j)
        for (Index i = 0; i < n; ++i, ++k) rows[k] = j, cols[k] = i;
      return true;
    }
    if (!p_.c_jacobian(at(n, x), jacobian_) || jacobian_.rows() != m || jacobian_.cols() != n ||
        !jacobian_.allFinite())
      return false;
    for (Index j = 0, k = 0; j < m; ++j)
      for (Index i = 0; i < n; ++i, ++k) values[k] = jacobian_(j, i);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_ = at(n, x);
    value_ = -value;
  }

  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  Eigen::VectorXd x_;
  double value_ = std::numeric_limits<double>::quiet_NaN();

 private:
  Eigen::VectorXd at(Index n, const Number* x) const { return Eigen::Map<const Eigen::VectorXd>(x, n); }

  const SmoothMaximumProblem& p_;
  Eigen::VectorXd start_, gradient_, values_;
  Eigen::MatrixXd jacobian_;
};

std::string in_words(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return "converged";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "converged to Ipopt's acceptable tolerance";
    case Ipopt::MAXITER_EXCEEDED: return "stopped at the iteration limit";
    case Ipopt::LOCAL_INFEASIBILITY: return "found the constraints c(x) >= 0 locally infeasible";
    case Ipopt::RESTORATION_FAILURE: return "failed in its restoration phase";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "could not compute a step";
    case Ipopt::INVALID_NUMBER_DETECTED: return "met a point where the function could not be evaluated";
    default: return "failed (Ipopt status " + std::to_string(static_cast<int>(s)) + ")";
  }
}

}  // namespace

SmoothMaximum smooth_maximum(const SmoothMaximumProblem& p, const Eigen::VectorXd& start,
                             const SmoothMaximumOptions& options) {
  checks::bounds(kWhere, "problem.lo", p.lo, "problem.hi", p.hi);
  if (!p.f) checks::fail(kWhere, "problem.f", "is empty, expected the function to maximise");
  if (!p.gradient) checks::fail(kWhere, "problem.gradient", "is empty, expected the gradient of f");
  if (p.constraints < 0 || (p.constraints > 0 && (!p.c || !p.c_jacobian)))
    checks::fail(kWhere, "problem.c", "expected m >= 0 constraints with c and its Jacobian when m > 0");
  checks::size(kWhere, "start", start, p.lo.size());
  checks::finite(kWhere, "start", start);
  if (!(options.tolerance > 0) || options.max_iterations < 1)
    checks::fail(kWhere, "options", "expected a positive tolerance and at least one iteration");
  const Eigen::VectorXd x0 = start.cwiseMax(p.lo).cwiseMin(p.hi);
  double f0 = 0;
  Eigen::VectorXd g0;
  if (!p.f(x0, f0) || !std::isfinite(f0) || !p.gradient(x0, g0))
    throw SolverError(std::string(kWhere) + ": f or its gradient cannot be evaluated at the start");
  detail::IpoptSettings settings;
  settings.tolerance = options.tolerance;
  settings.max_iterations = options.max_iterations;
  settings.limited_memory_hessian = true;
  settings.adaptive_mu = true;
  // A kink of f (a piecewise smooth f, e.g. an LP's value) keeps the KKT error from falling below
  // the tolerance: a few iterates within 10× of it are accepted.
  settings.acceptable_tolerance = 10 * options.tolerance;
  settings.acceptable_iterations = 5;
  detail::IpoptSession session(kWhere, settings);
  Ipopt::SmartPtr<MaximumNlp> nlp = new MaximumNlp(p, x0);
  session.solve(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  SmoothMaximum out;
  out.converged = nlp->status_ == Ipopt::SUCCESS || nlp->status_ == Ipopt::STOP_AT_ACCEPTABLE_POINT;
  out.status = in_words(nlp->status_);
  out.iterations = session.iterations();
  double value = 0;
  if (nlp->x_.size() == x0.size() && nlp->x_.allFinite() && p.f(nlp->x_, value) && std::isfinite(value)) {
    out.x = nlp->x_;
    out.value = value;
  } else {  // no evaluable point came back: the start
    out.x = x0;
    out.value = f0;
  }
  return out;
}

}  // namespace capkit
