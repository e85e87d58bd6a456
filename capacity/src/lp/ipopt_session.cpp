#include "lp/ipopt_session.hpp"

#include <IpSolveStatistics.hpp>
#include <string>

#include "capkit/capacity/errors.hpp"

namespace capkit::detail {

IpoptSession::IpoptSession(const char* where, const IpoptSettings& settings) : app_(IpoptApplicationFactory()) {
  const Ipopt::SmartPtr<Ipopt::OptionsList> o = app_->Options();
  o->SetIntegerValue("print_level", 0);
  o->SetStringValue("sb", "yes");  // no banner
  o->SetNumericValue("tol", settings.tolerance);
  if (settings.max_iterations) o->SetIntegerValue("max_iter", *settings.max_iterations);
  if (settings.constant_hessian) o->SetStringValue("hessian_constant", "yes");
  if (settings.constant_equality_jacobian) o->SetStringValue("jac_c_constant", "yes");
  if (settings.constant_inequality_jacobian) o->SetStringValue("jac_d_constant", "yes");
  if (settings.adaptive_mu) o->SetStringValue("mu_strategy", "adaptive");
  if (settings.limited_memory_hessian) o->SetStringValue("hessian_approximation", "limited-memory");
  if (settings.acceptable_tolerance) o->SetNumericValue("acceptable_tol", *settings.acceptable_tolerance);
  if (settings.acceptable_iterations) o->SetIntegerValue("acceptable_iter", *settings.acceptable_iterations);
  const Ipopt::ApplicationReturnStatus status = app_->Initialize();
  if (status != Ipopt::Solve_Succeeded)
    throw SolverError(std::string(where) + ": Ipopt failed to initialise (status " +
                      std::to_string(static_cast<int>(status)) + ")");
}

void IpoptSession::set_constraint_tolerance(double tolerance) {
  app_->Options()->SetNumericValue("constr_viol_tol", tolerance);
}

Ipopt::ApplicationReturnStatus IpoptSession::solve(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp) {
  return app_->OptimizeTNLP(nlp);
}

int IpoptSession::iterations() const {
  return IsValid(app_->Statistics()) ? app_->Statistics()->IterationCount() : 0;
}

}  // namespace capkit::detail
