// The torus's wrap, OpenSim's WrapTorus (wrap_surfaces.hpp).
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "wrap_surfaces.hpp"

namespace capkit::musculoskeletal::detail {
namespace {

// ---------------------------------------------------------------------------------------------
// Torus (OpenSim's WrapTorus): a cylinder of the tube's radius at the point c of the centre circle
// closest to the line P–S, its axis tangent to the circle, passed on the side towards the axis.
// ---------------------------------------------------------------------------------------------

/// f(φ) = squared distance from c(φ) = R (cos φ, sin φ, 0) to the line through P along the unit n,
/// = const + a1 cos φ + b1 sin φ + a2 cos 2φ + b2 sin 2φ.
struct CircleToLine {
  double a1, b1, a2, b2;
  CircleToLine(double R, const Eigen::Vector3d& P, const Eigen::Vector3d& n) {
    const Eigen::Vector3d perp = P - P.dot(n) * n;  // the line's point closest to the origin
    a1 = -2.0 * R * perp.x();
    b1 = -2.0 * R * perp.y();
    a2 = -0.5 * R * R * (n.x() * n.x() - n.y() * n.y());
    b2 = -R * R * n.x() * n.y();
  }
  [[nodiscard]] double value(double p) const {  // without the constant
    return a1 * std::cos(p) + b1 * std::sin(p) + a2 * std::cos(2 * p) + b2 * std::sin(2 * p);
  }
  [[nodiscard]] double first(double p) const {
    return -a1 * std::sin(p) + b1 * std::cos(p) - 2 * a2 * std::sin(2 * p) + 2 * b2 * std::cos(2 * p);
  }
  [[nodiscard]] double second(double p) const {
    return -a1 * std::cos(p) - b1 * std::sin(p) - 4 * a2 * std::cos(2 * p) - 4 * b2 * std::sin(2 * p);
  }
  [[nodiscard]] double scale() const { return std::abs(a1) + std::abs(b1) + std::abs(a2) + std::abs(b2); }

  /// The critical points: with z = e^{iφ}, z² f'(φ) is the quartic
  /// (b2 + i a2) z⁴ + (b1 + i a1)/2 z³ + (b1 − i a1)/2 z + (b2 − i a2); the arguments of its roots
  /// (companion matrix), polished by Newton's method on f'. Zero coefficients at either end are
  /// dropped (roots at 0 or ∞: the line along z).
  [[nodiscard]] std::vector<double> critical_points() const {
    using C = std::complex<double>;
    std::vector<C> c = {C(b2, -a2), C(0.5 * b1, -0.5 * a1), C(0.0, 0.0), C(0.5 * b1, 0.5 * a1), C(b2, a2)};
    const double tiny = 1e-14 * scale();
    while (!c.empty() && std::abs(c.back()) <= tiny) c.pop_back();             // leading (highest)
    std::size_t low = 0;
    while (low < c.size() && std::abs(c[low]) <= tiny) ++low;                   // roots at zero
    c.erase(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(low));
    std::vector<double> out;
    const int degree = static_cast<int>(c.size()) - 1;
    if (degree < 1) return out;
    Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(degree, degree);
    for (int k = 0; k < degree; ++k) companion(0, k) = -c[static_cast<std::size_t>(degree - 1 - k)] / c.back();
    for (int k = 1; k < degree; ++k) companion(k, k - 1) = 1.0;
    const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> roots(companion, false);
    for (int k = 0; k < degree; ++k) {
      double p = std::arg(roots.eigenvalues()(k));
      for (int it = 0; it < 8; ++it) {
        const double d2 = second(p);
        if (!(std::abs(d2) > 0.0)) break;
        const double step = first(p) / d2;
        p -= step;
        if (std::abs(step) <= 1e-15) break;
      }
      out.push_back(p);
    }
    return out;
  }
};

/// The angle of c: the lowest local minimum of f with c on the quadrant's side; the quadrant's axis
/// (+x when unconstrained) when f is constant. False when no minimum lies on the allowed side.
bool torus_contact_angle(const CircleToLine& f, WrapQuadrant quadrant, double& phi) {
  const Eigen::Vector3d axis = quadrant_axis(quadrant);
  if (f.scale() == 0.0) {
    phi = axis.squaredNorm() > 0.0 ? std::atan2(axis.y(), axis.x()) : 0.0;
    return true;
  }
  double best = kInf;
  for (const double p : f.critical_points()) {
    if (!(f.second(p) > 0.0) || std::abs(f.first(p)) > 1e-9 * f.scale()) continue;
    if (axis.squaredNorm() > 0.0 && !(axis.x() * std::cos(p) + axis.y() * std::sin(p) > 0.0)) continue;
    const double v = f.value(p);
    if (v < best) best = v, phi = p;
  }
  return best < kInf;
}

}  // namespace

WrapResult wrap_torus(const WrapSurface& torus, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                      const WrapContactLine& line, const WrapOptions& options) {
  const double R = torus.outer_radius();
  const Eigen::Vector3d d = line.S0 - line.P0;
  const double L = d.norm();
  if (!(L > 0.0)) return straight(P, S, WrapStatus::lifted_off);
  const Eigen::Vector3d n = d / L;
  const CircleToLine f(R, line.P0, n);
  double phi = 0.0;
  if (!torus_contact_angle(f, torus.quadrant(), phi)) return straight(P, S, WrapStatus::lifted_off);
  // The cylinder frame C at c: x towards the torus axis, y = −z, axis z_C = x × y (tangent).
  const Eigen::Vector3d u(std::cos(phi), std::sin(phi), 0.0), c = R * u;
  Eigen::Matrix3d R_TC;
  R_TC.col(0) = -u;
  R_TC.col(1) = -Eigen::Vector3d::UnitZ();
  R_TC.col(2) = Eigen::Vector3d(u.y(), -u.x(), 0.0);
  const WrapSurface cylinder = WrapSurface::cylinder(torus.inner_radius(), kInf, WrapQuadrant::positive_x);
  const Eigen::Vector3d p = R_TC.transpose() * (P - c), s = R_TC.transpose() * (S - c);
  // OpenSim's WrapTorus calls every segment with such a c a candidate ("wrapped"), also when the
  // cylinder at c lets it through straight or holds one of its points.
  const auto candidate = [&](WrapStatus status) {
    WrapResult r = straight(P, S, status);
    r.action = WrapAction::wrapped;
    return r;
  };
  if (cylinder.contains(p) || cylinder.contains(s)) return candidate(WrapStatus::point_inside);
  WrapResult res = wrap_cylinder(cylinder, p, s, options);
  if (!res.wrapped) return candidate(WrapStatus::lifted_off);
  res.action = WrapAction::wrapped;
  res.tangent_in = c + R_TC * res.tangent_in;
  res.tangent_out = c + R_TC * res.tangent_out;
  for (Eigen::Index k = 0; k < res.arc_points.cols(); ++k) res.arc_points.col(k) = c + R_TC * res.arc_points.col(k);
  res.dlength_dP = R_TC * res.dlength_dP;
  res.dlength_dS = R_TC * res.dlength_dS;
  // c moves with the line P0–S0: turning the cylinder frame about z by dφ changes the length by
  // −z·(P × e_P + S × e_S) dφ, and f'(φ) = 2 g = 0 with g = (Π w)·c', w = c − P0, Π = I − n nᵀ,
  // c' = dc/dφ gives ∂φ/∂P0 = −(∂g/∂P0) / g_φ (g_φ = f''/2 > 0 at a strict minimum).
  const double g_phi = 0.5 * f.second(phi);
  if (g_phi > 0.0) {
    const double dl_dphi = -(P.cross(res.dlength_dP).z() + S.cross(res.dlength_dS).z());
    const Eigen::Vector3d dc = R * Eigen::Vector3d(-u.y(), u.x(), 0.0), w = c - line.P0;
    const double cn = dc.dot(n), wn = w.dot(n);
    const Eigen::Vector3d Pw = (w - wn * n) / L, Pdc = (dc - cn * n) / L;
    const Eigen::Vector3d dg_dS = -cn * Pw - wn * Pdc;
    const Eigen::Vector3d dg_dP = -dc + cn * n - dg_dS;
    res.dlength_dP0 = -(dl_dphi / g_phi) * dg_dP;
    res.dlength_dS0 = -(dl_dphi / g_phi) * dg_dS;
  }
  return res;
}

}  // namespace capkit::musculoskeletal::detail
