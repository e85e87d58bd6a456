#include "capkit/capacity/geometry/alpha_wrap.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "capkit/capacity/checks.hpp"

namespace capkit {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

const char* const kWhere = "alpha_wrap";

void check_positive(const char* name, double value) {
  if (!std::isfinite(value) || value <= 0) {
    std::ostringstream s;
    s << "is " << value << ", expected a finite number > 0";
    checks::fail(kWhere, name, s.str());
  }
}

// At most this many alphas or offsets across the bounding box (the mesh grows with its square).
constexpr double kMaxRatio = 1e4;

void check_ratio(const char* name, double value, double diagonal) {
  if (diagonal > kMaxRatio * value) {
    std::ostringstream s;
    s << "is " << value << ", expected >= the points' bounding-box diagonal " << diagonal << " / "
      << kMaxRatio << " (a finer wrap has no bounded size)";
    checks::fail(kWhere, name, s.str());
  }
}

}  // namespace

AlphaWrap alpha_wrap(const Eigen::Ref<const Eigen::MatrixXd>& points, const AlphaWrapOptions& options) {
  if (points.rows() != 3 || points.cols() < 1) {
    std::ostringstream s;
    s << "has shape " << points.rows() << " x " << points.cols() << ", expected 3 x n with n >= 1";
    checks::fail(kWhere, "points", s.str());
  }
  checks::finite(kWhere, "points", points);
  const double diagonal = (points.rowwise().maxCoeff() - points.rowwise().minCoeff()).norm();
  AlphaWrap out;
  if (options.alpha) {
    out.alpha = *options.alpha;
    check_positive("options.alpha", out.alpha);
  } else {
    if (!(diagonal > 0))
      checks::fail(kWhere, "points",
                   "all coincide, expected a bounding box of positive diagonal (or set options.alpha)");
    out.alpha = diagonal / 5;
  }
  out.offset = options.offset;
  check_positive("options.offset", out.offset);
  check_ratio("options.alpha", out.alpha, diagonal);
  check_ratio("options.offset", out.offset, diagonal);

  std::vector<Point> input;
  input.reserve(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index j = 0; j < points.cols(); ++j) input.emplace_back(points(0, j), points(1, j), points(2, j));
  Mesh wrap;
  try {
    CGAL::alpha_wrap_3(input, out.alpha, out.offset, wrap);
  } catch (const CGAL::Failure_exception& e) {
    throw SolverError(std::string(kWhere) + ": CGAL's alpha wrapping failed", e.what());
  }
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (wrap.number_of_faces() == 0 || !CGAL::is_triangle_mesh(wrap) || !CGAL::is_closed(wrap) ||
      !PMP::is_outward_oriented(wrap))
    throw SolverError(std::string(kWhere) + ": CGAL's alpha wrap is not a closed, outward-oriented triangle mesh",
                      std::to_string(wrap.number_of_faces()) + " faces");
  out.volume = PMP::volume(wrap);

  // Dense indices (alpha_wrap_3 builds the mesh from a soup; collect_garbage makes sure): vertex i is
  // column i.
  if (wrap.has_garbage()) wrap.collect_garbage();
  out.mesh.vertices.resize(3, static_cast<Eigen::Index>(wrap.number_of_vertices()));
  for (const Mesh::Vertex_index v : wrap.vertices()) {
    const Point& p = wrap.point(v);
    out.mesh.vertices.col(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  out.mesh.faces.resize(static_cast<Eigen::Index>(wrap.number_of_faces()), 3);
  Eigen::Index row = 0;
  for (const Mesh::Face_index f : wrap.faces()) {
    int corner = 0;
    for (const Mesh::Vertex_index v : CGAL::vertices_around_face(wrap.halfedge(f), wrap))
      out.mesh.faces(row, corner++) = static_cast<int>(v.idx());
    ++row;
  }
  return out;
}

}  // namespace capkit
