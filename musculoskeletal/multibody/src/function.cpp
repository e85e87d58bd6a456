#include "capkit/multibody/function.hpp"

#include <algorithm>
#include <string>

#include "capkit/capacity/checks.hpp"

namespace capkit::multibody {

Function Function::constant(double value) {
  checks::finite("Function::constant", "value", Eigen::Matrix<double, 1, 1>::Constant(value));
  Function f;
  f.kind_ = Kind::constant;
  f.b_ = value;
  return f;
}

Function Function::linear(double slope, double intercept) {
  const Eigen::Vector2d ab(slope, intercept);
  checks::finite("Function::linear", "slope, intercept", ab);
  Function f;
  f.kind_ = Kind::linear;
  f.a_ = slope;
  f.b_ = intercept;
  return f;
}

Function Function::natural_cubic_spline(const Eigen::Ref<const Eigen::VectorXd>& x,
                                        const Eigen::Ref<const Eigen::VectorXd>& y) {
  const char* where = "Function::natural_cubic_spline";
  if (x.size() < 2)
    checks::fail(where, "x", "has " + std::to_string(x.size()) + " points, expected at least 2");
  checks::size(where, "y", y, x.size(), "(the size of x)");
  checks::finite(where, "x", x);
  checks::finite(where, "y", y);
  for (Eigen::Index i = 1; i < x.size(); ++i)
    if (!(x(i) > x(i - 1)))
      checks::fail(where, "x", "is not strictly increasing at index " + std::to_string(i));
  Function f;
  f.kind_ = Kind::natural_cubic_spline;
  f.x_ = x;
  f.y_ = y;
  // Second derivatives s at the knots: tridiagonal system with s(0) = s(k-1) = 0 (Thomas algorithm).
  const Eigen::Index k = x.size();
  f.second_ = Eigen::VectorXd::Zero(k);
  if (k > 2) {
    const Eigen::Index m = k - 2;
    Eigen::VectorXd diag(m), upper(m), rhs(m);
    for (Eigen::Index i = 1; i <= m; ++i) {
      const double h0 = x(i) - x(i - 1), h1 = x(i + 1) - x(i);
      diag(i - 1) = 2.0 * (h0 + h1);
      upper(i - 1) = h1;
      rhs(i - 1) = 6.0 * ((y(i + 1) - y(i)) / h1 - (y(i) - y(i - 1)) / h0);
    }
    for (Eigen::Index i = 1; i < m; ++i) {  // forward elimination; sub-diagonal(i) = h_i
      const double sub = x(i + 1) - x(i);
      const double w = sub / diag(i - 1);
      diag(i) -= w * upper(i - 1);
      rhs(i) -= w * rhs(i - 1);
    }
    for (Eigen::Index i = m - 1; i >= 0; --i)
      f.second_(i + 1) = (rhs(i) - (i + 1 < m ? upper(i) * f.second_(i + 2) : 0.0)) / diag(i);
  }
  return f;
}

namespace {
// Interval index i with x(i) <= t <= x(i+1), clamped to [0, k-2].
Eigen::Index interval(const Eigen::VectorXd& x, double t) {
  const auto it = std::upper_bound(x.data(), x.data() + x.size(), t);
  const Eigen::Index i = static_cast<Eigen::Index>(it - x.data()) - 1;
  return std::clamp<Eigen::Index>(i, 0, x.size() - 2);
}
}  // namespace

double Function::value(double t) const {
  switch (kind_) {
    case Kind::constant: return b_;
    case Kind::linear: return a_ * t + b_;
    case Kind::natural_cubic_spline: break;
  }
  const Eigen::Index k = x_.size();
  if (t < x_(0)) return y_(0) + derivative(x_(0)) * (t - x_(0));
  if (t > x_(k - 1)) return y_(k - 1) + derivative(x_(k - 1)) * (t - x_(k - 1));
  const Eigen::Index i = interval(x_, t);
  const double h = x_(i + 1) - x_(i), a = (x_(i + 1) - t) / h, b = (t - x_(i)) / h;
  return a * y_(i) + b * y_(i + 1) +
         ((a * a * a - a) * second_(i) + (b * b * b - b) * second_(i + 1)) * h * h / 6.0;
}

double Function::derivative(double t) const {
  switch (kind_) {
    case Kind::constant: return 0.0;
    case Kind::linear: return a_;
    case Kind::natural_cubic_spline: break;
  }
  const Eigen::Index k = x_.size();
  const double tc = std::clamp(t, x_(0), x_(k - 1));  // linear continuation beyond the ends
  const Eigen::Index i = interval(x_, tc);
  const double h = x_(i + 1) - x_(i), a = (x_(i + 1) - tc) / h, b = (tc - x_(i)) / h;
  return (y_(i + 1) - y_(i)) / h +
         (-(3.0 * a * a - 1.0) * second_(i) + (3.0 * b * b - 1.0) * second_(i + 1)) * h / 6.0;
}

}  // namespace capkit::multibody
