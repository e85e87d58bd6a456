// The coordinate directions that move something at a posture (moving_coordinates.hpp).
#include "capkit/musculoskeletal/moving_coordinates.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>

#include "capkit/capacity/checks.hpp"
#include "inertia_null_space.hpp"

namespace capkit::musculoskeletal {
namespace {

// M passes the Cholesky test of checks::inertia.
bool positive_definite(const Eigen::MatrixXd& M) {
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  const bool factorised = llt.info() == Eigen::Success;
  return checks::inertia_pivots_pass(M.size() ? M.cwiseAbs().maxCoeff() : 0.0, factorised,
                                     factorised ? llt.matrixLLT().diagonal().minCoeff() : 0.0);
}

// ‖X‖ / ‖reference‖ (0 for a zero reference: that quantity sees nothing).
Eigen::MatrixXd relative(const Eigen::MatrixXd& X, double reference) {
  return reference > 0 ? Eigen::MatrixXd(X / reference) : Eigen::MatrixXd::Zero(X.rows(), X.cols());
}

}  // namespace

Eigen::VectorXd MovingCoordinates::reduce(const Eigen::Ref<const Eigen::VectorXd>& tau) const {
  checks::size("MovingCoordinates::reduce", "tau", tau, basis.rows(), "(the independent coordinates)");
  if (idle.cols() == 0) return tau;
  return basis.transpose() * tau;
}

Eigen::MatrixXd MovingCoordinates::lift(const Eigen::Ref<const Eigen::MatrixXd>& X) const {
  if (X.size() == 0) return X;
  checks::shape("MovingCoordinates::lift", "X", X, basis.cols(), X.cols(), "(one row per moving coordinate)");
  if (idle.cols() == 0) return X;
  return basis * X;
}

MovingCoordinates moving_coordinates(const Evaluation& e, const Eigen::Ref<const Eigen::MatrixXd>& J_task) {
  const std::string where = "moving_coordinates";
  const Eigen::Index n = e.q.size();
  checks::shape(where, "evaluation.M", e.M, n, n, "(an evaluation with its mass matrix)");
  if (e.N.rows() != n || e.N.cols() == 0)
    checks::fail(where, "evaluation", "has no moment arms N, expected an evaluation with its muscles");
  checks::size(where, "evaluation.gravity", e.gravity, n);
  checks::shape(where, "J_task", J_task, J_task.rows(), n, "(one column per independent coordinate)");
  const MovingCoordinates as_is{Eigen::MatrixXd(n, 0), Eigen::MatrixXd::Identity(n, n), J_task, e.N, e.M};
  if (positive_definite(e.M)) return as_is;
  // Eigenvalues increasing: the first `null` columns span M's (numerical) null space.
  const detail::InertiaNullSpace space(e.M);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& eig = space.eig;
  const Eigen::Index null = space.null;
  const Eigen::MatrixXd V0 = eig.eigenvectors().leftCols(null);
  // Within M's null space, the directions that the hand, the muscles and gravity do not see.
  Eigen::MatrixXd seen(J_task.rows() + e.N.cols() + 1, null);
  seen << relative(J_task * V0, J_task.norm()), relative(e.N.transpose() * V0, e.N.norm()),
      relative(e.gravity.transpose() * V0, e.gravity.norm());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(seen, Eigen::ComputeFullV);
  Eigen::Index rank = 0;
  while (rank < svd.singularValues().size() && svd.singularValues()(rank) > 1e-9) ++rank;
  const Eigen::MatrixXd W = V0 * svd.matrixV();  // n × null: rank seen directions, then the idle ones
  if (rank == null) return as_is;  // no idle direction: a body moves without inertia (a broken model)
  MovingCoordinates out;
  out.idle = W.rightCols(null - rank);
  out.basis.resize(n, n - out.idle.cols());
  out.basis << eig.eigenvectors().rightCols(n - null), W.leftCols(rank);
  out.J = J_task * out.basis;
  out.N = out.basis.transpose() * e.N;
  out.M = out.basis.transpose() * e.M * out.basis;
  return out;
}

}  // namespace capkit::musculoskeletal
