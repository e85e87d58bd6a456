#pragma once
/// @file
/// ICHM, the Iterative Convex Hull Method (Skuric, Padois, Rezzoug, Daney, "On-line feasible wrench
/// polytope evaluation based on human musculoskeletal models: an iterative convex hull method",
/// IEEE RA-L / ICRA 2022), in its general form:
///
///     X = { x = P z  |  A z = B y + b,  G_in y ≤ h_in,  G_eq y = h_eq,  y_min ≤ y ≤ y_max }
///
/// with A k × m, B k × L, y ∈ ℝᴸ, z ∈ ℝᵐ, P dim × m (default: the identity, then dim = m),
/// b ∈ ℝᵏ (default 0), G_in r × L, G_eq s × L (default: no rows). Output dimension 1 … 6.
///
/// The algorithm: every support value h_X(c) = max cᵀx is one LP, in whichever of two forms has
/// the smaller simplex basis (IchmReport::formulation says which):
///  - IchmFormulation::eliminate_z (the general one): z is eliminated (z = A⁺(B y + b) with the
///    constraint that B y + b lies in the range of A — the rows U₂ᵀ(B y + b) = 0 of the SVD of
///    A), leaving an LP in y with (k − rank A) + s + r' rows (r' = the G_in rows after pairs
///    g, −g are merged into ranged rows); its basis is that many rows square.
///  - IchmFormulation::dual_in_z, when A has full column rank m and B full column rank L (y is
///    then determined by z: y = B⁺(A z − b), with A z − b in the range of B) and m is smaller
///    than the row count above: the LP max (Pᵀc)ᵀz over {z | lᵢ ≤ Rᵢ z ≤ uᵢ} (the box, G_in, G_eq
///    and range rows expressed in z, z free) is solved as its dual
///    min Σ uᵢλᵢ⁺ − lᵢλᵢ⁻  s.t.  Σ Rᵢᵀ(λᵢ⁺ − λᵢ⁻) = Pᵀc,  λ ≥ 0   (one free λᵢ for an equality row),
///    an LP of m equality rows (an m × m basis) whose right-hand side is the direction; z is its
///    row multiplier, read from the optimal basis (every basic λᵢ makes its row active). The
///    human velocity polytope {J q̇ | l̇_min ≤ −Nᵀq̇ ≤ l̇_max} (A = −Nᵀ 50 × 7, B = I) is the case
///    in point: 7 rows instead of 43.
/// The affine hull of X is found first (lower-dimensional sets, e.g. a velocity polytope of a
/// rank-deficient J, come out flat); an initial simplex of LP optima
/// is then refined: every facet of the current inner hull (in 3-D a triangle hull of capkit's own
/// with coplanar triangles merged, else Qhull) whose true support along its
/// outer normal exceeds its offset by more than the tolerance gets the LP optimum in that normal
/// added as a vertex, until every facet's gap is at most the tolerance. The LPs, all over one
/// feasible set, are solved by capkit's dense bounded-variable simplex, each warm-started from the
/// optimal basis of one of the facet's vertices (in the dual form that basis stays dual feasible:
/// the dual simplex repairs its primal feasibility for the new right-hand side).
///
/// Warm start (the overload with an IchmWarmStart; capacity along a motion): the previous solve of
/// a nearby problem — the same shapes, e.g. the last frame of a motion — leaves its vertices' LP
/// bases and directions and, for each facet, the basis that certified it. The next solve
///  1. re-solves each vertex from its basis alone (the basic solution of the new constraints: an
///     m × m system, no simplex) and keeps it when it is feasible — a point of the new X — or
///     else solves the LP along the vertex's direction from that basis;
///  2. builds the hull of those points at once and, for each facet whose vertices are those of a
///     facet before, bounds the true support along its normal by weak duality from that facet's
///     certifying basis (y-form: the Lagrangian bound h_X(u) ≤ uᵀc₀ + Σᵢ max(πᵢlᵢ, πᵢuᵢ) +
///     Σⱼ max(dⱼy_minⱼ, dⱼy_maxⱼ) with the basis's multipliers π and reduced costs d, valid for any
///     π; z-form: the dual objective at the basis's dual solution when it is feasible). A facet
///     whose bound is within the tolerance is certified without an LP; any other is measured by
///     its LP, and the refinement goes on as in a cold solve.
/// The certificate is the cold solve's: every facet's h_X(n) − d is at most its bound or LP value,
/// ≤ the tolerance. It falls back to a cold solve (IchmStart::cold_fallback, with the reason) when
/// the warm start does not fit (another shape or formulation, a set that was not full-dimensional,
/// points that no longer span one — a change of rank) or when more than half of the vertices
/// changed their bases (a jump).
///
/// Guarantees (see IchmReport): every returned vertex is a point of X (an LP optimum or, warm, a
/// basic feasible solution of the constraints, with its y and z); the inner polytope is ⊆ X; the outer polytope (the supporting half-spaces found) is
/// ⊇ X; for every facet of the inner polytope, h_X(n) − d ≤ report.tolerance_reached, which is
/// ≤ options.tolerance unless the LP budget ran out (report.converged says which).
///
/// Units: those of x (the tolerance is an absolute distance in the units of x).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "capkit/capacity/lp/linear_program.hpp"
#include "capkit/capacity/polytope_result.hpp"

namespace capkit {

namespace detail::ichm_steps {
struct WarmStartAccess;
struct Workspace;
// The storage an ICHM solve leaves to the next (its arrays, none of its values): made at first
// use. A copy starts without one, so that copies used on two threads share nothing.
class WorkspaceSlot {
 public:
  WorkspaceSlot();
  WorkspaceSlot(const WorkspaceSlot&);
  WorkspaceSlot(WorkspaceSlot&&) noexcept;
  WorkspaceSlot& operator=(const WorkspaceSlot&);  // keeps its own
  WorkspaceSlot& operator=(WorkspaceSlot&&) noexcept;
  ~WorkspaceSlot();
  Workspace& get();

 private:
  std::unique_ptr<Workspace> workspace_;
};
}  // namespace detail::ichm_steps

/// The general form of the set (see the file comment). Empty P, b, G_in/h_in, G_eq/h_eq mean
/// "absent" (P = identity, b = 0, no rows).
struct IchmProblem {
  Eigen::MatrixXd A;      ///< k × m
  Eigen::MatrixXd B;      ///< k × L
  Eigen::VectorXd y_min;  ///< L, finite
  Eigen::VectorXd y_max;  ///< L, finite, y_min ≤ y_max
  Eigen::MatrixXd P;      ///< dim × m, or empty for the identity
  Eigen::VectorXd b;      ///< k, or empty for 0
  Eigen::MatrixXd G_in;   ///< r × L, or empty
  Eigen::VectorXd h_in;   ///< r
  Eigen::MatrixXd G_eq;   ///< s × L, or empty
  Eigen::VectorXd h_eq;   ///< s
};

struct IchmOptions {
  /// Absolute, in the units of x: the largest allowed gap between the true support along a facet's
  /// normal and the facet's offset. 0 asks for the exact polytope (facet gaps below the relative
  /// numerical tolerance, coplanar facets merged).
  double tolerance = 1e-3;
  /// LP budget (all LPs, the initial ones included). When it runs out the result is still a valid
  /// inner polytope, and the report says which tolerance was reached and that the budget ran out.
  int max_lps = 100000;
  /// Relative numerical tolerance (times the extent of X): below it two points coincide, a gap is
  /// zero, a direction is flat, two facets are coplanar.
  double relative_tolerance = 1e-9;
  /// Also return the outer polytope {x | nᵢᵀx ≤ h_X(nᵢ)} of the supporting half-spaces found.
  bool compute_outer = false;
};

/// How ICHM's support LPs are posed (see the file comment).
enum class IchmFormulation {
  eliminate_z,  ///< LPs in y, z eliminated through the SVD of A
  dual_in_z,    ///< the dual of the LP in z (y determined by z), one equality row per entry of z
};

/// How a solve started (see the warm start in the file comment).
enum class IchmStart {
  cold,           ///< no warm start given (or an empty one)
  warm,           ///< from the previous solve's bases
  cold_fallback,  ///< a warm start was given but did not fit: IchmReport::start_note says why
};

/// What ICHM did, and what it guarantees.
struct IchmReport {
  IchmFormulation formulation = IchmFormulation::eliminate_z;  ///< how the LPs were posed
  IchmStart start = IchmStart::cold;                           ///< cold, warm or fallen back
  std::string start_note;  ///< why a warm start fell back to a cold solve (empty otherwise)
  /// Warm: vertices re-solved from their previous bases without an LP, and facets certified by a
  /// dual bound without an LP — the LPs the warm start saved (0 when cold).
  int vertices_from_bases = 0;
  int facets_certified_by_bounds = 0;
  int lp_count = 0;                 ///< LPs solved
  long simplex_iterations = 0;      ///< simplex pivots over all LPs
  int hull_computations = 0;        ///< inner hulls built (one a solve: points are added to it)
  int rounds = 0;                   ///< refinement rounds (all facets of one hull checked per round)
  int affine_dimension = 0;         ///< dimension of the affine hull of X (≤ dim)
  double tolerance_requested = 0;   ///< options.tolerance
  /// max over the facets of the inner polytope of (h_X(n) − d), each measured by its LP or, for
  /// facets left unchecked when the budget ran out, bounded above through the outer polytope.
  double tolerance_reached = 0;
  bool converged = false;            ///< tolerance_reached ≤ tolerance (up to the numerical tolerance)
  bool lp_budget_exhausted = false;  ///< options.max_lps ran out before convergence
  /// One sentence for users: converged or not, by how much.
  [[nodiscard]] std::string summary() const;
};

/// y and z at each vertex (columns match polytope.vertices()).
struct IchmInputs {
  Eigen::MatrixXd y;  ///< L × n
  Eigen::MatrixXd z;  ///< m × n
};

/// The inner polytope conv(vertices) ⊆ X, the y and z of its vertices, the report, and the outer
/// polytope ⊇ X when options.compute_outer.
using IchmResult = PolytopeResult<IchmInputs, IchmReport>;

/// What a solve leaves for the next solve of a nearby problem (see the file comment): filled by
/// ichm(problem, options, warm_start), read by the next such call. Default: empty (a cold solve).
/// Holds no pointer into the problem: a copy may seed another sequence (one per thread). It also
/// keeps the solve's working storage, so that a sequence of solves stops allocating it (a cold
/// ichm() reuses its thread's); the storage carries no values from solve to solve.
class IchmWarmStart {
 public:
  /// True before the first solve, after clear(), and after a solve that failed.
  [[nodiscard]] bool empty() const { return vertex_directions_.cols() == 0; }
  /// The vertices and facets of the last solve.
  [[nodiscard]] Eigen::Index vertex_count() const { return vertex_directions_.cols(); }
  [[nodiscard]] std::size_t facet_count() const { return facet_keys_.size(); }
  /// Forgets the last solve: the next one is cold.
  void clear();

 private:
  friend struct detail::ichm_steps::WarmStartAccess;
  detail::ichm_steps::WorkspaceSlot workspace_;
  bool z_form_ = false;
  Eigen::Index dim_ = 0, lp_columns_ = 0, lp_rows_ = 0;      // the LP's shape
  Eigen::MatrixXd vertex_directions_;                         // dim × V: each vertex's LP direction
  std::vector<VariableStatus> bases_;  // the distinct bases of the vertices and facets, B × (columns +
                                       // rows) statuses; over a box V × L: each vertex's corner
  std::vector<int> vertex_basis_;      // per vertex its basis (into bases_)
  std::vector<std::pair<std::uint64_t, int>> facet_keys_;     // (vertex-set key, facet), sorted
  std::vector<int> facet_basis_;                              // per facet its certifying basis (into bases_)
  std::vector<std::array<int, 3>> triangles_;                 // 3-D: the hull's triangles (vertices)
};

/// Checks a problem's shapes and values (as ichm() does), naming `where` in the message.
/// @throws InvalidArgument "<where>: argument '<name>' ..." on wrong sizes, NaN/Inf, y_min > y_max,
///         or an output dimension outside 1…6.
void validate(const IchmProblem& problem, const std::string& where);

/// Computes the polytope X of the file comment.
/// @throws InvalidArgument naming the argument on wrong sizes, NaN/Inf, y_min > y_max, a negative
///         tolerance, max_lps < 1, an output dimension outside 1…6;
///         EmptySet when the constraints admit no y; UnboundedSet when P has components in the null
///         space of A (x is not determined by y); SolverError when an LP or Qhull fails.
[[nodiscard]] IchmResult ichm(const IchmProblem& problem, const IchmOptions& options = {});

/// The same set, warm-started from `warm_start` (the previous solve of a problem with the same
/// shapes; empty: cold), which is then replaced by this solve's (emptied when it throws). The
/// result depends only on (problem, options, warm_start).
/// @throws what ichm(problem, options) throws.
[[nodiscard]] IchmResult ichm(const IchmProblem& problem, const IchmOptions& options,
                              IchmWarmStart& warm_start);

}  // namespace capkit
