#include "capkit/capacity/geometry/chebyshev_ball.hpp"

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "geometry/polytope_internal.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace capkit {
namespace detail {

void normalise_halfspaces(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& H,
                          const Eigen::Ref<const Eigen::VectorXd>& d, Eigen::MatrixXd& H_unit,
                          Eigen::VectorXd& d_unit) {
  if (H.cols() < 1) {
    std::ostringstream s;
    s << "is " << H.rows() << "x" << H.cols() << ", expected at least one column (the dimension)";
    checks::fail(where, "H", s.str());
  }
  checks::finite(where, "H", H);
  checks::size(where, "d", d, H.rows(), "(the rows of H)");
  checks::finite(where, "d", d);
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < H.rows(); ++i) {
    if (H.row(i).norm() > 0) {
      kept.push_back(i);
    } else if (d(i) < 0) {
      std::ostringstream s;
      s << where << ": the set {x | H x <= d} is empty (row " << i << " reads 0 <= " << d(i) << ")";
      throw EmptySet(s.str());
    }
  }
  H_unit.resize(static_cast<Eigen::Index>(kept.size()), H.cols());
  d_unit.resize(static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const Eigen::Index i = kept[k];
    const double norm = H.row(i).norm();
    H_unit.row(static_cast<Eigen::Index>(k)) = H.row(i) / norm;
    d_unit(static_cast<Eigen::Index>(k)) = d(i) / norm;
  }
}

ChebyshevBall unit_chebyshev_ball(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& H,
                                  const Eigen::Ref<const Eigen::VectorXd>& d) {
  const Eigen::Index m = H.rows(), dim = H.cols();
  const double inf = std::numeric_limits<double>::infinity();
  const double scale = d.size() > 0 && d.cwiseAbs().maxCoeff() > 0 ? d.cwiseAbs().maxCoeff() : 1.0;
  Eigen::MatrixXd A(m, dim + 1);
  A << H, Eigen::VectorXd::Ones(m);
  Eigen::VectorXd col_lower = Eigen::VectorXd::Constant(dim + 1, -inf);
  col_lower(dim) = 0;
  ClpSolver solver(LinearProgram(A, Eigen::VectorXd::Constant(m, -inf), d / scale, col_lower,
                                 Eigen::VectorXd::Constant(dim + 1, inf)));
  const LpResult result = solver.maximize(Eigen::VectorXd::Unit(dim + 1, dim));
  if (result.status == LpStatus::infeasible)
    throw EmptySet(where + ": the set {x | H x <= d} is empty (the Chebyshev-ball LP is infeasible)");
  if (result.status == LpStatus::unbounded)
    throw UnboundedSet(where + ": the set {x | H x <= d} is unbounded (it holds balls of any radius)");
  if (!result.optimal())
    throw SolverError(where + ": the Chebyshev-ball LP failed (CLP status " + to_string(result.status) +
                      "): " + result.message);
  return ChebyshevBall{scale * result.x.head(dim), scale * std::max(result.x(dim), 0.0)};
}

}  // namespace detail

ChebyshevBall chebyshev_ball(const Eigen::Ref<const Eigen::MatrixXd>& H,
                             const Eigen::Ref<const Eigen::VectorXd>& d) {
  Eigen::MatrixXd H_unit;
  Eigen::VectorXd d_unit;
  detail::normalise_halfspaces("chebyshev_ball", H, d, H_unit, d_unit);
  return detail::unit_chebyshev_ball("chebyshev_ball", H_unit, d_unit);
}

ChebyshevBall chebyshev_ball(const Polytope& P) {
  if (P.num_vertices() == 0)
    checks::fail("chebyshev_ball", "P", "is a default-constructed placeholder, expected a polytope");
  if (!P.is_full_dimensional()) return ChebyshevBall{P.vertices().rowwise().mean(), 0.0};
  return detail::unit_chebyshev_ball("chebyshev_ball", P.H(), P.d());
}

}  // namespace capkit
