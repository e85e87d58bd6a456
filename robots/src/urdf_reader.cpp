#include "urdf_reader.hpp"

#include <console_bridge/console.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "capkit/robots/urdf.hpp"

namespace capkit::robots::detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// urdfdom reports problems through console_bridge and returns null (or, for some, a model): capture
// them while parsing. console_bridge's handler is process-wide, hence the lock.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::mutex& parser_mutex() {
  static std::mutex mutex;
  return mutex;
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw UrdfError(source + ": " + what);
}

std::string quoted(const std::string& kind, const std::string& name) {
  return kind + " '" + name + "'";
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  double qx, qy, qz, qw;
  pose.rotation.getQuaternion(qx, qy, qz, qw);
  X.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

bool finite_pose(const urdf::Pose& pose) {
  double qx, qy, qz, qw;
  pose.rotation.getQuaternion(qx, qy, qz, qw);
  return std::isfinite(pose.position.x) && std::isfinite(pose.position.y) &&
         std::isfinite(pose.position.z) && std::isfinite(qx) && std::isfinite(qy) &&
         std::isfinite(qz) && std::isfinite(qw);
}

UrdfLink read_link(const urdf::Link& link, const std::string& source) {
  UrdfLink out;
  out.name = link.name;
  if (!link.inertial) return out;
  const urdf::Inertial& in = *link.inertial;
  const std::string who = quoted("link", link.name);
  if (!std::isfinite(in.mass) || in.mass < 0)
    fail(source, who + ": mass must be finite and >= 0, got " + std::to_string(in.mass));
  if (!finite_pose(in.origin)) fail(source, who + ": inertial origin is not finite");
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!I.allFinite()) fail(source, who + ": inertia is not finite");
  const Eigen::Isometry3d X = to_isometry(in.origin);
  out.mass = in.mass;
  out.com = X.translation();
  out.inertia = X.linear() * I * X.linear().transpose();
  if (out.mass == 0) {
    if (I.norm() != 0) fail(source, who + ": a massless link must have a zero inertia tensor");
    return out;
  }
  // Principal moments: positive and satisfying the triangle inequality (a physical rigid body).
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double scale = p.cwiseAbs().maxCoeff();
  const double tol = 1e-9 * scale;
  std::ostringstream moments;
  moments << p(0) << ", " << p(1) << ", " << p(2);
  if (!(p.minCoeff() > tol))
    fail(source, who + ": inertia is not positive definite (principal moments " + moments.str() +
                     " kg m^2)");
  if (p(0) + p(1) < p(2) - tol)
    fail(source, who + ": inertia violates the triangle inequality (principal moments " +
                     moments.str() + " kg m^2)");
  return out;
}

UrdfJoint read_joint(const urdf::Joint& joint, const std::string& source) {
  UrdfJoint out;
  out.name = joint.name;
  out.parent = joint.parent_link_name;
  out.child = joint.child_link_name;
  const std::string who = quoted("joint", joint.name);
  switch (joint.type) {
    case urdf::Joint::REVOLUTE: out.type = UrdfJointType::revolute; break;
    case urdf::Joint::CONTINUOUS: out.type = UrdfJointType::continuous; break;
    case urdf::Joint::PRISMATIC: out.type = UrdfJointType::prismatic; break;
    case urdf::Joint::FIXED: out.type = UrdfJointType::fixed; break;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
    default:
      fail(source, who + ": type " +
                       std::string(joint.type == urdf::Joint::FLOATING ? "floating"
                                   : joint.type == urdf::Joint::PLANAR ? "planar"
                                                                        : "unknown") +
                       " is not supported (revolute, continuous, prismatic, fixed)");
  }
  if (!finite_pose(joint.parent_to_joint_origin_transform))
    fail(source, who + ": origin is not finite");
  out.origin = to_isometry(joint.parent_to_joint_origin_transform);
  if (out.type == UrdfJointType::fixed) return out;

  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!axis.allFinite() || axis.norm() == 0) {
    std::ostringstream text;
    text << axis.transpose();
    fail(source, who + ": axis (" + text.str() + ") must be finite and non-zero");
  }
  out.axis = axis.normalized();

  out.lower = -kInfinity;
  out.upper = kInfinity;
  out.velocity = kInfinity;
  out.effort = kInfinity;
  if (joint.limits) {
    const urdf::JointLimits& lim = *joint.limits;
    if (!std::isfinite(lim.velocity) || lim.velocity < 0)
      fail(source, who + ": velocity limit must be finite and >= 0, got " +
                       std::to_string(lim.velocity));
    if (!std::isfinite(lim.effort) || lim.effort < 0)
      fail(source,
           who + ": effort limit must be finite and >= 0, got " + std::to_string(lim.effort));
    out.velocity = lim.velocity;
    out.effort = lim.effort;
    if (out.type != UrdfJointType::continuous) {
      if (!std::isfinite(lim.lower) || !std::isfinite(lim.upper))
        fail(source, who + ": position limits must be finite");
      if (lim.lower > lim.upper)
        fail(source, who + ": lower limit " + std::to_string(lim.lower) + " > upper limit " +
                         std::to_string(lim.upper));
      out.lower = lim.lower;
      out.upper = lim.upper;
    }
  }
  if (joint.mimic) {
    out.mimic = joint.mimic->joint_name;
    out.mimic_multiplier = joint.mimic->multiplier;
    out.mimic_offset = joint.mimic->offset;
    if (!std::isfinite(out.mimic_multiplier) || !std::isfinite(out.mimic_offset))
      fail(source, who + ": mimic multiplier and offset must be finite");
  }
  return out;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

// Mimic joints: a mimic on the chain follows a free joint on the chain; the chain has a movable joint.
void check_mimics(const UrdfTree& tree, const std::map<std::string, std::size_t>& index_of_joint) {
  const std::string& source = tree.source;
  bool movable = false;
  for (const UrdfJoint& joint : tree.joints) {
    if (!joint.on_chain || joint.type == UrdfJointType::fixed) continue;
    if (joint.mimic.empty()) {
      movable = true;
      continue;
    }
    const auto master = index_of_joint.find(joint.mimic);
    const std::string who = quoted("joint", joint.name);
    if (master == index_of_joint.end() || !tree.joints[master->second].on_chain)
      fail(source, who + " mimics " + quoted("joint", joint.mimic) +
                       ", which is not on the chain from " + tree.base + " to " + tree.tip);
    const UrdfJoint& m = tree.joints[master->second];
    if (m.type == UrdfJointType::fixed || !m.mimic.empty())
      fail(source, who + " mimics " + quoted("joint", joint.mimic) +
                       ", which is fixed or itself a mimic joint");
  }
  if (!movable)
    fail(source, "no movable joint between base " + quoted("link", tree.base) + " and tip " +
                     quoted("link", tree.tip));
}

// A free joint must move some mass, or the mass matrix is singular.
void check_masses(const UrdfTree& tree, const std::map<std::string, std::size_t>& index_of_link) {
  const std::string& source = tree.source;
  std::vector<double> subtree_mass(tree.links.size(), 0.0);
  for (std::size_t k = tree.links.size(); k-- > 0;) {
    subtree_mass[k] += tree.links[k].mass;
    if (k > 0) subtree_mass[index_of_link.at(tree.joints[k - 1].parent)] += subtree_mass[k];
  }
  for (std::size_t k = 0; k < tree.joints.size(); ++k) {
    const UrdfJoint& joint = tree.joints[k];
    if (joint.on_chain && joint.type != UrdfJointType::fixed && joint.mimic.empty() &&
        subtree_mass[k + 1] == 0)
      fail(source, quoted("joint", joint.name) + " moves no mass (no link from " +
                       quoted("link", joint.child) +
                       " on has an inertial): the mass matrix would be singular");
  }
}

}  // namespace

UrdfTree read_urdf(const std::string& xml, const std::string& source, const std::string& base,
                   const std::string& tip) {
  urdf::ModelInterfaceSharedPtr model;
  CapturingHandler handler;
  {
    const std::lock_guard<std::mutex> lock(parser_mutex());
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.errors.push_back(e.what());
    }
    console_bridge::useOutputHandler(previous);
  }
  if (!handler.errors.empty() || !model)
    fail(source, "not a valid URDF: " +
                     (handler.errors.empty() ? std::string("urdfdom rejected it")
                                             : join(handler.errors)));

  UrdfTree tree;
  tree.robot_name = model->getName();
  tree.source = source;
  tree.base = base.empty() ? model->getRoot()->name : base;
  urdf::LinkConstSharedPtr base_link = model->getLink(tree.base);
  if (!base_link) fail(source, "base " + quoted("link", tree.base) + " is not in the URDF");

  // Depth-first from the base: parents before children (joint order as in the file per link).
  std::vector<urdf::LinkConstSharedPtr> stack{base_link};
  std::map<std::string, std::size_t> index_of_link;
  std::vector<std::string> leaves;
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    index_of_link[link->name] = tree.links.size();
    tree.links.push_back(read_link(*link, source));
    if (link != base_link) tree.joints.push_back(read_joint(*link->parent_joint, source));
    if (link->child_links.empty()) leaves.push_back(link->name);
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it)
      stack.push_back(*it);
  }

  if (tip.empty()) {
    if (leaves.size() != 1)
      fail(source, "several tip links below base " + quoted("link", tree.base) + " (" +
                       join(leaves) + "): choose one");
    tree.tip = leaves.front();
  } else {
    tree.tip = tip;
  }
  const auto tip_it = index_of_link.find(tree.tip);
  if (tip_it == index_of_link.end())
    fail(source, "tip " + quoted("link", tree.tip) +
                     (model->getLink(tree.tip) ? " is not below base " + quoted("link", tree.base)
                                               : std::string(" is not in the URDF")));

  // Mark the chain: walk up from the tip to the base.
  std::map<std::string, std::size_t> index_of_joint;
  for (std::size_t k = 0; k < tree.joints.size(); ++k) index_of_joint[tree.joints[k].name] = k;
  for (std::size_t link = tip_it->second; link != 0;) {
    UrdfJoint& joint = tree.joints[link - 1];
    joint.on_chain = true;
    link = index_of_link.at(joint.parent);
  }

  check_mimics(tree, index_of_joint);
  check_masses(tree, index_of_link);
  return tree;
}

}  // namespace capkit::robots::detail
