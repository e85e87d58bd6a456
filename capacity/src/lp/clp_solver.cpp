#include "capkit/capacity/lp/clp_solver.hpp"

#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>
#include <CoinMessageHandler.hpp>

#include <cmath>
#include <sstream>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "lp/lp_checks.hpp"
#include "lp/lp_scaling.hpp"

namespace capkit {
namespace {

// Captures CLP's messages instead of printing them.
class CapturingHandler : public CoinMessageHandler {
 public:
  CapturingHandler() { setLogLevel(0); }
  int print() override {
    if (!text_.empty()) text_ += "; ";
    text_ += messageBuffer();
    return 0;
  }
  CoinMessageHandler* clone() const override { return new CapturingHandler(*this); }
  std::string take() {
    std::string out;
    out.swap(text_);
    return out;
  }

 private:
  std::string text_;
};

double to_coin(double bound) {
  if (bound == std::numeric_limits<double>::infinity()) return COIN_DBL_MAX;
  if (bound == -std::numeric_limits<double>::infinity()) return -COIN_DBL_MAX;
  return bound;
}

ClpSimplex::Status to_clp(VariableStatus status) {
  switch (status) {
    case VariableStatus::basic: return ClpSimplex::basic;
    case VariableStatus::at_lower: return ClpSimplex::atLowerBound;
    case VariableStatus::at_upper: return ClpSimplex::atUpperBound;
    case VariableStatus::at_zero: return ClpSimplex::isFree;
  }
  return ClpSimplex::isFree;
}

// CLP's status of a variable with the given bounds and value, in capkit's terms.
VariableStatus from_clp(ClpSimplex::Status status, double lower, double upper, double value) {
  switch (status) {
    case ClpSimplex::basic: return VariableStatus::basic;
    case ClpSimplex::atUpperBound:
      if (std::isfinite(upper)) return VariableStatus::at_upper;
      break;
    case ClpSimplex::atLowerBound:
    case ClpSimplex::isFixed:
      if (std::isfinite(lower)) return VariableStatus::at_lower;
      break;
    default: break;
  }
  // Free or superbasic: the nearest finite bound, or zero for a free variable.
  if (std::isfinite(lower) && (!std::isfinite(upper) || value - lower <= upper - value))
    return VariableStatus::at_lower;
  if (std::isfinite(upper)) return VariableStatus::at_upper;
  return VariableStatus::at_zero;
}

}  // namespace

struct ClpSolver::Impl {
  LpOptions options;
  detail::ScaledProgram scaled;
  CapturingHandler handler;
  ClpSimplex model;
  bool solved_once = false;

  Impl(const LinearProgram& program, const LpOptions& o) : options(o), scaled(program) {
    model.passInMessageHandler(&handler);
    model.setLogLevel(0);
    const int n = static_cast<int>(program.num_variables());
    const int m = static_cast<int>(program.num_rows());
    std::vector<CoinBigIndex> start(static_cast<std::size_t>(n) + 1);
    std::vector<int> index;
    std::vector<double> value;
    for (int j = 0; j < n; ++j) {
      start[static_cast<std::size_t>(j)] = static_cast<CoinBigIndex>(index.size());
      for (int i = 0; i < m; ++i)
        if (scaled.A(i, j) != 0.0) {
          index.push_back(i);
          value.push_back(scaled.A(i, j));
        }
    }
    start[static_cast<std::size_t>(n)] = static_cast<CoinBigIndex>(index.size());
    std::vector<double> col_lower(static_cast<std::size_t>(n)), col_upper(col_lower.size()),
        objective(col_lower.size(), 0.0), row_lower(static_cast<std::size_t>(m)),
        row_upper(row_lower.size());
    for (int j = 0; j < n; ++j) {
      col_lower[static_cast<std::size_t>(j)] = to_coin(scaled.col_lower(j));
      col_upper[static_cast<std::size_t>(j)] = to_coin(scaled.col_upper(j));
    }
    for (int i = 0; i < m; ++i) {
      row_lower[static_cast<std::size_t>(i)] = to_coin(scaled.row_lower(i));
      row_upper[static_cast<std::size_t>(i)] = to_coin(scaled.row_upper(i));
    }
    model.loadProblem(n, m, start.data(), index.data(), value.data(), col_lower.data(),
                      col_upper.data(), objective.data(), row_lower.data(), row_upper.data());
    model.setMaximumIterations(options.max_iterations);
    model.setPrimalTolerance(options.primal_tolerance);
    model.setDualTolerance(options.dual_tolerance);
    handler.take();
  }

  void load_basis(const LpBasis& basis) {
    for (int j = 0; j < model.numberColumns(); ++j)
      model.setColumnStatus(j, to_clp(basis.columns[static_cast<std::size_t>(j)]));
    for (int i = 0; i < model.numberRows(); ++i)
      model.setRowStatus(i, to_clp(basis.rows[static_cast<std::size_t>(i)]));
  }

  // The row bounds of the model, scaled (the program's own, or those of one solve).
  void set_row_bounds(const Eigen::Ref<const Eigen::VectorXd>& lower,
                      const Eigen::Ref<const Eigen::VectorXd>& upper) {
    for (int i = 0; i < model.numberRows(); ++i)
      model.setRowBounds(i, to_coin(lower(i)), to_coin(upper(i)));
  }

  // CLP's final basis in capkit's terms; the statuses of the bounds `program` has, with
  // `row_lower`, `row_upper` those of the solve.
  void write_basis(const LinearProgram& program, const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                   const Eigen::Ref<const Eigen::VectorXd>& row_upper, LpBasis& basis) const {
    const double* x = model.getColSolution();
    const double* activity = model.getRowActivity();
    basis.columns.clear();
    basis.rows.clear();
    for (int j = 0; j < model.numberColumns(); ++j)
      basis.columns.push_back(from_clp(model.getColumnStatus(j), program.col_lower()(j),
                                       program.col_upper()(j), x[j] * scaled.col_scale(j)));
    for (int i = 0; i < model.numberRows(); ++i)
      basis.rows.push_back(from_clp(model.getRowStatus(i), row_lower(i), row_upper(i),
                                    activity[i] / scaled.row_scale(i)));
  }

  // Runs CLP on the current objective; returns CLP's problem status.
  int run(bool warm) {
    if (warm)
      model.primal();
    else
      model.dual();
    return model.status();
  }

  // CLP on the objective −sense · (scaled c), from the warm start or CLP's current basis; CLP's
  // problem status (0 optimal, 1 infeasible, 2 unbounded, 3 iteration limit), its pivots added
  // to `iterations`.
  int run_clp(const Eigen::VectorXd& objective, const LpBasis* warm_start, int& iterations) {
    model.chgObjCoefficients(objective.data());
    if (warm_start != nullptr) load_basis(*warm_start);
    const bool warm = warm_start != nullptr || solved_once;
    int status = run(warm);
    iterations = model.numberIterations();
    if (status == 1 && !warm) {
      // CLP's dual simplex can call a feasible but unbounded problem (free variables) primal
      // infeasible: confirm with the primal simplex from the slack basis, whose phase 1 decides.
      // Only a definite answer (optimal, unbounded) overrides the dual's verdict.
      model.allSlackBasis(true);
      const int primal_status = run(true);
      iterations += model.numberIterations();
      if (primal_status == 0 || primal_status == 2) status = primal_status;
    }
    if (status == 0 && model.secondaryStatus() >= 2 && model.secondaryStatus() <= 4) {
      // "Optimal" for CLP's internally scaled problem only: the unscaled one still has primal or
      // dual infeasibilities (secondary status 2–4). It happens when CLP's geometric scaling is
      // thrown off by entries near roundoff (a facet normal with a 3e-18 component made the
      // Chebyshev-ball LP stop at x = 0 after 0 iterations). Finish with the primal simplex on the
      // unscaled problem from where it stopped; an answer still not optimal is not trusted.
      const int scaling = model.scalingFlag();
      model.scaling(0);
      status = run(true);
      iterations += model.numberIterations();
      if (status == 0 && model.secondaryStatus() >= 2 && model.secondaryStatus() <= 4) status = 4;
      model.scaling(scaling);
    }
    if (status == 2 && model.numberPrimalInfeasibilities() > 0) {
      // Dual infeasible without a feasible point: decide feasibility with a zero objective.
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(objective.size());
      model.chgObjCoefficients(zero.data());
      status = run(true) == 1 ? 1 : 2;
      iterations += model.numberIterations();
      model.chgObjCoefficients(objective.data());
    }
    return status;
  }

  void solve(const char* where, const LinearProgram& program, double sense,
             const Eigen::Ref<const Eigen::VectorXd>& c, const LpSolver::RowBounds* rows,
             const LpBasis* warm_start, LpResult& result) {
    detail::check_objective(where, program, c);
    if (rows != nullptr) detail::check_row_bounds(where, program, rows->lower, rows->upper);
    if (warm_start != nullptr) detail::check_basis(where, "warm_start", program, *warm_start);
    if (rows != nullptr)
      set_row_bounds(rows->lower.cwiseProduct(scaled.row_scale),
                     rows->upper.cwiseProduct(scaled.row_scale));
    const Eigen::VectorXd objective = -sense * scaled.objective(c);  // CLP minimises
    const int status = run_clp(objective, warm_start, result.iterations);
    result.x = Eigen::Map<const Eigen::VectorXd>(model.getColSolution(), program.num_variables())
                   .cwiseProduct(scaled.col_scale);
    result.objective = std::numeric_limits<double>::quiet_NaN();
    report(status, c, sense, result);
    if (result.status == LpStatus::optimal || result.status == LpStatus::unbounded)
      solved_once = true;
    if (result.status == LpStatus::optimal || result.status == LpStatus::unbounded ||
        result.status == LpStatus::iteration_limit) {
      if (rows != nullptr)
        write_basis(program, rows->lower, rows->upper, result.basis);
      else
        write_basis(program, program.row_lower(), program.row_upper(), result.basis);
    } else {
      solved_once = false;  // restart cold next time
      result.basis.columns.clear();
      result.basis.rows.clear();
    }
    if (rows != nullptr) set_row_bounds(scaled.row_lower, scaled.row_upper);  // the program's own
  }

  // Status, objective (x set) and message of a solve that ended with CLP's `status`.
  void report(int status, const Eigen::Ref<const Eigen::VectorXd>& c, double sense,
              LpResult& result) {
    const std::string clp_words = handler.take();
    std::ostringstream s;
    switch (status) {
      case 0:
        result.status = LpStatus::optimal;
        result.objective = c.dot(result.x);
        s << "CLP: optimal after " << result.iterations << " iterations";
        break;
      case 1:
        result.status = LpStatus::infeasible;
        s << "CLP: the feasible set is empty (primal infeasible)";
        break;
      case 2:
        result.status = LpStatus::unbounded;
        result.objective = sense * std::numeric_limits<double>::infinity();
        s << "CLP: the objective is unbounded on the feasible set (dual infeasible)";
        break;
      case 3:
        result.status = LpStatus::iteration_limit;
        result.objective = c.dot(result.x);
        s << "CLP: stopped at the iteration limit (" << options.max_iterations
          << " iterations, LpOptions::max_iterations) before reaching an optimum";
        break;
      default:
        result.status = LpStatus::numerical_failure;
        s << "CLP: stopped with status " << status << ", secondary status "
          << model.secondaryStatus() << " (numerical difficulties); try rescaling the problem";
        break;
    }
    if (result.status != LpStatus::optimal && !clp_words.empty()) s << "; CLP said: " << clp_words;
    result.message = s.str();
  }
};

ClpSolver::ClpSolver(LinearProgram program, LpOptions options)
    : LpSolver("ClpSolver", std::move(program), options),
      impl_(std::make_unique<Impl>(this->program(), options)) {}

ClpSolver::~ClpSolver() = default;
ClpSolver::ClpSolver(ClpSolver&&) noexcept = default;
ClpSolver& ClpSolver::operator=(ClpSolver&&) noexcept = default;

void ClpSolver::solve(Sense sense, const Eigen::Ref<const Eigen::VectorXd>& c,
                      const RowBounds* rows, const LpBasis* warm_start, LpResult& result) {
  const bool max = sense == Sense::maximize;
  impl_->solve(max ? "ClpSolver::maximize" : "ClpSolver::minimize", program(), max ? 1.0 : -1.0,
               c, rows, warm_start, result);
}

}  // namespace capkit
