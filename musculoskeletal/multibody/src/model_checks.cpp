#include "capkit/multibody/model_checks.hpp"

#include <cmath>
#include <sstream>

namespace capkit::multibody::model_checks {

std::string indexed(const std::string& list, std::size_t i) {
  return list + "[" + std::to_string(i) + "]";
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

void finite(const std::string& field, const Eigen::Ref<const Eigen::MatrixXd>& v, const std::string& what) {
  if (!v.allFinite()) throw ModelError(field, what + " is not finite");
}

void pose(const std::string& field, const Eigen::Isometry3d& X) {
  finite(field, X.matrix(), "pose");
  const Eigen::Matrix3d R = X.linear();
  if (!(R.transpose() * R).isIdentity(1e-9) || R.determinant() < 0.0)
    throw ModelError(field, "rotation is not a proper orthonormal matrix");
}

void axis(const std::string& field, const Eigen::Vector3d& axis) {
  finite(field, axis, "axis");
  if (std::abs(axis.norm() - 1.0) > 1e-9)
    throw ModelError(field, "axis must be a unit vector, has norm " + number(axis.norm()));
}

void unique(std::set<std::string>& names, const std::string& field, const std::string& kind,
            const std::string& name) {
  if (name.empty()) throw ModelError(field, kind + " has an empty name");
  if (!names.insert(name).second) throw ModelError(field, "duplicate " + kind + " name '" + name + "'");
}

void on_body(std::set<std::string>& names, const std::string& names_kind, const std::set<std::string>& bodies,
             const std::string& field, const std::string& kind, const std::string& name, const std::string& body) {
  unique(names, field + ".name", names_kind, name);
  if (!bodies.count(body))
    throw ModelError(field + ".body", kind + " '" + name + "': unknown body '" + body + "'");
}

void range(const std::string& field, const std::string& who, double min, double max) {
  if (!std::isfinite(min) || !std::isfinite(max))
    throw ModelError(field, who + ": range is not finite");
  if (min > max)
    throw ModelError(field, who + ": range min " + number(min) + " > max " + number(max));
}

void positive(const std::string& field, const std::string& who, double v, bool strict) {
  if (!std::isfinite(v) || v < 0.0 || (strict && v == 0.0))
    throw ModelError(field, who + " must be " + (strict ? "> 0" : ">= 0") + ", got " + number(v));
}

}  // namespace capkit::multibody::model_checks
