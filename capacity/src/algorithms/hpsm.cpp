#include "capkit/capacity/algorithms/hpsm.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "geometry/polytope_building.hpp"
#include "algorithms/zonotope.hpp"
#include "capkit/capacity/numerical_rank.hpp"

namespace capkit {
namespace {
using namespace detail;
constexpr const char* kWhere = "hpsm";

/// The rank k of the generators g (dim × L, longest column `scale`) and a basis U (dim × dim)
/// whose first k columns span their range, the rest its complement.
struct HullBasis {
  Eigen::Index k = 0;
  Eigen::MatrixXd U;
};

HullBasis hull_basis(const Eigen::MatrixXd& g, double scale, double tol) {
  const Eigen::Index dim = g.rows();
  HullBasis basis{0, Eigen::MatrixXd::Identity(dim, dim)};
  if (dim == 3 && scale > 0) {
    // Clearly full rank — the Gram matrix's smallest eigenvalue far above what its closed-form
    // eigenvalues (absolute error ~eps σ₁²) and the tolerance could put in doubt: no SVD needed.
    const Eigen::Matrix3d gram = (g / scale).lazyProduct((g / scale).transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(gram, Eigen::EigenvaluesOnly);
    if (eigen.eigenvalues()(0) > 1e-4 * eigen.eigenvalues()(2)) {  // σ₃ > 0.01 σ₁ > tol σ₁
      basis.k = 3;
      return basis;
    }
  }
  if (scale > 0) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(g / scale, Eigen::ComputeFullU);
    const Eigen::VectorXd& sv = svd.singularValues();
    // Relative to options.tolerance, not the library's rank rule: the generators HPSM drops and
    // merges are decided to that tolerance, and the rank must agree with them. σ₁ >= 1 here (the
    // longest column of g / scale has norm 1).
    basis.k = numerical_rank(sv, tol);
    if (basis.k < dim) {
      basis.U = svd.matrixU();
      if (dim == 3 && basis.k == 2)  // faces orient along +U.col(2)
        basis.U.col(2) = Eigen::Vector3d(basis.U.col(0)).cross(Eigen::Vector3d(basis.U.col(1)));
    }
  }
  return basis;
}

/// The distinct generator directions: G (k × m) the sums of the parallel generators, generator i
/// in group[i] (−1 when it is zero) with sign member_sign[i] relative to its group's sum.
struct MergedGenerators {
  Eigen::MatrixXd G;
  std::vector<int> group;
  std::vector<int> member_sign;
};

/// Parallel generators merged: the columns of gh (k × L, g_length their ambient lengths) longer
/// than tol·scale grouped by direction (within tol), G's first m columns the sum of each group
/// (signed to its first member's direction), group[i] the group of column i (−1: too short),
/// member_sign[i] its sign in the group; reps is scratch (the groups' unit directions). Returns m.
/// Matrix is Eigen::MatrixXd or a fixed-row Eigen::Matrix3Xd (the 3-D path's workspace).
template <typename Matrix>
Eigen::Index merge_parallel_generators(const Matrix& gh, const Eigen::VectorXd& g_length, double scale, double tol,
                                       Matrix& G, Matrix& reps, std::vector<int>& group,
                                       std::vector<int>& member_sign) {
  const Eigen::Index k = gh.rows(), L = gh.cols();
  G.resize(k, L);
  reps.resize(k, L);
  group.assign(static_cast<std::size_t>(L), -1);
  member_sign.assign(static_cast<std::size_t>(L), 1);
  Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1> u(k);
  Eigen::Index m = 0;
  for (Eigen::Index i = 0; i < L && k > 0; ++i) {
    if (g_length(i) <= tol * scale) continue;
    u = gh.col(i) / gh.col(i).norm();
    Eigen::Index r = 0;
    for (; r < m; ++r) {
      const double dot = u.dot(reps.col(r));
      if ((u - dot * reps.col(r)).norm() <= tol) break;
    }
    if (r == m) {
      reps.col(m) = u;
      G.col(m++).setZero();
    }
    member_sign[i] = u.dot(reps.col(r)) >= 0 ? 1 : -1;
    group[i] = static_cast<int>(r);
    G.col(r) += member_sign[i] * gh.col(i);
  }
  return m;
}

/// The general path's merged generators (G k × m).
MergedGenerators merge_parallel_generators(const Eigen::MatrixXd& gh, const Eigen::VectorXd& g_length, double scale,
                                           double tol) {
  MergedGenerators out;
  Eigen::MatrixXd reps;
  const Eigen::Index m = merge_parallel_generators(gh, g_length, scale, tol, out.G, reps, out.group, out.member_sign);
  out.G.conservativeResize(gh.rows(), m);
  return out;
}

/// The zonotope Σ_r [−1, 1] G_r (G k × m) in hull coordinates as its enumeration finds it: each
/// vertex once (keyed by its sign vector, bit r set for +), the facets, and the faces (3-D).
struct ZonotopeParts {
  explicit ZonotopeParts(const Eigen::MatrixXd& generators)
      : G(generators), k(G.rows()), m(G.cols()), table(m), key(table.words(), 0) {}

  /// The vertex t = base + Σ_{r ∈ members} ±G_r, the signs those of `key`, where `base` is the sum
  /// over the other generators (a facet's centre; zero when members are all); its index.
  int add_vertex(const double* base, const std::vector<int>& members) {
    bool inserted = false;
    const Eigen::Index index = table.insert(key.data(), inserted);
    if (inserted) {
      const std::size_t at = T.size();
      T.resize(at + static_cast<std::size_t>(k));
      double* t = T.data() + at;
      std::copy(base, base + k, t);
      for (const int r : members) {
        const double sign = get_bit(key.data(), r) ? 1.0 : -1.0;
        const double* column = G.col(r).data();
        for (Eigen::Index i = 0; i < k; ++i) t[i] += sign * column[i];
      }
    }
    return static_cast<int>(index);
  }
  /// The facet sign · nᵀ t <= offset.
  void add_facet(const Eigen::Ref<const Eigen::VectorXd>& n, double offset, double sign = 1.0) {
    for (Eigen::Index i = 0; i < k; ++i) Hrows.push_back(sign * n(i));
    offsets.push_back(offset);
  }
  /// key bit r = (side · p_r >= 0), without a branch per generator, a word at a time.
  void set_signs(const Eigen::VectorXd& p, int side) {
    const double* values = p.data();
    for (std::size_t w = 0; w < key.size(); ++w) {
      const Eigen::Index begin = 64 * static_cast<Eigen::Index>(w), end = std::min(m, begin + 64);
      std::uint64_t word = 0;
      for (Eigen::Index r = begin; r < end; ++r)
        word |= std::uint64_t{side * values[r] >= 0} << (r - begin);
      key[w] = word;
    }
  }

  const Eigen::MatrixXd& G;
  Eigen::Index k, m;
  BitKeyTable table;
  std::vector<std::uint64_t> key;
  std::vector<double> T;      // vertex coordinates t, k per vertex
  std::vector<double> Hrows;  // facet normals, k per facet
  std::vector<double> offsets;
  std::vector<int> faces;     // 3-D: triangles, 3 vertex indices each
};

/// k <= 2: the point, the interval (vertices [min max], facets [+1; −1]) or the polygon walked
/// counter-clockwise (in 3-D triangulated once, counter-clockwise about U.col(2)).
void enumerate_low_dimensional(ZonotopeParts& z, Eigen::Index dim) {
  const Eigen::Index k = z.k, m = z.m;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
  std::vector<int> all(static_cast<std::size_t>(m));
  std::iota(all.begin(), all.end(), 0);
  if (k == 0) {
    z.add_vertex(zero.data(), all);
    return;
  }
  if (k == 1) {
    for (int side : {-1, 1}) {
      for (Eigen::Index r = 0; r < m; ++r) set_bit(z.key.data(), r, side * z.G(0, r) >= 0);
      z.add_vertex(zero.data(), all);
      z.add_facet(Eigen::VectorXd::Constant(1, -side), z.G.row(0).cwiseAbs().sum());
    }
    return;
  }
  Walk w;
  walk_polygon(z.G, w);
  std::vector<int> boundary;
  for (Eigen::Index v = 0; v < 2 * m; ++v) {
    for (Eigen::Index t = 0; t < m; ++t) set_bit(z.key.data(), w.order[t], w.sign(v, t) > 0);
    boundary.push_back(z.add_vertex(zero.data(), all));
  }
  const std::vector<double>& T = z.T;
  for (Eigen::Index v = 0; v < 2 * m; ++v) {
    const Eigen::Vector2d a(T[2 * boundary[v]], T[2 * boundary[v] + 1]);
    const Eigen::Index nv = boundary[(v + 1) % (2 * m)];
    const Eigen::Vector2d e = Eigen::Vector2d(T[2 * nv], T[2 * nv + 1]) - a;
    const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
    z.add_facet(n, n.dot(a));
  }
  if (dim == 3)
    for (Eigen::Index v = 1; v + 1 < 2 * m; ++v)
      z.faces.insert(z.faces.end(), {boundary[0], boundary[v], boundary[v + 1]});
}

/// The scratch of one facet pair (reused: no allocation per facet).
struct FacetScratch {
  FacetScratch(Eigen::Index k, Eigen::Index m) : sigma(m), centre(k), mirrored(k), h(2, m) {}
  Eigen::VectorXd sigma, centre, mirrored;
  Eigen::Matrix2Xd h;
  Walk w;
  std::vector<int> polygon;
};

/// The facet pair ±n (p = Gᵀn, in_plane its generators) and their vertices. The +n facet is
/// centre + the zonotope of its in-plane generators, with centre = Σ_{r ∉ plane} sign(p_r) G_r;
/// the −n facet is its mirror image −t (every sign flipped).
void add_facet_pair(ZonotopeParts& z, FacetScratch& s, const Eigen::VectorXd& n,
                    const Eigen::VectorXd& p, const std::vector<int>& in_plane, double tol) {
  const Eigen::Index k = z.k;
  const double offset = p.cwiseAbs().sum();
  z.add_facet(n, offset);
  z.add_facet(n, offset, -1.0);
  for (Eigen::Index r = 0; r < z.m; ++r) s.sigma(r) = p(r) >= 0 ? 1.0 : -1.0;
  for (const int j : in_plane) s.sigma(j) = 0.0;
  s.centre.noalias() = z.G.lazyProduct(s.sigma);  // coefficient-wise: no GEMV set-up at k × m this small
  s.mirrored = -s.centre;
  const Eigen::Index q = static_cast<Eigen::Index>(in_plane.size());
  if (k == 3) {
    // the facet polygon, counter-clockwise seen from outside; mirrored, it is the −n facet's
    // polygon with the opposite orientation, so its fan is reversed
    const Eigen::Matrix<double, 3, 2> E = facet_basis_3d(n);
    for (Eigen::Index j = 0; j < q; ++j)
      s.h.col(j).noalias() = E.transpose() * z.G.col(in_plane[j]);
    walk_polygon(s.h.leftCols(q), s.w);
    for (int side : {1, -1}) {
      z.set_signs(p, side);
      s.polygon.clear();
      for (Eigen::Index v = 0; v < 2 * q; ++v) {
        for (Eigen::Index t = 0; t < q; ++t)
          set_bit(z.key.data(), in_plane[s.w.order[t]], side * s.w.sign(v, t) > 0);
        s.polygon.push_back(z.add_vertex(side > 0 ? s.centre.data() : s.mirrored.data(), in_plane));
      }
      for (std::size_t v = 1; v + 1 < s.polygon.size(); ++v) {
        z.faces.push_back(s.polygon[0]);
        z.faces.push_back(s.polygon[side > 0 ? v : v + 1]);
        z.faces.push_back(s.polygon[side > 0 ? v + 1 : v]);
      }
    }
    return;
  }
  const Eigen::MatrixXd basis = facet_basis(n);
  Eigen::MatrixXd sub(k - 1, q);
  for (Eigen::Index j = 0; j < q; ++j) sub.col(j) = basis.transpose() * z.G.col(in_plane[j]);
  // a parallelepiped facet: every sign combination is a vertex; otherwise the facet zonotope's
  // (a symmetric set: the same for both sides)
  const std::vector<std::vector<signed char>> signs =
      q == k - 1 ? std::vector<std::vector<signed char>>() : zonotope_sign_vectors(sub, tol);
  for (int side : {1, -1}) {
    z.set_signs(p, side);
    const double* base = side > 0 ? s.centre.data() : s.mirrored.data();
    if (q == k - 1) {
      for (std::int64_t mask = 0; mask < (std::int64_t{1} << q); ++mask) {
        for (Eigen::Index j = 0; j < q; ++j) set_bit(z.key.data(), in_plane[j], (mask >> j) & 1);
        z.add_vertex(base, in_plane);
      }
    } else {
      for (const auto& sv : signs) {
        for (Eigen::Index j = 0; j < q; ++j) set_bit(z.key.data(), in_plane[j], sv[j] > 0);
        z.add_vertex(base, in_plane);
      }
    }
  }
}

/// C(m, k−1) facet candidates of m generator directions in k dimensions. @throws InvalidArgument
/// naming 'B' above options.max_facet_candidates.
std::int64_t checked_facet_candidates(Eigen::Index m, Eigen::Index k, const HpsmOptions& options) {
  const std::int64_t candidates = binomial(m, k - 1);
  if (candidates > options.max_facet_candidates) {
    std::ostringstream s;
    s << "has " << m << " distinct generator directions in " << k << " dimensions, giving C(" << m
      << ", " << k - 1 << ") = " << candidates << " facet candidates, more than "
      << "options.max_facet_candidates = " << options.max_facet_candidates
      << " (raise the limit, or use an approximation such as ICHM)";
    checks::fail(kWhere, "B", s.str());
  }
  return candidates;
}

/// k >= 3: every facet pair of the zonotope, after the candidate count is checked.
void enumerate_by_facets(ZonotopeParts& z, const HpsmOptions& options, HpsmReport& report) {
  const Eigen::Index k = z.k, m = z.m;
  const std::int64_t candidates = checked_facet_candidates(m, k, options);
  report.facet_candidates = candidates;
  const std::size_t facets = static_cast<std::size_t>(std::min<std::int64_t>(candidates, 1 << 20)) * 2;
  z.T.reserve(facets * k);
  z.Hrows.reserve(facets * k);
  z.offsets.reserve(facets);
  if (k == 3) z.faces.reserve(facets * 2 * 3);  // parallelogram facets: two triangles each
  FacetScratch scratch(k, m);
  for_each_facet(z.G, options.tolerance,
                 [&](const Eigen::VectorXd& n, const Eigen::VectorXd& p,
                     const std::vector<int>& in_plane) {
                   add_facet_pair(z, scratch, n, p, in_plane, options.tolerance);
                 });
}

/// The zonotope c + U_k (parts) of ℝ^dim (U's first k columns the hull, the rest its complement).
Polytope to_ambient(const ZonotopeParts& z, const HullBasis& basis, const Eigen::VectorXd& c) {
  const Eigen::Index dim = c.size(), k = basis.k;
  const Eigen::MatrixXd& U = basis.U;
  const bool full = k == dim;
  const Eigen::Index nv = z.table.size();
  const Eigen::Map<const Eigen::MatrixXd> Th(z.T.data(), k, nv);
  Eigen::MatrixXd V(dim, nv);
  const Eigen::Index nf = static_cast<Eigen::Index>(z.offsets.size());
  const Eigen::Index complement = dim - k;
  Eigen::MatrixXd H(nf + 2 * complement, dim);
  Eigen::VectorXd d(nf + 2 * complement);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Hh(
      z.Hrows.data(), nf, k);
  if (full) {
    V = Th.colwise() + c;
    H.topRows(nf) = Hh;
  } else {
    V = (U.leftCols(k) * Th).colwise() + c;
    H.topRows(nf) = Hh * U.leftCols(k).transpose();
    for (Eigen::Index j = 0; j < complement; ++j) {
      H.row(nf + 2 * j) = U.col(k + j).transpose();
      H.row(nf + 2 * j + 1) = -U.col(k + j).transpose();
    }
  }
  d.head(nf) = Eigen::Map<const Eigen::VectorXd>(z.offsets.data(), nf) + H.topRows(nf) * c;
  for (Eigen::Index j = 0; j < complement; ++j) {
    d(nf + 2 * j) = U.col(k + j).dot(c);
    d(nf + 2 * j + 1) = -U.col(k + j).dot(c);
  }
  Eigen::MatrixXi F(static_cast<Eigen::Index>(z.faces.size()) / 3, 3);
  for (Eigen::Index t = 0; t < F.rows(); ++t)
    for (int j = 0; j < 3; ++j) F(t, j) = z.faces[3 * t + j];
  if (full)
    return detail::full_dimensional_polytope(std::move(V), std::move(H), std::move(d), std::move(F));
  return Polytope::from_vertices_and_halfspaces(V, H, d, F);
}

/// The box corner y (L × n, into Y) of each vertex: y_i = y_max_i where the sign of generator
/// group[i] agrees with member i's, y_min_i otherwise, mid_i for a zero generator (either bit); no
/// branch per entry. choice and bit are scratch.
void box_corners(const BitKeyTable& table, const std::vector<int>& group, const std::vector<int>& member_sign,
                 const Eigen::Ref<const Eigen::VectorXd>& y_min, const Eigen::Ref<const Eigen::VectorXd>& y_max,
                 Eigen::Matrix2Xd& choice, std::vector<Eigen::Index>& bit, Eigen::MatrixXd& Y) {
  const Eigen::Index L = y_min.size();
  choice.resize(2, L);
  bit.assign(static_cast<std::size_t>(L), 0);
  for (Eigen::Index i = 0; i < L; ++i) {
    if (group[i] < 0) {
      choice.col(i).setConstant(0.5 * (y_min(i) + y_max(i)));
    } else {
      bit[i] = group[i];
      choice.col(i) = member_sign[i] > 0 ? Eigen::Vector2d(y_min(i), y_max(i))
                                         : Eigen::Vector2d(y_max(i), y_min(i));
    }
  }
  const Eigen::Index nv = table.size();
  Y.resize(L, nv);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const std::uint64_t* s = table.key(v);
    double* y = Y.col(v).data();
    for (Eigen::Index i = 0; i < L; ++i) y[i] = choice(get_bit(s, bit[i]) ? 1 : 0, i);
  }
}

/// Any dimension and rank: the zonotope through its hull basis and the enumerations above.
ZonotopeResult hpsm_general(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& y_min,
                            const Eigen::Ref<const Eigen::VectorXd>& y_max, const HpsmOptions& options) {
  const double tol = options.tolerance;
  const Eigen::VectorXd mid = 0.5 * (y_min + y_max);
  const Eigen::VectorXd half = 0.5 * (y_max - y_min);
  // The centre and generators are formed from the full y (not from B·y_mid) so that huge limits
  // with tiny ranges keep their accuracy.
  const Eigen::VectorXd c = B * mid;
  const Eigen::MatrixXd g = B * half.asDiagonal();
  const Eigen::VectorXd g_length = g.colwise().norm();
  const double scale = g_length.maxCoeff();

  ZonotopeResult result;
  const HullBasis basis = hull_basis(g, scale, tol);
  const Eigen::Index k = basis.k;
  result.report.rank = k;
  const Eigen::MatrixXd gh =
      k == B.rows() ? g : Eigen::MatrixXd(basis.U.leftCols(k).transpose() * g);
  const MergedGenerators merged = merge_parallel_generators(gh, g_length, scale, tol);
  result.report.generators = merged.G.cols();

  ZonotopeParts parts(merged.G);
  if (k <= 2)
    enumerate_low_dimensional(parts, B.rows());
  else
    enumerate_by_facets(parts, options, result.report);
  result.polytope = to_ambient(parts, basis, c);
  Eigen::Matrix2Xd choice;
  std::vector<Eigen::Index> bit;
  box_corners(parts.table, merged.group, merged.member_sign, y_min, y_max, choice, bit, result.inputs);
  return result;
}

}  // namespace

/// The 3-D full-rank path's memory: generators, merged directions, the vertex table and the lists
/// the facets and vertices are collected in (all reused: cleared, never shrunk).
struct HpsmWorkspace::Data {
  Eigen::Matrix3Xd g, G, reps;  // generators; merged directions (first m columns); their unit directions
  Eigen::VectorXd length, G_length, p;
  std::vector<int> group, member_sign, in_plane, polygon, faces;
  std::vector<double> T, Hrows, offsets;  // vertices, 3 per vertex; facet normals, 3 per facet; offsets
  std::vector<std::uint64_t> key;
  BitKeyTable table{64, 32};
  Eigen::Matrix2Xd h, choice;
  Walk walk;
  std::vector<Eigen::Index> bit;
};

HpsmWorkspace::HpsmWorkspace() : data_(std::make_unique<Data>()) {}
HpsmWorkspace::~HpsmWorkspace() = default;
HpsmWorkspace::HpsmWorkspace(HpsmWorkspace&&) noexcept = default;
HpsmWorkspace& HpsmWorkspace::operator=(HpsmWorkspace&&) noexcept = default;

namespace {

/// The vertex base + Σ_{r ∈ members} ±G_r (signs from w.key) of the 3-D path; its index.
int add_vertex_3d(HpsmWorkspace::Data& w, const Eigen::Vector3d& base, const std::vector<int>& members) {
  bool inserted = false;
  const Eigen::Index index = w.table.insert(w.key.data(), inserted);
  if (inserted) {
    Eigen::Vector3d t = base;
    for (const int r : members) t += (get_bit(w.key.data(), r) ? 1.0 : -1.0) * w.G.col(r);
    w.T.insert(w.T.end(), t.data(), t.data() + 3);
  }
  return static_cast<int>(index);
}

/// key bit r = (side · p_r >= 0) for the m generators.
void set_signs_3d(HpsmWorkspace::Data& w, Eigen::Index m, int side) {
  for (std::size_t word = 0; word < w.key.size(); ++word) {
    const Eigen::Index begin = 64 * static_cast<Eigen::Index>(word), end = std::min(m, begin + 64);
    std::uint64_t bits = 0;
    for (Eigen::Index r = begin; r < end; ++r) bits |= std::uint64_t{side * w.p(r) >= 0} << (r - begin);
    w.key[word] = bits;
  }
}

/// dim = 3: the zonotope computed directly in ℝ³ when its generators clearly span it (else false,
/// nothing written): the same generators, merging, facets (from the pairs of merged directions: a
/// facet from the first two generators in its plane, as for_each_facet) and vertices (each facet
/// polygon walked as add_facet_pair does) as the general path, in fixed-size arithmetic and the
/// workspace's memory, written into `result`.
bool hpsm_3d(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& y_min,
             const Eigen::Ref<const Eigen::VectorXd>& y_max, const HpsmOptions& options, HpsmWorkspace::Data& w,
             ZonotopeResult& result) {
  const Eigen::Index L = B.cols();
  const double tol = options.tolerance;
  w.g.resize(3, L);
  w.length.resize(L);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < L; ++i) {
    c += B.col(i) * (0.5 * (y_min(i) + y_max(i)));
    w.g.col(i) = B.col(i) * (0.5 * (y_max(i) - y_min(i)));
    w.length(i) = w.g.col(i).norm();
  }
  const double scale = w.length.maxCoeff();
  if (!(scale > 0)) return false;
  // clearly of full rank (hull_basis's closed-form test), else the general path decides the rank
  Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < L; ++i) {
    const Eigen::Vector3d u = w.g.col(i) / scale;
    gram.noalias() += u * u.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(gram, Eigen::EigenvaluesOnly);
  if (!(eigen.eigenvalues()(0) > 1e-4 * eigen.eigenvalues()(2))) return false;

  const Eigen::Index m = merge_parallel_generators(w.g, w.length, scale, tol, w.G, w.reps, w.group, w.member_sign);
  result.report.rank = 3;
  result.report.generators = m;
  result.report.facet_candidates = checked_facet_candidates(m, 3, options);

  w.G_length.resize(m);
  for (Eigen::Index r = 0; r < m; ++r) w.G_length(r) = w.G.col(r).norm();
  w.p.resize(m);
  w.key.assign(static_cast<std::size_t>((m + 63) / 64), 0);
  w.table.reset(m, m * (m - 1) + 2);  // at most 2 Σ_{j<3} C(m−1, j) vertices
  w.T.clear();
  w.Hrows.clear();
  w.offsets.clear();
  w.faces.clear();
  w.h.resize(2, m);
  for (Eigen::Index a = 0; a < m; ++a)
    for (Eigen::Index b = a + 1; b < m; ++b) {
      Eigen::Vector3d n = w.G.col(a).cross(w.G.col(b));
      const double norm = n.norm();
      if (!(norm > tol * w.G_length(a) * w.G_length(b))) continue;
      n /= norm;
      w.in_plane.clear();
      for (Eigen::Index r = 0; r < m; ++r) {
        w.p(r) = w.G.col(r).dot(n);
        if (std::abs(w.p(r)) <= tol * w.G_length(r)) w.in_plane.push_back(static_cast<int>(r));
      }
      if (w.in_plane.size() < 2 || w.in_plane[0] != a || w.in_plane[1] != b) continue;  // found from its first pair
      // the facet pair ±n: the +n facet is centre + the zonotope of its in-plane generators, the −n
      // facet its mirror image
      const double offset = w.p.cwiseAbs().sum();
      for (const double side : {1.0, -1.0}) {
        w.Hrows.insert(w.Hrows.end(), {side * n(0), side * n(1), side * n(2)});
        w.offsets.push_back(offset);
      }
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // Σ_{r ∉ plane} sign(p_r) G_r
      for (Eigen::Index r = 0, next = 0; r < m; ++r) {
        if (next < static_cast<Eigen::Index>(w.in_plane.size()) && w.in_plane[next] == r) {
          ++next;
          continue;
        }
        centre += (w.p(r) >= 0 ? 1.0 : -1.0) * w.G.col(r);
      }
      const Eigen::Index q = static_cast<Eigen::Index>(w.in_plane.size());
      const Eigen::Matrix<double, 3, 2> E = facet_basis_3d(n);
      for (Eigen::Index j = 0; j < q; ++j) w.h.col(j).noalias() = E.transpose() * w.G.col(w.in_plane[j]);
      walk_polygon(w.h.leftCols(q), w.walk);
      for (int side : {1, -1}) {
        set_signs_3d(w, m, side);
        w.polygon.clear();
        for (Eigen::Index v = 0; v < 2 * q; ++v) {
          for (Eigen::Index t = 0; t < q; ++t)
            set_bit(w.key.data(), w.in_plane[w.walk.order[t]], side * w.walk.sign(v, t) > 0);
          w.polygon.push_back(add_vertex_3d(w, side > 0 ? centre : Eigen::Vector3d(-centre), w.in_plane));
        }
        // mirrored, the polygon has the opposite orientation: its fan is reversed
        for (std::size_t v = 1; v + 1 < w.polygon.size(); ++v)
          w.faces.insert(w.faces.end(), {w.polygon[0], w.polygon[side > 0 ? v : v + 1], w.polygon[side > 0 ? v + 1 : v]});
      }
    }

  const Eigen::Index nv = w.table.size(), nf = static_cast<Eigen::Index>(w.offsets.size());
  PolytopeAccess::rewrite_full_dimensional(result.polytope, [&](Eigen::MatrixXd& V, Eigen::MatrixXd& H,
                                                                Eigen::VectorXd& d, Eigen::MatrixXi& F) {
    V.resize(3, nv);
    V = Eigen::Map<const Eigen::Matrix3Xd>(w.T.data(), 3, nv).colwise() + c;
    H.resize(nf, 3);
    H = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(w.Hrows.data(), nf, 3);
    d.resize(nf);
    for (Eigen::Index f = 0; f < nf; ++f) d(f) = w.offsets[f] + H.row(f).dot(c);
    F.resize(static_cast<Eigen::Index>(w.faces.size()) / 3, 3);
    for (Eigen::Index t = 0; t < F.rows(); ++t)
      for (int j = 0; j < 3; ++j) F(t, j) = w.faces[3 * t + j];
  });
  box_corners(w.table, w.group, w.member_sign, y_min, y_max, w.choice, w.bit, result.inputs);
  return true;
}

}  // namespace

void hpsm(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& y_min,
          const Eigen::Ref<const Eigen::VectorXd>& y_max, const HpsmOptions& options,
          HpsmWorkspace& workspace, ZonotopeResult& result) {
  check_matrix_and_limits(kWhere, "B", B, "y_min", y_min, "y_max", y_max, B.cols(),
                          "(the columns of B)", options.tolerance);
  // {B y} = s_B s_y {(B / s_B)(y / s_y)}: far from 1, computed at unit scale (exact powers of two)
  const double s_B = unit_power_of_two(B.cwiseAbs().maxCoeff());
  const double s_y = unit_power_of_two(std::max(y_min.cwiseAbs().maxCoeff(), y_max.cwiseAbs().maxCoeff()));
  if (s_B != 1 || s_y != 1) {
    hpsm(B / s_B, y_min / s_y, y_max / s_y, options, workspace, result);
    result.polytope = scaled(result.polytope, s_B * s_y);
    result.inputs *= s_y;
    return;
  }
  if (B.rows() == 3 && hpsm_3d(B, y_min, y_max, options, workspace.data(), result)) return;
  result = hpsm_general(B, y_min, y_max, options);
}

ZonotopeResult hpsm(const Eigen::Ref<const Eigen::MatrixXd>& B,
                    const Eigen::Ref<const Eigen::VectorXd>& y_min,
                    const Eigen::Ref<const Eigen::VectorXd>& y_max, const HpsmOptions& options) {
  HpsmWorkspace workspace;
  ZonotopeResult result;
  hpsm(B, y_min, y_max, options, workspace, result);
  return result;
}

}  // namespace capkit
