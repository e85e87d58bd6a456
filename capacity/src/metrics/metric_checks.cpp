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
  return checks::inertia(where, "M", M, X.rows()).solve(X);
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
