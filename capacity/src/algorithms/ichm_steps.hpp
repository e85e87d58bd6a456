#pragma once
// Private (not installed): the steps of ICHM (ichm.hpp), one source each —
//   ichm_reduction.cpp  the input checks and the reduction x = C y + c0 subject to LP rows on y;
//   ichm_support_lps.cpp  the support values h_X(u) = max uᵀx, one warm-started LP each;
//   ichm_hull.cpp       the inner hull, kept alive across rounds;
//   ichm_refinement.cpp the affine hull, the refinement rounds and the result;
// and ichm.cpp, which runs them.

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <string>
#include <vector>

#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/lp/bounded_simplex.hpp"
#include "capkit/capacity/lp/linear_program.hpp"
#include "algorithms/triangle_hull.hpp"
#include "geometry/qhull.hpp"

namespace capkit::detail::ichm_steps {

inline constexpr const char* kWhere = "ichm";
using LpEngine = BoundedSimplex;  // dense, warm-started: the LPs here are small and many

// ------------------------------------------------------------------------------------------------
// Input checks and the reduction (ichm_reduction.cpp).
// ------------------------------------------------------------------------------------------------

/// @throws InvalidArgument naming 'options' when a field is out of its range.
void check_options(const IchmOptions& options);

// The support LPs h_X(u) = max uᵀx in one of two forms (see the file comment of ichm.hpp):
//  y-form: x = C y + c0, z = ZB y + Zb over {y | row_lower ≤ rows y ≤ row_upper, y in box},
//          z eliminated through the SVD of A;
//  z-form: (A and B of full column rank) y = Yz z + y0 is determined by z, x = P z over
//          {z | R_lower ≤ R z ≤ R_upper}, z free; each LP is solved as its dual
//          min costᵀλ s.t. D λ = Pᵀu, λ ≥ 0 (free where the row is an equality), D = [±Rᵢᵀ].
struct Reduction {
  bool z_form = false;
  Eigen::Index dim = 0;
  // y-form
  Eigen::MatrixXd C, ZB;
  Eigen::VectorXd c0, Zb;
  Eigen::MatrixXd rows;
  Eigen::VectorXd row_lower, row_upper, y_min, y_max;
  // z-form
  Eigen::MatrixXd P, Yz, D;
  Eigen::VectorXd y0, dual_cost, dual_lower, dual_upper;
};

// The z-form when its basis (m rows) is smaller than the y-form's (the equality and ranged rows
// on y) and y is determined by z; the y-form otherwise.
// @throws EmptySet, UnboundedSet (see ichm()).
Reduction reduce(const IchmProblem& p);

// ------------------------------------------------------------------------------------------------
// Support values h_X(u) = max uᵀx, one LP each, warm-started from the basis of an earlier optimum
// (ichm_support_lps.cpp).
// ------------------------------------------------------------------------------------------------

// A point or direction of the output space (dimension ≤ 6), kept off the heap.
using OutputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

struct Optimum {
  OutputVector x;
  Eigen::VectorXd y, z;  // z only in the z-form (z_of)
  bool has_y = true;     // false over a box but at a warm start's corner (see SupportSolver::y_of)
  double value = 0;      // uᵀx
  int basis = -1;        // index into SupportSolver::bases (-1: no basis, the LP has no rows)
};

class SupportSolver {
 public:
  // For the LPs of `r` (kept by reference until the next reset), with no basis kept: the state of
  // a new solver, in the storage of the last one.
  void reset(const Reduction& r);

  // The LP in direction u (dim), warm-started from the basis of optimum `warm` when warm >= 0, into
  // `o` (its arrays reused).
  void maximize(const OutputVector& u, int warm, Optimum& o);

  // The warm start's two uses of a basis kept from an earlier solve (ichm_basis_certificates.cpp),
  // each one m × m solve and no simplex:
  //  point_from_basis: the basic solution of this problem's constraints at basis `basis` — in the
  //    y-form the LP's own (y), in the z-form its dual's (z, the row multipliers) — into `o` when
  //    it is feasible (a point of X, its value left to the caller); false otherwise.
  //  bound_from_basis: an upper bound on h_X(u) by weak duality (see ichm.hpp), +∞ when the basis
  //    gives none; in the y-form, for a basis of this solve's LPs, from its bound factor (kept).
  bool point_from_basis(int basis, Optimum& o);
  double bound_from_basis(int basis, const OutputVector& u);

  // Stores a basis given as (columns + rows) statuses (a warm start's, which stores each once),
  // returns its index.
  int adopt(const VariableStatus* statuses);
  // The bases kept so far (an LP's optimal basis or an adopted one each).
  [[nodiscard]] int basis_count() const { return stored_; }
  // The statuses of kept basis `basis` (basis_size() of them).
  [[nodiscard]] const VariableStatus* statuses(int basis) const;
  // columns + rows of the LP (0 over a box, where there is no LP and no basis).
  [[nodiscard]] Eigen::Index lp_columns() const;
  [[nodiscard]] Eigen::Index lp_rows() const;
  [[nodiscard]] std::size_t basis_size() const {
    return static_cast<std::size_t>(lp_columns() + lp_rows());
  }

  // z at an optimum, into `z` (in the y-form computed here, for the few optima that become
  // vertices).
  void z_of(const Optimum& o, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> z) const;

  // y at the optimum `o` of direction u, into `y` (size L). Over a box (no LP rows) y is the corner
  // that u's cost picks, a function of u alone: it is recomputed here for the few optima that
  // become vertices rather than stored for every LP.
  void y_of(const Optimum& o, const OutputVector& u, Eigen::Ref<Eigen::VectorXd> y) const;

  int lp_count = 0;
  long simplex_iterations = 0;

 private:
  // The optimal bases, one after another in one array (columns then rows, n + m statuses each),
  // and one LpBasis that a warm start is copied into: no allocation per LP.
  const LpBasis* warm_start(int warm);
  int keep(const LpBasis& basis);

  void maximize_y(const OutputVector& u, int warm, Optimum& o);

  // The dual min costᵀλ, D λ = w = Pᵀu; z is its row multiplier, from the optimal basis: every
  // basic λⱼ makes its row active (Dⱼᵀ z = costⱼ), every basic row slack has zero multiplier.
  void maximize_z(const OutputVector& u, int warm, Optimum& o);

  const Reduction* r_ = nullptr;
  std::unique_ptr<LpEngine> solver_;
  LpResult result_;                    // reused by every solve
  Eigen::VectorXd cost_;               // the LP's objective (y-form) or right-hand side (z-form)
  std::vector<VariableStatus> bases_;  // see warm_start()
  int stored_ = 0;
  LpBasis warm_;
  Eigen::MatrixXd system_;
  Eigen::VectorXd dual_rhs_;  // maximize_z(): the right-hand side of z's system
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  // The statuses of kept basis `basis`, its basic columns, basic rows and fixed (nonbasic) rows into
  // the workspace below.
  const VariableStatus* partition(int basis);
  // point_from_basis() / bound_from_basis() workspace
  std::vector<Eigen::Index> basic_columns_, fixed_rows_, basic_rows_;
  Eigen::VectorXd values_;
  std::vector<double> square_;  // a basis' square system, row-major (solve_square)
  Eigen::VectorXd row_values_;  // one value per LP row (or [u; −π], see bound_from_basis())
  // y-form: [Cᵀ Rᵀ] (n × (dim + m)), the columns of C and of the LP's rows R as rows: products
  // with y and with [u; −π] are contiguous dots and axpys
  Eigen::MatrixXd RCt_;
  Eigen::VectorXd reduced_;  // the reduced costs d of a bound
  [[nodiscard]] double box_term_added(double bound) const;
  // The y-form's bound of a basis is linear in u up to its max terms (π = M u, d = D u, see
  // bound_from_basis()): for a basis of this solve's LPs, M, D and the fixed rows' bounds are
  // computed when it first gives a bound and kept here (the facets around one vertex share its
  // basis, round after round).
  struct BoundFactor {
    std::size_t begin = 0;  // into bound_data_: lower (k), upper (k), M (k × dim), D (n × dim)
    Eigen::Index k = -1;    // fixed rows; −1: the basis gives no bound
  };
  const BoundFactor& bound_factor(int basis);
  std::vector<int> bound_factor_of_;  // by basis: index into bound_factors_, or −1 (not yet)
  std::vector<BoundFactor> bound_factors_;
  std::vector<double> bound_data_;
  std::vector<char> adopted_flag_;  // by basis: adopted (else an LP's)
};


// Every LP optimum found (the candidate vertices) and every direction solved, with its support
// value (the outer half-spaces).
struct Supports {
  explicit Supports(SupportSolver& solver) : lp(solver) {}
  // No points: those of the last solve keep their arrays for the next ones (spare_).
  void clear() {
    for (Optimum& o : points) spare_.push_back(std::move(o));
    points.clear();
    directions.clear();
    values.clear();
    supporting.clear();
  }
  // The optimum in direction u (valid until the next solve).
  const Optimum& solve(const OutputVector& u, int warm) {
    Optimum& o = new_point();
    lp.maximize(u, warm, o);
    directions.push_back(u);
    values.push_back(o.value);
    supporting.push_back(true);
    return o;
  }
  // The optimum in direction u into entry `index` (a placeholder of new_point()), in place.
  void solve_into(std::size_t index, const OutputVector& u, int warm) {
    lp.maximize(u, warm, points[index]);
    directions[index] = u;
    values[index] = points[index].value;
    supporting[index] = true;
  }
  // A new point, to be filled by the caller (its arrays those of a spare point, if any) and then
  // given its direction by add_point().
  Optimum& new_point() {
    if (spare_.empty()) {
      points.emplace_back();
    } else {
      points.push_back(std::move(spare_.back()));
      spare_.pop_back();
    }
    return points.back();
  }
  // The last new_point(), a point of X that is not an optimum (a warm start's vertex, re-solved
  // from its basis), with the direction it was once the optimum of: no supporting half-space.
  void add_point(const OutputVector& u) {
    Optimum& o = points.back();
    o.value = u.dot(o.x);
    directions.push_back(u);
    values.push_back(o.value);
    supporting.push_back(false);
  }
  [[nodiscard]] int last_basis() const { return points.back().basis; }

  SupportSolver& lp;
  std::vector<Optimum> points;
  std::vector<OutputVector> directions;
  std::vector<double> values;
  std::vector<bool> supporting;  // values[i] = h_X(directions[i]) (an LP optimum), else a point only

 private:
  std::vector<Optimum> spare_;  // points of earlier solves, for their arrays
};
// ------------------------------------------------------------------------------------------------
// The inner hull, kept alive across rounds: new vertices are added to it one by one, so it is
// never rebuilt (ichm_hull.cpp).
// ------------------------------------------------------------------------------------------------

// The (≤ 6-D) hull coordinates: the hull is read every round.
using HullVector = OutputVector;

struct FacetPlane {
  unsigned id = 0;        // identifies it from round to round (Qhull's facet id, or the smallest id
                          // of its triangles): a gap is reused only while its plane is unchanged
  HullVector normal;      // unit, outward
  double offset = 0;      // normalᵀξ <= offset
  int first_vertex = -1;  // a point index of one of its vertices (it gives the warm start)
  int slot = -1;          // the triangle hull's slot of this facet (−1 under Qhull)
};

// [first, last) of ints: a list inside an IndexLists or another flat array.
struct IndexSpan {
  const int* first = nullptr;
  const int* last = nullptr;
  [[nodiscard]] const int* begin() const { return first; }
  [[nodiscard]] const int* end() const { return last; }
  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(last - first); }
  [[nodiscard]] int front() const { return *first; }
  [[nodiscard]] int operator[](std::size_t i) const { return first[i]; }
};

// Lists of point indices one after another in one array (e.g. each facet's vertices): list i is
// items[begin[i], begin[i + 1]). Cleared and refilled solve after solve without allocating.
struct IndexLists {
  std::vector<int> begin{0};
  std::vector<int> items;
  void clear() {
    begin.assign(1, 0);
    items.clear();
  }
  void end_list() { begin.push_back(static_cast<int>(items.size())); }  // closes the list being filled
  [[nodiscard]] std::size_t size() const { return begin.size() - 1; }
  [[nodiscard]] IndexSpan operator[](std::size_t i) const {
    return {items.data() + begin[i], items.data() + begin[i + 1]};
  }
};
class IncrementalHull {
 public:
  // The hull of the columns of `points` (k × n, k >= 2); `ids` gives each column's point index.
  // Facets whose centrums are within `merge_distance` of a neighbour's hyperplane are merged
  // (Qhull's 'C-n'), so coplanar facets of the exact set come out as one. Qhull works on the
  // points divided by `scale` (the extent of the set), so that its decisions do not depend on
  // the units; offsets are returned in the units of the points. In 3-D the hull is a triangle
  // hull (cheaper an addition than Qhull's) whose coplanar triangles are merged the same
  // way; Qhull takes over where the triangle hull cannot settle a configuration.
  // (Each build starts afresh, in the storage of the last hull.)
  void build(const Eigen::MatrixXd& points, const std::vector<int>& ids, double merge_distance, double scale);
  // 3-D, from a warm start's triangles (outward, as column numbers of `points`): kept as a
  // TriangleHull while every edge stays convex, else (and whenever that hull cannot settle an
  // addition) built by Qhull as above. Its facets are triangles (coplanar ones not merged).
  // The columns `moved` are vertices re-solved by LP (they may have moved onto others).
  void build(const Eigen::MatrixXd& points, const std::vector<int>& ids,
             const std::vector<std::array<int, 3>>& triangles, const std::vector<int>& moved,
             double merge_distance, double scale);

  // Adds point ξ with index `id`, found beyond facet `beyond` (a plane of planes(), or null);
  // false if it lies inside the current hull.
  bool add(const HullVector& xi, int id, const FacetPlane* beyond = nullptr);

  // The current facets' planes, into `out` (its storage reused round after round).
  void planes(std::vector<FacetPlane>& out);

  // The current facets' neighbours (see detail::Qhull::facet_neighbours), facets in the order of
  // planes().
  void neighbours(std::vector<int>& first, std::vector<int>& adjacent);

  // 3-D: the point indices of each current facet's vertices in order around it (facets in the
  // order of planes()), into `out`.
  void rings(IndexLists& out);

  [[nodiscard]] std::vector<int> vertices();

  // Is the hull the triangle hull (3-D) rather than Qhull?
  [[nodiscard]] bool triangle_hull() const { return !qhull_; }

  // The point indices of each current facet's vertices, facets in the order of planes(), into `out`.
  void facet_points(IndexLists& out);

 private:
  static std::string merge_option(double merge_distance);
  FacetPlane plane_of(const detail::Qhull::Facet& facet) const;
  // A facet of the triangle hull: its triangles (slots, ascending), its plane, the ring of its
  // vertices (point numbers, counter-clockwise seen from outside) — the two lists as ranges of
  // facet_triangles_ and facet_rings_, shared by all facets (no allocation per facet).
  struct MeshFacet {
    std::size_t triangles_begin = 0, triangles_count = 0;
    std::size_t ring_begin = 0, ring_count = 0;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double offset = 0;
    unsigned id = 0;  // the smallest id of its triangles
  };
  [[nodiscard]] IndexSpan triangles_of(const MeshFacet& f) const {
    const int* first = facet_triangles_.data() + f.triangles_begin;
    return {first, first + f.triangles_count};
  }
  [[nodiscard]] IndexSpan ring_of(const MeshFacet& f) const {
    const int* first = facet_rings_.data() + f.ring_begin;
    return {first, first + f.ring_count};
  }
  FacetPlane plane_of(const MeshFacet& f) const;
  void build_qhull(const Eigen::MatrixXd& scaled_points);
  // The state of a new hull of k-D points (scaled by `scale`), before its first points.
  void reset(int k, const std::vector<int>& ids, double merge_distance, double scale);
  // The triangle hull's facets (mesh_facets_, facet_of_) from its triangles, once after each change:
  // with merge_coplanar_, neighbours whose far corners lie within the merge distance of each
  // other's plane are one facet, as Qhull merges them (its plane the area-weighted normal through
  // its outermost corner; a point is a vertex where three facets or more meet); else, or when a
  // merged facet is not a flat disk, each triangle is a facet.
  void merge();
  bool merge_facets();
  void singleton_facets();
  MeshFacet& new_facet();  // the next of mesh_facets_, emptied

  int k_ = 0;
  double scale_ = 1;
  double merge_distance_ = 0;
  Eigen::MatrixXd scaled_;  // build()'s points over the scale
  std::unique_ptr<detail::Qhull> qhull_;  // null while the triangle hull holds
  detail::TriangleHull mesh_;
  bool merge_coplanar_ = false;  // the cold path: facets as Qhull would merge them
  bool merged_ = false;          // mesh_facets_ describe mesh_
  std::vector<MeshFacet> mesh_facets_;  // the first facet_count_ are the hull's
  std::size_t facet_count_ = 0;
  std::vector<int> facet_triangles_, facet_rings_;  // the facets' triangles and rings (MeshFacet)
  std::vector<int> ring_;                           // merge_facets()' workspace
  std::vector<int> facet_of_;  // by triangle slot: its facet (−1: dead)
  std::vector<int> parent_, boundary_slot_, edge_from_;  // merge()'s workspace
  // by slot: the coplanarity tests of its triangle (id) with its neighbours (their ids), one bit each
  static constexpr unsigned kNoId = ~0U;
  struct PairTests {
    unsigned id = kNoId;
    std::array<unsigned, 3> neighbour{kNoId, kNoId, kNoId};
    unsigned char coplanar = 0;
  };
  std::vector<PairTests> pair_tests_;
  std::vector<signed char> vertex_of_;  // merge_facets(): by point, is it a vertex (−1: not asked yet)
  std::vector<std::pair<int, int>> boundary_;
  std::vector<int> ids_;  // the point index of each of Qhull's point numbers
  std::vector<detail::Qhull::Facet> facets_;
};

// ------------------------------------------------------------------------------------------------
// The affine hull, the refinement and the result (ichm_refinement.cpp).
// ------------------------------------------------------------------------------------------------

// The affine hull of X, x = origin + Q ξ (Q dim × kdim, orthonormal columns); eps = the relative
// tolerance times the diagonal of X's bounding box: below it a width is zero.
struct Frame {
  Eigen::MatrixXd Q;
  Eigen::VectorXd origin;
  double diagonal = 0;
  double eps = 0;
};

// The inner polytope: its vertices (indices into Supports::points, ascending) and, in an affine
// hull of dimension >= 2, its facets; the largest facet gap (measured, or bounded through the
// outer polytope where the LP budget ran out) and whether it ran out.
struct Inner {
  void clear() {
    vertices.clear();
    facets.clear();
    rings.clear();
    facet_basis.clear();
    facet_points.clear();
    reached = 0;
    budget_hit = false;
  }
  std::vector<int> vertices;
  std::vector<FacetPlane> facets;
  IndexLists rings;             // 3-D: per facet its vertices in order around it
  std::vector<int> facet_basis;  // per facet: the basis that certified it, or −1
  IndexLists facet_points;       // per facet its vertices (when asked for; in 3-D they are `rings`)
  double reached = 0;
  bool budget_hit = false;
};

// What a warm start brings to the refinement (ichm_warm_start.cpp): the previous solve's identity
// of each point (−1: new) and, for a facet of the first hull whose vertices were a facet's before,
// the basis that certified that facet.
struct WarmCertificates {
  std::vector<int> identity;  // by point index
  const std::vector<std::pair<std::uint64_t, int>>* keys = nullptr;  // the previous facets'
  std::vector<int> facet_basis;  // previous facet → its basis, adopted by the SupportSolver
  std::vector<int> adopted;      // the previous solve's distinct bases → their index in the solver
  std::vector<std::array<int, 3>> triangles;  // 3-D: the previous hull's triangles, as point indices
  std::vector<int> moved;  // the points re-solved by LP (they may have moved onto others)
  // The basis certifying the facet with these vertices (point indices) before, or −1.
  [[nodiscard]] int basis_for(IndexSpan vertex_points) const;
  mutable std::vector<int> scratch;  // basis_for()'s workspace
  void clear() {
    identity.clear();
    keys = nullptr;
    facet_basis.clear();
    triangles.clear();
    moved.clear();
  }
};

// The key of a facet from the identities of its vertices (any order).
std::uint64_t facet_key(std::vector<int>& identities);

// 1. The bounding box, then the affine hull of X (see ichm_refinement.cpp).
Frame affine_hull_of_x(Supports& s, Eigen::Index dim, double relative_tolerance);

// A facet's measured gap, kept while its plane is unchanged (ichm_refinement.cpp).
struct MeasuredFacet {
  HullVector normal;
  double offset = 0;
  double gap = 0;      // h_X(normal) − offset, or an upper bound on it (a warm start's certificate)
  int basis = -1;      // the basis of its LP optimum or of the certificate
  std::uint64_t solve = 0;  // the solve that measured it (RefinementStorage::solve; 0: none)
};

// The refinement's arrays (ichm_refinement.cpp), kept from solve to solve in the Workspace.
struct RefinementStorage {
  std::uint64_t solve = 0;  // the number of the last solve
  std::vector<int> certificate;   // by facet of the first round: a warm start's basis for it, or −1
  IndexLists facet_points;        // the first round's facets' vertices (for certificate)
  std::vector<MeasuredFacet> gap_of;  // by facet id (ids are small)
  std::vector<FacetPlane> facets;     // this round's
  std::vector<double> gaps;
  std::vector<bool> unknown;
  std::vector<int> fresh;             // this round's new vertices (indices into points)
  std::vector<HullVector> fresh_xi;   // and their hull coordinates
  std::vector<int> fresh_facet;       // and the facets they were found beyond
  std::vector<bool> doomed;           // by facet: seen from one of fresh
  std::vector<int> first_neighbour, neighbours;  // the facets' neighbours (IncrementalHull::neighbours)
  std::vector<int> visited, walk_stack;          // the walk over the facets a new vertex sees
};

struct Workspace;

// 2. The refinement from the optima found so far in w.supports (a segment's two ends are exact; a
//    point is itself), into w.inner.
//    With `certificates` (a warm start), the first hull's facets are certified by their bases where
//    they can be; with keep_facet_points, Inner::facet_points is filled.
const Inner& refine(Workspace& w, const Frame& frame, double tol, int max_lps, IchmReport& report,
                    const WarmCertificates* certificates = nullptr, bool keep_facet_points = false);

// 3. The result: the inner polytope with the y and z of its vertices.
void set_inner(IchmResult& result, const Supports& s, const Frame& frame, const Inner& inner,
               const IchmProblem& problem, double relative_tolerance);

// The outer polytope {x | uᵢᵀx ≤ h_X(uᵢ)} of the directions solved.
Polytope outer_polytope(const Supports& s, Eigen::Index dim, double relative_tolerance);

// ------------------------------------------------------------------------------------------------
// The warm start (ichm_warm_start.cpp).
// ------------------------------------------------------------------------------------------------

struct WarmStartAccess {
  // The storage of the warm start's solves.
  static Workspace& workspace(IchmWarmStart& warm) { return warm.workspace_.get(); }
  // The points of the previous solve re-solved for this problem (into s), the frame they span and
  // the certificates of the previous facets; false, with the reason in `why`, when the warm start
  // does not fit (a cold solve follows).
  static bool start(const IchmWarmStart& warm, Supports& s, const Reduction& r, double relative_tolerance,
                    Frame& frame, WarmCertificates& certificates, IchmReport& report, std::string& why);
  // This solve's vertices and facets (a full-dimensional inner polytope), for the next.
  static void keep(IchmWarmStart& warm, const Reduction& r, const Supports& s, const Inner& inner,
                   const Frame& frame);
};

// ------------------------------------------------------------------------------------------------
// The storage of a solve, reused by the next (ichm.cpp): one per warm start (IchmWarmStart's
// WorkspaceSlot), one per thread for cold solves. Each solve resets what it uses: no value carries
// over, only the arrays' capacity.
// ------------------------------------------------------------------------------------------------
struct Workspace {
  SupportSolver lp;
  Supports supports{lp};
  WarmCertificates certificates;
  IncrementalHull hull;
  RefinementStorage refinement;
  Inner inner;
  bool in_use = false;  // a solve is running on it (a nested solve takes another)
};

}  // namespace capkit::detail::ichm_steps
