#include "capkit/capacity/geometry/chebyshev_ball.hpp"

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "geometry/polytope_building.hpp"

#include <Eigen/LU>
#include <Eigen/QR>

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace capkit {
namespace detail {
namespace {

/// The ball (x, r) solved exactly from the rows active at the LP's optimum, when dim + 1 of them
/// are independent (the optimum is then the vertex they determine): [H_i 1] (x, r) = d_i over
/// those rows, by LU on the unscaled data. CLP's answer is only within its tolerances (1e-12 off
/// for a box with exact bounds); this one is exact where the data are. Kept only if it is a ball
/// of the set at least as large as CLP's, within round-off; else std::nullopt.
std::optional<ChebyshevBall> polished(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                      const Eigen::Ref<const Eigen::VectorXd>& d, double scale,
                                      const ChebyshevBall& lp) {
  const Eigen::Index m = H.rows(), dim = H.cols();
  const double tol = 1e-9 * scale;
  if (!(lp.radius > tol)) return std::nullopt;  // flat: the optimum rests on r >= 0, not on rows
  const Eigen::VectorXd slack = d - H * lp.center - Eigen::VectorXd::Constant(m, lp.radius);
  std::vector<Eigen::Index> active;
  for (Eigen::Index i = 0; i < m; ++i)
    if (std::abs(slack(i)) <= tol) active.push_back(i);
  if (static_cast<Eigen::Index>(active.size()) < dim + 1) return std::nullopt;
  Eigen::MatrixXd At(dim + 1, static_cast<Eigen::Index>(active.size()));  // active rows, as columns
  for (std::size_t k = 0; k < active.size(); ++k)
    At.col(static_cast<Eigen::Index>(k)) << H.row(active[k]).transpose(), 1.0;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(At);
  if (qr.rank() < dim + 1) return std::nullopt;  // the optimum is not a vertex: keep CLP's point
  Eigen::MatrixXd A(dim + 1, dim + 1);
  Eigen::VectorXd b(dim + 1);
  for (Eigen::Index k = 0; k <= dim; ++k) {
    const Eigen::Index row = active[static_cast<std::size_t>(qr.colsPermutation().indices()(k))];
    A.row(k) << H.row(row), 1.0;
    b(k) = d(row);
  }
  const Eigen::VectorXd z = Eigen::PartialPivLU<Eigen::MatrixXd>(A).solve(b);
  ChebyshevBall ball{z.head(dim), z(dim)};
  if (!z.allFinite() || ball.radius < lp.radius - tol ||
      (d - H * ball.center).minCoeff() < ball.radius - tol)
    return std::nullopt;
  return ball;
}

}  // namespace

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
  const ChebyshevBall ball{scale * result.x.head(dim), scale * std::max(result.x(dim), 0.0)};
  if (std::optional<ChebyshevBall> exact = polished(H, d, scale, ball)) return *std::move(exact);
  return ball;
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
