#include "metrics/metric_checks.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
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

void check_jacobian_shape_and_limits(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& J,
                                     const std::string& v_name, const Eigen::Ref<const Eigen::VectorXd>& v,
                                     bool strict) {
  // |x| <= max is false for NaN and ±Inf; x >= the least subnormal is x > 0.
  constexpr double largest = std::numeric_limits<double>::max();
  const double least = strict ? std::numeric_limits<double>::denorm_min() : 0.0;
  bool pass = J.rows() >= 1 && J.cols() >= 1 && v.size() == J.cols();
  for (Eigen::Index j = 0; pass && j < v.size(); ++j) pass = v(j) >= least && v(j) <= largest;
  if (pass) return;
  check_jacobian(where, "J", J);  // the check that fails throws its message
  checks::size(where, v_name, v, J.cols(), "(the columns of J)");
  checks::limits(where, v_name, v, strict);
}

Eigen::MatrixXd solve_inertia(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& M,
                              const Eigen::Ref<const Eigen::MatrixXd>& X) {
  return checks::inertia(where, "M", M, X.rows()).solve(X);
}

namespace {

using SmallFactor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>;

// B = J (L Lᵀ)⁻¹ for J of `Rows` rows (Eigen::Dynamic: any) and n <= 8 columns, by substitution,
// the rows advancing together (a fixed row count lets the compiler unroll them).
template <int Rows>
Eigen::MatrixXd solve_rows(const Eigen::Ref<const Eigen::MatrixXd>& J, const SmallFactor& L) {
  const Eigen::Index n = J.cols();
  Eigen::Matrix<double, Rows, Eigen::Dynamic, 0, Rows, 8> B = J;
  const Eigen::Index k = B.rows();
  double inverse_pivot[8];
  for (Eigen::Index i = 0; i < n; ++i) inverse_pivot[i] = 1.0 / L(i, i);
  for (Eigen::Index i = 0; i < n; ++i) {  // B ← B L⁻ᵀ
    for (Eigen::Index j = 0; j < i; ++j)
      for (Eigen::Index r = 0; r < k; ++r) B(r, i) -= L(i, j) * B(r, j);
    for (Eigen::Index r = 0; r < k; ++r) B(r, i) *= inverse_pivot[i];
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {  // B ← B L⁻¹
    for (Eigen::Index j = i + 1; j < n; ++j)
      for (Eigen::Index r = 0; r < k; ++r) B(r, i) -= L(j, i) * B(r, j);
    for (Eigen::Index r = 0; r < k; ++r) B(r, i) *= inverse_pivot[i];
  }
  return B;
}

}  // namespace

Eigen::MatrixXd jacobian_inverse_inertia(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& J,
                                         const Eigen::Ref<const Eigen::MatrixXd>& M) {
  const Eigen::Index n = J.cols();
  if (n > 8) return solve_inertia(where, M, J.transpose()).transpose();  // J M⁻¹ = (M⁻¹ Jᵀ)ᵀ
  // An arm of up to 8 joints: M factorised in storage of fixed capacity (no heap), then each row b
  // of B = J M⁻¹ solves b L Lᵀ = j by substitution. At this size these loops take a fraction of the
  // time of Eigen's general triangular kernels and their set-up.
  const Eigen::LLT<SmallFactor> llt = checks::inertia<SmallFactor>(where, "M", M, n);
  if (J.rows() == 3) return solve_rows<3>(J, llt.matrixLLT());  // a point's Jacobian
  if (J.rows() == 6) return solve_rows<6>(J, llt.matrixLLT());  // a frame's
  return solve_rows<Eigen::Dynamic>(J, llt.matrixLLT());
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
