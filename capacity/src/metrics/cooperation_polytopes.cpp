// The force polytopes of a human and a robot acting together (cooperation.hpp).
#include <algorithm>
#include <limits>
#include <sstream>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/metrics/cooperation.hpp"
#include "capkit/capacity/geometry/minkowski_sum.hpp"
#include "capkit/capacity/geometry/volume.hpp"

namespace capkit::metrics {

CooperativeForcePolytopes cooperative_force_polytopes(const Polytope& human, const Polytope& robot,
                                                      const HullOptions& options,
                                                      Eigen::Index max_vertex_pairs) {
  const std::string where = "cooperative_force_polytopes";
  if (human.dim() == 0) checks::fail(where, "human", "is a placeholder (dimension 0)");
  if (robot.dim() != human.dim()) {
    std::ostringstream s;
    s << "has dimension " << robot.dim() << ", expected " << human.dim() << " (the human's)";
    checks::fail(where, "robot", s.str());
  }
  const Eigen::Index nh = human.num_vertices(), nr = robot.num_vertices();
  if (nh > max_vertex_pairs / std::max<Eigen::Index>(nr, 1)) {
    std::ostringstream s;
    s << "has " << nr << " vertices: " << nh << " x " << nr
      << " vertex sums exceed max_vertex_pairs = " << max_vertex_pairs;
    checks::fail(where, "robot", s.str());
  }
  CooperativeForcePolytopes out;
  out.human = human;
  out.robot = robot;
  out.together = minkowski_sum(human, robot, options);
  out.human_volume = volume(human);
  out.robot_volume = volume(robot);
  out.together_volume = volume(out.together);
  out.volume_ratio = out.robot_volume > 0 ? out.human_volume / out.robot_volume
                     : out.human_volume > 0 ? std::numeric_limits<double>::infinity()
                                            : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace capkit::metrics
