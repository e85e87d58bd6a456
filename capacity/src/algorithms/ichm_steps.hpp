#pragma once
// Private (not installed): the steps of ICHM (ichm.hpp), one source each —
//   ichm_reduction.cpp  the input checks and the reduction x = C y + c0 subject to LP rows on y;
//   ichm_support_lps.cpp  the support values h_X(u) = max uᵀx, one warm-started LP each;
//   ichm_hull.cpp       the inner hull, kept alive across rounds;
//   ichm_refinement.cpp the affine hull, the refinement rounds and the result;
// and ichm.cpp, which runs them.

#include <Eigen/Core>
#include <Eigen/LU>
#include <memory>
#include <string>
#include <vector>

#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/lp/bounded_simplex.hpp"
#include "capkit/capacity/lp/linear_program.hpp"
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
  Eigen::VectorXd y, z;  // y empty over a box (see SupportSolver::y_of); z only in the z-form (z_of)
  double value = 0;  // uᵀx
  int basis = -1;    // index into SupportSolver::bases (-1: no basis, the LP has no rows)
};

class SupportSolver {
 public:
  explicit SupportSolver(const Reduction& r);

  // The LP in direction u (dim), warm-started from the basis of optimum `warm` when warm >= 0.
  Optimum maximize(const OutputVector& u, int warm);

  // z at an optimum, into `z` (in the y-form computed here, for the few optima that become
  // vertices).
  void z_of(const Optimum& o, const Eigen::VectorXd& y, Eigen::Ref<Eigen::VectorXd> z) const;

  // y at the optimum `o` of direction u. Over a box (no LP rows) y is the corner that u's cost
  // picks, a function of u alone: it is recomputed here for the few optima that become vertices
  // rather than stored for every LP.
  [[nodiscard]] Eigen::VectorXd y_of(const Optimum& o, const OutputVector& u) const;

  int lp_count = 0;
  long simplex_iterations = 0;

 private:
  // The optimal bases, one after another in one array (columns then rows, n + m statuses each),
  // and one LpBasis that a warm start is copied into: no allocation per LP.
  const LpBasis* warm_start(int warm);
  int keep(const LpBasis& basis);

  Optimum maximize_y(const OutputVector& u, int warm);

  // The dual min costᵀλ, D λ = w = Pᵀu; z is its row multiplier, from the optimal basis: every
  // basic λⱼ makes its row active (Dⱼᵀ z = costⱼ), every basic row slack has zero multiplier.
  Optimum maximize_z(const OutputVector& u, int warm);

  const Reduction& r_;
  std::unique_ptr<LpEngine> solver_;
  LpResult result_;                    // reused by every solve
  Eigen::VectorXd cost_;               // the LP's objective (y-form) or right-hand side (z-form)
  std::vector<VariableStatus> bases_;  // see warm_start()
  int stored_ = 0;
  LpBasis warm_;
  Eigen::MatrixXd system_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};


// Every LP optimum found (the candidate vertices) and every direction solved, with its support
// value (the outer half-spaces).
struct Supports {
  explicit Supports(SupportSolver& solver) : lp(solver) {
    points.reserve(256);
    directions.reserve(256);
    values.reserve(256);
  }
  // The optimum in direction u (valid until the next solve).
  const Optimum& solve(const OutputVector& u, int warm) {
    points.push_back(lp.maximize(u, warm));
    directions.push_back(u);
    values.push_back(points.back().value);
    return points.back();
  }
  [[nodiscard]] int last_basis() const { return points.back().basis; }

  SupportSolver& lp;
  std::vector<Optimum> points;
  std::vector<OutputVector> directions;
  std::vector<double> values;
};
// ------------------------------------------------------------------------------------------------
// The inner hull, kept alive across rounds: new vertices are added to it one by one, so it is
// never rebuilt (ichm_hull.cpp).
// ------------------------------------------------------------------------------------------------

// The (≤ 6-D) hull coordinates: the hull is read every round.
using HullVector = OutputVector;

struct FacetPlane {
  unsigned id = 0;        // Qhull's facet id (never reused)
  HullVector normal;      // unit, outward
  double offset = 0;      // normalᵀξ <= offset
  int first_vertex = -1;  // a point index of one of its vertices (it gives the warm start)
};

struct HullFacet {
  FacetPlane plane;
  std::vector<int> ring;  // 3-D: the point indices of its vertices in order around it
};
class IncrementalHull {
 public:
  // The hull of the columns of `points` (k × n, k >= 2); `ids` gives each column's point index.
  // Facets whose centrums are within `merge_distance` of a neighbour's hyperplane are merged
  // (Qhull's 'C-n'), so coplanar facets of the exact set come out as one. Qhull works on the
  // points divided by `scale` (the extent of the set), so that its decisions do not depend on
  // the units; offsets are returned in the units of the points.
  IncrementalHull(const Eigen::MatrixXd& points, const std::vector<int>& ids, double merge_distance,
                  double scale);

  // Adds point ξ with index `id`; false if it lies inside the current hull.
  bool add(const HullVector& xi, int id);

  // The current facets' planes, into `out` (its storage reused round after round).
  void planes(std::vector<FacetPlane>& out);

  // The current facets' neighbours (see detail::Qhull::facet_neighbours), facets in the order of
  // planes().
  void neighbours(std::vector<int>& first, std::vector<int>& adjacent) const;

  // The current facets with (3-D) their ordered rings of vertices.
  [[nodiscard]] std::vector<HullFacet> facets();

  [[nodiscard]] std::vector<int> vertices() const;

 private:
  static std::string merge_option(double merge_distance);
  FacetPlane plane_of(const detail::Qhull::Facet& facet) const;

  int k_;
  double scale_;
  detail::Qhull qhull_;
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
  std::vector<int> vertices;
  std::vector<HullFacet> facets;
  double reached = 0;
  bool budget_hit = false;
};

// 1. The bounding box, then the affine hull of X (see ichm_refinement.cpp).
Frame affine_hull_of_x(Supports& s, Eigen::Index dim, double relative_tolerance);

// 2. The refinement from the optima found so far (a segment's two ends are exact; a point is
//    itself).
Inner refine(Supports& s, const Frame& frame, double tol, int max_lps, IchmReport& report);

// 3. The result: the inner polytope with the y and z of its vertices.
void set_inner(IchmResult& result, const Supports& s, const Frame& frame, const Inner& inner,
               const IchmProblem& problem, double relative_tolerance);

// The outer polytope {x | uᵢᵀx ≤ h_X(uᵢ)} of the directions solved.
Polytope outer_polytope(const Supports& s, Eigen::Index dim, double relative_tolerance);

}  // namespace capkit::detail::ichm_steps
