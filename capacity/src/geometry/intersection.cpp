#include "capkit/capacity/geometry/intersection.hpp"

#include <string>

#include "capkit/capacity/checks.hpp"
#include "geometry/polytope_building.hpp"

namespace capkit {

Polytope intersection(const Polytope& P, const Polytope& Q, const HullOptions& options) {
  const std::string where = "intersection";
  detail::check_operands(where, P, Q);
  checks::non_negative(where, "options.tolerance", options.tolerance);
  Eigen::MatrixXd H(P.H().rows() + Q.H().rows(), P.dim());
  H << P.H(), Q.H();
  Eigen::VectorXd d(H.rows());
  d << P.d(), Q.d();
  try {
    return detail::polytope_of_halfspaces(where, H, d, options.tolerance);
  } catch (const EmptySet&) {
    throw EmptySet(where + ": P and Q do not intersect (their stacked half-spaces are infeasible)");
  }
}

}  // namespace capkit
