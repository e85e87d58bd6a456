#pragma once
/// @file
/// VEPOLI² — vertex enumeration of the polytope
///
///     X = { x ∈ R^m | A x = b, b_min <= b <= b_max } = { x | b_min <= A x <= b_max },
///     A n × m (n >= m, rank m), b_min, b_max ∈ R^n,
///
/// the robot force polytope's set (A = Jᵀ, b the joint torques), with the b = A x at each vertex
/// (Skuric, Padois, Daney, "On-line force capability evaluation based on efficient polytope vertex
/// search", ICRA 2021). As in the paper, a vertex of X is where the m-dimensional affine image
/// {A x} meets an (n−m)-face of the box [b_min, b_max], i.e. where m linearly independent limits are
/// active: every m-subset of rows and every choice of lower/upper limit for it is solved (an m × m
/// factorisation per subset) and kept when the other limits hold. The half-space form is the box
/// rows themselves, kept when they support a facet (redundant limits are dropped, coincident ones
/// merged); in 3-D each facet's vertices are ordered into triangles.
///
/// Degenerate input:
///  - rank(A) < m: X is unbounded when not empty (the null space of A needs no b): UnboundedSet;
///  - X empty (e.g. limits that a bias has shifted so that no x fits): EmptySet;
///  - a zero row of A: its limit must contain 0 (else EmptySet) and is otherwise dropped;
///  - zero-width limits (b_min_i = b_max_i) give a lower-dimensional X, represented in its affine
///    hull as Polytope documents.
/// Cost: C(n, m)·2^m candidate points, each checked against the n limits in O(n·m); exact.
///
/// (The header is laid out as hpsm.hpp — the set, options, report, result, the function — as every
/// algorithm's is; the two share the result family, not code.)

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "capkit/capacity/polytope_result.hpp"

namespace capkit {

struct Vepoli2Options {
  /// Relative tolerance: limits hold within tolerance·(largest |limit| of the normalised rows), and
  /// subsets of rows whose m × m system is this close to singular are skipped. Scale invariant.
  double tolerance = 1e-9;
  /// Refuse (InvalidArgument, with the count) beyond this many candidate points C(n, m)·2^m.
  std::int64_t max_candidates = 20'000'000;
};

struct Vepoli2Report {
  std::int64_t candidates = 0;  ///< candidate points solved, C(n', m)·2^m (n' non-zero rows)
  std::int64_t feasible = 0;    ///< candidates within the limits (before merging duplicates)
};

/// X (vertices m × nv, H, d, faces in 3-D) with `inputs` n × nv: b = A x at each vertex (column j
/// of polytope.vertices()).
using Vepoli2Result = PolytopeResult<Eigen::MatrixXd, Vepoli2Report>;

/// The vertices of { x | A x = b, b_min <= b <= b_max } by VEPOLI².
/// @param A      n × m, n >= m >= 1, full column rank
/// @param b_min  n, b_min <= b_max entrywise (never swapped)
/// @param b_max  n
/// @throws InvalidArgument naming 'A', 'b_min', 'b_max' (shapes, non-finite entries, b_min > b_max,
///         more than options.max_candidates candidates); UnboundedSet when rank(A) < m (also n < m);
///         EmptySet when no x satisfies the limits.
[[nodiscard]] Vepoli2Result vepoli2(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                    const Eigen::Ref<const Eigen::VectorXd>& b_min,
                                    const Eigen::Ref<const Eigen::VectorXd>& b_max,
                                    const Vepoli2Options& options = {});

/// Scratch memory of vepoli2() reused from call to call (the normalised limits, the vertex table,
/// the facet lists): one per thread, like multibody::Workspace. With it and a previous result to
/// overwrite, a full-dimensional call allocates nothing once it has seen its sizes (the same vertex
/// and facet counts as a previous call reuse the result's matrices).
class Vepoli2Workspace {
 public:
  Vepoli2Workspace();
  ~Vepoli2Workspace();
  Vepoli2Workspace(Vepoli2Workspace&&) noexcept;
  Vepoli2Workspace& operator=(Vepoli2Workspace&&) noexcept;
  Vepoli2Workspace(const Vepoli2Workspace&) = delete;
  Vepoli2Workspace& operator=(const Vepoli2Workspace&) = delete;

  struct Data;  // defined in the library's sources
  [[nodiscard]] Data& data() { return *data_; }

 private:
  std::unique_ptr<Data> data_;
};

/// vepoli2() written into `result` (its previous polytope's and inputs' storage reused), with the
/// scratch of `workspace`: the same set, vertex for vertex, as the function above.
/// @throws as vepoli2(); `result` is then unspecified.
void vepoli2(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b_min,
             const Eigen::Ref<const Eigen::VectorXd>& b_max, const Vepoli2Options& options,
             Vepoli2Workspace& workspace, Vepoli2Result& result);

}  // namespace capkit
