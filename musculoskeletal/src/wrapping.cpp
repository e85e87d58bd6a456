#include "capkit/musculoskeletal/wrapping.hpp"

#include "capkit/capacity/checks.hpp"
#include "wrap_surfaces.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace capkit::musculoskeletal {

using namespace detail;  // the surfaces' shared parts (wrap_surfaces.hpp)

// ---------------------------------------------------------------------------------------------
// Quadrants and surfaces
// ---------------------------------------------------------------------------------------------

WrapQuadrant parse_wrap_quadrant(const std::string& name) {
  if (name == "all") return WrapQuadrant::all;
  if (name == "x" || name == "+x") return WrapQuadrant::positive_x;
  if (name == "-x") return WrapQuadrant::negative_x;
  if (name == "y" || name == "+y") return WrapQuadrant::positive_y;
  if (name == "-y") return WrapQuadrant::negative_y;
  if (name == "z" || name == "+z") return WrapQuadrant::positive_z;
  if (name == "-z") return WrapQuadrant::negative_z;
  checks::fail("parse_wrap_quadrant", "name",
               "is '" + name + "', expected one of all, x, +x, -x, y, +y, -y, z, +z, -z");
}

std::string to_string(WrapQuadrant quadrant) {
  switch (quadrant) {
    case WrapQuadrant::all: return "all";
    case WrapQuadrant::positive_x: return "+x";
    case WrapQuadrant::negative_x: return "-x";
    case WrapQuadrant::positive_y: return "+y";
    case WrapQuadrant::negative_y: return "-y";
    case WrapQuadrant::positive_z: return "+z";
    case WrapQuadrant::negative_z: return "-z";
  }
  return "all";
}

namespace {

void check_radius(const std::string& where, const std::string& name, double r) {
  if (!std::isfinite(r) || r <= 0.0) {
    std::ostringstream s;
    s << "is " << r << ", expected a finite number > 0";
    checks::fail(where, name, s.str());
  }
}

/// z is the axis of cylinders and tori: no ±z quadrant on them.
void check_not_axial(const std::string& where, WrapQuadrant quadrant, const std::string& shape) {
  if (quadrant == WrapQuadrant::positive_z || quadrant == WrapQuadrant::negative_z)
    checks::fail(where, "quadrant",
                 "is '" + to_string(quadrant) + "', expected all, +x, -x, +y or -y (z is the " + shape +
                     "'s axis)");
}

}  // namespace

WrapSurface WrapSurface::cylinder(double radius, double length, WrapQuadrant quadrant) {
  static const std::string where = "WrapSurface::cylinder";
  check_radius(where, "radius", radius);
  if (std::isnan(length) || length <= 0.0) {
    std::ostringstream s;
    s << "is " << length << ", expected a number > 0 (or +inf for an infinite cylinder)";
    checks::fail(where, "length", s.str());
  }
  check_not_axial(where, quadrant, "cylinder");
  return WrapSurface(WrapShape::cylinder, Eigen::Vector3d(radius, radius, kInf), length, quadrant);
}

WrapSurface WrapSurface::sphere(double radius, WrapQuadrant quadrant) {
  check_radius("WrapSurface::sphere", "radius", radius);
  return WrapSurface(WrapShape::sphere, Eigen::Vector3d::Constant(radius), kInf, quadrant);
}

WrapSurface WrapSurface::ellipsoid(const Eigen::Vector3d& radii, WrapQuadrant quadrant) {
  static const std::string where = "WrapSurface::ellipsoid";
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(radii(k)) || radii(k) <= 0.0) {
      std::ostringstream s;
      s << "has entry " << radii(k) << " at index " << k << ", expected finite numbers > 0";
      checks::fail(where, "radii", s.str());
    }
  return WrapSurface(WrapShape::ellipsoid, radii, kInf, quadrant);
}

WrapSurface WrapSurface::torus(double inner_radius, double outer_radius, WrapQuadrant quadrant) {
  static const std::string where = "WrapSurface::torus";
  check_radius(where, "inner_radius", inner_radius);
  if (!std::isfinite(outer_radius) || !(outer_radius > inner_radius)) {
    std::ostringstream s;
    s << "is " << outer_radius << ", expected a finite number > inner_radius = " << inner_radius
      << " (the centre circle's radius; the tube's radius is inner_radius)";
    checks::fail(where, "outer_radius", s.str());
  }
  check_not_axial(where, quadrant, "torus");
  const double extent = outer_radius + inner_radius;
  WrapSurface t(WrapShape::torus, Eigen::Vector3d(extent, extent, inner_radius), kInf, quadrant);
  t.inner_radius_ = inner_radius;
  t.outer_radius_ = outer_radius;
  return t;
}

bool WrapSurface::contains(const Eigen::Vector3d& point) const {
  switch (shape_) {
    case WrapShape::torus: {
      const double rho = point.head<2>().norm() - outer_radius_;
      return rho * rho + point.z() * point.z() < inner_radius_ * inner_radius_;
    }
    case WrapShape::cylinder: return point.head<2>().squaredNorm() < radii_(0) * radii_(0);
    case WrapShape::sphere: return point.squaredNorm() < radii_(0) * radii_(0);
    case WrapShape::ellipsoid: return point.cwiseQuotient(radii_).squaredNorm() < 1.0;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// The circle engine: the two ways around a circle of radius r in a plane
// ---------------------------------------------------------------------------------------------

namespace detail {

/// side: the quadrant axis expressed in the plane (zero = unconstrained). The way whose bisector b
/// has side·b > 0 is taken; unconstrained (or a tie) takes the shorter way.
CircleWay circle_way(const Eigen::Vector2d& p, const Eigen::Vector2d& s, double r,
                     const Eigen::Vector2d& side) {
  const double np = p.norm(), ns = s.norm();
  const double theta_p = std::atan2(p.y(), p.x()), theta_s = std::atan2(s.y(), s.x());
  double phi = theta_s - theta_p;  // counter-clockwise angle from p to s in [0, 2π)
  if (phi < 0.0) phi += kTwoPi;
  if (phi >= kTwoPi) phi -= kTwoPi;
  const double a_p = std::acos(std::min(1.0, r / np)), a_s = std::acos(std::min(1.0, r / ns));
  const double beta_ccw = phi - a_p - a_s, beta_cw = (kTwoPi - phi) - a_p - a_s;

  double sense;
  const double half = theta_p + 0.5 * phi;
  const double along = side.x() * std::cos(half) + side.y() * std::sin(half);
  if (side.squaredNorm() > 0.0 && std::abs(along) > 1e-12 * side.norm()) {
    sense = along > 0.0 ? 1.0 : -1.0;
  } else {
    if (beta_ccw <= 0.0 || beta_cw <= 0.0) return CircleWay{};  // the straight line clears
    sense = beta_ccw <= beta_cw ? 1.0 : -1.0;
  }
  CircleWay w;
  w.sense = sense;
  w.beta = sense > 0.0 ? beta_ccw : beta_cw;
  if (w.beta <= 0.0) return CircleWay{};  // lift-off on the allowed side
  w.lifted = false;
  w.theta_in = theta_p + sense * a_p;
  w.theta_out = theta_s - sense * a_s;
  w.tangent_p = std::sqrt(std::max(0.0, np * np - r * r));
  w.tangent_s = std::sqrt(std::max(0.0, ns * ns - r * r));
  return w;
}

GreatCircle great_circle(const Eigen::Vector3d& P, const Eigen::Vector3d& S, double r,
                         WrapQuadrant quadrant) {
  GreatCircle g;
  const double np = P.norm();
  g.e1 = P / np;
  const Eigen::Vector3d axis = quadrant_axis(quadrant);
  const Eigen::Vector3d s_perp = S - S.dot(g.e1) * g.e1;
  if (s_perp.norm() > 1e-13 * S.norm()) {
    g.e2 = s_perp.normalized();
  } else if (S.dot(g.e1) >= 0.0) {
    return g;  // S on P's ray: the straight segment is outside the sphere
  } else {
    // Antipodal: the plane is not unique. Take the one holding the quadrant axis if it is not along
    // P, else the one holding the coordinate axis most perpendicular to P.
    Eigen::Vector3d a = axis - axis.dot(g.e1) * g.e1;
    if (a.norm() < 1e-6) {
      Eigen::Index k;
      g.e1.cwiseAbs().minCoeff(&k);
      a = Eigen::Vector3d::Unit(k) - g.e1(k) * g.e1;
    }
    g.e2 = a.normalized();
  }
  const Eigen::Vector2d p2(np, 0.0), s2(S.dot(g.e1), S.dot(g.e2));
  g.way = circle_way(p2, s2, r, Eigen::Vector2d(axis.dot(g.e1), axis.dot(g.e2)));
  return g;
}

// ---------------------------------------------------------------------------------------------
// Cylinder and sphere (exact)
// ---------------------------------------------------------------------------------------------

WrapResult wrap_cylinder(const WrapSurface& c, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                         const WrapOptions& options) {
  const double r = c.radii()(0);
  const Eigen::Vector3d axis = quadrant_axis(c.quadrant());
  const CircleWay w = circle_way(P.head<2>(), S.head<2>(), r, axis.head<2>());
  if (w.lifted) return straight(P, S, WrapStatus::lifted_off);
  // Unrolled, the path is a straight line of horizontal extent L2 and vertical extent dz.
  const double arc2 = r * w.beta;
  const double L2 = w.tangent_p + arc2 + w.tangent_s;
  const double dz = S.z() - P.z();
  const double length = std::hypot(L2, dz);
  const double z_in = P.z() + dz * (w.tangent_p / L2);
  const double z_out = P.z() + dz * ((w.tangent_p + arc2) / L2);
  const double half = 0.5 * c.length();
  if (std::abs(z_in) > half && std::abs(z_out) > half)  // OpenSim: both beyond the ends, no wrap
    return straight(P, S, WrapStatus::lifted_off);

  WrapResult res;
  res.status = WrapStatus::wrapped;
  res.wrapped = true;
  const bool enters = segment_enters_ball<2>(P.head<2>(), S.head<2>(), r);
  res.action = enters && (!constrained(c.quadrant()) || on_allowed_side(P, c.quadrant()) ||
                          on_allowed_side(S, c.quadrant()))
                   ? WrapAction::mandatory_wrap
                   : WrapAction::wrapped;
  res.tangent_in = Eigen::Vector3d(r * std::cos(w.theta_in), r * std::sin(w.theta_in), z_in);
  res.tangent_out = Eigen::Vector3d(r * std::cos(w.theta_out), r * std::sin(w.theta_out), z_out);
  res.length = length;
  res.arc_length = arc2 * length / L2;
  // The path's travel direction at T1 and T2 (the tangent segments have the same direction).
  const double h = L2 / length, v = dz / length;
  res.dlength_dP = -Eigen::Vector3d(-w.sense * std::sin(w.theta_in) * h,
                                    w.sense * std::cos(w.theta_in) * h, v);
  res.dlength_dS = Eigen::Vector3d(-w.sense * std::sin(w.theta_out) * h,
                                   w.sense * std::cos(w.theta_out) * h, v);
  if (options.arc_samples > 0) {
    res.arc_points.resize(3, options.arc_samples);
    for (int k = 0; k < options.arc_samples; ++k) {
      const double t = double(k) / double(options.arc_samples - 1);
      const double th = w.theta_in + w.sense * w.beta * t;
      res.arc_points.col(k) << r * std::cos(th), r * std::sin(th), z_in + (z_out - z_in) * t;
    }
  }
  return res;
}

}  // namespace detail

namespace {

WrapResult wrap_sphere(const WrapSurface& sph, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                       const WrapOptions& options) {
  const double r = sph.radii()(0);
  if (!segment_enters_ball<3>(P, S, r)) return straight(P, S, WrapStatus::lifted_off);  // OpenSim
  const GreatCircle g = great_circle(P, S, r, sph.quadrant());
  const CircleWay& w = g.way;
  if (w.lifted) return straight(P, S, WrapStatus::lifted_off);
  auto on_circle = [&](double th) { return r * (std::cos(th) * g.e1 + std::sin(th) * g.e2); };
  auto travel = [&](double th) { return w.sense * (-std::sin(th) * g.e1 + std::cos(th) * g.e2); };
  WrapResult res;
  res.status = WrapStatus::wrapped;
  res.wrapped = true;
  res.action = constrained(sph.quadrant()) && (on_allowed_side(P, sph.quadrant()) || on_allowed_side(S, sph.quadrant()))
                   ? WrapAction::mandatory_wrap
                   : WrapAction::wrapped;
  res.tangent_in = on_circle(w.theta_in);
  res.tangent_out = on_circle(w.theta_out);
  res.arc_length = r * w.beta;
  res.length = w.tangent_p + res.arc_length + w.tangent_s;
  res.dlength_dP = -travel(w.theta_in);
  res.dlength_dS = travel(w.theta_out);
  if (options.arc_samples > 0) {
    res.arc_points.resize(3, options.arc_samples);
    for (int k = 0; k < options.arc_samples; ++k)
      res.arc_points.col(k) =
          on_circle(w.theta_in + w.sense * w.beta * double(k) / double(options.arc_samples - 1));
  }
  return res;
}

}  // namespace


WrapResult wrap_path(const WrapSurface& surface, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                     const WrapOptions& options) {
  WrapResult r = wrap_path(surface, P, S, WrapContactLine{P, S}, options);
  r.dlength_dP += r.dlength_dP0;
  r.dlength_dS += r.dlength_dS0;
  r.dlength_dP0.setZero();
  r.dlength_dS0.setZero();
  return r;
}

WrapResult wrap_path(const WrapSurface& surface, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                     const WrapContactLine& line, const WrapOptions& options) {
  static const std::string where = "wrap_path";
  if (!P.allFinite()) checks::finite(where, "P", P);
  if (!S.allFinite()) checks::finite(where, "S", S);
  if (!line.P0.allFinite()) checks::finite(where, "line.P0", line.P0);
  if (!line.S0.allFinite()) checks::finite(where, "line.S0", line.S0);
  if (options.arc_samples < 0 || options.arc_samples == 1) {
    std::ostringstream s;
    s << "is " << options.arc_samples << ", expected 0 (no samples) or >= 2";
    checks::fail(where, "options.arc_samples", s.str());
  }
  if (options.ellipsoid_nodes < 3) {
    std::ostringstream s;
    s << "is " << options.ellipsoid_nodes << ", expected >= 3";
    checks::fail(where, "options.ellipsoid_nodes", s.str());
  }
  if (!(std::isfinite(options.ellipsoid_tolerance) && options.ellipsoid_tolerance > 0.0))
    checks::non_negative(where, "options.ellipsoid_tolerance", options.ellipsoid_tolerance, true);
  if (options.ellipsoid_max_iterations < 1) {
    std::ostringstream s;
    s << "is " << options.ellipsoid_max_iterations << ", expected >= 1";
    checks::fail(where, "options.ellipsoid_max_iterations", s.str());
  }
  if (surface.shape() != WrapShape::torus && (surface.contains(P) || surface.contains(S))) {
    WrapResult r = straight(P, S, WrapStatus::point_inside);
    r.action = WrapAction::inside_radius;
    return r;
  }
  switch (surface.shape()) {
    case WrapShape::cylinder: return wrap_cylinder(surface, P, S, options);
    case WrapShape::sphere: return wrap_sphere(surface, P, S, options);
    case WrapShape::ellipsoid: return wrap_ellipsoid(surface, P, S, line, options);
    case WrapShape::torus: return wrap_torus(surface, P, S, line, options);
  }
  return straight(P, S, WrapStatus::lifted_off);
}

}  // namespace capkit::musculoskeletal

