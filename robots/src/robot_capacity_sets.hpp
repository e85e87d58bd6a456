#pragma once
// Private to capkit::robots: the sets of robot_capacity at an evaluation, shared by robot_capacity
// (cold) and RobotCapacityTracker (the reachable space warm-started, each set timed).

#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/robots/capacity_tracker.hpp"
#include "capkit/robots/robot.hpp"
#include "capkit/robots/robot_capacity.hpp"

namespace capkit::robots::detail {

/// Computes the sets switched on in options.compute at out.evaluation (set by the caller) into
/// `out`, whose failures it first empties (and the sets switched off). The velocity and force
/// polytopes are written into out's previous ones with the scratch of *polytopes when given (a
/// tracker's: no allocation once their sizes repeat), of a workspace of this call otherwise; the
/// other sets are replaced. The reachable space is warm-started from *warm_start when given (which
/// is then this solve's, or empty when the set failed); when timing is given, each set's wall time
/// goes into it (the evaluation and total fields untouched).
void compute_robot_sets(const Robot& robot, const RobotCapacityOptions& options, RobotCapacity& out,
                        IchmWarmStart* warm_start, RobotCapacityTiming* timing,
                        metrics::robot::RobotPolytopeWorkspace* polytopes);

}  // namespace capkit::robots::detail
