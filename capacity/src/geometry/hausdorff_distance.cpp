#include "capkit/capacity/geometry/hausdorff_distance.hpp"

#include "capkit/capacity/checks.hpp"
#include "geometry/polytope_building.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace capkit {
namespace {

/// Minimum-norm point of conv{columns of Y} by Wolfe's algorithm: a corral S of affinely
/// independent points whose affine minimum-norm point lies in its relative interior.
Eigen::VectorXd min_norm_point(const Eigen::MatrixXd& Y, const std::string& where) {
  const Eigen::Index dim = Y.rows(), n = Y.cols();
  const double size2 = Y.colwise().squaredNorm().maxCoeff();
  const double eps = 1e-13 * size2;
  Eigen::Index first = 0;
  Y.colwise().squaredNorm().minCoeff(&first);
  std::vector<Eigen::Index> S{first};
  std::vector<double> lambda{1.0};
  Eigen::VectorXd x = Y.col(first);
  const int max_iterations = 100 + 20 * static_cast<int>(n + dim);
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    // Major cycle: the point minimising x·y; x is optimal when no point lies beyond x's plane.
    Eigen::Index j = 0;
    const double best = (x.transpose() * Y).minCoeff(&j);
    if (x.squaredNorm() - best <= eps || std::find(S.begin(), S.end(), j) != S.end()) return x;
    if (static_cast<Eigen::Index>(S.size()) > dim) return x;  // x = 0 inside a full simplex
    S.push_back(j);
    lambda.push_back(0.0);
    // Minor cycles: move towards the affine minimum-norm point of S, dropping points on the way.
    for (;;) {
      const Eigen::Index k = static_cast<Eigen::Index>(S.size());
      Eigen::MatrixXd D(dim, k - 1);
      for (Eigen::Index i = 1; i < k; ++i) D.col(i - 1) = Y.col(S[static_cast<std::size_t>(i)]) - Y.col(S[0]);
      // min ‖y_0 + D c‖: mu = (1 − Σc, c).
      const Eigen::VectorXd c = D.colPivHouseholderQr().solve(-Y.col(S[0]));
      Eigen::VectorXd mu(k);
      mu(0) = 1 - c.sum();
      mu.tail(k - 1) = c;
      if ((mu.array() > 1e-14).all()) {
        for (Eigen::Index i = 0; i < k; ++i) lambda[static_cast<std::size_t>(i)] = mu(i);
        x = Y.col(S[0]) + D * c;
        break;
      }
      double theta = 1;
      for (Eigen::Index i = 0; i < k; ++i) {
        const double l = lambda[static_cast<std::size_t>(i)];
        if (mu(i) <= 1e-14 && l - mu(i) > 0) theta = std::min(theta, l / (l - mu(i)));
      }
      std::vector<Eigen::Index> S_next;
      std::vector<double> lambda_next;
      for (Eigen::Index i = 0; i < k; ++i) {
        const double l = (1 - theta) * lambda[static_cast<std::size_t>(i)] + theta * mu(i);
        if (l > 1e-14) {
          S_next.push_back(S[static_cast<std::size_t>(i)]);
          lambda_next.push_back(l);
        }
      }
      if (S_next.empty()) {  // roundoff: restart from the newest point
        S_next.push_back(S.back());
        lambda_next.push_back(1.0);
      }
      S = std::move(S_next);
      lambda = std::move(lambda_next);
      double total = 0;
      for (double l : lambda) total += l;
      x.setZero();
      for (std::size_t i = 0; i < S.size(); ++i) x += (lambda[i] / total) * Y.col(S[i]);
      for (double& l : lambda) l /= total;
      if (S.size() == 1) break;
    }
  }
  throw SolverError(where + ": Wolfe's minimum-norm-point algorithm did not converge in " +
                    std::to_string(max_iterations) + " iterations");
}

void check_point(const std::string& where, const Polytope& P,
                 const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (P.num_vertices() == 0)
    checks::fail(where, "P", "is a default-constructed placeholder, expected a polytope");
  checks::size(where, "x", x, P.dim(), "(the dimension of P)");
  checks::finite(where, "x", x);
}

Eigen::VectorXd nearest(const Polytope& P, const Eigen::Ref<const Eigen::VectorXd>& x,
                        const std::string& where) {
  if (((P.H() * x - P.d()).array() <= 0).all()) return x;
  return x + min_norm_point(P.vertices().colwise() - x, where);
}

double max_vertex_distance(const Polytope& from, const Polytope& to, const std::string& where) {
  double worst = 0;
  for (Eigen::Index j = 0; j < from.num_vertices(); ++j)
    worst = std::max(worst, (nearest(to, from.vertices().col(j), where) - from.vertices().col(j)).norm());
  return worst;
}

}  // namespace

Eigen::VectorXd closest_point(const Polytope& P, const Eigen::Ref<const Eigen::VectorXd>& x) {
  check_point("closest_point", P, x);
  return nearest(P, x, "closest_point");
}

double distance(const Polytope& P, const Eigen::Ref<const Eigen::VectorXd>& x) {
  check_point("distance", P, x);
  return (nearest(P, x, "distance") - x).norm();
}

double hausdorff_distance(const Polytope& P, const Polytope& Q) {
  const std::string where = "hausdorff_distance";
  detail::check_operands(where, P, Q);
  return std::max(max_vertex_distance(P, Q, where), max_vertex_distance(Q, P, where));
}

namespace {

// max_i min_j ‖x_i − y_j‖.
double directed_point_set_distance(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                   const Eigen::Ref<const Eigen::MatrixXd>& Y) {
  double worst = 0;
  for (Eigen::Index i = 0; i < X.cols(); ++i)
    worst = std::max(worst, (Y.colwise() - X.col(i)).colwise().norm().minCoeff());
  return worst;
}

}  // namespace

double point_set_hausdorff_distance(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                    const Eigen::Ref<const Eigen::MatrixXd>& Y) {
  static const char* const where = "point_set_hausdorff_distance";
  if (X.cols() < 1) checks::fail(where, "X", "has no column, expected at least one point");
  if (Y.cols() < 1) checks::fail(where, "Y", "has no column, expected at least one point");
  if (Y.rows() != X.rows())
    checks::fail(where, "Y", "has dimension " + std::to_string(Y.rows()) + ", expected " +
                                 std::to_string(X.rows()) + " (the dimension of X)");
  checks::finite(where, "X", X);
  checks::finite(where, "Y", Y);
  return std::max(directed_point_set_distance(X, Y), directed_point_set_distance(Y, X));
}

}  // namespace capkit
