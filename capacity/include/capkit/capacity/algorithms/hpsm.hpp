#pragma once
/// @file
/// HPSM — the hyperplane shifting method (Gouttefarde & Krut, "Characterization of parallel
/// manipulator available wrench set facets", ARK 2010) for the zonotope
///
///     Z = { B y | y_min <= y <= y_max } ⊂ R^dim,   B dim × L,  y_min, y_max ∈ R^L,
///
/// computed exactly in both forms (vertices and facets) without a generic hull computation.
///
/// With centre c = B (y_min + y_max)/2 and generators g_i = B_i (y_max_i − y_min_i)/2,
/// Z = c + Σ_i [−1, 1] g_i. Every facet normal n is orthogonal to dim−1 linearly independent
/// generators; its offset is the support h_Z(n) = nᵀc + Σ_i |nᵀg_i|. Vertices are c + Σ_i s_i g_i for
/// the sign vectors s that some direction u selects (s_i = sign(uᵀg_i)); every vertex is a vertex of
/// a facet, whose own vertices come from the sign pattern of the generators in it, so no H→V pass is
/// needed (in 3-D a facet is a polygon walked in angular order; for dim >= 4 the facet's vertices
/// are found recursively).
///
/// Degenerate input:
///  - zero generators (a zero column of B, or y_min_i = y_max_i) only move the centre;
///  - parallel generators are merged (a zonotope only depends on the sum of their lengths);
///  - several generators in one facet hyperplane give one facet (the facet is found from the
///    lexicographically first independent subset of its generators, so no normal comparison or
///    hashing of normals is needed: duplicates are never produced);
///  - rank(B) = k < dim (e.g. a rank-2 Jacobian in a 3-D velocity polytope): the result is the
///    k-dimensional zonotope in its affine hull, represented as Polytope documents (in-hull facets,
///    then ± rows of the hull's normals; a flat polygon in 3-D is triangulated once);
///  - all generators zero: the point {c}.
/// In 3-D at full rank (the usual task-space set) the facets are enumerated from the generator pairs
/// directly (normals by cross products, each facet polygon's vertices from its sign vectors).
/// Cost: C(G, k−1) facet candidates for G distinct generator directions, each O(G·k); the result has
/// at most 2·C(G, k−1) facets and 2·Σ_{j<k} C(G−1, j) vertices.

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "capkit/capacity/polytope_result.hpp"

namespace capkit {

// This header and vepoli2.hpp share their shape (options, report, one function returning a
// PolytopeResult) by the house convention for algorithms, not by copied logic.
struct HpsmOptions {
  /// Relative tolerance for rank, zero generators, parallel generators and generators lying in a
  /// facet hyperplane (angles and lengths relative to the largest generator): scale invariant.
  double tolerance = 1e-10;
  /// Refuse (InvalidArgument, with the count) when the number of facet candidates C(G, k−1)
  /// exceeds this: the result would have up to twice as many facets.
  std::int64_t max_facet_candidates = 5'000'000;
};

/// What the computation did.
struct HpsmReport {
  Eigen::Index rank = 0;                ///< dimension k of the zonotope (of its affine hull)
  Eigen::Index generators = 0;          ///< distinct non-zero generator directions G after merging
  std::int64_t facet_candidates = 0;    ///< (k−1)-subsets examined, C(G, k−1)
};

/// A zonotope with the inputs y that produce each of its vertices: `inputs` is L × n, a box corner
/// y (y_i ∈ {y_min_i, y_max_i}; the midpoint for a generator that is zero) with B y = vertex j, for
/// each vertex j (column j of polytope.vertices()).
using ZonotopeResult = PolytopeResult<Eigen::MatrixXd, HpsmReport>;

/// The zonotope { B y | y_min <= y <= y_max } by the hyperplane shifting method.
/// @param B      dim × L, dim >= 1, L >= 1
/// @param y_min  L, y_min <= y_max entrywise (never swapped)
/// @param y_max  L
/// @throws InvalidArgument naming 'B', 'y_min' or 'y_max' on bad shapes, non-finite entries,
///         y_min > y_max, or when the facet candidates exceed options.max_facet_candidates (the
///         message gives the count).
[[nodiscard]] ZonotopeResult hpsm(const Eigen::Ref<const Eigen::MatrixXd>& B,
                                  const Eigen::Ref<const Eigen::VectorXd>& y_min,
                                  const Eigen::Ref<const Eigen::VectorXd>& y_max,
                                  const HpsmOptions& options = {});

}  // namespace capkit

namespace capkit {

/// Scratch memory of hpsm() reused from call to call (generators, the vertex table, the facet
/// lists): one per thread, like multibody::Workspace. With it and a previous result to overwrite, a
/// 3-D full-rank call allocates nothing once it has seen its sizes (the same vertex and facet counts
/// as a previous call reuse the result's matrices).
class HpsmWorkspace {
 public:
  HpsmWorkspace();
  ~HpsmWorkspace();
  HpsmWorkspace(HpsmWorkspace&&) noexcept;
  HpsmWorkspace& operator=(HpsmWorkspace&&) noexcept;
  HpsmWorkspace(const HpsmWorkspace&) = delete;
  HpsmWorkspace& operator=(const HpsmWorkspace&) = delete;

  struct Data;  // defined in the library's sources
  [[nodiscard]] Data& data() { return *data_; }

 private:
  std::unique_ptr<Data> data_;
};

/// hpsm() written into `result` (its previous polytope's and inputs' storage reused), with the
/// scratch of `workspace`: the same set, vertex for vertex, as the function above.
/// @throws as hpsm(); `result` is then unspecified.
void hpsm(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& y_min,
          const Eigen::Ref<const Eigen::VectorXd>& y_max, const HpsmOptions& options,
          HpsmWorkspace& workspace, ZonotopeResult& result);

}  // namespace capkit
