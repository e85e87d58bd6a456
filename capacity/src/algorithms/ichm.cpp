#include "capkit/capacity/algorithms/ichm.hpp"

#include <algorithm>
#include <memory>
#include <sstream>

#include "algorithms/ichm_steps.hpp"
#include "geometry/polytope_building.hpp"

// ICHM's steps are in ichm_reduction.cpp, ichm_support_lps.cpp, ichm_hull.cpp and
// ichm_refinement.cpp (ichm_steps.hpp); this file runs them.

namespace capkit {

std::string IchmReport::summary() const {
  std::ostringstream s;
  if (converged)
    s << "converged: every facet within " << tolerance_reached << " of the true support (asked "
      << tolerance_requested << ")";
  else
    s << "NOT converged: a facet gap of up to " << tolerance_reached << " remains (asked "
      << tolerance_requested << ", exceeded by " << tolerance_reached - tolerance_requested << ")"
      << (lp_budget_exhausted ? ", the LP budget ran out" : "");
  s << "; " << lp_count
    << (formulation == IchmFormulation::dual_in_z ? " LPs (duals of the LPs in z), " : " LPs (in y), ")
    << simplex_iterations << " simplex iterations, "
    << hull_computations << " hulls";
  if (start == IchmStart::warm)
    s << "; warm-started: " << vertices_from_bases << " vertices from their bases and "
      << facets_certified_by_bounds << " facets by dual bounds, without an LP";
  else if (start == IchmStart::cold_fallback)
    s << "; cold (the warm start did not fit: " << start_note << ")";
  return s.str();
}

namespace {

// max |entry| of the problem's right-hand sides (the limits, b, h_in, h_eq): the scale of y and z.
double limit_scale(const IchmProblem& p) {
  double largest = std::max(p.y_min.cwiseAbs().maxCoeff(), p.y_max.cwiseAbs().maxCoeff());
  for (const Eigen::VectorXd* v : {&p.b, &p.h_in, &p.h_eq})
    if (v->size() > 0) largest = std::max(largest, v->cwiseAbs().maxCoeff());
  return largest;
}

}  // namespace

namespace {

IchmResult solve(const IchmProblem& problem, const IchmOptions& options, IchmWarmStart* warm);

// The set is linear in (limits, b, h_in, h_eq) together: far from 1, solved at unit scale (an
// exact power of two) and scaled back, tolerances with it. (A warm start is unit-free: bases and
// directions.)
IchmResult solve_at_unit_scale(const IchmProblem& problem, const IchmOptions& options, IchmWarmStart* warm) {
  using namespace detail::ichm_steps;
  validate(problem, kWhere);
  check_options(options);
  const double scale = detail::unit_power_of_two(limit_scale(problem));
  if (scale == 1) return solve(problem, options, warm);
  IchmProblem unit = problem;
  for (Eigen::VectorXd* v : {&unit.y_min, &unit.y_max, &unit.b, &unit.h_in, &unit.h_eq}) *v /= scale;
  IchmOptions unit_options = options;
  unit_options.tolerance /= scale;
  IchmResult r = solve(unit, unit_options, warm);
  r.polytope = detail::scaled(r.polytope, scale);
  if (r.outer) r.outer = detail::scaled(*r.outer, scale);
  r.inputs.y *= scale;
  r.inputs.z *= scale;
  r.report.tolerance_requested = options.tolerance;
  r.report.tolerance_reached *= scale;
  return r;
}

// The workspace of a solve (ichm_steps.hpp): the warm start's, else this thread's; a solve nested
// in another on the same workspace (none does today) gets one of its own.
class WorkspaceLease {
 public:
  explicit WorkspaceLease(IchmWarmStart* warm) {
    using detail::ichm_steps::Workspace;
    thread_local Workspace thread_workspace;
    Workspace& w = warm != nullptr ? detail::ichm_steps::WarmStartAccess::workspace(*warm) : thread_workspace;
    if (w.in_use) {
      own_ = std::make_unique<Workspace>();
      workspace_ = own_.get();
    } else {
      workspace_ = &w;
    }
    workspace_->in_use = true;
  }
  ~WorkspaceLease() { workspace_->in_use = false; }
  WorkspaceLease(const WorkspaceLease&) = delete;
  WorkspaceLease& operator=(const WorkspaceLease&) = delete;
  detail::ichm_steps::Workspace& operator*() const { return *workspace_; }

 private:
  std::unique_ptr<detail::ichm_steps::Workspace> own_;
  detail::ichm_steps::Workspace* workspace_ = nullptr;
};

IchmResult solve(const IchmProblem& problem, const IchmOptions& options, IchmWarmStart* warm) {
  using namespace detail::ichm_steps;
  const WorkspaceLease lease(warm);
  Workspace& w = *lease;
  const Reduction r = reduce(problem);
  SupportSolver& lp = w.lp;
  lp.reset(r);
  Supports& s = w.supports;
  s.clear();
  IchmReport report;
  report.tolerance_requested = options.tolerance;
  Frame frame;
  WarmCertificates& certificates = w.certificates;
  certificates.clear();
  bool warm_started = false;
  if (warm != nullptr && !warm->empty()) {
    std::string why;
    warm_started = WarmStartAccess::start(*warm, s, r, options.relative_tolerance, frame, certificates, report, why);
    if (warm_started) {
      report.start = IchmStart::warm;
    } else {  // cold, from scratch: the warm start's LPs are not counted as saved
      report.start = IchmStart::cold_fallback;
      report.start_note = why;
      report.vertices_from_bases = 0;
      s.clear();
    }
  }
  if (!warm_started) frame = affine_hull_of_x(s, r.dim, options.relative_tolerance);
  const double tol = std::max(options.tolerance, frame.eps);
  report.affine_dimension = static_cast<int>(frame.Q.cols());
  const bool full = frame.Q.cols() == r.dim && r.dim >= 2;
  const Inner& inner = refine(w, frame, tol, options.max_lps, report, warm_started ? &certificates : nullptr,
                              warm != nullptr && full);

  IchmResult result;
  set_inner(result, s, frame, inner, problem, options.relative_tolerance);
  if (options.compute_outer) result.outer = outer_polytope(s, r.dim, options.relative_tolerance);
  report.formulation = r.z_form ? IchmFormulation::dual_in_z : IchmFormulation::eliminate_z;
  report.lp_count = lp.lp_count;
  report.simplex_iterations = lp.simplex_iterations;
  report.tolerance_reached = std::max(0.0, inner.reached);
  report.converged = report.tolerance_reached <= tol;
  report.lp_budget_exhausted = inner.budget_hit;
  result.report = report;
  if (warm != nullptr) {
    if (full)
      WarmStartAccess::keep(*warm, r, s, inner, frame);
    else
      warm->clear();  // a flat set: the next solve is cold
  }
  return result;
}

}  // namespace

IchmResult ichm(const IchmProblem& problem, const IchmOptions& options) {
  return solve_at_unit_scale(problem, options, nullptr);
}

IchmResult ichm(const IchmProblem& problem, const IchmOptions& options, IchmWarmStart& warm_start) {
  try {
    return solve_at_unit_scale(problem, options, &warm_start);
  } catch (...) {
    warm_start.clear();
    throw;
  }
}

}  // namespace capkit
