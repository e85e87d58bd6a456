#include "capkit/capacity/geometry/affine_hull.hpp"

#include <Eigen/Eigenvalues>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "capkit/capacity/checks.hpp"
#include "geometry/polytope_building.hpp"

namespace capkit {
namespace detail {

AffineFrame frame_of(const Eigen::Ref<const Eigen::MatrixXd>& points, double tolerance) {
  const Eigen::Index dim = points.rows();
  AffineFrame frame;
  frame.origin = points.rowwise().mean();
  const Eigen::MatrixXd centred = points.colwise() - frame.origin;
  const double spread = centred.cols() > 0 ? centred.colwise().norm().maxCoeff() : 0.0;
  // Spreads at roundoff level of the coordinates are noise (e.g. the centroid's own rounding).
  const double roundoff = 64 * std::numeric_limits<double>::epsilon() * points.cwiseAbs().maxCoeff();
  if (!(spread > roundoff)) {
    frame.basis = Eigen::MatrixXd(dim, 0);
    frame.complement = Eigen::MatrixXd::Identity(dim, dim);
    return frame;
  }
  frame.scale = spread;
  // Principal directions of the scaled points; a direction is kept when the points spread along it.
  const Eigen::MatrixXd scaled = centred / spread;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled * scaled.transpose());
  std::vector<Eigen::Index> kept, dropped;
  for (Eigen::Index i = dim - 1; i >= 0; --i) {  // decreasing eigenvalues
    const double deviation = (eig.eigenvectors().col(i).transpose() * scaled).cwiseAbs().maxCoeff();
    (deviation > tolerance && deviation * spread > roundoff ? kept : dropped).push_back(i);
  }
  if (dropped.empty()) {
    frame.basis = Eigen::MatrixXd::Identity(dim, dim);
    frame.complement = Eigen::MatrixXd(dim, 0);
    return frame;
  }
  frame.basis.resize(dim, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k)
    frame.basis.col(static_cast<Eigen::Index>(k)) = eig.eigenvectors().col(kept[k]);
  frame.complement.resize(dim, static_cast<Eigen::Index>(dropped.size()));
  for (std::size_t k = 0; k < dropped.size(); ++k)
    frame.complement.col(static_cast<Eigen::Index>(k)) = eig.eigenvectors().col(dropped[k]);
  return frame;
}

AffineHull affine_hull_of(const Eigen::Ref<const Eigen::MatrixXd>& points, double tolerance) {
  AffineFrame frame = frame_of(points, tolerance);
  return AffineHull{std::move(frame.origin), std::move(frame.basis)};
}

}  // namespace detail

AffineHull affine_hull(const Eigen::Ref<const Eigen::MatrixXd>& points, double tolerance) {
  if (points.rows() < 1 || points.cols() < 1) {
    std::ostringstream s;
    s << "is " << points.rows() << "x" << points.cols()
      << ", expected at least one point of dimension >= 1";
    checks::fail("affine_hull", "points", s.str());
  }
  checks::finite("affine_hull", "points", points);
  checks::non_negative("affine_hull", "tolerance", tolerance);
  return detail::affine_hull_of(points, tolerance);
}

}  // namespace capkit
