#pragma once
// Private to capkit::multibody: the Simbody system behind an Evaluator and the memory of a
// Workspace, shared by evaluator.cpp (building the system), kinematics.cpp (positions, body
// Jacobians) and evaluation.cpp (J, J6, M, gravity). Simbody names are always qualified:
// `using namespace SimTK;` does not compile next to Eigen.

#include <map>
#include <string>
#include <vector>

#include "capkit/multibody/evaluator.hpp"
#include "capkit/multibody/kinematics.hpp"
#include "simbody.hpp"

namespace capkit::multibody {

struct Evaluator::Impl {
  struct Mobility {
    int coordinate;     // model coordinate driving it
    Function function;  // θ = function(q_coordinate)
    SimTK::QIndex q;
    SimTK::UIndex u;
    int mobod = -1;     // the mobilized body it moves
    int slot = -1;      // the independent coordinate it depends on (-1: locked)
    bool rotation = true;    // Pin (about the M frame's z) or Slider (along its x)
    Eigen::Vector3d axis_B;  // the joint axis in the mobod's body frame
    Eigen::Vector3d point_B; // the M frame's origin (on the axis) in the body frame
  };
  // Each model coordinate depends on at most one independent coordinate:
  // ∂q_c/∂q = factor · e_slot (slot -1: locked, no dependence).
  struct CoordinateMap {
    int slot = -1;
    int coupler = -1;  // index into model.couplers if dependent
  };
  struct Mass {
    int body;  // Kinematics body index
    double mass;
    Eigen::Vector3d com;
    Eigen::Matrix3d inertia;  // about the centre of mass, body axes
  };
  struct Target {
    int body;  // Kinematics body index
    Eigen::Isometry3d X_BF;
  };

  explicit Impl(const Model& m);

  // The end-effector frame's body and pose in it. @throws InvalidArgument naming 'end_effector'.
  const Target& target(const std::string& name) const;

  Model model;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::State default_state;
  std::vector<Mobility> mobilities;
  std::vector<CoordinateMap> coordinates;
  std::vector<std::string> names;        // independent coordinates
  std::vector<int> independent;          // their model coordinate indices
  std::vector<Mass> masses;
  std::map<std::string, Target> targets;  // bodies, frames, markers
  std::map<std::string, int> coordinate_index;
  std::map<std::string, int> body_index;  // ground 0, Model::bodies[k] 1 + k
  std::vector<std::size_t> mobod_of_body;  // per body index
  std::vector<int> coupler_independent;  // model coordinate index of each coupler's independent
  std::vector<int> parent;               // parent mobod of each mobod (-1 for ground)
  std::vector<int> mobility_of;          // mobility index of each mobod (-1: weld or ground)

 private:
  void index_coordinates();
  void build_bodies();
  SimTK::MobilizedBodyIndex add_joint(const Joint& joint, SimTK::MobilizedBodyIndex parent);
  void add_targets();
  void record_mobilities();
};

// The Simbody State, the kinematics at the last posture and the scratch space of one evaluation,
// sized once.
struct Workspace::Data {
  const Evaluator::Impl* owner = nullptr;
  SimTK::State state;
  Eigen::VectorXd coefficient;  // per mobility m: ∂θ_m/∂q_slot(m), the one non-zero of C's row m
  Kinematics kinematics;
  Eigen::Matrix3Xd scratch_linear, scratch_angular;  // 3 × n

  // The kinematics at q (a posture of the owner's model: checked by the caller).
  const Kinematics& compute_kinematics(const Eigen::Ref<const Eigen::VectorXd>& q);
};

}  // namespace capkit::multibody
