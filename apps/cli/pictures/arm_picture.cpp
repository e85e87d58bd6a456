#include "cli/pictures/arm_picture.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "capkit/capacity/errors.hpp"
#include "capkit/capacity/geometry/planar.hpp"

namespace capkit::cli {
namespace {

const char* const kAxisLetters[] = {"x", "y", "z"};

std::string format(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  const std::string out = s.str();
  return out.find_first_not_of("-0.") == std::string::npos ? out.substr(out[0] == '-' ? 1 : 0) : out;
}

// The smallest of 1, 2, 5 × 10^k that is >= x (x > 0).
double nice_ceil(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= x * (1 - 1e-12)) return m * p;
  return 10 * p;
}

// The index of the axis d lies along (|d_i| ≈ 1), or −1.
int axis_of(const Eigen::Vector3d& d) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(std::abs(d(i)) - 1.0) < 1e-9) return i;
  return -1;
}

// The embedding of a task space's coordinates into 3-D: Pᵀ for the basis P (dim × 3, orthonormal rows).
Eigen::Matrix3Xd embedding(const Eigen::Ref<const Eigen::MatrixXd>& basis, Eigen::Index dim, const char* who) {
  if (basis.rows() != dim || basis.cols() != 3)
    throw InvalidArgument(std::string(who) + ": argument 'basis' is " + std::to_string(basis.rows()) + " x " +
                          std::to_string(basis.cols()) + ", expected " + std::to_string(dim) +
                          " x 3 (one row per coordinate of the set)");
  if (!((basis * basis.transpose() - Eigen::MatrixXd::Identity(dim, dim)).cwiseAbs().maxCoeff() <= 1e-9))
    throw InvalidArgument(std::string(who) + ": argument 'basis' does not have orthonormal rows (to 1e-9)");
  return basis.transpose();
}

// The edges of a 3-D polytope: the sides of its triangles that border one triangle only (a flat
// sheet's rim) or two of different normals (the sides of the facets, not the fan's diagonals).
std::vector<std::array<int, 2>> edges_3d(const Polytope& P) {
  const Eigen::MatrixXd& V = P.vertices();
  const Eigen::MatrixXi& F = P.faces();
  std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> sides;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector3d a = V.col(F(t, 0)), b = V.col(F(t, 1)), c = V.col(F(t, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    for (int s = 0; s < 3; ++s) {
      const int i = F(t, s), j = F(t, (s + 1) % 3);
      sides[{std::min(i, j), std::max(i, j)}].push_back(n);
    }
  }
  std::vector<std::array<int, 2>> edges;
  for (const auto& [side, normals] : sides)
    if (normals.size() != 2 || normals[0].dot(normals[1]) < 1 - 1e-9) edges.push_back({side.first, side.second});
  return edges;
}

// One of the three views: its title, and the directions of its right and up screen axes.
struct View {
  std::string title;
  Eigen::Vector3d right, up;
};

std::array<View, 3> views(const PictureAxes& a) {
  const Eigen::Vector3d f = a.forward, u = a.up, l = f.cross(u);
  return {View{"front view (seen from " + a.name(f) + ")", u.cross(f), u},
          View{"side view (seen from " + a.name(l) + ")", f, u},
          View{"top view (seen from " + a.name(u) + ")", l, f}};
}

// The picture's geometry in metres: every point drawn, for the bounds.
std::vector<Eigen::Vector3d> drawn_points(const ArmPicture& p, double scale) {
  std::vector<Eigen::Vector3d> points;
  for (const PictureArm& arm : p.arms) {
    for (const Bone& b : arm.skeleton.bones) points.insert(points.end(), {b.from, b.to});
    points.push_back(arm.skeleton.end_effector);
  }
  points.push_back(p.anchor);
  for (const PictureSet& s : p.sets) {
    if (s.is_ellipsoid) {
      const Eigen::Vector3d half = s.shape.diagonal().cwiseMax(0.0).cwiseSqrt();
      points.push_back(p.anchor + (s.centre + half) / scale);
      points.push_back(p.anchor + (s.centre - half) / scale);
    }
    for (Eigen::Index j = 0; j < s.points.cols(); ++j) points.push_back(p.anchor + s.points.col(j) / scale);
  }
  return points;
}

// Where a panel is on the canvas and how metres map to it.
struct Panel {
  Eigen::Vector2d corner;  // top-left, px
  double size = 0;         // px
  double ppm = 0;          // px per m
  Eigen::Vector2d centre_m;  // the view's (right, up) coordinates at the panel's centre, m
  View view;
  [[nodiscard]] Eigen::Vector2d px(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d v(view.right.dot(p), view.up.dot(p));
    return corner + Eigen::Vector2d(size / 2, size / 2) + ppm * Eigen::Vector2d(v.x() - centre_m.x(), centre_m.y() - v.y());
  }
};

void draw_frame(Svg& svg, const Panel& panel, const PictureAxes& axes) {
  svg.rect(panel.corner, panel.size, panel.size, {"#888888", 1.0, "#fafafa"});
  svg.text(panel.corner + Eigen::Vector2d(panel.size / 2, -8), panel.view.title, {13, "middle", "black", true});
  const double half = panel.size / 2 / panel.ppm;
  const double step = nice_ceil(2 * half / 6);
  const int digits = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  for (int axis = 0; axis < 2; ++axis) {
    const double c = panel.centre_m(axis);
    for (double t = std::ceil((c - half) / step) * step; t <= c + half + 1e-12; t += step) {
      Eigen::Vector2d a = panel.corner, b = panel.corner;
      const double offset = panel.ppm * (axis == 0 ? t - c : c - t) + panel.size / 2;
      if (axis == 0) {
        a.x() += offset, b.x() += offset, b.y() += panel.size;
        svg.text(b + Eigen::Vector2d(0, 14), format(t, digits), {10, "middle", "#444444"});
      } else {
        a.y() += offset, b.y() += offset, b.x() += panel.size;
        svg.text(a + Eigen::Vector2d(-4, 3), format(t, digits), {10, "end", "#444444"});
      }
      svg.line(a, b, {"#e2e2e2", 0.8});
    }
  }
  const Eigen::Vector2d bottom = panel.corner + Eigen::Vector2d(panel.size / 2, panel.size + 30);
  svg.text(bottom, axes.name(panel.view.right) + " [m] →", {11, "middle"});
  const Eigen::Vector2d left = panel.corner + Eigen::Vector2d(-38, panel.size / 2);
  svg.text(left, axes.name(panel.view.up) + " [m] →", {11, "middle", "black", false, -90});
}

void draw_set(Svg& svg, const Panel& panel, const ArmPicture& p, const PictureSet& s, double scale) {
  if (s.is_ellipsoid) {
    const Ellipse2d shadow = projected_ellipse(s.shape, panel.view.right, panel.view.up);
    const double rx = shadow.major_radius / scale * panel.ppm;
    const double ry = shadow.minor_radius / scale * panel.ppm;
    const double angle = -std::atan2(shadow.major_axis.y(), shadow.major_axis.x()) * 180.0 / M_PI;
    svg.ellipse(panel.px(p.anchor + s.centre / scale), rx, ry, angle, {s.colour, 1.6, "none", 1, 1, "6 4"});
    return;
  }
  Eigen::Matrix2Xd projected(2, s.points.cols());
  for (Eigen::Index j = 0; j < s.points.cols(); ++j) projected.col(j) = panel.px(p.anchor + s.points.col(j) / scale);
  for (const auto& t : s.triangles) {
    Eigen::Matrix2Xd corners(2, 3);
    for (int k = 0; k < 3; ++k) corners.col(k) = projected.col(t[static_cast<std::size_t>(k)]);
    svg.polygon(corners, {"none", 0, s.colour, 0.12});
  }
  if (s.triangles.empty() && projected.cols() >= 3)
    svg.polygon(convex_hull_2d(projected), {s.colour, 1.2, s.colour, 0.18});
  for (const auto& [i, j] : s.edges) svg.line(projected.col(i), projected.col(j), {s.colour, 0.8, "none", 1, 0.7});
}

void draw_arm(Svg& svg, const Panel& panel, const PictureArm& arm) {
  for (const Bone& b : arm.skeleton.bones)
    svg.line(panel.px(b.from), panel.px(b.to), {b.on_ground ? "#999999" : arm.colour, b.on_ground ? 3.0 : 5.0, "none",
                                                1, 0.8, b.on_ground ? "5 4" : ""});
  for (const Eigen::Vector3d& j : arm.skeleton.joints) svg.circle(panel.px(j), 4.5, {arm.colour, 1.5, "white"});
  const char* colours[] = {"#d62728", "#2ca02c", "#1f77b4"};  // the hand frame's x, y, z
  const Eigen::Vector3d& o = arm.skeleton.end_effector;
  for (int k = 0; k < 3; ++k)
    svg.line(panel.px(o), panel.px(o + 0.05 * arm.skeleton.end_effector_axes.col(k)), {colours[k], 2.0});
  svg.circle(panel.px(o), 3.5, {"black", 1.0, "black"});
}

void draw_legend(Svg& svg, const ArmPicture& p, double scale, double ppm, double top) {
  double x = 60, y = top;
  const auto entry = [&](const std::string& colour, const std::string& label, const std::string& dash, double width) {
    if (x > 60 && x + 360 > kArmPictureWidth) x = 60, y += 20;
    svg.line({x, y - 4}, {x + 28, y - 4}, {colour, width, "none", 1, 1, dash});
    svg.text({x + 36, y}, label, {12});
    x += 390;
  };
  for (const PictureArm& arm : p.arms) entry(arm.colour, arm.label, "", 5.0);
  for (const PictureSet& s : p.sets) entry(s.colour, s.label, s.is_ellipsoid ? "6 4" : "", s.is_ellipsoid ? 1.6 : 6.0);
  x = 60, y += 24;
  const double bar = nice_ceil(scale * 80 / ppm);  // a round force (or length) about 80 px long
  // decimals enough for a round number below 1 (a reachable space's 0.2 m)
  const auto digits = [](double v) { return v >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(v) - 1e-9)); };
  svg.line({x, y - 4}, {x + bar / scale * ppm, y - 4}, {"black", 3.0});
  svg.text({x + bar / scale * ppm + 8, y},
           "= " + format(bar, digits(bar)) + " " + p.unit + "   (sets drawn at the hand at " +
               format(scale, digits(scale)) + " " + p.unit +
               " per m; hand frame x red, y green, z blue, 5 cm)",
           {12});
}

}  // namespace

PictureAxes PictureAxes::anatomical() {
  PictureAxes a;
  a.positive = {"anterior", "superior", "lateral"};
  a.negative = {"posterior", "inferior", "medial"};
  return a;
}

PictureAxes PictureAxes::robot_base() {
  PictureAxes a;
  a.up = Eigen::Vector3d::UnitZ();
  a.positive = {"forward", "left", "up"};
  a.negative = {"backward", "right", "down"};
  return a;
}

PictureAxes PictureAxes::rotated(const Eigen::Matrix3d& R) const {
  PictureAxes out;
  out.forward = R * forward;
  out.up = R * up;
  for (int i = 0; i < 3; ++i) {
    const int k = axis_of(R.row(i).transpose());
    if (k < 0) continue;
    const bool flipped = R(i, k) < 0;
    out.positive[static_cast<std::size_t>(i)] = flipped ? negative[static_cast<std::size_t>(k)] : positive[static_cast<std::size_t>(k)];
    out.negative[static_cast<std::size_t>(i)] = flipped ? positive[static_cast<std::size_t>(k)] : negative[static_cast<std::size_t>(k)];
  }
  return out;
}

std::string PictureAxes::name(const Eigen::Vector3d& d) const {
  const int i = axis_of(d);
  if (i < 0) return "(" + format(d(0), 2) + ", " + format(d(1), 2) + ", " + format(d(2), 2) + ")";
  const bool minus = d(i) < 0;
  const std::string symbol = std::string(minus ? "-" : "+") + kAxisLetters[i];
  const std::string& word = (minus ? negative : positive)[static_cast<std::size_t>(i)];
  return word == symbol ? symbol : word + " (" + symbol + ")";
}

PictureSet polytope_set(std::string label, std::string colour, const Polytope& P,
                        const Eigen::Ref<const Eigen::MatrixXd>& basis, const Eigen::Matrix3d& R) {
  if (P.dim() < 1 || P.dim() > 3) throw InvalidArgument("polytope_set: argument 'P' must have dimension 1 to 3");
  PictureSet s{std::move(label), std::move(colour)};
  s.points = R * embedding(basis, P.dim(), "polytope_set") * P.vertices();
  if (P.dim() == 3) {
    s.edges = edges_3d(P);
  } else {
    const Eigen::VectorXi& b = P.boundary();
    for (Eigen::Index k = 0; b.size() > 1 && k < b.size(); ++k) {
      if (b.size() == 2 && k == 1) break;
      s.edges.push_back({b(k), b((k + 1) % b.size())});
    }
  }
  return s;
}

PictureSet mesh_set(std::string label, std::string colour, const TriangleMesh& mesh, const Eigen::Matrix3d& R) {
  PictureSet s{std::move(label), std::move(colour)};
  s.points = R * mesh.vertices;
  std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> sides;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const std::array<int, 3> t{mesh.faces(f, 0), mesh.faces(f, 1), mesh.faces(f, 2)};
    s.triangles.push_back(t);
    const Eigen::Vector3d a = mesh.vertices.col(t[0]), b = mesh.vertices.col(t[1]), c = mesh.vertices.col(t[2]);
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    for (int k = 0; k < 3; ++k) {
      const int i = t[static_cast<std::size_t>(k)], j = t[static_cast<std::size_t>((k + 1) % 3)];
      sides[{std::min(i, j), std::max(i, j)}].push_back(normal);
    }
  }
  const double crease = std::cos(20.0 * M_PI / 180.0);
  for (const auto& [side, normals] : sides)
    if (normals.size() != 2 || normals[0].dot(normals[1]) < crease) s.edges.push_back({side.first, side.second});
  return s;
}

PictureSet ellipsoid_set(std::string label, std::string colour, const Ellipsoid& E,
                         const Eigen::Ref<const Eigen::MatrixXd>& basis, const Eigen::Matrix3d& R) {
  PictureSet s{std::move(label), std::move(colour)};
  const Eigen::Matrix3Xd M = R * embedding(basis, E.dim(), "ellipsoid_set");
  s.is_ellipsoid = true;
  s.centre = M * E.center();
  s.shape = M * E.shape_matrix() * M.transpose();
  return s;
}

double picture_scale(const ArmPicture& p) {
  double largest = 0;
  for (const PictureSet& s : p.sets) {
    if (s.is_ellipsoid)
      largest = std::max(largest, s.centre.norm() + std::sqrt(std::max(0.0, s.shape.trace())));
    for (Eigen::Index j = 0; j < s.points.cols(); ++j) largest = std::max(largest, s.points.col(j).norm());
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const PictureArm& arm : p.arms)
    for (const Bone& b : arm.skeleton.bones)
      for (const Eigen::Vector3d& x : {b.from, b.to}) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double arms = p.arms.empty() || hi.x() < lo.x() ? 0.25 / 0.9 : std::max(0.1, (hi - lo).maxCoeff());
  return largest > 0 ? nice_ceil(largest / (0.9 * arms)) : 1.0;
}

Svg arm_picture(const ArmPicture& p) {
  if (!std::isfinite(p.scale) || p.scale < 0)
    throw InvalidArgument("arm_picture: argument 'scale' must be > 0 (or 0 for automatic), got " + format(p.scale, 3));
  const double scale = p.scale > 0 ? p.scale : picture_scale(p);
  Svg svg(kArmPictureWidth, kArmPictureHeight);
  svg.title(p.title);
  svg.text({kArmPictureWidth / 2, 24}, p.title, {15, "middle", "black", true});

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3d& x : drawn_points(p, scale)) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const Eigen::Vector3d mid = (lo + hi) / 2;
  const double range = std::max(0.05, 1.1 * (hi - lo).maxCoeff());
  const double size = 340;
  const double ppm = size / range;
  const std::array<View, 3> vs = views(p.axes);
  for (std::size_t k = 0; k < vs.size(); ++k) {
    const Panel panel{{75 + 390.0 * static_cast<double>(k), 62}, size, ppm,
                      {vs[k].right.dot(mid), vs[k].up.dot(mid)}, vs[k]};
    draw_frame(svg, panel, p.axes);
    for (const PictureSet& s : p.sets) draw_set(svg, panel, p, s, scale);
    for (const PictureArm& arm : p.arms) draw_arm(svg, panel, arm);
  }
  draw_legend(svg, p, scale, ppm, 62 + size + 62);
  return svg;
}

}  // namespace capkit::cli
