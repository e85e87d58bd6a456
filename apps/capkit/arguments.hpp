#pragma once
// Values of command-line options shared by the subcommands: lists of numbers and rotations.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace capkit::app {

/// The whitespace-separated numbers of `text`. @throws UsageError "<option>: '<token>' is not a number".
[[nodiscard]] std::vector<double> parse_numbers(const std::string& option, const std::string& text);

/// The same, as a vector of exactly `count` values (any count when count < 0).
/// @throws UsageError naming the option and the count it takes.
[[nodiscard]] Eigen::VectorXd parse_vector(const std::string& option, const std::string& text,
                                           Eigen::Index count = -1);

/// A rotation matrix from 9 numbers, row by row. @throws UsageError when it is not orthonormal with
/// determinant +1 (within 1e-6).
[[nodiscard]] Eigen::Matrix3d parse_rotation(const std::string& option, const std::string& text);

}  // namespace capkit::app
