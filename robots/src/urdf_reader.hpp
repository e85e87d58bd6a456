#pragma once
// Private: reads a URDF document with urdfdom and extracts the kinematic tree below a base link, with
// the chain from base to tip marked, as plain Eigen data checked link by link and joint by joint.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace capkit::robots::detail {

struct UrdfLink {
  std::string name;
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, link-frame axes
};

enum class UrdfJointType { revolute, continuous, prismatic, fixed };

struct UrdfJoint {
  std::string name;
  UrdfJointType type = UrdfJointType::fixed;
  std::string parent, child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();             ///< unit axis in the joint frame
  double lower = 0, upper = 0;        ///< position range (±∞ for a continuous joint)
  double velocity = 0, effort = 0;    ///< |dq| and |τ| limits (+∞ when the URDF gives none)
  bool on_chain = false;              ///< between base and tip (its coordinate is free)
  std::string mimic;                  ///< the joint it mimics ("" for none)
  double mimic_multiplier = 1, mimic_offset = 0;
};

/// The links below (and including) the base, parents before children; joints[k] makes links[k + 1].
struct UrdfTree {
  std::string robot_name;
  std::string source;  ///< file name (or "<string>") for messages
  std::string base, tip;
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
};

/// Parses `xml` (from `source`) and extracts the tree below `base` ("" = the URDF root) with the chain
/// to `tip` ("" = the only leaf below base). Throws capkit::UrdfError naming source and the
/// link or joint at fault.
[[nodiscard]] UrdfTree read_urdf(const std::string& xml, const std::string& source,
                                 const std::string& base, const std::string& tip);

}  // namespace capkit::robots::detail
