#include "capkit/capacity/algorithms/hpsm.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "geometry/polytope_internal.hpp"
#include "algorithms/zonotope.hpp"

namespace capkit {

namespace {
using namespace detail;
constexpr const char* kWhere = "hpsm";

}  // namespace

ZonotopeResult hpsm(const Eigen::Ref<const Eigen::MatrixXd>& B,
                    const Eigen::Ref<const Eigen::VectorXd>& y_min,
                    const Eigen::Ref<const Eigen::VectorXd>& y_max, const HpsmOptions& options) {
  const Eigen::Index dim = B.rows();
  const Eigen::Index L = B.cols();
  if (dim < 1 || L < 1) {
    std::ostringstream s;
    s << "is " << dim << "x" << L << ", expected at least one row and one column";
    checks::fail(kWhere, "B", s.str());
  }
  checks::finite(kWhere, "B", B);
  checks::size(kWhere, "y_min", y_min, L, "(the columns of B)");
  checks::size(kWhere, "y_max", y_max, L, "(the columns of B)");
  checks::bounds(kWhere, "y_min", y_min, "y_max", y_max);
  if (!(options.tolerance > 0 && options.tolerance < 1e-2))
    checks::fail(kWhere, "options.tolerance", "is " + std::to_string(options.tolerance) +
                                                  ", expected a number in (0, 1e-2)");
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
  result.inputs.resize(L, 0);

  // --- rank and hull basis -----------------------------------------------------------------------
  Eigen::Index k = 0;
  // dim × dim: the first k columns span the hull, the rest its complement
  Eigen::MatrixXd U = Eigen::MatrixXd::Identity(dim, dim);
  if (scale > 0) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(g / scale, Eigen::ComputeFullU);
    const Eigen::VectorXd& sv = svd.singularValues();
    while (k < sv.size() && sv(k) > tol * std::max(1.0, sv(0))) ++k;
    if (k < dim) {
      U = svd.matrixU();
      if (dim == 3 && k == 2)
        U.col(2) = Eigen::Vector3d(U.col(0)).cross(Eigen::Vector3d(U.col(1)));  // faces orient along +U.col(2)
    }
  }
  result.report.rank = k;
  const bool full = k == dim;
  const Eigen::MatrixXd gh = full ? g : Eigen::MatrixXd(U.leftCols(k).transpose() * g);

  // --- merge parallel generators, drop zero ones --------------------------------------------------
  std::vector<int> group(L, -1);
  std::vector<int> member_sign(L, 1);
  std::vector<Eigen::VectorXd> reps;  // unit directions
  std::vector<Eigen::VectorXd> merged;
  for (Eigen::Index i = 0; i < L && k > 0; ++i) {
    if (g_length(i) <= tol * scale) continue;
    const Eigen::VectorXd u = gh.col(i) / gh.col(i).norm();
    std::size_t r = 0;
    for (; r < reps.size(); ++r) {
      const double dot = u.dot(reps[r]);
      if ((u - dot * reps[r]).norm() <= tol) break;
    }
    if (r == reps.size()) {
      reps.push_back(u);
      merged.push_back(Eigen::VectorXd::Zero(k));
    }
    member_sign[i] = u.dot(reps[r]) >= 0 ? 1 : -1;
    group[i] = static_cast<int>(r);
    merged[r] += member_sign[i] * gh.col(i);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(merged.size());
  Eigen::MatrixXd G(k, m);
  for (Eigen::Index r = 0; r < m; ++r) G.col(r) = merged[r];
  result.report.generators = m;

  // --- facets and vertices in hull coordinates ---------------------------------------------------
  BitKeyTable table(m);
  std::vector<double> T;      // vertex coordinates t, k per vertex
  std::vector<double> Hrows;  // facet normals, k per facet
  std::vector<double> offsets;
  std::vector<int> faces;
  std::vector<int> boundary;
  std::vector<std::uint64_t> key(table.words(), 0);
  // The vertex t = base + Σ_{r ∈ members} ±G_r, the signs those of `key` (bit r set: +), where
  // `base` is the sum over the other generators (a facet's centre; zero when members are all).
  auto add_vertex = [&](const double* base, const std::vector<int>& members) {
    bool inserted = false;
    const Eigen::Index index = table.insert(key.data(), inserted);
    if (inserted) {
      const std::size_t at = T.size();
      T.insert(T.end(), base, base + k);
      double* t = T.data() + at;
      for (const int r : members) {
        const double sign = get_bit(key.data(), r) ? 1.0 : -1.0;
        const double* column = G.col(r).data();
        for (Eigen::Index i = 0; i < k; ++i) t[i] += sign * column[i];
      }
    }
    return static_cast<int>(index);
  };
  auto add_facet = [&](const Eigen::VectorXd& n, double offset) {
    Hrows.insert(Hrows.end(), n.data(), n.data() + k);
    offsets.push_back(offset);
  };

  if (k <= 2) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
    std::vector<int> all(static_cast<std::size_t>(m));
    std::iota(all.begin(), all.end(), 0);
    if (k == 0) {
      add_vertex(zero.data(), all);
    } else if (k == 1) {  // vertices [min max], facets [+1; -1] (the interval convention)
      for (int side : {-1, 1}) {
        for (Eigen::Index r = 0; r < m; ++r) set_bit(key.data(), r, side * G(0, r) >= 0);
        add_vertex(zero.data(), all);
        add_facet(Eigen::VectorXd::Constant(1, -side), G.row(0).cwiseAbs().sum());
      }
    } else {
      Walk w;
      walk_polygon(G, w);
      const Eigen::Index q = m;
      for (Eigen::Index v = 0; v < 2 * q; ++v) {
        for (Eigen::Index t = 0; t < q; ++t) set_bit(key.data(), w.order[t], w.sign(v, t) > 0);
        boundary.push_back(add_vertex(zero.data(), all));
      }
      for (Eigen::Index v = 0; v < 2 * q; ++v) {
        const Eigen::Vector2d a(T[2 * boundary[v]], T[2 * boundary[v] + 1]);
        const Eigen::Index nv = boundary[(v + 1) % (2 * q)];
        const Eigen::Vector2d e = Eigen::Vector2d(T[2 * nv], T[2 * nv + 1]) - a;
        const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
        add_facet(n, n.dot(a));
      }
      if (dim == 3)  // the flat polygon, triangulated once (counter-clockwise about U.col(2))
        for (Eigen::Index v = 1; v + 1 < 2 * q; ++v)
          faces.insert(faces.end(), {boundary[0], boundary[v], boundary[v + 1]});
    }
  } else {
    const std::int64_t candidates = binomial(m, k - 1);
    result.report.facet_candidates = candidates;
    if (candidates > options.max_facet_candidates) {
      std::ostringstream s;
      s << "has " << m << " distinct generator directions in " << k << " dimensions, giving C(" << m
        << ", " << k - 1 << ") = " << candidates << " facet candidates, more than "
        << "options.max_facet_candidates = " << options.max_facet_candidates
        << " (raise the limit, or use an approximation such as ICHM)";
      checks::fail(kWhere, "B", s.str());
    }
    T.reserve(static_cast<std::size_t>(std::min<std::int64_t>(candidates, 1 << 20)) * 2 * k);
    // key bit r = (side · p_r >= 0), without a branch per generator, a word at a time
    auto set_signs = [&](const Eigen::VectorXd& p, int side) {
      const double* values = p.data();
      for (std::size_t w = 0; w < key.size(); ++w) {
        const Eigen::Index begin = 64 * static_cast<Eigen::Index>(w), end = std::min(m, begin + 64);
        std::uint64_t word = 0;
        for (Eigen::Index r = begin; r < end; ++r)
          word |= std::uint64_t{side * values[r] >= 0} << (r - begin);
        key[w] = word;
      }
    };
    // Reused per facet. The +n facet is centre + the zonotope of its in-plane generators, with
    // centre = Σ_{r ∉ plane} sign(p_r) G_r; the −n facet is its mirror image −t (every sign flipped).
    Eigen::VectorXd sigma(m), centre(k), mirrored(k);
    Eigen::Matrix2Xd h(2, m);
    Walk w;
    std::vector<int> polygon;
    for_each_facet(G, tol, [&](const Eigen::VectorXd& n, const Eigen::VectorXd& p,
                               const std::vector<int>& in_plane) {
      const double offset = p.cwiseAbs().sum();
      add_facet(n, offset);
      add_facet(-n, offset);
      for (Eigen::Index r = 0; r < m; ++r) sigma(r) = p(r) >= 0 ? 1.0 : -1.0;
      for (const int j : in_plane) sigma(j) = 0.0;
      centre.noalias() = G * sigma;
      mirrored = -centre;
      const Eigen::Index q = static_cast<Eigen::Index>(in_plane.size());
      if (k == 3) {
        // the facet polygon, counter-clockwise seen from outside; mirrored, it is the −n facet's
        // polygon with the opposite orientation, so its fan is reversed
        const Eigen::Matrix<double, 3, 2> E = facet_basis_3d(n);
        for (Eigen::Index j = 0; j < q; ++j) h.col(j).noalias() = E.transpose() * G.col(in_plane[j]);
        walk_polygon(h.leftCols(q), w);
        for (int side : {1, -1}) {
          set_signs(p, side);
          polygon.clear();
          for (Eigen::Index v = 0; v < 2 * q; ++v) {
            for (Eigen::Index t = 0; t < q; ++t)
              set_bit(key.data(), in_plane[w.order[t]], side * w.sign(v, t) > 0);
            polygon.push_back(add_vertex(side > 0 ? centre.data() : mirrored.data(), in_plane));
          }
          for (std::size_t v = 1; v + 1 < polygon.size(); ++v)
            faces.insert(faces.end(), {polygon[0], polygon[side > 0 ? v : v + 1],
                                       polygon[side > 0 ? v + 1 : v]});
        }
        return;
      }
      const Eigen::MatrixXd basis = facet_basis(n);
      Eigen::MatrixXd sub(k - 1, q);
      for (Eigen::Index j = 0; j < q; ++j) sub.col(j) = basis.transpose() * G.col(in_plane[j]);
      // a parallelepiped facet: every sign combination is a vertex; otherwise the facet zonotope's
      // (a symmetric set: the same for both sides)
      const std::vector<std::vector<signed char>> signs =
          q == k - 1 ? std::vector<std::vector<signed char>>() : zonotope_sign_vectors(sub, tol);
      for (int side : {1, -1}) {
        set_signs(p, side);
        const double* base = side > 0 ? centre.data() : mirrored.data();
        if (q == k - 1) {
          for (std::int64_t mask = 0; mask < (std::int64_t{1} << q); ++mask) {
            for (Eigen::Index j = 0; j < q; ++j) set_bit(key.data(), in_plane[j], (mask >> j) & 1);
            add_vertex(base, in_plane);
          }
        } else {
          for (const auto& sv : signs) {
            for (Eigen::Index j = 0; j < q; ++j) set_bit(key.data(), in_plane[j], sv[j] > 0);
            add_vertex(base, in_plane);
          }
        }
      }
    });
  }

  // --- back to the ambient space -----------------------------------------------------------------
  const Eigen::Index nv = table.size();
  const Eigen::Map<const Eigen::MatrixXd> Th(T.data(), k, nv);
  Eigen::MatrixXd V(dim, nv);
  const Eigen::Index nf = static_cast<Eigen::Index>(offsets.size());
  const Eigen::Index complement = dim - k;
  Eigen::MatrixXd H(nf + 2 * complement, dim);
  Eigen::VectorXd d(nf + 2 * complement);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Hh(
      Hrows.data(), nf, k);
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
  d.head(nf) = Eigen::Map<const Eigen::VectorXd>(offsets.data(), nf) + H.topRows(nf) * c;
  for (Eigen::Index j = 0; j < complement; ++j) {
    d(nf + 2 * j) = U.col(k + j).dot(c);
    d(nf + 2 * j + 1) = -U.col(k + j).dot(c);
  }
  Eigen::MatrixXi F(static_cast<Eigen::Index>(faces.size()) / 3, 3);
  for (Eigen::Index t = 0; t < F.rows(); ++t)
    for (int j = 0; j < 3; ++j) F(t, j) = faces[3 * t + j];
  result.polytope =
      full ? detail::full_dimensional_polytope(std::move(V), std::move(H), std::move(d), std::move(F))
           : Polytope::from_vertices_and_halfspaces(V, H, d, F);

  // --- the box corner of each vertex ---------------------------------------------------------------
  // y_i = choice(bit of generator group[i], i): y_max_i where the group's sign agrees with member i's,
  // y_min_i otherwise, mid_i for a zero generator (either bit); no branch per entry
  Eigen::Matrix2Xd choice(2, L);
  std::vector<Eigen::Index> bit(static_cast<std::size_t>(L), 0);
  for (Eigen::Index i = 0; i < L; ++i) {
    if (group[i] < 0) {
      choice.col(i).setConstant(mid(i));
    } else {
      bit[i] = group[i];
      choice.col(i) = member_sign[i] > 0 ? Eigen::Vector2d(y_min(i), y_max(i)) : Eigen::Vector2d(y_max(i), y_min(i));
    }
  }
  result.inputs.resize(L, nv);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const std::uint64_t* s = table.key(v);
    double* y = result.inputs.col(v).data();
    for (Eigen::Index i = 0; i < L; ++i) y[i] = choice(get_bit(s, bit[i]) ? 1 : 0, i);
  }
  return result;
}

}  // namespace capkit
