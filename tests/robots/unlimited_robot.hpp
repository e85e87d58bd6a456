#pragma once
// A robot without limits, for the tests of the messages that name a joint: one continuous joint
// "c" about x without <limit> (so no position, velocity or torque limit) moving a 1 kg link.

#include "capkit/robots/urdf.hpp"

namespace capkit::testing {

inline robots::Robot unlimited_robot() {
  return robots::parse_urdf(
      "<robot name=\"c\"><link name=\"base\"/><link name=\"a\"><inertial><mass value=\"1\"/><inertia "
      "ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link><joint "
      "name=\"c\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/><axis xyz=\"1 0 0\"/>"
      "</joint></robot>");
}

}  // namespace capkit::testing
