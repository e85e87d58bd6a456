#include "cli/arguments.hpp"

#include <Eigen/Dense>
#include <sstream>

#include "cli/command.hpp"

namespace capkit::cli {

std::vector<double> parse_numbers(const std::string& option, const std::string& text) {
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    std::size_t used = 0;
    try {
      values.push_back(std::stod(token, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size()) throw UsageError(option + ": '" + token + "' is not a number");
  }
  return values;
}

Eigen::VectorXd parse_vector(const std::string& option, const std::string& text, Eigen::Index count) {
  std::vector<double> v = parse_numbers(option, text);
  if (count >= 0 && static_cast<Eigen::Index>(v.size()) != count)
    throw UsageError(option + " takes " + std::to_string(count) + " numbers, got " + std::to_string(v.size()));
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::Matrix3d parse_rotation(const std::string& option, const std::string& text) {
  const Eigen::VectorXd v = parse_vector(option, text, 9);
  Eigen::Matrix3d R;
  R << v(0), v(1), v(2), v(3), v(4), v(5), v(6), v(7), v(8);
  if (!(R.transpose() * R).isIdentity(1e-6) || R.determinant() < 0)
    throw UsageError(option + ": is not a rotation matrix (9 numbers row by row, orthonormal, determinant +1)");
  return R;
}

}  // namespace capkit::cli
