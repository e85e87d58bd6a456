#pragma once
/// The picture `capkit analyse` and `capkit compare` write beside their result: three orthogonal
/// views (front, side, top) of one or two arms' skeletons at their postures (skeleton.hpp) with
/// capacity sets — polytopes (edges, and the filled outline of their projection) and ellipsoids
/// (their exact projected ellipses) — drawn at the hand at a stated scale (set units per metre, e.g.
/// N per m), the axes in metres labelled with their directions (anterior, superior, lateral for a
/// human model), and a legend.
///
/// Views, from the frame's forward axis f and up axis u (l = f × u): the front view is seen from
/// +f (right = u × f, up = u), the side view from +l (right = f, up = u), the top view from +u
/// (right = l, up = f). For capkit's and OpenSim's human models (x anterior, y superior, z lateral
/// for a right arm) that is the anatomical front, the right side and the view from above.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "capkit/capacity/geometry/ellipsoid.hpp"
#include "capkit/capacity/geometry/mesh_export.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "cli/pictures/skeleton.hpp"
#include "cli/pictures/svg.hpp"

namespace capkit::cli {

/// The picture's frame: its forward and up directions (orthogonal unit vectors) and a name for
/// each direction ±x, ±y, ±z.
struct PictureAxes {
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  std::array<std::string, 3> positive{"+x", "+y", "+z"};
  std::array<std::string, 3> negative{"-x", "-y", "-z"};

  /// capkit's human models (OpenSim's convention): x anterior, y superior, z lateral (right arm).
  [[nodiscard]] static PictureAxes anatomical();
  /// A robot's base frame: x forward, z up.
  [[nodiscard]] static PictureAxes robot_base();
  /// The frame R · (this frame) (e.g. a human's anatomical axes taken into a task frame by R): the
  /// directions rotate and keep their names where R maps an axis onto an axis, else "+x", ….
  [[nodiscard]] PictureAxes rotated(const Eigen::Matrix3d& R) const;
  /// The name of the direction d (a unit vector), e.g. "anterior (+x)", or "(0.6, 0.8, 0)".
  [[nodiscard]] std::string name(const Eigen::Vector3d& d) const;
};

/// A set drawn at the picture's anchor: its points scaled by 1 / scale, in the picture's frame.
struct PictureSet {
  std::string label;   ///< legend text, e.g. "force polytope (ICHM, with gravity)"
  std::string colour;  ///< SVG colour
  Eigen::Matrix3Xd points = Eigen::Matrix3Xd(3, 0);  ///< polytope vertices (set units)
  std::vector<std::array<int, 2>> edges{};           ///< polytope edges (columns of points)
  /// A non-convex closed mesh's triangles (columns of points): drawn filled, their union its
  /// projection, instead of the filled convex outline of the points.
  std::vector<std::array<int, 3>> triangles{};
  bool is_ellipsoid = false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< ellipsoid {centre + S^½ u | ‖u‖ ≤ 1}
  Eigen::Matrix3d shape = Eigen::Matrix3d::Zero();   ///< S, symmetric positive semi-definite
};

/// A polytope of the task space with basis P (dim × 3, orthonormal rows in ground, as
/// TaskSpace::basis; the identity for a 3-D set in x, y, z) as a picture set: R Pᵀ · (its vertices)
/// and its edges (3-D: the sides of the facets, shared by two faces of different normals; 2-D: the
/// boundary; 1-D: the segment).
/// @throws InvalidArgument naming 'basis' when it is not dim × 3 with orthonormal rows.
[[nodiscard]] PictureSet polytope_set(std::string label, std::string colour, const Polytope& P,
                                      const Eigen::Ref<const Eigen::MatrixXd>& basis,
                                      const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity());
/// A closed triangle mesh in x, y, z (e.g. an alpha wrap) as a picture set: R · (its vertices), its
/// triangles and its edges between faces of different normals (creases of more than 20°).
[[nodiscard]] PictureSet mesh_set(std::string label, std::string colour, const TriangleMesh& mesh,
                                  const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity());
/// An ellipsoid of the task space with basis P as a picture set (centre R Pᵀ c, shape
/// (R Pᵀ) S (R Pᵀ)ᵀ in 3-D). @throws as polytope_set.
[[nodiscard]] PictureSet ellipsoid_set(std::string label, std::string colour, const Ellipsoid& E,
                                       const Eigen::Ref<const Eigen::MatrixXd>& basis,
                                       const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity());

struct PictureArm {
  std::string label;   ///< legend text, e.g. "upper_limb_7dof (posture reference)"
  std::string colour;  ///< SVG colour of the bones
  Skeleton skeleton;   ///< m, in the picture's frame
};

struct ArmPicture {
  std::string title;
  PictureAxes axes = PictureAxes::anatomical();
  std::vector<PictureArm> arms;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  ///< where the sets' origin is drawn (the hand), m
  std::vector<PictureSet> sets;
  std::string unit = "N";  ///< the sets' unit
  double scale = 0.0;      ///< set units per metre of the picture; 0: automatic (see picture_scale)
};

/// The size of every arm picture (user units = pixels at 96 dpi).
inline constexpr double kArmPictureWidth = 1200, kArmPictureHeight = 530;

/// The automatic scale: a round number (1, 2 or 5 × 10^k units per m) that draws the largest set
/// about 0.9 times the size of the arms (0.25 m when there are none).
[[nodiscard]] double picture_scale(const ArmPicture& picture);

/// The picture (kArmPictureWidth × kArmPictureHeight).
/// @throws InvalidArgument when scale < 0 or not finite.
[[nodiscard]] Svg arm_picture(const ArmPicture& picture);

}  // namespace capkit::cli
