#include "capkit/capacity/geometry/planar.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "capkit/capacity/checks.hpp"

namespace capkit {

Eigen::Matrix2Xd convex_hull_2d(const Eigen::Ref<const Eigen::Matrix2Xd>& points) {
  checks::finite("convex_hull_2d", "points", points);
  std::vector<Eigen::Vector2d> p(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index j = 0; j < points.cols(); ++j) p[static_cast<std::size_t>(j)] = points.col(j);
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) {
    Eigen::Matrix2Xd out(2, static_cast<Eigen::Index>(p.size()));
    for (std::size_t j = 0; j < p.size(); ++j) out.col(static_cast<Eigen::Index>(j)) = p[j];
    return out;
  }
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // the lower chain, left to right
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // the upper chain, right to left
    while (k >= lower && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  Eigen::Matrix2Xd out(2, static_cast<Eigen::Index>(k - 1));  // the last point is the first again
  for (std::size_t j = 0; j + 1 < k; ++j) out.col(static_cast<Eigen::Index>(j)) = h[j];
  return out;
}

Ellipse2d projected_ellipse(const Eigen::Matrix3d& S, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  static const char* const where = "projected_ellipse";
  checks::finite(where, "S", S);
  checks::finite(where, "a", a);
  checks::finite(where, "b", b);
  Eigen::Matrix<double, 2, 3> P;
  P << a.transpose(), b.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(P * S * P.transpose());  // increasing
  Ellipse2d e;
  e.major_axis = eig.eigenvectors().col(1);
  e.major_radius = std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
  e.minor_radius = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  return e;
}

}  // namespace capkit
