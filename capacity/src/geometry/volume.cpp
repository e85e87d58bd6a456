#include "capkit/capacity/geometry/volume.hpp"

#include "capkit/capacity/checks.hpp"
#include "geometry/polytope_building.hpp"
#include "geometry/qhull.hpp"

#include <cmath>

namespace capkit {

double volume(const Polytope& P) {
  if (P.num_vertices() == 0)
    checks::fail("volume", "P", "is a default-constructed placeholder, expected a polytope");
  if (!P.is_full_dimensional()) return 0.0;
  const Eigen::MatrixXd& V = P.vertices();
  if (P.dim() == 1) return V.maxCoeff() - V.minCoeff();
  const Eigen::VectorXd centroid = V.rowwise().mean();
  const double scale = detail::extent_of(V);
  const Eigen::MatrixXd unit = (V.colwise() - centroid) / scale;
  const double unit_volume = detail::Qhull("volume", unit, "Pp C-1e-13 Qt").volume();
  return unit_volume * std::pow(scale, static_cast<double>(P.dim()));
}

}  // namespace capkit
