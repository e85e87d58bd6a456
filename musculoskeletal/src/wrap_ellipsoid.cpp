// The ellipsoid's wrap: the discrete geodesic and OpenSim's contact rules (wrap_surfaces.hpp).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "capkit/capacity/errors.hpp"
#include "wrap_surfaces.hpp"

namespace capkit::musculoskeletal::detail {
namespace {

// ---------------------------------------------------------------------------------------------
// Ellipsoid: the discrete geodesic is a billiard path (docs/wrapping.md). A polyline through n
// nodes on the surface is stationary in its length iff, at every node, the incoming and outgoing
// directions have equal tangential parts (Fermat): the chords between nodes run inside the
// ellipsoid and reflect at the nodes, the first chord continues the line from P, the last one
// continues to S. We shoot that billiard from P (two unknowns) and solve for it to hit S.
// ---------------------------------------------------------------------------------------------

/// An orthonormal pair perpendicular to the unit vector n.
void perpendicular_basis(const Eigen::Vector3d& n, Eigen::Vector3d& a, Eigen::Vector3d& b) {
  Eigen::Index k;
  n.cwiseAbs().minCoeff(&k);
  a = Eigen::Vector3d::Unit(k).cross(n).normalized();
  b = n.cross(a);
}

/// The billiard shot from P through the entry node x_0 = D t_0, t_0 = normalize(anchor + a u + b v)
/// on the unit sphere (the affine image): unknowns z = (a, b), tangent offsets from a fixed anchor.
/// (Parametrising by the entry node keeps grazing shots accurate: the chord depth comes from the
/// node and the direction, not from 1 − h².) The shot is differentiated exactly (forward mode:
/// every quantity carries its 3 × 2 derivative with respect to z).
struct Billiard {
  Eigen::Vector3d D, A, P, S, anchor, u, v;
  int n;

  Billiard(const Eigen::Vector3d& radii, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
           const Eigen::Vector3d& at, int nodes)
      : D(radii), A(radii.cwiseProduct(radii).cwiseInverse()), P(from), S(to), anchor(at), n(nodes) {
    perpendicular_basis(anchor, u, v);
  }

  /// Nodes x (n of them), the last chord's direction e and the miss r = e × (S − x_{n−1}) (zero
  /// when S lies on the last chord's line), with dr/dz in J. False if the line from P does not
  /// enter the body at x_0, a reflection does not move forward, or S is behind the last node.
  bool shoot(const Eigen::Vector2d& z, std::vector<Eigen::Vector3d>& x, Eigen::Vector3d& e,
             Eigen::Vector3d& r, Eigen::Matrix<double, 3, 2>& J) const {
    using M32 = Eigen::Matrix<double, 3, 2>;
    const Eigen::Vector3d t = anchor + z(0) * u + z(1) * v;
    const double nt = t.norm();
    const Eigen::Vector3d th = t / nt;
    M32 T;
    T.col(0) = (u - th.dot(u) * th) / nt;
    T.col(1) = (v - th.dot(v) * th) / nt;
    x[0] = D.cwiseProduct(th);
    M32 dx = D.asDiagonal() * T;
    const Eigen::Vector3d w = x[0] - P;
    const double nw = w.norm();
    e = w / nw;
    M32 de = (dx - e * (e.transpose() * dx)) / nw;
    for (int k = 0; k + 1 < n; ++k) {
      const Eigen::Vector3d g = A.cwiseProduct(x[k]);  // outward normal direction at x_k
      const M32 dg = A.asDiagonal() * dx;
      if (k > 0) {  // reflect (x_0 transmits)
        const double c = e.dot(g), igg = 1.0 / g.squaredNorm(), beta = 2.0 * c * igg;
        const Eigen::RowVector2d dc = g.transpose() * de + e.transpose() * dg;
        const Eigen::RowVector2d dgg = 2.0 * g.transpose() * dg;
        const Eigen::RowVector2d dbeta = 2.0 * igg * (dc - (c * igg) * dgg);
        e -= beta * g;
        de -= g * dbeta + beta * dg;
      }
      const Eigen::Vector3d Ae = A.cwiseProduct(e);
      const double ge = g.dot(e), iq = 1.0 / e.dot(Ae);
      const double lambda = -2.0 * ge * iq;  // next intersection
      if (!(lambda > 0.0)) return false;
      const Eigen::RowVector2d dge = e.transpose() * dg + g.transpose() * de;
      const Eigen::RowVector2d dq = 2.0 * Ae.transpose() * de;
      const Eigen::RowVector2d dlambda = -2.0 * iq * (dge - (ge * iq) * dq);
      x[k + 1] = x[k] + lambda * e;
      dx += e * dlambda + lambda * de;
    }
    const Eigen::Vector3d to_s = S - x.back();
    r = e.cross(to_s);
    for (int c = 0; c < 2; ++c)
      J.col(c) = Eigen::Vector3d(de.col(c)).cross(to_s) - e.cross(Eigen::Vector3d(dx.col(c)));
    return to_s.dot(e) >= 0.0;
  }
};

/// Gauss–Newton on the shot z until S is hit to `tol` (exact Jacobian), steps at most `trust`
/// long on the unit sphere (the branch is followed, not jumped), halved until the miss shrinks.
/// Returns the final residual (inf if the start is not a valid shot). `iterations` accumulates.
double solve_shot(const Billiard& bil, double tol, int max_iterations, double trust,
                  Eigen::Vector2d& z, std::vector<Eigen::Vector3d>& x, Eigen::Vector3d& e,
                  std::vector<Eigen::Vector3d>& x_trial, int& iterations) {
  Eigen::Vector3d r, e_trial, r_trial;
  Eigen::Matrix<double, 3, 2> J, J_trial;
  if (!bil.shoot(z, x, e, r, J)) return kInf;
  double res = r.norm();
  for (int it = 0; it < max_iterations && !(res <= tol); ++it, ++iterations) {
    const Eigen::Matrix2d JtJ = J.transpose() * J;
    const double det = JtJ.determinant();
    if (!(std::abs(det) > 1e-300)) return res;
    const Eigen::Matrix2d inv = (Eigen::Matrix2d() << JtJ(1, 1), -JtJ(0, 1), -JtJ(1, 0), JtJ(0, 0)).finished() / det;
    const Eigen::Vector2d step = -(inv * (J.transpose() * r));
    double t = std::min(1.0, trust / std::max(step.norm(), 1e-300));
    bool accepted = false;
    for (int ls = 0; ls < 30 && !accepted; ++ls, t *= 0.5) {
      const Eigen::Vector2d z_new = z + t * step;
      if (bil.shoot(z_new, x_trial, e_trial, r_trial, J_trial) && r_trial.norm() < res) {
        accepted = true;
        z = z_new;
        x.swap(x_trial);
        e = e_trial;
        r = r_trial;
        J = J_trial;
        res = r.norm();
      }
    }
    if (!accepted) return res;
  }
  return res;
}

/// True if the nodes' images advance monotonically, in one sense about `normal`, by less than a
/// full turn in all: the path goes once round the chosen way (no loop, no turning back).
bool advances_once(const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& D,
                   const Eigen::Vector3d& normal) {
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const Eigen::Vector3d a = x[k].cwiseQuotient(D), b = x[k + 1].cwiseQuotient(D);
    const Eigen::Vector3d c = a.cross(b);
    if (!(c.dot(normal) > 0.0)) return false;
    total += std::atan2(c.norm(), a.dot(b));
  }
  return total < kTwoPi;
}

/// The entry node (on the unit sphere) of the exact billiard of n nodes around the unit sphere
/// from p to s in the great circle through p̂ spanned by e1 = p̂ and e2, going the way `sense`
/// through the arc angle beta: n − 1 equal chords of angle δ with
/// acos(cos(δ/2)/|p|) + acos(cos(δ/2)/|s|) + (n − 2) δ = beta + acos(1/|p|) + acos(1/|s|).
Eigen::Vector3d sphere_entry(const Eigen::Vector3d& p, const Eigen::Vector3d& s, const Eigen::Vector3d& e1,
                             const Eigen::Vector3d& e2, double sense, double beta, int n) {
  const double np = p.norm(), ns = s.norm();
  const double a_p = std::acos(std::min(1.0, 1.0 / np)), a_s = std::acos(std::min(1.0, 1.0 / ns));
  const double travelled = beta + a_p + a_s;
  double delta = beta / (n - 2);
  for (int k = 0; k < 50; ++k) {
    const double c = std::cos(0.5 * delta), sn = std::sin(0.5 * delta);
    const double F = std::acos(c / np) + std::acos(c / ns) + (n - 2) * delta - travelled;
    const double dF = (n - 2) + 0.5 * sn / std::sqrt(std::max(1e-300, np * np - c * c)) +
                      0.5 * sn / std::sqrt(std::max(1e-300, ns * ns - c * c));
    const double next = std::clamp(delta - F / dF, 0.5 * delta, 2.0 * delta);
    const bool done = std::abs(next - delta) <= 1e-15 * delta;
    delta = next;
    if (done) break;
  }
  // At angle acos(cos(δ/2)/|p|) − δ/2 from P's image, on the travel side.
  const double theta0 = std::acos(std::cos(0.5 * delta) / np) - 0.5 * delta;
  return std::cos(theta0) * e1 + sense * std::sin(theta0) * e2;
}

/// One discrete geodesic of n nodes around the ellipsoid of radii D from p to s (images, outside
/// the unit sphere), shot from the entry node `anchor` (unit sphere) and required to advance
/// about `normal`: Gauss–Newton directly on the ellipsoid and, if `continuation` and that fails,
/// continued from the sphere through radii D^λ. False (res = the last miss) if S is not reached
/// to `tol` by a valid path. A finite `screen` abandons a direct shot not converged after 4
/// iterations whose polyline P → x_0 … x_{n−1} → S is then longer than `screen`.
bool solve_from(const Eigen::Vector3d& D, const Eigen::Vector3d& p, const Eigen::Vector3d& s,
                const Eigen::Vector3d& anchor, const Eigen::Vector3d& normal, int n, double tol,
                int max_iterations, bool continuation, double screen, std::vector<Eigen::Vector3d>& x,
                Eigen::Vector3d& e, std::vector<Eigen::Vector3d>& work, int& iterations, double& res) {
  x.resize(static_cast<std::size_t>(n));
  work.resize(static_cast<std::size_t>(n));
  const auto accept = [&](double r) { return r <= tol && advances_once(x, D, normal); };
  // Direct (steps up to 0.25 on the unit sphere).
  Eigen::Vector2d z = Eigen::Vector2d::Zero();
  const Billiard direct(D, D.cwiseProduct(p), D.cwiseProduct(s), anchor, n);
  if (screen < kInf) {
    res = solve_shot(direct, tol, std::min(max_iterations, 4), 0.25, z, x, e, work, iterations);
    if (!(res <= tol)) {
      if (!(res < kInf)) return false;
      double len = (D.cwiseProduct(p) - x.front()).norm() + (D.cwiseProduct(s) - x.back()).norm();
      for (int k = 0; k + 1 < n; ++k) len += (x[k + 1] - x[k]).norm();
      if (len > screen) return false;
      res = solve_shot(direct, tol, max_iterations - 4, 0.25, z, x, e, work, iterations);
    }
  } else {
    res = solve_shot(direct, tol, max_iterations, 0.25, z, x, e, work, iterations);
  }
  if (accept(res)) return true;
  if (!continuation) return false;
  // Continuation from the sphere (λ = 0) to the ellipsoid (λ = 1) through radii D^λ with the
  // points' images fixed, in steps that change the aspect ratio by at most 1.25 each, each step's
  // shot moving at most 0.02: the branch is tracked from the sphere solution. If a step fails,
  // twice as many steps.
  const double aspect = D.maxCoeff() / D.minCoeff();
  const int min_steps = std::max(1, int(std::ceil(std::log(aspect) / std::log(1.25) - 1e-12)));
  for (int steps = min_steps; steps <= 64 * min_steps; steps *= 2) {
    z.setZero();
    for (int k = 1; k <= steps; ++k) {
      const double lambda = double(k) / steps;
      const Eigen::Vector3d D_l = D.array().pow(lambda);
      const Billiard bil(D_l, D_l.cwiseProduct(p), D_l.cwiseProduct(s), anchor, n);
      // Intermediate steps only need to stay on the branch.
      const double tol_k = k == steps ? tol : 1e-4 * D_l.maxCoeff();
      res = solve_shot(bil, tol_k, max_iterations, 0.02, z, x, e, work, iterations);
      if (!(res <= tol_k)) break;
    }
    if (accept(res)) return true;
  }
  return false;
}

double polyline_length(const std::vector<Eigen::Vector3d>& x) {
  double arc = 0.0;
  for (std::size_t k = 0; k + 1 < x.size(); ++k) arc += (x[k + 1] - x[k]).norm();
  return arc;
}

// The shortest discrete geodesic found from the starts below (x empty when none converged: then
// `residual` is the smallest miss and `iterations` the Gauss–Newton iterations spent).
struct Geodesic {
  std::vector<Eigen::Vector3d> x;  // the n nodes
  Eigen::Vector3d e = Eigen::Vector3d::Zero();  // the last chord's direction
  double length = kInf;  // P_eff → x_0 … x_{n−1} → S_eff
  double residual = kInf;
  int iterations = 0;
};

// Starts: the way chosen on the image, then the sphere billiards of great circles through P's
// image tilted about it by multiples of 60°, both senses; the shortest valid path wins. On a
// triaxial ellipsoid several geodesics of one way can join P and S, and the shortest can pass
// far from the image's great circle (random cases: the principal plane alone, both senses,
// misses the shortest path in 4.5 % of wrapped cases, by up to 13 mm on a 4:1 ellipsoid; these
// 6 starts find the same paths as 24 starts on 4 000 cases). A path of image length ℓ has a
// real length in [min D, max D] · ℓ: a start whose sphere path is longer than the best / min D
// is skipped, and so is one whose polyline after 4 iterations is 0.5 % longer than the best
// (heuristics: with them the 6 starts still find the paths of 24 unscreened starts on the 4 000
// cases, at half the cost).
Geodesic shortest_geodesic(const WrapSurface& ell, const Eigen::Vector3d& p, const Eigen::Vector3d& s,
                           const GreatCircle& g, double tol, const WrapOptions& options) {
  constexpr int kTilts = 3, kTiltedIterations = 15;
  constexpr double kScreen = 1.005;
  const Eigen::Vector3d D = ell.radii();
  const Eigen::Vector3d P_eff = D.cwiseProduct(p), S_eff = D.cwiseProduct(s);
  const int n = options.ellipsoid_nodes;
  const double a_p = std::acos(std::min(1.0, 1.0 / p.norm())), a_s = std::acos(std::min(1.0, 1.0 / s.norm()));
  const double tangents = std::sqrt(std::max(0.0, p.squaredNorm() - 1.0)) + std::sqrt(std::max(0.0, s.squaredNorm() - 1.0));
  const Eigen::Vector3d plane_normal = g.e1.cross(g.e2);
  std::vector<Eigen::Vector3d> x, work;
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  Geodesic best;
  for (int start = 0; start < 2 * kTilts; ++start) {
    const double psi = (start / 2) * (kPi / kTilts);
    const Eigen::Vector3d e2 = std::cos(psi) * g.e2 + std::sin(psi) * plane_normal;
    double phi = std::atan2(s.dot(e2), s.dot(g.e1));  // counter-clockwise from P's image
    if (phi < 0.0) phi += kTwoPi;
    const double sense = start % 2 == 0 ? g.way.sense : -g.way.sense;
    const double beta = start == 0 ? g.way.beta : (sense > 0.0 ? phi : kTwoPi - phi) - a_p - a_s;
    if (start > 0 && !(beta > 0.0 && D.minCoeff() * (tangents + beta) < best.length)) continue;
    double r = kInf;
    if (!solve_from(D, p, s, sphere_entry(p, s, g.e1, e2, sense, beta, n), sense * g.e1.cross(e2), n, tol,
                    start == 0 ? options.ellipsoid_max_iterations : std::min(options.ellipsoid_max_iterations, kTiltedIterations),
                    start == 0, start == 0 ? kInf : best.length * kScreen, x, e, work, best.iterations, r)) {
      best.residual = std::min(best.residual, r);
      continue;
    }
    const double length = (P_eff - x.front()).norm() + polyline_length(x) + (S_eff - x.back()).norm();
    if (length < best.length) {
      best.length = length;
      best.x.swap(x);
      best.e = e;
    }
  }
  return best;
}

// `samples` points of the node polyline x, uniform in length (arc_length in all), mapped radially
// (in the affine image of radii D) onto the surface.
Eigen::Matrix3Xd sample_arc(const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& D, double arc_length,
                            int samples) {
  const int n = static_cast<int>(x.size());
  Eigen::Matrix3Xd out(3, samples);
  int j = 0;
  double before = 0.0, seg = (x[1] - x[0]).norm();
  for (int k = 0; k < samples; ++k) {
    const double target = arc_length * double(k) / double(samples - 1);
    while (j < n - 2 && before + seg < target) {
      before += seg;
      ++j;
      seg = (x[j + 1] - x[j]).norm();
    }
    const double f = seg > 0.0 ? std::clamp((target - before) / seg, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d q = ((1.0 - f) * x[j] + f * x[j + 1]).cwiseQuotient(D);
    out.col(k) = D.cwiseProduct(q.normalized());
  }
  return out;
}

// The shortest path from P to S around the ellipsoid `ell`, whatever its quadrant (the unconstrained
// discrete geodesic, a straight segment when P–S clears it).
WrapResult ellipsoid_geodesic(const WrapSurface& ell, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                              const WrapOptions& options) {
  const Eigen::Vector3d D = ell.radii();
  // The affine image of the ellipsoid is the unit sphere: lines map to lines, so lift-off and the
  // side are decided exactly there.
  Eigen::Vector3d p = P.cwiseQuotient(D), s = S.cwiseQuotient(D);
  const GreatCircle g = great_circle(p, s, 1.0, WrapQuadrant::all);
  if (g.way.lifted) return straight(P, S, WrapStatus::lifted_off);
  // An end point on the surface is moved out by 1e-9 (relative, radially in the image) so that
  // the line from it has a direction; the length changes by about 1e-9 of the radius.
  constexpr double kLift = 1.0 + 1e-9;
  if (p.norm() < kLift) p *= kLift / p.norm();
  if (s.norm() < kLift) s *= kLift / s.norm();
  // A wrap this shallow is the straight line to within rounding (the excess is O(r δ³)): the
  // sphere billiard's chord angle δ ≈ β / (n − 2) in the image.
  const int n = options.ellipsoid_nodes;
  if (g.way.beta / (n - 2) < 1e-9) return straight(P, S, WrapStatus::lifted_off);
  const double tol = options.ellipsoid_tolerance * std::max({D.maxCoeff(), P.norm(), S.norm()});
  const Geodesic best = shortest_geodesic(ell, p, s, g, tol, options);
  if (best.x.empty()) {
    std::ostringstream msg;
    msg << "wrap_path: the ellipsoid geodesic (billiard shooting, " << n
        << " nodes) did not converge in " << best.iterations << " Gauss-Newton iterations: residual "
        << best.residual << " > tolerance " << tol << " (radii " << D.transpose() << ", P " << P.transpose()
        << ", S " << S.transpose()
        << "); try other ellipsoid_nodes, more ellipsoid_max_iterations or a looser "
           "ellipsoid_tolerance";
    throw SolverError(msg.str());
  }
  const std::vector<Eigen::Vector3d>& x = best.x;
  WrapResult out;
  out.status = WrapStatus::wrapped;
  out.wrapped = true;
  out.iterations = best.iterations;
  out.tangent_in = x.front();
  out.tangent_out = x.back();
  out.arc_length = polyline_length(x);
  out.length = best.length;
  // P, x_0 and x_1 are collinear by construction; S lies on the last chord's line (to tol).
  out.dlength_dP = -(x[1] - x[0]).normalized();
  out.dlength_dS = best.e;
  if (options.arc_samples > 0) out.arc_points = sample_arc(x, D, out.arc_length, options.arc_samples);
  return out;
}


constexpr double kThroughLift = 1.0 + 1e-3;

// OpenSim's contact point c1 of the segment P–S (midpoint method): the surface point closest to the
// middle of the chord the segment cuts, taken in the affine image (the unit sphere: the chord's
// midpoint m is the line's point closest to the centre, c = D ⊙ m/|m|), raised off the surface by
// `lift` (relative, in the image).
Eigen::Vector3d ellipsoid_contact(const Eigen::Vector3d& D, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                                  double lift = 1.0) {
  const Eigen::Vector3d p = P.cwiseQuotient(D), n = (S - P).cwiseQuotient(D).normalized();
  const Eigen::Vector3d m = p - p.dot(n) * n;
  const double r = m.norm();
  return D.cwiseProduct(lift * (r > 0.0 ? Eigen::Vector3d(m / r) : Eigen::Vector3d::UnitX()));
}

// The path P → c → S over the surface point c = mirror(ellipsoid_contact(P, S)): the two shortest
// pieces joined at c raised by kThroughLift (a via point 1e-3 of the radius off the surface: the
// shots stay well posed, the length is that of the path through c to about 1e-3 r · the kink).
// The length depends on P and S also through c(P, S), whose Jacobians are taken by central
// differences of that closed form.
WrapResult ellipsoid_through(const WrapSurface& free, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                             const WrapContactLine& line, WrapQuadrant quadrant, const WrapOptions& options) {
  const Eigen::Vector3d D = free.radii(), axis = quadrant_axis(quadrant);
  const Eigen::Vector3d mirror = Eigen::Vector3d::Ones() - 2.0 * axis.cwiseAbs();
  const auto contact = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return Eigen::Vector3d(mirror.cwiseProduct(ellipsoid_contact(D, a, b, kThroughLift)));
  };
  const Eigen::Vector3d c = contact(line.P0, line.S0);
  const WrapResult in = ellipsoid_geodesic(free, P, c, options), out = ellipsoid_geodesic(free, c, S, options);
  WrapResult res;
  res.status = WrapStatus::wrapped;
  res.wrapped = true;
  res.iterations = in.iterations + out.iterations;
  res.tangent_in = in.wrapped ? in.tangent_in : c;
  res.tangent_out = out.wrapped ? out.tangent_out : c;
  res.length = in.length + out.length;
  res.arc_length = res.length - (P - res.tangent_in).norm() - (S - res.tangent_out).norm();
  const Eigen::Vector3d kink = in.dlength_dS + out.dlength_dP;  // ∂l/∂c
  const double h = 1e-7 * std::max({D.maxCoeff(), line.P0.norm(), line.S0.norm()});
  res.dlength_dP = in.dlength_dP;
  res.dlength_dS = out.dlength_dS;
  for (Eigen::Index k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
    res.dlength_dP0(k) = kink.dot(contact(line.P0 + e, line.S0) - contact(line.P0 - e, line.S0)) / (2.0 * h);
    res.dlength_dS0(k) = kink.dot(contact(line.P0, line.S0 + e) - contact(line.P0, line.S0 - e)) / (2.0 * h);
  }
  if (options.arc_samples > 0) {
    const Eigen::Index na = in.arc_points.cols(), nb = out.arc_points.cols();
    Eigen::Matrix3Xd all(3, na + 1 + nb);
    all << in.arc_points, c, out.arc_points;
    res.arc_points.resize(3, options.arc_samples);
    for (int k = 0; k < options.arc_samples; ++k)
      res.arc_points.col(k) = all.col(static_cast<Eigen::Index>(std::lround(double(k) * double(all.cols() - 1) /
                                                                            double(options.arc_samples - 1))));
  }
  return res;
}

}  // namespace

// OpenSim's WrapEllipsoid: only a segment that enters the surface wraps. Unconstrained, or when
// the contact point c lies on the allowed side, the path is the shortest (the geodesic); when c
// lies on the forbidden side, OpenSim mirrors c into the allowed half and wraps through it: the
// path P → mirror(c) → S.
WrapResult wrap_ellipsoid(const WrapSurface& ell, const Eigen::Vector3d& P, const Eigen::Vector3d& S,
                          const WrapContactLine& line, const WrapOptions& options) {
  const Eigen::Vector3d D = ell.radii();
  if (!segment_enters_ball<3>(Eigen::Vector3d(P.cwiseQuotient(D)), Eigen::Vector3d(S.cwiseQuotient(D)), 1.0))
    return straight(P, S, WrapStatus::lifted_off);
  const WrapSurface free = WrapSurface::ellipsoid(D);
  WrapResult res = constrained(ell.quadrant()) && !on_allowed_side(ellipsoid_contact(D, line.P0, line.S0), ell.quadrant())
                       ? ellipsoid_through(free, P, S, line, ell.quadrant(), options)
                       : ellipsoid_geodesic(free, P, S, options);
  if (res.wrapped) res.action = WrapAction::mandatory_wrap;
  return res;
}

}  // namespace capkit::musculoskeletal::detail
