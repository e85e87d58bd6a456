#pragma once
/// @file
/// Robots from URDF files (parsed with urdfdom): the chain from a base link to a tip link, with a tool
/// offset, mapped onto a multibody model (capkit/multibody/model.hpp) and evaluated by its Simbody
/// evaluator. See docs/robots.md.
///
/// Mapping (URDF → model): every link below the base becomes a body (mass, centre of mass, inertia
/// about the centre of mass in link axes — the URDF <inertial> origin rotation applied); the base
/// link is the fixed ground; a revolute or continuous joint becomes a pin about its axis, a prismatic
/// joint a slider along its axis, a fixed joint a weld, each with the URDF origin as the joint frame in
/// the parent (child frame = link frame). The independent coordinates (the q of every evaluation) are
/// the movable, non-mimic joints on the chain, in chain order from base to tip. A mimic joint on the
/// chain is a coupled coordinate, q_mimic = multiplier · q_master + offset. Movable joints below the
/// base but off the chain (e.g. gripper fingers) are locked at 0 (or the midpoint of their range
/// when 0 lies outside it); their links still carry their mass. Links above the base are ignored.
/// Gravity: (0, 0, −9.80665) m/s² in the base frame (URDF's z-up convention).
///
/// Limits: position from <limit lower upper> (±∞ for continuous joints), velocity |dq| ≤ <limit
/// velocity>, torque (force for prismatic joints) |τ| ≤ <limit effort>; +∞ when a continuous joint
/// has no <limit>. For a mimic joint the master's position and velocity ranges are narrowed so the
/// mimic joint stays within its own; the torque limit is the master's.

#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "capkit/capacity/errors.hpp"
#include "capkit/robots/robot.hpp"

namespace capkit::robots {

struct UrdfChainOptions {
  std::string base_link;  ///< "" = the URDF's root link
  std::string tip_link;   ///< "" = the only leaf link below the base (an error if there are several)
  Eigen::Vector3d tool_offset = Eigen::Vector3d::Zero();  ///< tool point in the tip link frame, m
};

/// Loads a URDF file. @throws UrdfError (unreadable file, invalid URDF, unknown base or tip, tip not
/// below base, unsupported joint type, non-physical inertia, zero axis, lower > upper, negative
/// velocity or effort limit, mimic of a joint off the chain, no movable joint, a joint that moves no
/// mass), capkit::InvalidArgument for a non-finite tool offset.
[[nodiscard]] Robot load_urdf(const std::filesystem::path& file, const UrdfChainOptions& options = {});

/// As load_urdf, from the text of a URDF document; `source` names it in messages.
[[nodiscard]] Robot parse_urdf(const std::string& xml, const UrdfChainOptions& options = {},
                               const std::string& source = "<string>");

}  // namespace capkit::robots
