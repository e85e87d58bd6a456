// A muscle path over its wrap surfaces at one posture (muscle_path.hpp).
#include "muscle_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace capkit::musculoskeletal::detail {

namespace {

void remove_wrap(MusclePath& path, int wrap) {
  if (!path.placed[static_cast<std::size_t>(wrap)]) return;
  std::vector<PathNode>& n = path.nodes;
  n.erase(std::remove_if(n.begin(), n.end(), [&](const PathNode& x) { return x.wrap == wrap; }), n.end());
  path.placed[static_cast<std::size_t>(wrap)] = 0;
}

// The nodes of the first and the last active path point in [first, last]; false unless they
// bound at least one segment.
bool range_nodes(const MusclePath& path, int first, int last, std::size_t& start, std::size_t& end) {
  bool found = false;
  for (std::size_t i = 0; i < path.nodes.size(); ++i) {
    const int p = path.nodes[i].point;
    if (p < 0 || p < first || p > last) continue;
    if (!found) start = i, found = true;
    end = i;
  }
  return found && start < end;
}

// The path points bounding node s's segment s → s+1 of the path (the segment itself unless an
// end is a tangent point): the nodes of the contact line (WrapContactLine).
std::array<std::size_t, 2> line_nodes(const MusclePath& path, std::size_t s) {
  std::size_t from = s, to = s + 1;
  while (path.nodes[from].point < 0) --from;  // the path's ends are path points
  while (path.nodes[to].point < 0) ++to;
  return {from, to};
}

// A node's identity whatever nodes come before it: its path point (≥ 0), or wrap w's first (−1 − 2w)
// or second (−2 − 2w) tangent point.
constexpr std::array<int, 2> kNoSegment{std::numeric_limits<int>::min(), std::numeric_limits<int>::min()};

int node_key(const MusclePath& path, std::size_t i) {
  const PathNode& n = path.nodes[i];
  if (n.point >= 0) return n.point;
  const bool first = i + 1 < path.nodes.size() && path.nodes[i + 1].wrap == n.wrap;
  return -1 - 2 * n.wrap - (first ? 0 : 1);
}

// The wrap of the segment a→b (ground) over w's surface, its contact point placed by the line
// p0→s0 (ground), its points and derivatives in ground.
WrapResult wrap_segment(const PathWrapInGround& w, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& p0, const Eigen::Vector3d& s0, const WrapOptions& options) {
  const auto local = [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(w.R_GW.transpose() * (x - w.p_GW)); };
  WrapResult r = wrap_path(*w.surface, local(a), local(b), WrapContactLine{local(p0), local(s0)}, options);
  r.tangent_in = w.p_GW + w.R_GW * r.tangent_in;
  r.tangent_out = w.p_GW + w.R_GW * r.tangent_out;
  r.dlength_dP = w.R_GW * r.dlength_dP;
  r.dlength_dS = w.R_GW * r.dlength_dS;
  r.dlength_dP0 = w.R_GW * r.dlength_dP0;
  r.dlength_dS0 = w.R_GW * r.dlength_dS0;
  for (Eigen::Index k = 0; k < r.arc_points.cols(); ++k) r.arc_points.col(k) = w.p_GW + w.R_GW * r.arc_points.col(k);
  return r;
}

// Wrap `i` of the round (PathWrap path.order[i]) over the segment of its range that OpenSim picks,
// or, `fixed`, over the segment it holds (path.segments; none when that is not in the path).
void place_wrap(const std::vector<PathWrapInGround>& wraps, std::size_t i, const WrapOptions& options,
                MusclePath& path, bool fixed = false) {
  const int wi = path.order[i];
  const PathWrapInGround& w = wraps[static_cast<std::size_t>(wi)];
  std::array<int, 2>& segment = path.segments[static_cast<std::size_t>(wi)];
  remove_wrap(path, wi);
  path.actions[i] = WrapAction::no_wrap;
  if (!fixed) segment = kNoSegment;
  std::size_t start = 0, end = 0;
  if (!range_nodes(path, w.first, w.last, start, end)) return;
  if (fixed) {  // only the held segment, if it is still there
    while (start < end && !(node_key(path, start) == segment[0] && node_key(path, start + 1) == segment[1])) ++start;
    if (start == end) return;
    end = start + 1;
  }
  std::size_t best = end;
  double least = std::numeric_limits<double>::infinity();
  WrapResult chosen;
  std::array<std::size_t, 2> chosen_line{0, 0};
  for (std::size_t s = start; s < end; ++s) {
    const PathNode& a = path.nodes[s];
    const PathNode& b = path.nodes[s + 1];
    if (a.wrap >= 0 && b.wrap >= 0 &&
        wraps[static_cast<std::size_t>(a.wrap)].object == wraps[static_cast<std::size_t>(b.wrap)].object)
      continue;  // the arc of a wrap over the same object
    const std::array<std::size_t, 2> line = line_nodes(path, s);
    WrapResult r = wrap_segment(w, a.position, b.position, path.nodes[line[0]].position,
                                path.nodes[line[1]].position, options);
    path.actions[i] = r.action;
    if (r.action == WrapAction::mandatory_wrap) {
      best = s;
      chosen = std::move(r);
      chosen_line = line;
      break;
    }
    if (r.action != WrapAction::wrapped) continue;
    const double lengthening = r.length - (b.position - a.position).norm();
    if (lengthening < least) {
      least = lengthening;
      best = s;
      chosen = std::move(r);
      chosen_line = line;
    }
  }
  if (best == end || !chosen.wrapped) return;  // no segment, or the best one passes straight
  segment = {node_key(path, best), node_key(path, best + 1)};
  path.line_points[static_cast<std::size_t>(wi)] = {path.nodes[chosen_line[0]].point, path.nodes[chosen_line[1]].point};
  const auto at = path.nodes.begin() + static_cast<std::ptrdiff_t>(best + 1);
  const PathNode t1{w.body, chosen.tangent_in, -1, wi}, t2{w.body, chosen.tangent_out, -1, wi};
  path.nodes.insert(path.nodes.insert(at, t2), t1);
  path.results[static_cast<std::size_t>(wi)] = std::move(chosen);
  path.placed[static_cast<std::size_t>(wi)] = 1;
}

// Two length gradients (dimensionless) closer than this are the same.
constexpr double kSame = 1e-12;

Eigen::Vector3d unit_or_zero(const Eigen::Vector3d& v) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

// How far the tangent points moved since `remember_tangents` (infinite when a wrap was placed or
// taken off in between).
double tangent_shift(const MusclePath& path) {
  double shift = 0.0;
  for (std::size_t w = 0; w < path.placed.size(); ++w) {
    if (path.placed[w] != path.previous_placed[w]) return std::numeric_limits<double>::infinity();
    if (!path.placed[w]) continue;
    shift = std::max({shift, (path.results[w].tangent_in - path.previous_tangents[2 * w]).norm(),
                      (path.results[w].tangent_out - path.previous_tangents[2 * w + 1]).norm()});
  }
  return shift;
}

void remember_tangents(MusclePath& path) {
  path.previous_placed = path.placed;
  for (std::size_t w = 0; w < path.placed.size(); ++w) {
    if (!path.placed[w]) continue;
    path.previous_tangents[2 * w] = path.results[w].tangent_in;
    path.previous_tangents[2 * w + 1] = path.results[w].tangent_out;
  }
}

// Rounds with every wrap on the segment it holds until the path settles; false if it does not.
bool settle_on_segments(const std::vector<PathWrapInGround>& wraps, const WrapOptions& options, MusclePath& path);

}  // namespace

double path_length(const MusclePath& path) {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < path.nodes.size(); ++i) {
    const PathNode& a = path.nodes[i];
    const PathNode& b = path.nodes[i + 1];
    l += a.wrap >= 0 && a.wrap == b.wrap ? path.results[static_cast<std::size_t>(a.wrap)].arc_length
                                         : (b.position - a.position).norm();
  }
  return l;
}

void place_wraps(const std::vector<PathWrapInGround>& wraps, const WrapOptions& options, MusclePath& path) {
  const std::size_t nw = wraps.size();
  path.results.resize(nw);
  path.line_points.resize(nw);
  path.placed.assign(nw, 0);
  path.order.resize(nw);
  path.actions.assign(nw, WrapAction::no_wrap);
  path.segments.assign(nw, kNoSegment);
  path.previous_tangents.resize(2 * nw);
  path.previous_placed.assign(nw, 0);
  for (std::size_t i = 0; i < nw; ++i) path.order[i] = static_cast<int>(i);
  if (nw == 1) place_wrap(wraps, 0, options, path);  // one round, no length to compare
  if (nw < 2) return;
  const int rounds = MusclePath::kMaxIterations;
  const auto settled = [](double a, double b) {
    return std::abs(a - b) < MusclePath::kLengthTolerance * std::max(1.0, std::abs(a));
  };
  double before_last = std::numeric_limits<double>::infinity(), last = before_last, length = 0.0;
  double shortest = before_last;
  bool converged = true;
  for (int round = 0; round < rounds; ++round) {
    remember_tangents(path);
    for (std::size_t i = 0; i < nw; ++i) place_wrap(wraps, i, options, path);
    length = path_length(path);
    const bool still = settled(length, last);
    if (still && tangent_shift(path) < MusclePath::kPointTolerance) break;
    if (round + 1 == rounds || (!still && settled(length, before_last))) {  // a cycle: no fixed point
      converged = false;
      break;
    }
    if (length < shortest) {
      shortest = length;
      path.shortest_nodes = path.nodes;
      path.shortest_results = path.results;
      path.shortest_line_points = path.line_points;
      path.shortest_placed = path.placed;
    }
    before_last = last;
    last = length;
    if (round == 0 && path.actions[0] == WrapAction::no_wrap && path.actions[1] == WrapAction::inside_radius) {
      std::swap(path.order[0], path.order[1]);
      remove_wrap(path, 0);
    }
  }
  if (converged) return;
  // A cycle: the segments of this round and of the next, each settled.
  MusclePath next = path;
  for (std::size_t i = 0; i < nw; ++i) place_wrap(wraps, i, options, next);
  const bool here = settle_on_segments(wraps, options, path), there = settle_on_segments(wraps, options, next);
  if (there && (!here || path_length(next) < path_length(path))) {
    path.nodes.swap(next.nodes);
    path.results.swap(next.results);
    path.line_points.swap(next.line_points);
    path.placed.swap(next.placed);
    path.segments.swap(next.segments);
    path.order.swap(next.order);
    path.actions.swap(next.actions);
  }
  if (!here && !there && shortest < path_length(path)) {  // OpenSim would stop where its 8th round ends
    path.nodes.swap(path.shortest_nodes);
    path.results.swap(path.shortest_results);
    path.line_points.swap(path.shortest_line_points);
    path.placed.swap(path.shortest_placed);
  }
}

namespace {

bool settle_on_segments(const std::vector<PathWrapInGround>& wraps, const WrapOptions& options, MusclePath& path) {
  double last = std::numeric_limits<double>::infinity();
  for (int round = 0; round < MusclePath::kMaxIterations; ++round) {
    remember_tangents(path);
    for (std::size_t i = 0; i < wraps.size(); ++i) place_wrap(wraps, i, options, path, true);
    const double length = path_length(path);
    if (std::abs(length - last) < MusclePath::kLengthTolerance * std::max(1.0, std::abs(length)) &&
        tangent_shift(path) < MusclePath::kPointTolerance)
      return true;
    last = length;
  }
  return false;
}

}  // namespace

double path_gradient(const std::vector<PathWrapInGround>& wraps, MusclePath& path) {
  const std::size_t n = path.nodes.size();
  path.gradient.assign(n, Eigen::Vector3d::Zero());
  path.reactions.clear();
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const PathNode& a = path.nodes[i];
    const PathNode& b = path.nodes[i + 1];
    if (a.wrap >= 0 && a.wrap == b.wrap) {  // an arc: it moves rigidly with its surface
      l += path.results[static_cast<std::size_t>(a.wrap)].arc_length;
      continue;
    }
    const Eigen::Vector3d d = b.position - a.position;
    const double len = d.norm();
    l += len;
    if (!(len > 0.0)) continue;
    path.gradient[i] -= d / len;
    path.gradient[i + 1] += d / len;
  }
  // The wrap's own derivative at its neighbours replaces the riding piece's: equal for a geodesic,
  // not for a torus (its cylinder turns with the neighbours), a path through OpenSim's mirrored
  // contact point, or a zero-length tangent piece (a neighbour on the surface).
  for (std::size_t i = 1; i + 2 < n; ++i) {
    const PathNode& t1 = path.nodes[i];
    const PathNode& t2 = path.nodes[i + 1];
    if (t1.wrap < 0 || t1.wrap != t2.wrap) continue;
    const PathWrapInGround& w = wraps[static_cast<std::size_t>(t1.wrap)];
    const WrapResult& r = path.results[static_cast<std::size_t>(t1.wrap)];
    const auto correct = [&](std::size_t neighbour, const Eigen::Vector3d& tangent, const Eigen::Vector3d& dl) {
      const Eigen::Vector3d extra = dl - unit_or_zero(path.nodes[neighbour].position - tangent);
      if (extra.squaredNorm() <= kSame * kSame) return;  // a geodesic's own: equal up to rounding
      path.gradient[neighbour] += extra;
      path.reactions.push_back({w.body, path.nodes[neighbour].position, -extra});
    };
    correct(i - 1, t1.position, r.dlength_dP);
    correct(i + 2, t2.position, r.dlength_dS);
    // Through the contact point: at the path points of its line, reacted on the surface's body.
    for (int end = 0; end < 2; ++end) {
      const Eigen::Vector3d& dl = end == 0 ? r.dlength_dP0 : r.dlength_dS0;
      if (dl.squaredNorm() == 0.0) continue;
      const int point = path.line_points[static_cast<std::size_t>(t1.wrap)][static_cast<std::size_t>(end)];
      for (std::size_t k = 0; k < n; ++k)
        if (path.nodes[k].point == point) {
          path.gradient[k] += dl;
          path.reactions.push_back({w.body, path.nodes[k].position, -dl});
        }
    }
  }
  return l;
}

}  // namespace capkit::musculoskeletal::detail
