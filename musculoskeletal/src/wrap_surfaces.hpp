#pragma once
// Private (not installed): what the wrap surfaces share. wrapping.cpp holds the surfaces' values,
// the circle engine, the cylinder and the sphere, and wrap_path(); wrap_ellipsoid.cpp the
// ellipsoid's geodesic; wrap_torus.cpp the torus.

#include <Eigen/Core>
#include <limits>

#include "capkit/musculoskeletal/wrapping.hpp"

namespace capkit::musculoskeletal::detail {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// The quadrant as an axis direction (zero vector for "all").
inline Eigen::Vector3d quadrant_axis(WrapQuadrant q) {
  switch (q) {
    case WrapQuadrant::all: return Eigen::Vector3d::Zero();
    case WrapQuadrant::positive_x: return Eigen::Vector3d::UnitX();
    case WrapQuadrant::negative_x: return -Eigen::Vector3d::UnitX();
    case WrapQuadrant::positive_y: return Eigen::Vector3d::UnitY();
    case WrapQuadrant::negative_y: return -Eigen::Vector3d::UnitY();
    case WrapQuadrant::positive_z: return Eigen::Vector3d::UnitZ();
    case WrapQuadrant::negative_z: return -Eigen::Vector3d::UnitZ();
  }
  return Eigen::Vector3d::Zero();
}

// ---------------------------------------------------------------------------------------------
// The circle engine: the two ways around a circle of radius r in a plane (wrapping.cpp)
// ---------------------------------------------------------------------------------------------

/// One way around a circle from p to s (2-D, both outside or on the circle).
struct CircleWay {
  bool lifted = true;    ///< the straight segment is the shortest path of the chosen way
  double sense = 1.0;    ///< +1 counter-clockwise, −1 clockwise
  double theta_in = 0;   ///< angle of T1
  double theta_out = 0;  ///< angle of T2
  double beta = 0;       ///< arc angle T1→T2 (> 0 when wrapped)
  double tangent_p = 0;  ///< |p − T1|
  double tangent_s = 0;  ///< |s − T2|
};

/// side: the quadrant axis expressed in the plane (zero = unconstrained). The way whose bisector b
/// has side·b > 0 is taken; unconstrained (or a tie) takes the shorter way.
CircleWay circle_way(const Eigen::Vector2d& p, const Eigen::Vector2d& s, double r,
                     const Eigen::Vector2d& side);

/// The plane through P, S and the centre (unit basis e1 along P, e2 towards S) and the way around
/// the great circle of radius r in it.
struct GreatCircle {
  Eigen::Vector3d e1, e2;
  CircleWay way;
};

GreatCircle great_circle(const Eigen::Vector3d& P, const Eigen::Vector3d& S, double r,
                         WrapQuadrant quadrant);

inline WrapResult straight(const Eigen::Vector3d& P, const Eigen::Vector3d& S, WrapStatus status) {
  WrapResult res;
  res.status = status;
  res.tangent_in = S;
  res.tangent_out = P;
  res.length = (P - S).norm();
  if (res.length > 0.0) {
    res.dlength_dP = (P - S) / res.length;
    res.dlength_dS = -res.dlength_dP;
  }
  return res;
}

/// True when the segment P–S enters the ball of radius r about the origin: its closest point to the
/// centre lies strictly between P and S and strictly inside (OpenSim: both intersections of the
/// line with the surface lie on the segment). Used in 2-D (cylinder cross-section) and 3-D.
template <int Dim>
inline bool segment_enters_ball(const Eigen::Matrix<double, Dim, 1>& P, const Eigen::Matrix<double, Dim, 1>& S,
                         double r) {
  const Eigen::Matrix<double, Dim, 1> d = S - P;
  const double dd = d.squaredNorm();
  if (!(dd > 0.0)) return false;
  const double t = -P.dot(d) / dd;
  return t > 0.0 && t < 1.0 && (P + t * d).squaredNorm() < r * r;
}

/// OpenSim's DSIGN(x[k]) == sign for the quadrant's axis k and sign (x_k = 0 counts as +); true for
/// "all".
inline bool on_allowed_side(const Eigen::Vector3d& X, WrapQuadrant quadrant) {
  const Eigen::Vector3d axis = quadrant_axis(quadrant);
  if (axis.squaredNorm() == 0.0) return true;
  Eigen::Index k;
  axis.cwiseAbs().maxCoeff(&k);
  return (X(k) >= 0.0 ? 1.0 : -1.0) == axis(k);
}

inline bool constrained(WrapQuadrant quadrant) { return quadrant != WrapQuadrant::all; }

// ---------------------------------------------------------------------------------------------
// The surfaces
// ---------------------------------------------------------------------------------------------

/// The cylinder (wrapping.cpp): exact.
WrapResult wrap_cylinder(const WrapSurface& c, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                         const WrapOptions& options);

/// The ellipsoid (wrap_ellipsoid.cpp): the discrete geodesic, OpenSim's contact rules.
WrapResult wrap_ellipsoid(const WrapSurface& ell, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                          const WrapContactLine& line, const WrapOptions& options);

/// The torus (wrap_torus.cpp): OpenSim's WrapTorus.
WrapResult wrap_torus(const WrapSurface& torus, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                      const WrapContactLine& line, const WrapOptions& options);

}  // namespace capkit::musculoskeletal::detail
