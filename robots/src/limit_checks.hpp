#pragma once
// Private to capkit::robots: the checks a metric makes of a robot's limits.

#include <Eigen/Core>
#include <string>

#include "capkit/robots/robot.hpp"

namespace capkit::robots::detail {

/// Every joint has finite min and max ("<what>" limits, e.g. "torque"); otherwise InvalidArgument
/// "<where>: argument 'robot' has no finite <what> limit for joint '<name>'" for the first one.
void require_finite_limits(const std::string& where, const Robot& robot, const Eigen::VectorXd& min,
                           const Eigen::VectorXd& max, const std::string& what);

}  // namespace capkit::robots::detail
