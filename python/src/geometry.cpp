// The geometry core (capkit/capacity/geometry/*.hpp): Polytope, Ellipsoid and the set operations,
// under their C++ names in capkit._core. The sets' conventions are those of docs/conventions.md:
// vertices dim x n (a column per vertex), H with unit rows (m x dim), d (m), 3-D faces k x 3 counter-
// clockwise seen from outside; an Ellipsoid is {c + R diag(r) u | |u| <= 1}.
#include "bindings.hpp"

#include "capkit/capacity/geometry/affine_hull.hpp"
#include "capkit/capacity/geometry/alpha_wrap.hpp"
#include "capkit/capacity/geometry/chebyshev_ball.hpp"
#include "capkit/capacity/geometry/ellipsoid.hpp"
#include "capkit/capacity/geometry/hausdorff_distance.hpp"
#include "capkit/capacity/geometry/intersection.hpp"
#include "capkit/capacity/geometry/minkowski_sum.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/capacity/geometry/volume.hpp"

namespace capkit::python {

namespace {

// pycapacity's face_indices of a polytope: the 3-D triangles, the 2-D boundary edges (k x 2, in
// order), the one edge [[0, 1]] of an interval, and no rows in other dimensions.
Eigen::MatrixXi face_indices(const Polytope& P) {
  if (P.dim() == 3) return P.faces();
  if (P.dim() == 1) return Eigen::MatrixXi{{0, 1}};
  if (P.dim() != 2) return Eigen::MatrixXi(0, P.dim());
  const Eigen::VectorXi& b = P.boundary();
  Eigen::MatrixXi edges(b.size(), 2);
  for (Eigen::Index i = 0; i < b.size(); ++i) edges.row(i) << b(i), b((i + 1) % b.size());
  return edges;
}

void bind_polytope(py::module_& m) {
  py::class_<HullOptions>(m, "HullOptions", "tolerances of the hull computations, relative to the set's size")
      .def(py::init([](double tolerance) { return HullOptions{tolerance}; }), py::arg("tolerance") = 1e-9)
      .def_readwrite("tolerance", &HullOptions::tolerance)
      .def("__repr__", [](py::handle self) { return attribute_repr(self, "HullOptions", {"tolerance"}); });
  py::class_<AffineHull>(m, "AffineHull", "{origin + basis t}: basis dim x k, orthonormal columns")
      .def_property_readonly("origin", copy_of(&AffineHull::origin))
      .def_property_readonly("basis", copy_of(&AffineHull::basis));
  py::class_<Polytope>(m, "Polytope",
                       "A bounded convex polytope conv{v_j} = {x | H x <= d}, immutable "
                       "(capkit/capacity/geometry/polytope.hpp)")
      .def_static("from_vertices", &Polytope::from_vertices, py::arg("points"), py::arg("options") = HullOptions{},
                  Release(), "convex hull of the columns of points (dim x n)")
      .def_static("from_halfspaces", &Polytope::from_halfspaces, py::arg("H"), py::arg("d"),
                  py::arg("options") = HullOptions{}, Release(), "the polytope {x | H x <= d}")
      .def_static("from_vertices_and_halfspaces", &Polytope::from_vertices_and_halfspaces, py::arg("V"),
                  py::arg("H"), py::arg("d"), py::arg("faces") = Eigen::MatrixXi(0, 3), Release(),
                  "both forms known by the caller (cheap checks only)")
      .def_property_readonly("dim", &Polytope::dim)
      .def_property_readonly("affine_dim", &Polytope::affine_dim)
      .def_property_readonly("is_full_dimensional", &Polytope::is_full_dimensional)
      .def_property_readonly("num_vertices", &Polytope::num_vertices)
      .def_property_readonly("vertices", &Polytope::vertices, "dim x n, a column per vertex")
      .def_property_readonly("H", &Polytope::H, "m x dim, unit-norm rows")
      .def_property_readonly("d", &Polytope::d, "m")
      .def_property_readonly("faces", &Polytope::faces, "3-D: k x 3 vertex indices, outward; else 0 x 3")
      .def_property_readonly("boundary", &Polytope::boundary, "2-D: vertex indices counter-clockwise")
      .def_property_readonly("affine_hull", &Polytope::affine_hull)
      .def(
          "arrays",
          [](const Polytope& P) {
            return py::make_tuple(Eigen::MatrixXd(P.vertices()), Eigen::MatrixXd(P.H()),
                                  Eigen::MatrixXd(P.d()), face_indices(P));
          },
          "(vertices, H, d as a column, face_indices): writable copies in pycapacity's layout "
          "(face_indices: 3-D triangles k x 3, 2-D boundary edges k x 2, 1-D [[0, 1]])")
      .def("__repr__", [](const Polytope& p) {
        return "Polytope(dim=" + std::to_string(p.dim()) + ", affine_dim=" + std::to_string(p.affine_dim()) +
               ", " + std::to_string(p.num_vertices()) + " vertices, " + std::to_string(p.H().rows()) + " facets)";
      });
  m.def("support", py::overload_cast<const Polytope&, const VectorRef&>(&support), py::arg("P"), py::arg("c"),
        "max over P of c^T x");
  m.def("support_point", py::overload_cast<const Polytope&, const VectorRef&>(&support_point), py::arg("P"),
        py::arg("c"));
  m.def("contains", py::overload_cast<const Polytope&, const VectorRef&, double>(&contains), py::arg("P"),
        py::arg("x"), py::arg("tolerance") = 1e-9, "H x <= d + tolerance * extent(P)");
  m.def("extent", &extent, py::arg("P"));
  m.def("minkowski_sum", &minkowski_sum, py::arg("P"), py::arg("Q"), py::arg("options") = HullOptions{}, Release());
  m.def("intersection", &intersection, py::arg("P"), py::arg("Q"), py::arg("options") = HullOptions{}, Release(),
        "P ∩ Q; raises EmptySet when they do not meet");
  m.def("volume", &volume, py::arg("P"), Release());
  m.def("distance", &distance, py::arg("P"), py::arg("x"), Release());
  m.def("closest_point", &closest_point, py::arg("P"), py::arg("x"), Release());
  m.def("hausdorff_distance", &hausdorff_distance, py::arg("P"), py::arg("Q"), Release());
  py::class_<ChebyshevBall>(m, "ChebyshevBall", "the ball {x | |x - center| <= radius}")
      .def_property_readonly("center", copy_of(&ChebyshevBall::center))
      .def_readonly("radius", &ChebyshevBall::radius);
  m.def("chebyshev_ball", py::overload_cast<const MatrixRef&, const VectorRef&>(&chebyshev_ball), py::arg("H"),
        py::arg("d"), Release(), "largest ball inside {x | H x <= d}");
  m.def("chebyshev_ball", py::overload_cast<const Polytope&>(&chebyshev_ball), py::arg("P"), Release());
}

void bind_ellipsoid(py::module_& m) {
  py::class_<Ellipsoid>(m, "Ellipsoid",
                        "E = {c + R diag(r) u | |u| <= 1}: centre c, axes R (orthonormal columns), radii r >= 0 "
                        "(capkit/capacity/geometry/ellipsoid.hpp)")
      .def(py::init<const VectorRef&, const MatrixRef&, const VectorRef&>(), py::arg("center"), py::arg("axes"),
           py::arg("radii"))
      .def_static("from_shape_matrix", &Ellipsoid::from_shape_matrix, py::arg("center"), py::arg("S"))
      .def_property_readonly("dim", &Ellipsoid::dim)
      .def_property_readonly("center", &Ellipsoid::center)
      .def_property_readonly("axes", &Ellipsoid::axes, "dim x dim, a principal axis per column")
      .def_property_readonly("radii", &Ellipsoid::radii)
      .def("shape_matrix", &Ellipsoid::shape_matrix, "R diag(r^2) R^T")
      .def("__repr__", [](py::handle self) { return attribute_repr(self, "Ellipsoid", {"center", "radii"}); });
  m.def("support", py::overload_cast<const Ellipsoid&, const VectorRef&>(&support), py::arg("E"), py::arg("c"));
  m.def("support_point", py::overload_cast<const Ellipsoid&, const VectorRef&>(&support_point), py::arg("E"),
        py::arg("c"));
  m.def("contains", py::overload_cast<const Ellipsoid&, const VectorRef&, double>(&contains), py::arg("E"),
        py::arg("x"), py::arg("tolerance") = 1e-9);
  m.def("boundary_points", &boundary_points, py::arg("E"), py::arg("count"), "dim x count points on E's boundary");
}

void bind_alpha_wrap(py::module_& m) {
  py::class_<AlphaWrap>(m, "AlphaWrap",
                        "a closed, outward-oriented triangle mesh around a point set (CGAL's alpha wrap; "
                        "capkit/capacity/geometry/alpha_wrap.hpp)")
      .def_property_readonly("vertices", [](const AlphaWrap& w) { return Eigen::MatrixXd(w.mesh.vertices); },
                             "3 x v, a column per vertex")
      .def_property_readonly("faces", [](const AlphaWrap& w) { return Eigen::MatrixXi(w.mesh.faces); },
                             "k x 3 vertex indices, counter-clockwise seen from outside")
      .def_readonly("volume", &AlphaWrap::volume)
      .def_readonly("alpha", &AlphaWrap::alpha)
      .def_readonly("offset", &AlphaWrap::offset)
      .def("__repr__", [](const AlphaWrap& w) {
        return "AlphaWrap(" + std::to_string(w.mesh.vertices.cols()) + " vertices, " +
               std::to_string(w.mesh.faces.rows()) + " faces, volume=" + std::to_string(w.volume) +
               ", alpha=" + std::to_string(w.alpha) + ", offset=" + std::to_string(w.offset) + ")";
      });
  m.def(
      "alpha_wrap",
      [](const MatrixRef& points, std::optional<double> alpha, double offset) {
        return alpha_wrap(points, AlphaWrapOptions{alpha, offset});
      },
      py::arg("points"), py::arg("alpha") = py::none(), py::arg("offset") = AlphaWrapOptions{}.offset, Release(),
      "the alpha wrap of the columns of points (3 x n); alpha None: bounding-box diagonal / 5");
}

}  // namespace

void bind_geometry(py::module_& m) {
  bind_polytope(m);
  bind_ellipsoid(m);
  bind_alpha_wrap(m);
}

}  // namespace capkit::python
