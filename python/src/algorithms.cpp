// The algorithms on bare matrices (capkit/capacity/algorithms/*.hpp) under their C++ names: hpsm,
// vepoli2, ichm, their options (keyword constructors with the C++ defaults), reports and results.
#include "bindings.hpp"

#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/algorithms/vepoli2.hpp"

namespace capkit::python {

namespace {

void bind_hpsm(py::module_& m) {
  py::class_<HpsmOptions>(m, "HpsmOptions", "options of hpsm (capkit/capacity/algorithms/hpsm.hpp)")
      .def(py::init([](double tolerance, std::int64_t max_facet_candidates) {
             return HpsmOptions{tolerance, max_facet_candidates};
           }),
           py::arg("tolerance") = HpsmOptions{}.tolerance,
           py::arg("max_facet_candidates") = HpsmOptions{}.max_facet_candidates)
      .def_readwrite("tolerance", &HpsmOptions::tolerance)
      .def_readwrite("max_facet_candidates", &HpsmOptions::max_facet_candidates)
      .def("__repr__", [](py::handle self) {
        return attribute_repr(self, "HpsmOptions", {"tolerance", "max_facet_candidates"});
      });
  py::class_<HpsmReport>(m, "HpsmReport", "what hpsm did")
      .def_readonly("rank", &HpsmReport::rank)
      .def_readonly("generators", &HpsmReport::generators)
      .def_readonly("facet_candidates", &HpsmReport::facet_candidates)
      .def("__repr__", [](py::handle self) {
        return attribute_repr(self, "HpsmReport", {"rank", "generators", "facet_candidates"});
      });
  bind_polytope_result<ZonotopeResult>(m, "HpsmResult", "hpsm's zonotope; inputs: the y (L x k) of each vertex");
  m.def("hpsm", py::overload_cast<const MatrixRef&, const VectorRef&, const VectorRef&, const HpsmOptions&>(&hpsm),
        py::arg("B"), py::arg("y_min"), py::arg("y_max"), py::arg("options") = HpsmOptions{},
        Release(), "the zonotope {B y | y_min <= y <= y_max} by the hyperplane shifting method");
}

void bind_vepoli2(py::module_& m) {
  py::class_<Vepoli2Options>(m, "Vepoli2Options", "options of vepoli2 (capkit/capacity/algorithms/vepoli2.hpp)")
      .def(py::init([](double tolerance, std::int64_t max_candidates) {
             return Vepoli2Options{tolerance, max_candidates};
           }),
           py::arg("tolerance") = Vepoli2Options{}.tolerance,
           py::arg("max_candidates") = Vepoli2Options{}.max_candidates)
      .def_readwrite("tolerance", &Vepoli2Options::tolerance)
      .def_readwrite("max_candidates", &Vepoli2Options::max_candidates)
      .def("__repr__", [](py::handle self) {
        return attribute_repr(self, "Vepoli2Options", {"tolerance", "max_candidates"});
      });
  py::class_<Vepoli2Report>(m, "Vepoli2Report", "what vepoli2 did")
      .def_readonly("candidates", &Vepoli2Report::candidates)
      .def_readonly("feasible", &Vepoli2Report::feasible)
      .def("__repr__", [](py::handle self) { return attribute_repr(self, "Vepoli2Report", {"candidates", "feasible"}); });
  bind_polytope_result<Vepoli2Result>(m, "Vepoli2Result", "vepoli2's polytope; inputs: b = A x (n x k) at each vertex");
  m.def("vepoli2", py::overload_cast<const MatrixRef&, const VectorRef&, const VectorRef&, const Vepoli2Options&>(&vepoli2),
        py::arg("A"), py::arg("b_min"), py::arg("b_max"),
        py::arg("options") = Vepoli2Options{}, Release(),
        "the vertices of {x | A x = b, b_min <= b <= b_max} by VEPOLI²");
}

void bind_ichm(py::module_& m) {
  py::class_<IchmProblem>(m, "IchmProblem",
                          "X = {P z | A z = B y + b, G_in y <= h_in, G_eq y = h_eq, y_min <= y <= y_max}; "
                          "empty P, b, G_in/h_in, G_eq/h_eq mean absent")
      .def(py::init([](Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::VectorXd y_min, Eigen::VectorXd y_max,
                       Eigen::MatrixXd P, Eigen::VectorXd b, Eigen::MatrixXd G_in, Eigen::VectorXd h_in,
                       Eigen::MatrixXd G_eq, Eigen::VectorXd h_eq) {
             return IchmProblem{std::move(A),    std::move(B), std::move(y_min), std::move(y_max),
                                std::move(P),    std::move(b), std::move(G_in),  std::move(h_in),
                                std::move(G_eq), std::move(h_eq)};
           }),
           py::arg("A"), py::arg("B"), py::arg("y_min"), py::arg("y_max"), py::arg("P") = Eigen::MatrixXd(),
           py::arg("b") = Eigen::VectorXd(), py::arg("G_in") = Eigen::MatrixXd(), py::arg("h_in") = Eigen::VectorXd(),
           py::arg("G_eq") = Eigen::MatrixXd(), py::arg("h_eq") = Eigen::VectorXd())
      .def_readwrite("A", &IchmProblem::A)
      .def_readwrite("B", &IchmProblem::B)
      .def_readwrite("y_min", &IchmProblem::y_min)
      .def_readwrite("y_max", &IchmProblem::y_max)
      .def_readwrite("P", &IchmProblem::P)
      .def_readwrite("b", &IchmProblem::b)
      .def_readwrite("G_in", &IchmProblem::G_in)
      .def_readwrite("h_in", &IchmProblem::h_in)
      .def_readwrite("G_eq", &IchmProblem::G_eq)
      .def_readwrite("h_eq", &IchmProblem::h_eq);
  const IchmOptions defaults;
  py::class_<IchmOptions>(m, "IchmOptions", "options of ichm (capkit/capacity/algorithms/ichm.hpp)")
      .def(py::init([](double tolerance, int max_lps, double relative_tolerance, bool compute_outer) {
             return IchmOptions{tolerance, max_lps, relative_tolerance, compute_outer};
           }),
           py::arg("tolerance") = defaults.tolerance, py::arg("max_lps") = defaults.max_lps,
           py::arg("relative_tolerance") = defaults.relative_tolerance,
           py::arg("compute_outer") = defaults.compute_outer)
      .def_readwrite("tolerance", &IchmOptions::tolerance)
      .def_readwrite("max_lps", &IchmOptions::max_lps)
      .def_readwrite("relative_tolerance", &IchmOptions::relative_tolerance)
      .def_readwrite("compute_outer", &IchmOptions::compute_outer)
      .def("__repr__", [](py::handle self) {
        return attribute_repr(self, "IchmOptions", {"tolerance", "max_lps", "relative_tolerance", "compute_outer"});
      });
  py::enum_<IchmFormulation>(m, "IchmFormulation")
      .value("eliminate_z", IchmFormulation::eliminate_z)
      .value("dual_in_z", IchmFormulation::dual_in_z);
  py::enum_<IchmStart>(m, "IchmStart")
      .value("cold", IchmStart::cold)
      .value("warm", IchmStart::warm)
      .value("cold_fallback", IchmStart::cold_fallback);
  py::class_<IchmReport>(m, "IchmReport", "what ichm did and what it guarantees")
      .def_readonly("formulation", &IchmReport::formulation)
      .def_readonly("start", &IchmReport::start)
      .def_readonly("start_note", &IchmReport::start_note)
      .def_readonly("vertices_from_bases", &IchmReport::vertices_from_bases)
      .def_readonly("facets_certified_by_bounds", &IchmReport::facets_certified_by_bounds)
      .def_readonly("lp_count", &IchmReport::lp_count)
      .def_readonly("simplex_iterations", &IchmReport::simplex_iterations)
      .def_readonly("hull_computations", &IchmReport::hull_computations)
      .def_readonly("rounds", &IchmReport::rounds)
      .def_readonly("affine_dimension", &IchmReport::affine_dimension)
      .def_readonly("tolerance_requested", &IchmReport::tolerance_requested)
      .def_readonly("tolerance_reached", &IchmReport::tolerance_reached)
      .def_readonly("converged", &IchmReport::converged)
      .def_readonly("lp_budget_exhausted", &IchmReport::lp_budget_exhausted)
      .def("summary", &IchmReport::summary)
      .def("__repr__", [](py::handle self) {
        return attribute_repr(self, "IchmReport",
                              {"lp_count", "tolerance_requested", "tolerance_reached", "converged", "lp_budget_exhausted"});
      });
  py::class_<IchmInputs>(m, "IchmInputs", "y (L x k) and z (m x k) at each vertex")
      .def_property_readonly("y", copy_of(&IchmInputs::y))
      .def_property_readonly("z", copy_of(&IchmInputs::z));
  bind_polytope_result<IchmResult>(m, "IchmResult", "ichm's inner polytope; inputs: y and z at each vertex");
  m.def("validate", &validate, py::arg("problem"), py::arg("where") = "ichm",
        "checks a problem's shapes and values as ichm does");
  py::class_<IchmWarmStart>(m, "IchmWarmStart",
                            "what one ichm solve leaves for the next, nearby one (a motion's next frame); "
                            "empty: the next solve is cold")
      .def(py::init<>())
      .def("empty", &IchmWarmStart::empty)
      .def("clear", &IchmWarmStart::clear)
      .def_property_readonly("vertex_count", &IchmWarmStart::vertex_count)
      .def_property_readonly("facet_count", &IchmWarmStart::facet_count);
  m.def("ichm", py::overload_cast<const IchmProblem&, const IchmOptions&>(&ichm), py::arg("problem"),
        py::arg("options") = IchmOptions{}, Release(),
        "the polytope X of an IchmProblem by the iterative convex hull method");
  m.def("ichm", py::overload_cast<const IchmProblem&, const IchmOptions&, IchmWarmStart&>(&ichm),
        py::arg("problem"), py::arg("options"), py::arg("warm_start"), Release(),
        "the same, warm-started from the previous solve of a nearby problem (warm_start is then this solve's)");
}

}  // namespace

void bind_algorithms(py::module_& m) {
  bind_hpsm(m);
  bind_vepoli2(m);
  bind_ichm(m);
}

}  // namespace capkit::python
