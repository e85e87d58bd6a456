// The strongest (or weakest) posture for a hand force along a direction (strongest_posture.hpp).
#include "capkit/musculoskeletal/strongest_posture.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "capkit/capacity/algorithms/smooth_maximum.hpp"
#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/errors.hpp"
#include "capkit/capacity/lp/bounded_simplex.hpp"
#include "capkit/capacity/numerical_rank.hpp"
#include "capkit/musculoskeletal/moving_coordinates.hpp"
#include "independent_coordinate.hpp"

namespace capkit::musculoskeletal {
namespace {

constexpr const char* kWhere = "strongest_posture";
constexpr double kStep = 1e-6;  // rad (or m): the central differences of the model's matrices
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Vector3d unit(const std::string& where, const Eigen::Vector3d& direction) {
  checks::finite(where, "direction", direction);
  if (!(direction.norm() > 0)) checks::fail(where, "direction", "is zero, expected a direction (x y z)");
  return direction.normalized();
}

EvaluationOptions with_matrices(EvaluationOptions options) {
  options.mass_matrix = true;  // the idle directions of moving_coordinates() are M's
  options.muscles = true;
  return options;
}

// The LP of h at one evaluation: max cᵀx, A x = b, lo ≤ x ≤ hi, x = (f, F).
struct ForceLp {
  Eigen::MatrixXd A;
  Eigen::VectorXd b, lo, hi, c;
};

ForceLp force_lp(const Evaluation& e, const MovingCoordinates& m, const Eigen::Vector3d& u) {
  const Eigen::Index r = m.J.cols(), L = e.N.cols();
  ForceLp lp;
  lp.A.resize(r, 3 + L);
  lp.A << m.J.transpose(), -m.N;
  lp.b = -m.gravity;
  lp.lo.resize(3 + L);
  lp.hi.resize(3 + L);
  lp.lo << Eigen::Vector3d::Constant(-kInf), e.F_min;
  lp.hi << Eigen::Vector3d::Constant(kInf), e.F_max;
  lp.c = Eigen::VectorXd::Zero(3 + L);
  lp.c.head<3>() = u;
  return lp;
}

struct Solved {
  HandForceAlong h;
  ForceLp lp;
  LpResult result;
  bool regular = true;  // no idle direction: the neighbours' matrices have the same shape
};

Solved solve(const Evaluation& e, const Eigen::Vector3d& u) {
  const MovingCoordinates m = moving_coordinates(e, Eigen::Matrix3d::Identity(), SetsOf::force_and_velocity);
  Solved s;
  s.regular = m.idle.cols() == 0;
  s.lp = force_lp(e, m, u);
  // capkit's own simplex: a few rows, tens of columns, solved from scratch at every posture (CLP's
  // set-up costs more than the solve here).
  BoundedSimplex simplex(LinearProgram(s.lp.A, s.lp.b, s.lp.b, s.lp.lo, s.lp.hi));
  s.result = simplex.maximize(s.lp.c);
  s.h.feasible = s.result.status != LpStatus::infeasible;
  s.h.bounded = s.result.status != LpStatus::unbounded;
  s.h.smallest_singular_value = smallest_singular_value(m.J);
  if (!s.result.optimal() && s.h.feasible && s.h.bounded)
    throw SolverError(std::string("hand_force_along: the LP failed (") + to_string(s.result.status) + ")",
                      s.result.message);
  if (s.result.optimal()) {
    s.h.force = s.result.objective;
    s.h.hand_force = s.result.x.head<3>();
    s.h.muscle_forces = s.result.x.tail(e.N.cols());
  } else {
    s.h.force = s.h.bounded ? -kInf : kInf;
  }
  return s;
}

Solved solve(const Evaluator& evaluator, Workspace& workspace, const Eigen::Ref<const Eigen::VectorXd>& q,
             const multibody::EndEffector& end_effector, const Eigen::Vector3d& u, const EvaluationOptions& options) {
  require_muscles(evaluator.model(), "the hand force is what the muscles can produce");
  return solve(evaluate(evaluator, workspace, q, end_effector, with_matrices(options)), u);
}

// The multipliers λ of the rows at the optimal basis: A_jᵀ λ = c_j for every basic column, λ_i = 0
// for every basic row (its slack basic: the row is not binding).
std::optional<Eigen::VectorXd> multipliers(const Solved& s) {
  const LpBasis& basis = s.result.basis;
  const Eigen::Index m = s.lp.A.rows(), n = s.lp.A.cols();
  if (static_cast<Eigen::Index>(basis.columns.size()) != n || static_cast<Eigen::Index>(basis.rows.size()) != m)
    return std::nullopt;
  Eigen::MatrixXd E(m, m);
  Eigen::VectorXd rhs(m);
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < n && k < m; ++j)
    if (basis.columns[static_cast<std::size_t>(j)] == VariableStatus::basic)
      E.row(k) = s.lp.A.col(j).transpose(), rhs(k++) = s.lp.c(j);
  for (Eigen::Index i = 0; i < m && k < m; ++i)
    if (basis.rows[static_cast<std::size_t>(i)] == VariableStatus::basic)
      E.row(k) = Eigen::RowVectorXd::Unit(m, i), rhs(k++) = 0.0;
  if (k != m) return std::nullopt;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(E);
  if (qr.rank() < m) return std::nullopt;
  return Eigen::VectorXd(qr.solve(rhs));
}

// h and σ_min at q (`s`), and once asked for, their gradients — one pass over the neighbours
// q ± step e_i serves both (the search asks for f, ∇f, c and its Jacobian at the same points).
struct Sample {
  Solved s;
  Eigen::VectorXd dh, dsigma;  ///< empty until add_derivatives()
};

// The gradients of h and σ_min at q, the point `out.s` was solved at.
void add_derivatives(Sample& out, const Evaluator& evaluator, Workspace& workspace,
                     const Eigen::Ref<const Eigen::VectorXd>& q, const multibody::EndEffector& end_effector,
                     const Eigen::Vector3d& u, const EvaluationOptions& options) {
  const Solved& s = out.s;
  const Eigen::Index n = q.size();
  out.dh.resize(n);
  out.dsigma.resize(n);
  const std::optional<Eigen::VectorXd> lambda = s.regular && s.result.optimal() ? multipliers(s) : std::nullopt;
  const Eigen::VectorXd d = lambda ? Eigen::VectorXd(s.lp.c - s.lp.A.transpose() * *lambda) : Eigen::VectorXd();
  const EvaluationOptions eval = with_matrices(options);
  const double h2 = 2 * kStep;
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::VectorXd a = q, b = q;
    a(i) += kStep, b(i) -= kStep;
    const Evaluation ea = evaluate(evaluator, workspace, a, end_effector, eval);
    const Evaluation eb = evaluate(evaluator, workspace, b, end_effector, eval);
    const MovingCoordinates ma = moving_coordinates(ea, Eigen::Matrix3d::Identity(), SetsOf::force_and_velocity);
    const MovingCoordinates mb = moving_coordinates(eb, Eigen::Matrix3d::Identity(), SetsOf::force_and_velocity);
    out.dsigma(i) = (smallest_singular_value(ma.J) - smallest_singular_value(mb.J)) / h2;
    if (lambda && ma.idle.cols() == 0 && mb.idle.cols() == 0) {  // the multipliers (file comment)
      const ForceLp pa = force_lp(ea, ma, u), pb = force_lp(eb, mb, u);
      const Eigen::VectorXd& x = s.result.x;
      double gi = lambda->dot((pa.b - pb.b) / h2 - (pa.A - pb.A) / h2 * x);
      for (Eigen::Index k = 3; k < x.size(); ++k) {
        const VariableStatus sk = s.result.basis.columns[static_cast<std::size_t>(k)];
        if (sk == VariableStatus::at_lower) gi += d(k) * (pa.lo(k) - pb.lo(k)) / h2;
        if (sk == VariableStatus::at_upper) gi += d(k) * (pa.hi(k) - pb.hi(k)) / h2;
      }
      out.dh(i) = gi;
    } else {  // the matrices change shape around q (a coordinate singularity): h's own differences
      out.dh(i) = (solve(evaluator, workspace, a, end_effector, u, options).h.force -
                   solve(evaluator, workspace, b, end_effector, u, options).h.force) / h2;
    }
  }
}

}  // namespace

HandForceAlong hand_force_along(const Evaluation& evaluation, const Eigen::Vector3d& direction) {
  return solve(evaluation, unit("hand_force_along", direction)).h;
}

HandForceAlong hand_force_along(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const multibody::EndEffector& end_effector, const Eigen::Vector3d& direction,
                                const EvaluationOptions& options) {
  Workspace workspace(evaluator);
  return solve(evaluator, workspace, q, end_effector, unit("hand_force_along", direction), options).h;
}

Eigen::VectorXd hand_force_gradient(const Evaluator& evaluator, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const multibody::EndEffector& end_effector, const Eigen::Vector3d& direction,
                                    const EvaluationOptions& options) {
  const std::string where = "hand_force_gradient";
  const Eigen::Vector3d u = unit(where, direction);
  Workspace workspace(evaluator);
  Sample x{solve(evaluator, workspace, q, end_effector, u, options), {}, {}};
  if (!x.s.result.optimal())
    checks::fail(where, "q", std::string("is a posture where h is not finite (the LP is ") + to_string(x.s.result.status) + ")");
  add_derivatives(x, evaluator, workspace, q, end_effector, u, options);
  return x.dh;
}

namespace {

void within_range(const std::string& coordinate, const char* argument, double value, double low, double high) {
  if (std::isfinite(value) && value >= low - 1e-12 && value <= high + 1e-12) return;
  std::ostringstream s;
  s << "gives " << coordinate << " = " << value << ", outside its range [" << low << ", " << high << "]";
  checks::fail(kWhere, argument, s.str());
}

// Two optima are one when their postures are within 1e-3 (rad or m) and their forces within 1e-3 N.
bool same_optimum(const PostureOptimum& a, const PostureOptimum& b) {
  return (a.q - b.q).cwiseAbs().maxCoeff() < 1e-3 && std::abs(a.force.force - b.force.force) < 1e-3;
}

}  // namespace

StrongestPosture strongest_posture(const Evaluator& evaluator, const multibody::EndEffector& end_effector,
                                   const Eigen::Vector3d& direction, const StrongestPostureOptions& options) {
  require_muscles(evaluator.model(), "the hand force is what the muscles can produce");
  const Eigen::Vector3d u = unit(kWhere, direction);
  if (options.starts < 1 || options.starts > 1000)
    checks::fail(kWhere, "options.starts", "is " + std::to_string(options.starts) + ", expected 1 to 1000");
  if (!std::isfinite(options.singularity_margin) || options.singularity_margin < 0)
    checks::fail(kWhere, "options.singularity_margin", "expected a finite margin >= 0 (m)");
  const Eigen::Index n = evaluator.dof();
  Eigen::VectorXd lo = evaluator.q_min(), hi = evaluator.q_max();
  for (const auto& [name, range] : options.bounds) {
    const Eigen::Index i = detail::independent_coordinate(evaluator, kWhere, "options.bounds", name);
    within_range(name, "options.bounds", range.first, lo(i), hi(i));
    within_range(name, "options.bounds", range.second, lo(i), hi(i));
    if (range.first > range.second) {
      std::ostringstream s;
      s << "gives " << name << " the bounds [" << range.first << ", " << range.second << "]; expected min <= max";
      checks::fail(kWhere, "options.bounds", s.str());
    }
    lo(i) = std::max(lo(i), range.first);
    hi(i) = std::min(hi(i), range.second);
  }
  for (const auto& [name, value] : options.fixed) {
    const Eigen::Index i = detail::independent_coordinate(evaluator, kWhere, "options.fixed", name);
    within_range(name, "options.fixed", value, lo(i), hi(i));
    lo(i) = hi(i) = value;
  }
  Eigen::VectorXd first = options.start ? *options.start : evaluator.default_posture();
  checks::size(kWhere, "options.start", first, n, "(the independent coordinates)");
  checks::finite(kWhere, "options.start", first);
  std::vector<Eigen::VectorXd> starts{first.cwiseMax(lo).cwiseMin(hi)};
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  while (static_cast<int>(starts.size()) < options.starts) {
    Eigen::VectorXd q(n);
    for (Eigen::Index i = 0; i < n; ++i) q(i) = lo(i) + uniform(rng) * (hi(i) - lo(i));
    starts.push_back(q);
  }
  const double sign = options.weakest ? -1.0 : 1.0;
  const EvaluationOptions& eval = options.evaluation;
  Workspace workspace(evaluator);
  // The last point asked for: solved once, its derivatives added when first asked for.
  struct Cached {
    Eigen::VectorXd q;
    bool derivatives = false;
    bool failed = false;
    Sample value;
  } cache;
  const auto at = [&](const Eigen::VectorXd& x, bool derivatives) -> const Cached& {
    try {
      if (!(cache.q.size() == x.size() && cache.q == x)) {
        cache.q = x;
        cache.derivatives = false;
        cache.failed = false;
        cache.value = Sample{solve(evaluator, workspace, x, end_effector, u, eval), {}, {}};
      }
      if (derivatives && !cache.derivatives && !cache.failed) {
        add_derivatives(cache.value, evaluator, workspace, x, end_effector, u, eval);
        cache.derivatives = true;
      }
    } catch (const SolverError&) {
      cache.failed = true;
    }
    return cache;
  };
  const auto finite = [](const Cached& c) { return !c.failed && c.value.s.result.optimal(); };
  SmoothMaximumProblem p;
  p.lo = lo;
  p.hi = hi;
  p.f = [&](const Eigen::VectorXd& x, double& v) {
    const Cached& c = at(x, false);
    if (!finite(c)) return false;
    v = sign * c.value.s.h.force;
    return true;
  };
  p.gradient = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    const Cached& c = at(x, true);
    if (!finite(c)) return false;
    g = sign * c.value.dh;
    return g.allFinite();
  };
  if (options.singularity_margin > 0) {
    p.constraints = 1;
    p.c = [&](const Eigen::VectorXd& x, Eigen::VectorXd& c) {
      const Cached& k = at(x, false);
      if (k.failed) return false;
      c = Eigen::VectorXd::Constant(1, k.value.s.h.smallest_singular_value - options.singularity_margin);
      return true;
    };
    p.c_jacobian = [&](const Eigen::VectorXd& x, Eigen::MatrixXd& J) {
      const Cached& k = at(x, true);
      if (k.failed) return false;
      J = k.value.dsigma.transpose();
      return J.allFinite();
    };
  }
  SmoothMaximumOptions ipopt;
  ipopt.tolerance = options.tolerance;
  ipopt.max_iterations = options.max_iterations;
  StrongestPosture out;
  out.direction = u;
  std::vector<PostureOptimum> found;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    double v = 0;
    if (!p.f(starts[k], v)) {
      out.skipped.push_back("start " + std::to_string(k) + ": the hand force cannot be evaluated there (the muscles "
                            "cannot hold the posture, or the skeleton bears the force)");
      continue;
    }
    const SmoothMaximum m = smooth_maximum(p, starts[k], ipopt);
    PostureOptimum o;
    o.q = m.x;
    o.force = solve(evaluator, workspace, m.x, end_effector, u, eval).h;
    o.start = static_cast<int>(k);
    o.iterations = m.iterations;
    o.converged = m.converged;
    o.status = m.status;
    found.push_back(std::move(o));
  }
  if (found.empty()) throw SolverError(std::string(kWhere) + ": no start gives a finite hand force along the direction");
  std::stable_sort(found.begin(), found.end(), [&](const PostureOptimum& a, const PostureOptimum& b) {
    return sign * a.force.force > sign * b.force.force;
  });
  const std::vector<std::string> muscles = evaluator.muscle_names();
  for (PostureOptimum& o : found) {
    if (std::any_of(out.optima.begin(), out.optima.end(), [&](const PostureOptimum& x) { return same_optimum(x, o); }))
      continue;
    const Evaluation e = evaluate(evaluator, workspace, o.q, end_effector, with_matrices(eval));
    for (Eigen::Index i = 0; i < o.force.muscle_forces.size(); ++i)
      if (o.force.muscle_forces(i) - e.F_min(i) > 1e-3 * (e.F_max(i) - e.F_min(i)))
        o.active_muscles.push_back(muscles[static_cast<std::size_t>(i)]);
    out.optima.push_back(std::move(o));
  }
  return out;
}

}  // namespace capkit::musculoskeletal
