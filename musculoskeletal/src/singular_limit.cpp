// The idle directions of a posture and the limit of its matrices along one (singular_limit.hpp).
#include "singular_limit.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/numerical_rank.hpp"
#include "inertia_null_space.hpp"

namespace capkit::musculoskeletal::detail {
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

constexpr double kStep = 1e-4;         // rad (or m) for the central differences
constexpr double kMovesSomething = 1e-6;  // ‖∂(J v)‖/‖J‖ + ‖∂(Nᵀ v)‖/‖N‖ per unit of q_s

}  // namespace

IdleDirections idle_directions(const Evaluation& e, const Eigen::Ref<const Eigen::MatrixXd>& J_task) {
  const Eigen::Index n = e.q.size();
  IdleDirections as_is{Eigen::MatrixXd(n, 0), Eigen::MatrixXd::Identity(n, n)};
  if (positive_definite(e.M)) return as_is;
  // Eigenvalues increasing: the first `null` columns span M's (numerical) null space.
  const InertiaNullSpace space(e.M);
  const Eigen::Index null = space.null;
  const Eigen::MatrixXd V0 = space.eig.eigenvectors().leftCols(null);
  // Within M's null space, the directions that the hand, the muscles and gravity do not see.
  Eigen::MatrixXd seen(J_task.rows() + e.N.cols() + 1, null);
  seen << relative(J_task * V0, J_task.norm()), relative(e.N.transpose() * V0, e.N.norm()),
      relative(e.gravity.transpose() * V0, e.gravity.norm());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(seen, Eigen::ComputeFullV);
  // Absolute: relative() already divides each block of `seen` by its norm, so 1e-9 is measured
  // against 1, not against σ₁.
  const Eigen::Index rank = rank_above(svd.singularValues(), 1e-9);
  const Eigen::MatrixXd W = V0 * svd.matrixV();  // n × null: rank seen directions, then the idle ones
  if (rank == null) return as_is;  // no idle direction: a body moves without inertia (a broken model)
  IdleDirections out;
  out.idle = W.rightCols(null - rank);
  out.basis.resize(n, n - out.idle.cols());
  out.basis << space.eig.eigenvectors().rightCols(n - null), W.leftCols(rank);
  return out;
}

namespace {

// 1 / ‖X‖² (0 for a zero X: that quantity sees nothing).
double inverse_square(double norm) { return norm > 0 ? 1.0 / (norm * norm) : 0.0; }

// The one unit direction the hand, the muscles and gravity do not see, if there is exactly one.
std::optional<Eigen::VectorXd> unseen_direction(const Evaluation& e) {
  const Eigen::Index n = e.q.size();
  if (n < 2) return std::nullopt;
  const double J_norm = e.J.norm(), N_norm = e.N.norm(), g_norm = e.gravity.norm();
  // Their Gram matrix G = Σ rowsᵀ rows. Its pivots d of the diagonally pivoted LDLᵀ bound its
  // smallest eigenvalue: λ_min ≥ min d / 4^(n−1) (Higham, Accuracy and Stability of Numerical
  // Algorithms, 2nd ed., §10.3) — a regular posture is told in one small factorisation.
  Eigen::MatrixXd G(n, n);
  G.noalias() = inverse_square(J_norm) * e.J.transpose() * e.J;
  G.noalias() += inverse_square(N_norm) * e.N * e.N.transpose();
  G.noalias() += inverse_square(g_norm) * e.gravity * e.gravity.transpose();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(G);
  if (ldlt.vectorD().cwiseAbs().minCoeff() > std::ldexp(1e-12, 2 * static_cast<int>(n - 1))) return std::nullopt;
  Eigen::MatrixXd rows(3 + e.N.cols() + 1, n);
  rows << relative(e.J, J_norm), relative(e.N.transpose(), N_norm), relative(e.gravity.transpose(), g_norm);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (!(sigma(n - 1) <= 1e-9) || sigma(n - 2) <= 1e-9) return std::nullopt;
  return Eigen::VectorXd(svd.matrixV().col(n - 1));
}

}  // namespace

std::optional<SingularLimit> singular_limit(const Evaluator& evaluator, Workspace& workspace,
                                            const multibody::EndEffector& end_effector,
                                            const EvaluationOptions& options, const Evaluation& e) {
  if (!options.mass_matrix || !options.muscles || e.N.cols() == 0 || e.q.size() == 0) return std::nullopt;
  const std::optional<Eigen::VectorXd> unseen = unseen_direction(e);
  if (!unseen) return std::nullopt;
  const Eigen::VectorXd& v = *unseen;
  EvaluationOptions regular = options;
  regular.singular_limit = false;
  const double J_norm = e.J.norm(), N_norm = e.N.norm();
  const bool inertial = v.dot(e.M * v) > 1e-10 * InertiaNullSpace(e.M).largest;  // a body turns with v
  std::optional<SingularLimit> best;
  double best_score = kMovesSomething;
  for (Eigen::Index s = 0; s < e.q.size(); ++s) {
    Eigen::VectorXd q = e.q;
    q(s) += kStep;
    const Evaluation plus = evaluate(evaluator, workspace, q, end_effector, regular);
    q(s) = e.q(s) - kStep;
    const Evaluation minus = evaluate(evaluator, workspace, q, end_effector, regular);
    SingularLimit limit;
    limit.direction = v;
    limit.coordinate = s;
    limit.J = (plus.J - minus.J) * v / (2 * kStep);
    limit.N = (plus.N - minus.N).transpose() * v / (2 * kStep);
    const double score = (J_norm > 0 ? limit.J.norm() / J_norm : 0.0) + (N_norm > 0 ? limit.N.norm() / N_norm : 0.0);
    if (!(score > best_score)) continue;  // the first of equals: the same choice every time
    limit.gravity = v.dot(plus.gravity - minus.gravity) / (2 * kStep);
    limit.M = (plus.M - minus.M) * v / (2 * kStep);
    limit.M_ww = v.dot((plus.M + minus.M - 2 * e.M) * v) / (2 * kStep * kStep);
    limit.inertial = inertial;
    best = std::move(limit);
    best_score = score;
  }
  return best;
}

}  // namespace capkit::musculoskeletal::detail
