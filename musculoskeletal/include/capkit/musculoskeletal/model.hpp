#pragma once
/// @file
/// The in-memory musculoskeletal (or robot) model: what does not change between postures.
///
/// A tree of rigid bodies rooted at the implicit fixed body `ground`, connected by joints whose
/// motion X_FM(q) is a sequence of elementary rotations/translations, each a function of one
/// coordinate (pin, slider, universal, ball and OpenSim's CustomJoint are special cases);
/// coordinates with ranges, defaults and locks; couplers (dependent coordinate = f(independent),
/// OpenSim's CoordinateCouplerConstraint); fixed frames and markers; named postures; gravity;
/// wrap surfaces fixed on bodies; muscles with their Hill-model parameters and paths (fixed,
/// conditional and moving points; wraps over a path-point range).
///
/// Plain value types (copyable, bindable); `validate(model)` checks every invariant. The YAML file
/// format is docs/model-format.md (loader: model_yaml.hpp); evaluation is evaluator.hpp.
/// Units: SI, angles in radians. Frame naming as Simbody: X_PF is the pose of frame F in frame P,
/// p_P = X_PF · p_F.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "capkit/capacity/errors.hpp"
#include "capkit/musculoskeletal/function.hpp"
#include "capkit/musculoskeletal/muscle_model.hpp"
#include "capkit/musculoskeletal/wrapping.hpp"

namespace capkit::musculoskeletal {

/// The name of the implicit fixed body (the world frame, in which gravity is expressed).
inline const std::string ground_body = "ground";

struct Body {
  std::string name;
  double mass = 0.0;                                   ///< kg, >= 0
  Eigen::Vector3d com = Eigen::Vector3d::Zero();        ///< centre of mass in the body frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    ///< about the COM, body axes, kg·m²; SPD or 0
};

enum class CoordinateType { rotational, translational };

struct Coordinate {
  std::string name;
  CoordinateType type = CoordinateType::rotational;
  double min = 0.0;            ///< rad or m; min <= max
  double max = 0.0;
  double default_value = 0.0;  ///< in [min, max]
  bool locked = false;         ///< a locked coordinate stays at default_value (not in q)
};

/// One elementary motion of a joint: rotation by f(q_c) about `axis`, or translation by f(q_c)
/// along `axis`, in the frame produced by the joint's previous motions. `coordinate` empty means a
/// constant motion (f must then be constant).
struct JointMotion {
  enum class Type { rotation, translation };
  Type type = Type::rotation;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector
  std::string coordinate;
  Function function = Function::identity();
};

enum class JointType { weld, pin, slider, universal, ball, custom };

/// Child pose: X_G,child = X_G,parent · parent_frame · X_FM(q) · child_frame⁻¹, with
/// X_FM(q) = motions[0] · motions[1] · … (each about/along its axis in the running frame).
struct Joint {
  std::string name;
  JointType type = JointType::custom;  ///< informative for pin..ball (validated against motions)
  std::string parent;
  std::string child;
  Eigen::Isometry3d parent_frame = Eigen::Isometry3d::Identity();  ///< X_PF: joint frame F in parent
  Eigen::Isometry3d child_frame = Eigen::Isometry3d::Identity();   ///< X_CM: joint frame M in child
  std::vector<std::string> coordinates;  ///< names of this joint's coordinates (Model::coordinates)
  std::vector<JointMotion> motions;
};

/// Builders of the standard joints (motions filled in, identity functions of the coordinates).
[[nodiscard]] Joint weld_joint(std::string name, std::string parent, std::string child,
                               const Eigen::Isometry3d& parent_frame,
                               const Eigen::Isometry3d& child_frame);
[[nodiscard]] Joint pin_joint(std::string name, std::string parent, std::string child,
                              const Eigen::Isometry3d& parent_frame,
                              const Eigen::Isometry3d& child_frame, std::string coordinate,
                              const Eigen::Vector3d& axis);
[[nodiscard]] Joint slider_joint(std::string name, std::string parent, std::string child,
                                 const Eigen::Isometry3d& parent_frame,
                                 const Eigen::Isometry3d& child_frame, std::string coordinate,
                                 const Eigen::Vector3d& axis);
/// Universal (2 coordinates) or ball (3): successive rotations about `axes` (body-fixed).
[[nodiscard]] Joint rotation_joint(JointType type, std::string name, std::string parent,
                                   std::string child, const Eigen::Isometry3d& parent_frame,
                                   const Eigen::Isometry3d& child_frame,
                                   std::vector<std::string> coordinates,
                                   const std::vector<Eigen::Vector3d>& axes);

/// dependent = function(independent).
struct CoordinateCoupler {
  std::string dependent;
  std::string independent;
  Function function = Function::identity();
};

struct Frame {
  std::string name;
  std::string body;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< X_BF
};

struct Marker {
  std::string name;
  std::string body;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  ///< in the body frame, m
};

/// Coordinate values by name; unlisted coordinates take their default.
struct Posture {
  std::string name;
  std::map<std::string, double> values;
};

/// A wrap surface (wrapping.hpp: cylinder about local z, sphere, ellipsoid; quadrant) fixed on a
/// body at pose X_BW.
struct WrapObject {
  std::string name;
  std::string body;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< X_BW: surface frame in body
  WrapSurface surface = WrapSurface::sphere(1.0);
};

/// A path point in `body`. fixed: at `location`. conditional: at `location`, active only while
/// min <= q_coordinate <= max. moving: at (f_x(q_cx), f_y(q_cy), f_z(q_cz)) where an empty
/// moving_coordinates[i] means a constant moving_functions[i].
struct PathPoint {
  enum class Type { fixed, conditional, moving };
  std::string name;
  std::string body;
  Type type = Type::fixed;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();
  std::string coordinate;  ///< conditional
  double min = 0.0;        ///< conditional range
  double max = 0.0;
  std::array<std::string, 3> moving_coordinates;  ///< moving
  std::array<Function, 3> moving_functions;
};

/// A wrap surface acting on the path segments between points first..last (0-based, inclusive;
/// last = -1: to the end of the path).
struct PathWrap {
  std::string surface;
  int first = 0;
  int last = -1;
};

struct Muscle {
  std::string name;
  MuscleParameters parameters;
  std::vector<PathPoint> path;  ///< origin to insertion, >= 2 points, ends never conditional
  std::vector<PathWrap> wraps;  ///< applied in order
};

struct Model {
  std::string name;
  std::string description;
  Eigen::Vector3d gravity{0.0, -9.80665, 0.0};  ///< m/s², in ground
  std::vector<Body> bodies;                     ///< every body except ground
  std::vector<Joint> joints;                    ///< one per body
  std::vector<Coordinate> coordinates;          ///< all joints' coordinates
  std::vector<CoordinateCoupler> couplers;
  std::vector<Frame> frames;
  std::vector<Marker> markers;
  std::vector<Posture> postures;
  std::vector<WrapObject> wrap_surfaces;
  std::vector<Muscle> muscles;
  std::string end_effector;  ///< optional default frame/marker/body name (capkit analyse)
};

/// Checks every invariant: unique non-empty names (per kind; frames, markers and bodies share one
/// namespace, as end-effector names); references to existing bodies, coordinates and surfaces;
/// each body the child of exactly one joint, no cycles; mass >= 0, inertia symmetric positive
/// definite (or zero with zero mass); ranges min <= max and defaults inside; unit non-zero axes;
/// joint motions consistent with the joint type; couplers (dependent not independent, at most one
/// coupler per dependent); muscle parameters and paths (>= 2 points, ends not conditional).
/// @throws ModelError naming the item (field path and name).
void validate(const Model& model);

/// Pose from translation and body-fixed X-Y-Z Euler angles (rad): R = Rx(a)·Ry(b)·Rz(c).
[[nodiscard]] Eigen::Isometry3d pose_from_xyz(const Eigen::Vector3d& translation,
                                              const Eigen::Vector3d& xyz_angles);

}  // namespace capkit::musculoskeletal
