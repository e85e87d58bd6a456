#include "capkit/capacity/algorithms/support_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "lp/ipopt_session.hpp"

namespace capkit {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// max cᵀP z over { (z, y) | A z − B y = b, G_eq y = h_eq, G_in y ≤ h_in, y_min ≤ y ≤ y_max },
// as the Ipopt problem min −cᵀP z: linear constraints, constant Jacobian, zero Hessian.
class SupportNlp : public Ipopt::TNLP {
 public:
  explicit SupportNlp(const IchmProblem& p) : p_(p) {
    m_ = p.A.cols();
    L_ = p.B.cols();
    const Eigen::Index k = p.A.rows(), s = p.G_eq.rows(), r = p.G_in.rows();
    rows_ = Eigen::MatrixXd::Zero(k + s + r, m_ + L_);
    lower_.resize(rows_.rows());
    upper_.resize(rows_.rows());
    if (k > 0) {
      rows_.topLeftCorner(k, m_) = p.A;
      rows_.block(0, m_, k, L_) = -p.B;
      const Eigen::VectorXd b = p.b.size() > 0 ? p.b : Eigen::VectorXd::Zero(k);
      lower_.head(k) = b;
      upper_.head(k) = b;
    }
    if (s > 0) {
      rows_.block(k, m_, s, L_) = p.G_eq;
      lower_.segment(k, s) = p.h_eq;
      upper_.segment(k, s) = p.h_eq;
    }
    if (r > 0) {
      rows_.block(k + s, m_, r, L_) = p.G_in;
      lower_.tail(r).setConstant(-2e19);
      upper_.tail(r) = p.h_in;
    }
    for (Eigen::Index j = 0; j < rows_.cols(); ++j)
      for (Eigen::Index i = 0; i < rows_.rows(); ++i)
        if (rows_(i, j) != 0.0) nonzeros_.emplace_back(static_cast<Index>(i), static_cast<Index>(j));
    P_ = p.P.size() > 0 ? p.P : Eigen::MatrixXd::Identity(m_, m_);
  }

  void set_direction(const Eigen::VectorXd& c) {
    gradient_ = Eigen::VectorXd::Zero(m_ + L_);
    gradient_.head(m_) = -(P_.transpose() * c);
    value_ = std::numeric_limits<double>::quiet_NaN();
  }
  [[nodiscard]] double value() const { return value_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(m_ + L_);
    m = static_cast<Index>(rows_.rows());
    nnz_jac_g = static_cast<Index>(nonzeros_.size());
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      const bool is_z = j < static_cast<Index>(m_);
      x_l[j] = is_z ? -2e19 : p_.y_min(j - static_cast<Index>(m_));
      x_u[j] = is_z ? 2e19 : p_.y_max(j - static_cast<Index>(m_));
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = lower_(i);
      g_u[i] = upper_(i);
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index j = 0; j < n; ++j) {
      const bool is_z = j < static_cast<Index>(m_);
      x[j] = is_z ? 0.0
                  : 0.5 * (p_.y_min(j - static_cast<Index>(m_)) + p_.y_max(j - static_cast<Index>(m_)));
    }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = gradient_.dot(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) = gradient_;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, m) = rows_ * Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    for (std::size_t e = 0; e < nonzeros_.size(); ++e) {
      if (values == nullptr) {
        iRow[e] = nonzeros_[e].first;
        jCol[e] = nonzeros_[e].second;
      } else {
        values[e] = rows_(nonzeros_[e].first, nonzeros_[e].second);
      }
    }
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*,
              Index*, Number*) override {
    return true;  // linear problem: the Hessian of the Lagrangian is zero
  }
  void finalize_solution(Ipopt::SolverReturn status, Index, const Number*, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    const bool ok = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    value_ = ok ? -obj_value : std::numeric_limits<double>::quiet_NaN();
  }

 private:
  const IchmProblem& p_;
  Eigen::Index m_ = 0, L_ = 0;
  Eigen::MatrixXd rows_, P_;
  Eigen::VectorXd lower_, upper_, gradient_;
  std::vector<std::pair<Index, Index>> nonzeros_;
  double value_ = std::numeric_limits<double>::quiet_NaN();
};

class IpoptSupport {
 public:
  IpoptSupport(const IchmProblem& p, const SupportCheckOptions& options)
      : nlp_(new SupportNlp(p)), session_("check_support", settings(options)) {}
  double support(const Eigen::VectorXd& c) {
    nlp_->set_direction(c);
    session_.solve(nlp_);
    return nlp_->value();
  }

 private:
  // An LP: linear constraints and objective.
  static detail::IpoptSettings settings(const SupportCheckOptions& options) {
    detail::IpoptSettings s;
    s.tolerance = options.ipopt_tolerance;
    s.max_iterations = options.ipopt_max_iterations;
    s.adaptive_mu = true;
    s.constant_equality_jacobian = s.constant_inequality_jacobian = s.constant_hessian = true;
    return s;
  }

  Ipopt::SmartPtr<SupportNlp> nlp_;
  detail::IpoptSession session_;
};

}  // namespace

double ipopt_support(const IchmProblem& constraints, const Eigen::Ref<const Eigen::VectorXd>& c,
                     const SupportCheckOptions& options) {
  validate(constraints, "ipopt_support");
  const Eigen::Index dim = constraints.P.size() > 0 ? constraints.P.rows() : constraints.A.cols();
  checks::size("ipopt_support", "c", c, dim, "(the output dimension of the set)");
  checks::finite("ipopt_support", "c", c);
  IpoptSupport solver(constraints, options);
  return solver.support(c);
}

SupportCheckReport check_support(const IchmProblem& constraints, const Polytope& polytope,
                                 const SupportCheckOptions& options) {
  const std::string where = "check_support";
  validate(constraints, where);
  const Eigen::Index dim = constraints.P.size() > 0 ? constraints.P.rows() : constraints.A.cols();
  if (polytope.dim() != dim) {
    std::ostringstream s;
    s << "has dimension " << polytope.dim() << ", expected " << dim
      << " (the output dimension of the constraint set)";
    checks::fail(where, "polytope", s.str());
  }
  if (options.random_directions < 0 || options.max_facet_normals < 0)
    checks::fail(where, "options", "has a negative direction count");

  std::vector<Eigen::VectorXd> directions;
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < options.random_directions; ++i) {
    Eigen::VectorXd c(dim);
    for (Eigen::Index j = 0; j < dim; ++j) c(j) = normal(rng);
    directions.push_back(c / c.norm());
  }
  const Eigen::Index facets = polytope.H().rows();
  const Eigen::Index facet_count = std::min<Eigen::Index>(facets, options.max_facet_normals);
  std::vector<Eigen::Index> facet_rows;
  for (Eigen::Index i = 0; i < facet_count; ++i) facet_rows.push_back(i * facets / facet_count);

  IpoptSupport solver(constraints, options);
  SupportCheckReport report;
  report.max_inner_gap = -std::numeric_limits<double>::infinity();
  report.max_outer_violation = -std::numeric_limits<double>::infinity();
  report.max_facet_gap = facet_rows.empty() ? 0.0 : -std::numeric_limits<double>::infinity();
  auto account = [&](const Eigen::VectorXd& c, double polytope_support) {
    const double h = solver.support(c);
    if (std::isnan(h)) {
      ++report.ipopt_failures;
      return h;
    }
    ++report.directions;
    if (h - polytope_support > report.max_inner_gap) {
      report.max_inner_gap = h - polytope_support;
      report.worst_inner_direction = c;
    }
    if (polytope_support - h > report.max_outer_violation) {
      report.max_outer_violation = polytope_support - h;
      report.worst_outer_direction = c;
    }
    return h;
  };
  for (const Eigen::VectorXd& c : directions) account(c, support(polytope, c));
  for (Eigen::Index row : facet_rows) {
    const Eigen::VectorXd n = polytope.H().row(row).transpose();
    const double h = account(n, support(polytope, n));
    if (!std::isnan(h)) report.max_facet_gap = std::max(report.max_facet_gap, h - polytope.d()(row));
  }
  return report;
}

}  // namespace capkit
