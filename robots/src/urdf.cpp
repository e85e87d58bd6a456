#include "capkit/robots/urdf.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "capkit/capacity/checks.hpp"
#include "urdf_reader.hpp"

namespace capkit::robots {
namespace {

namespace mb = capkit::multibody;
using detail::UrdfJoint;
using detail::UrdfJointType;
using detail::UrdfTree;

// The model's coordinate ranges must be finite; an unlimited (continuous) joint gets the widest
// finite range. RobotLimits keeps ±∞.
constexpr double kUnlimited = std::numeric_limits<double>::max();

double bounded(double v) { return std::clamp(v, -kUnlimited, kUnlimited); }

// 0 when inside [lower, upper], else the middle of the range.
double default_value(double lower, double upper) {
  if (lower <= 0 && 0 <= upper) return 0.0;
  return 0.5 * (lower + upper);
}

std::string joint_label(const UrdfTree& tree, const UrdfJoint& joint) {
  return tree.source + ": joint '" + joint.name + "'";
}

Robot build(const UrdfTree& tree, const UrdfChainOptions& options) {
  mb::Model model;
  model.name = tree.robot_name;
  model.description = "URDF " + tree.source + ", chain " + tree.base + " -> " + tree.tip;
  model.gravity = Eigen::Vector3d(0, 0, -9.80665);
  model.end_effector = tree.tip;
  for (std::size_t k = 1; k < tree.links.size(); ++k) {
    const detail::UrdfLink& link = tree.links[k];
    model.bodies.push_back(mb::Body{link.name, link.mass, link.com, link.inertia});
  }

  std::map<std::string, const UrdfJoint*> joint_by_name;
  for (const UrdfJoint& joint : tree.joints) joint_by_name[joint.name] = &joint;
  std::map<std::string, double> defaults;
  for (const UrdfJoint& joint : tree.joints) {
    const std::string parent = joint.parent == tree.base ? mb::ground_body : joint.parent;
    const Eigen::Isometry3d child_frame = Eigen::Isometry3d::Identity();
    if (joint.type == UrdfJointType::fixed) {
      model.joints.push_back(mb::weld_joint(joint.name, parent, joint.child, joint.origin, child_frame));
      continue;
    }
    mb::Coordinate c;
    c.name = joint.name;
    c.type = joint.type == UrdfJointType::prismatic ? mb::CoordinateType::translational
                                                    : mb::CoordinateType::rotational;
    c.min = bounded(joint.lower);
    c.max = bounded(joint.upper);
    c.default_value = default_value(joint.lower, joint.upper);
    c.locked = !joint.on_chain;  // off the chain: held at its default
    defaults[joint.name] = c.default_value;
    model.coordinates.push_back(c);
    model.joints.push_back(joint.type == UrdfJointType::prismatic
                               ? mb::slider_joint(joint.name, parent, joint.child, joint.origin,
                                                   child_frame, joint.name, joint.axis)
                               : mb::pin_joint(joint.name, parent, joint.child, joint.origin,
                                                child_frame, joint.name, joint.axis));
  }

  // Mimic joints on the chain are coupled: q_mimic = multiplier · q_master + offset.
  std::map<std::string, double> q_lo, q_hi, v_max;
  for (const UrdfJoint& joint : tree.joints) {
    if (joint.type == UrdfJointType::fixed || !joint.on_chain || joint.mimic.empty()) continue;
    model.couplers.push_back(mb::CoordinateCoupler{
        joint.name, joint.mimic, mb::Function::linear(joint.mimic_multiplier, joint.mimic_offset)});
    auto coordinate = std::find_if(model.coordinates.begin(), model.coordinates.end(),
                                   [&](const mb::Coordinate& c) { return c.name == joint.name; });
    coordinate->locked = false;
    coordinate->default_value =
        std::clamp(joint.mimic_multiplier * defaults.at(joint.mimic) + joint.mimic_offset,
                   coordinate->min, coordinate->max);
    // Narrow the master's ranges so that the mimic joint stays within its own.
    const double a = joint.mimic_multiplier, b = joint.mimic_offset;
    if (a != 0) {
      double lo = (joint.lower - b) / a, hi = (joint.upper - b) / a;
      if (a < 0) std::swap(lo, hi);
      q_lo[joint.mimic] = std::max(q_lo.count(joint.mimic) ? q_lo[joint.mimic] : -INFINITY, lo);
      q_hi[joint.mimic] = std::min(q_hi.count(joint.mimic) ? q_hi[joint.mimic] : INFINITY, hi);
      const double v = joint.velocity / std::abs(a);
      v_max[joint.mimic] = std::min(v_max.count(joint.mimic) ? v_max[joint.mimic] : INFINITY, v);
    }
  }

  RobotLimits limits;
  std::vector<const UrdfJoint*> free;
  for (const UrdfJoint& joint : tree.joints)
    if (joint.on_chain && joint.type != UrdfJointType::fixed && joint.mimic.empty())
      free.push_back(&joint);
  const auto n = static_cast<Eigen::Index>(free.size());
  limits.q_min.resize(n);
  limits.q_max.resize(n);
  limits.dq_min.resize(n);
  limits.dq_max.resize(n);
  limits.t_min.resize(n);
  limits.t_max.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const UrdfJoint& joint = *free[static_cast<std::size_t>(i)];
    double lo = joint.lower, hi = joint.upper, v = joint.velocity;
    if (q_lo.count(joint.name)) {
      lo = std::max(lo, q_lo[joint.name]);
      hi = std::min(hi, q_hi[joint.name]);
      v = std::min(v, v_max[joint.name]);
      if (lo > hi)
        throw UrdfError(joint_label(tree, joint) +
                        ": no position keeps the joints that mimic it within their limits");
    }
    limits.q_min(i) = lo;
    limits.q_max(i) = hi;
    limits.dq_min(i) = -v;
    limits.dq_max(i) = v;
    limits.t_min(i) = -joint.effort;
    limits.t_max(i) = joint.effort;
  }

  try {
    return Robot(model, mb::EndEffector{tree.tip, options.tool_offset}, limits);
  } catch (const capkit::ModelError& e) {
    throw UrdfError(tree.source + ": " + e.what());
  }
}

}  // namespace

Robot parse_urdf(const std::string& xml, const UrdfChainOptions& options, const std::string& source) {
  checks::finite("parse_urdf", "options.tool_offset", options.tool_offset);
  return build(detail::read_urdf(xml, source, options.base_link, options.tip_link), options);
}

Robot load_urdf(const std::filesystem::path& file, const UrdfChainOptions& options) {
  checks::finite("load_urdf", "options.tool_offset", options.tool_offset);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw UrdfError(file.string() + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return build(detail::read_urdf(text.str(), file.string(), options.base_link, options.tip_link),
               options);
}

}  // namespace capkit::robots
