// The coordinate directions that move something at a posture (moving_coordinates.hpp).
#include "capkit/musculoskeletal/moving_coordinates.hpp"

#include <Eigen/QR>

#include "capkit/capacity/checks.hpp"
#include "singular_limit.hpp"

namespace capkit::musculoskeletal {

Eigen::VectorXd MovingCoordinates::reduce(const Eigen::Ref<const Eigen::VectorXd>& tau) const {
  checks::size("MovingCoordinates::reduce", "tau", tau, basis.rows(), "(the independent coordinates)");
  if (idle.cols() == 0) return tau;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(J.cols());
  out.head(basis.cols()) = basis.transpose() * tau;
  return out;
}

Eigen::MatrixXd MovingCoordinates::lift(const Eigen::Ref<const Eigen::MatrixXd>& X) const {
  if (X.size() == 0) return X;
  checks::shape("MovingCoordinates::lift", "X", X, J.cols(), X.cols(), "(one row per moving coordinate)");
  if (idle.cols() == 0) return X;
  return basis * X.topRows(basis.cols());
}

MovingCoordinates moving_coordinates(const Evaluation& e, const Eigen::Ref<const Eigen::MatrixXd>& task_basis,
                                     SetsOf sets) {
  const std::string where = "moving_coordinates";
  const Eigen::Index n = e.q.size();
  checks::shape(where, "evaluation.M", e.M, n, n, "(an evaluation with its mass matrix)");
  if (e.N.rows() != n || e.N.cols() == 0)
    checks::fail(where, "evaluation", "has no moment arms N, expected an evaluation with its muscles");
  checks::size(where, "evaluation.gravity", e.gravity, n);
  checks::shape(where, "task_basis", task_basis, task_basis.rows(), 3, "(the task directions in ground, k x 3)");
  const Eigen::MatrixXd J_task = task_basis * e.J;
  detail::IdleDirections split = detail::idle_directions(e, J_task);
  const std::optional<SingularLimit>& limit = e.singular_limit;
  MovingCoordinates out;
  if (limit && limit->inertial && split.idle.cols() == 0 && sets == SetsOf::force_and_velocity) {
    // v has inertia, so it is not idle; the static sets still see the hidden rotation instead of it.
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(limit->direction);
    const Eigen::MatrixXd Q = qr.householderQ();
    out.idle = limit->direction;
    out.basis = Q.rightCols(n - 1);
    out.hidden_rotation = true;
  } else if (split.idle.cols() == 0) {
    return {std::move(split.idle), std::move(split.basis), false, J_task, e.N, e.M, e.gravity};
  } else {
    out.idle = std::move(split.idle);
    out.basis = std::move(split.basis);
    // The limit belongs to this idle direction (found with J itself).
    out.hidden_rotation = limit && !limit->inertial && out.idle.cols() == 1 &&
                          std::abs(limit->direction.dot(out.idle.col(0))) > 1 - 1e-9;
  }
  const Eigen::MatrixXd& B = out.basis;
  const Eigen::Index r = B.cols(), m = r + (out.hidden_rotation ? 1 : 0);
  const bool with_M = !(limit && limit->inertial && out.hidden_rotation);
  out.J.resize(J_task.rows(), m);
  out.N.resize(m, e.N.cols());
  out.gravity.resize(m);
  out.J.leftCols(r) = J_task * B;
  out.N.topRows(r) = B.transpose() * e.N;
  out.gravity.head(r) = B.transpose() * e.gravity;
  if (with_M) {
    out.M.resize(m, m);
    out.M.topLeftCorner(r, r) = B.transpose() * e.M * B;
  }
  if (out.hidden_rotation) {
    out.J.col(r) = task_basis * limit->J;
    out.N.row(r) = limit->N.transpose();
    out.gravity(r) = limit->gravity;
    if (with_M) {
      out.M.col(r).head(r) = B.transpose() * limit->M;
      out.M.row(r).head(r) = out.M.col(r).head(r).transpose();
      out.M(r, r) = limit->M_ww;
    }
  }
  return out;
}

}  // namespace capkit::musculoskeletal
