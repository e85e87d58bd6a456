#include "capkit/robots/capacity_tracker.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "capkit/capacity/checks.hpp"
#include "robot_capacity_sets.hpp"

namespace capkit::robots {

namespace {

constexpr const char* kWhere = "RobotCapacityTracker";
const multibody::EvaluationOptions kEvaluation{/*mass_matrix=*/true};

}  // namespace

RobotCapacityTracker::RobotCapacityTracker(const Robot& robot, multibody::EndEffector end_effector,
                                           RobotCapacityOptions options)
    : robot_(robot), end_effector_(std::move(end_effector)), options_(std::move(options)), workspace_(robot_.evaluator()) {
  checks::finite(kWhere, "end_effector.offset", end_effector_.offset);
  if (options_.compute.reachable_space && (!std::isfinite(options_.horizon) || options_.horizon <= 0)) {
    std::ostringstream s;
    s << "is " << options_.horizon << ", expected a finite horizon > 0 (s)";
    checks::fail(kWhere, "options.horizon", s.str());
  }
  try {
    (void)multibody::evaluate(robot_.evaluator(), workspace_, robot_.default_posture(), end_effector_, kEvaluation);
  } catch (const InvalidArgument&) {  // at the default posture only the frame can be wrong
    checks::fail(kWhere, "end_effector",
                 "names '" + end_effector_.frame + "', which is no body, frame or marker of robot '" + robot_.name() + "'");
  }
}

const RobotCapacity& RobotCapacityTracker::update(const Eigen::Ref<const Eigen::VectorXd>& q) {
  const auto start = std::chrono::steady_clock::now();
  // throws for a bad q, nothing changed
  multibody::evaluate(robot_.evaluator(), workspace_, q, end_effector_, kEvaluation, current_.evaluation);
  const auto evaluated = std::chrono::steady_clock::now();
  timing_.evaluation = std::chrono::duration<double>(evaluated - start).count();
  detail::compute_robot_sets(robot_, options_, current_, &warm_, &timing_, &polytopes_);
  timing_.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++updates_;
  return current_;
}

void RobotCapacityTracker::reset() {
  warm_.clear();
  updates_ = 0;
}

}  // namespace capkit::robots
