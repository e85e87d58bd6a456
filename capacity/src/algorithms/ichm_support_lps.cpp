// ICHM's support values h_X(u) = max uᵀx, one LP each, warm-started from the basis of an earlier
// optimum (ichm_steps.hpp).
#include <Eigen/LU>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "algorithms/ichm_steps.hpp"
#include "capkit/capacity/errors.hpp"

namespace capkit::detail::ichm_steps {
namespace {

// The corner of the box [y_min, y_max] that maximises costᵀy (y_max where the cost is >= 0), as an
// expression (no temporary).
inline auto box_corner(const Eigen::VectorXd& cost, const Eigen::VectorXd& y_min, const Eigen::VectorXd& y_max) {
  return (cost.array() >= 0).select(y_max, y_min);
}

}  // namespace

void SupportSolver::reset(const Reduction& r) {
  r_ = &r;
  lp_count = 0;
  simplex_iterations = 0;
  bases_.clear();
  stored_ = 0;
  bound_factor_of_.clear();
  bound_factors_.clear();
  bound_data_.clear();
  adopted_flag_.clear();
  solver_.reset();
  if (r.z_form) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.D.rows());
    solver_ = std::make_unique<LpEngine>(LinearProgram(r.D, zero, zero, r.dual_lower, r.dual_upper));
  } else if (r.rows.rows() > 0) {
    solver_ = std::make_unique<LpEngine>(LinearProgram(r.rows, r.row_lower, r.row_upper, r.y_min,
                                                       r.y_max));
    RCt_.resize(r.rows.cols(), r.dim + r.rows.rows());
    RCt_.leftCols(r.dim) = r.C.transpose();
    RCt_.rightCols(r.rows.rows()) = r.rows.transpose();
  }
}

// The LP in direction u (dim), warm-started from the basis of optimum `warm` when warm >= 0.
void SupportSolver::maximize(const OutputVector& u, int warm, Optimum& o) {
  ++lp_count;
  o.has_y = true;
  o.basis = -1;
  if (r_->z_form)
    maximize_z(u, warm, o);
  else
    maximize_y(u, warm, o);
  o.value = u.dot(o.x);
}

// z at an optimum, into `z` (in the y-form computed here, for the few optima that become
// vertices).
void SupportSolver::z_of(const Optimum& o, const Eigen::Ref<const Eigen::VectorXd>& y,
                         Eigen::Ref<Eigen::VectorXd> z) const {
  if (r_->z_form) {
    z = o.z;
    return;
  }
  z.noalias() = r_->ZB * y;
  z += r_->Zb;
}

// y at the optimum `o` of direction u. Over a box (no LP rows) y is the corner that u's cost
// picks, a function of u alone: it is recomputed here for the few optima that become vertices
// rather than stored for every LP.
void SupportSolver::y_of(const Optimum& o, const OutputVector& u, Eigen::Ref<Eigen::VectorXd> y) const {
  if (o.has_y) {  // (a warm start's corner keeps its y)
    y = o.y;
    return;
  }
  const Eigen::VectorXd cost = r_->C.transpose().lazyProduct(u);  // as maximize_y computed it
  y = box_corner(cost, r_->y_min, r_->y_max);
}

// The optimal bases, one after another in one array (columns then rows, n + m statuses each),
// and one LpBasis that a warm start is copied into: no allocation per LP.
const LpBasis* SupportSolver::warm_start(int warm) {
  if (warm < 0) return nullptr;
  const auto n = static_cast<std::size_t>(solver_->program().num_variables());
  const auto m = static_cast<std::size_t>(solver_->program().num_rows());
  const auto first = bases_.begin() + static_cast<std::ptrdiff_t>(warm) * static_cast<std::ptrdiff_t>(n + m);
  warm_.columns.assign(first, first + static_cast<std::ptrdiff_t>(n));
  warm_.rows.assign(first + static_cast<std::ptrdiff_t>(n), first + static_cast<std::ptrdiff_t>(n + m));
  return &warm_;
}

int SupportSolver::keep(const LpBasis& basis) {
  bases_.insert(bases_.end(), basis.columns.begin(), basis.columns.end());
  bases_.insert(bases_.end(), basis.rows.begin(), basis.rows.end());
  return stored_++;
}

int SupportSolver::adopt(const VariableStatus* statuses) {
  bases_.insert(bases_.end(), statuses, statuses + static_cast<std::ptrdiff_t>(basis_size()));
  adopted_flag_.resize(static_cast<std::size_t>(stored_) + 1, 0);
  adopted_flag_[static_cast<std::size_t>(stored_)] = 1;
  return stored_++;
}

const VariableStatus* SupportSolver::statuses(int basis) const {
  return bases_.data() + static_cast<std::ptrdiff_t>(basis) * static_cast<std::ptrdiff_t>(basis_size());
}

Eigen::Index SupportSolver::lp_columns() const { return solver_ ? solver_->program().num_variables() : 0; }
Eigen::Index SupportSolver::lp_rows() const { return solver_ ? solver_->program().num_rows() : 0; }

void SupportSolver::maximize_y(const OutputVector& u, int warm, Optimum& o) {
  cost_.noalias() = r_->C.transpose().lazyProduct(u);  // dim ≤ 6 rows: no blocked kernel
  if (!solver_) {  // a box: the optimum is a corner, no simplex needed (y: see y_of)
    o.x.noalias() = r_->C.lazyProduct(box_corner(cost_, r_->y_min, r_->y_max));
    o.x += r_->c0;
    o.has_y = false;
    return;
  }
  solver_->maximize(cost_, warm_start(warm), result_);
  simplex_iterations += result_.iterations;
  // The LP solver's own words (CLP's among them) go into the error's detail, never its message.
  if (result_.status == LpStatus::infeasible)
    throw EmptySet("ichm: the constraint set is empty (the LP over y is infeasible)");
  if (!result_.optimal())
    throw SolverError("ichm: an LP failed with status " + to_string(result_.status), result_.message);
  o.y = result_.x;
  o.basis = keep(result_.basis);
  o.x.noalias() = r_->C.lazyProduct(o.y);
  o.x += r_->c0;
}

// The dual min costᵀλ, D λ = w = Pᵀu; z is its row multiplier, from the optimal basis: every
// basic λⱼ makes its row active (Dⱼᵀ z = costⱼ), every basic row slack has zero multiplier.
void SupportSolver::maximize_z(const OutputVector& u, int warm, Optimum& o) {
  cost_.noalias() = r_->P.transpose().lazyProduct(u);  // the right-hand side w
  solver_->minimize(r_->dual_cost, cost_, cost_, warm_start(warm), result_);
  simplex_iterations += result_.iterations;
  if (result_.status == LpStatus::unbounded)
    throw EmptySet("ichm: the constraint set is empty (the LP over z is infeasible: its dual is "
                   "unbounded)");
  if (!result_.optimal())
    throw SolverError("ichm: an LP (the dual of the LP over z) failed with status " + to_string(result_.status),
                      result_.message);
  const Eigen::Index m = r_->D.rows();
  Eigen::MatrixXd& E = system_;
  E.setZero(m, m);
  Eigen::VectorXd& e = dual_rhs_;
  e.setZero(m);
  Eigen::Index row = 0;
  const LpBasis& basis = result_.basis;
  for (std::size_t j = 0; j < basis.columns.size(); ++j)
    if (basis.columns[j] == VariableStatus::basic) {
      E.row(row) = r_->D.col(static_cast<Eigen::Index>(j)).transpose();
      e(row++) = r_->dual_cost(static_cast<Eigen::Index>(j));
    }
  for (std::size_t i = 0; i < basis.rows.size(); ++i)
    if (basis.rows[i] == VariableStatus::basic) E(row++, static_cast<Eigen::Index>(i)) = 1;
  lu_.compute(E);
  o.z = lu_.solve(e);
  o.y.noalias() = r_->Yz * o.z;
  o.y += r_->y0;
  o.x.noalias() = r_->P * o.z;
  o.basis = keep(basis);
}

}  // namespace capkit::detail::ichm_steps
