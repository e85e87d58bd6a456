#pragma once
/// @file
/// Scalar functions of one coordinate, as used by joint motions, couplers and moving path points
/// (OpenSim's Constant, LinearFunction and — as a natural cubic spline — SimmSpline):
///
///   constant:             f(x) = c
///   linear:               f(x) = a·x + b
///   natural cubic spline: the C² piecewise cubic through (xᵢ, yᵢ), i = 0..k−1 (k ≥ 2, x strictly
///                         increasing), with f'' = 0 at both ends; outside [x₀, x_{k−1}] it continues
///                         linearly with the end slope (so f stays C¹ everywhere).
///
/// Immutable value type; value() and derivative() are pure and thread-safe.

#include <Eigen/Core>

namespace capkit::multibody {

class Function {
 public:
  enum class Kind { constant, linear, natural_cubic_spline };

  /// The constant 0.
  Function() = default;
  [[nodiscard]] static Function constant(double value);
  [[nodiscard]] static Function linear(double slope, double intercept);
  /// f(x) = x (the motion of a pin or slider joint).
  [[nodiscard]] static Function identity() { return linear(1.0, 0.0); }
  /// @throws capkit::InvalidArgument if x and y differ in size, have fewer than 2 entries, are not
  ///         finite, or x is not strictly increasing.
  [[nodiscard]] static Function natural_cubic_spline(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                     const Eigen::Ref<const Eigen::VectorXd>& y);

  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] double value(double x) const;
  [[nodiscard]] double derivative(double x) const;

  /// Parameters: constant → value(); linear → slope(), intercept(); spline → x(), y().
  [[nodiscard]] double slope() const { return a_; }
  [[nodiscard]] double intercept() const { return b_; }
  [[nodiscard]] const Eigen::VectorXd& x() const { return x_; }
  [[nodiscard]] const Eigen::VectorXd& y() const { return y_; }

 private:
  Kind kind_ = Kind::constant;
  double a_ = 0.0;  // slope (linear)
  double b_ = 0.0;  // value (constant) or intercept (linear)
  Eigen::VectorXd x_, y_, second_;  // spline knots and second derivatives at the knots
};

}  // namespace capkit::multibody
