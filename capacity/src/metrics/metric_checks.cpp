#include "metrics/metric_checks.hpp"

#include <Eigen/Dense>
#include <sstream>

#include "capkit/capacity/checks.hpp"

namespace capkit::detail {

void check_jacobian(const std::string& where, const std::string& name,
                    const Eigen::Ref<const Eigen::MatrixXd>& J) {
  if (J.rows() < 1 || J.cols() < 1) {
    std::ostringstream s;
    s << "is " << J.rows() << "x" << J.cols() << ", expected at least one row and one column";
    checks::fail(where, name, s.str());
  }
  checks::finite(where, name, J);
}

Eigen::MatrixXd solve_inertia(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& M,
                              const Eigen::Ref<const Eigen::MatrixXd>& X) {
  checks::shape(where, "M", M, X.rows(), X.rows(), "(the joint-space inertia, n x n)");
  checks::finite(where, "M", M);
  const double scale = M.cwiseAbs().maxCoeff();
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    checks::fail(where, "M", "is not symmetric, expected a symmetric positive definite inertia");
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() != Eigen::Success || scale == 0 ||
      llt.matrixLLT().diagonal().minCoeff() <= 1e-12 * std::sqrt(scale))
    checks::fail(where, "M", "is not positive definite, expected a symmetric positive definite inertia");
  return llt.solve(X);
}

Eigen::VectorXd bias_or_zero(const std::string& where, const std::string& name,
                             const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Index n,
                             const std::string& why) {
  if (b.size() == 0) return Eigen::VectorXd::Zero(n);
  checks::size(where, name, b, n, why);
  checks::finite(where, name, b);
  return b;
}

}  // namespace capkit::detail
