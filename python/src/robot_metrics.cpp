// capkit::metrics::robot (capkit/capacity/metrics/robot_metrics.hpp, reachable_space.hpp) under
// its C++ names and argument order (min before max; t_bias the torque the actuators must also
// supply: tau = J^T f + t_bias), and the result family every capacity metric returns.
#include "bindings.hpp"

#include <optional>
#include <tuple>

#include "capkit/capacity/metrics/reachable_space.hpp"
#include "capkit/capacity/metrics/robot_metrics.hpp"

namespace capkit::python {

namespace {

void bind_polytopes(py::module_& m) {
  namespace robot = metrics::robot;
  m.def("velocity_polytope",
        py::overload_cast<const MatrixRef&, const VectorRef&, const VectorRef&, const HpsmOptions&>(&robot::velocity_polytope),
        py::arg("J"), py::arg("dq_min"), py::arg("dq_max"),
        py::arg("options") = HpsmOptions{}, Release(), "{J dq | dq_min <= dq <= dq_max} (HPSM)");
  m.def(
      "acceleration_polytope",
      [](const MatrixRef& J, const MatrixRef& M, const VectorRef& t_min, const VectorRef& t_max,
         const OptionalVector& t_bias, const HpsmOptions& options) {
        return robot::acceleration_polytope(J, M, t_min, t_max, or_empty(t_bias), options);
      },
      py::arg("J"), py::arg("M"), py::arg("t_min"), py::arg("t_max"), py::arg("t_bias") = py::none(),
      py::arg("options") = HpsmOptions{}, Release(), "{J M^-1 (tau - t_bias) | t_min <= tau <= t_max} (HPSM)");
  m.def(
      "force_polytope",
      [](const MatrixRef& J, const VectorRef& t_min, const VectorRef& t_max, const OptionalVector& t_bias,
         const Vepoli2Options& options) { return robot::force_polytope(J, t_min, t_max, or_empty(t_bias), options); },
      py::arg("J"), py::arg("t_min"), py::arg("t_max"), py::arg("t_bias") = py::none(),
      py::arg("options") = Vepoli2Options{}, Release(), "{f | J^T f + t_bias = tau, t_min <= tau <= t_max} (VEPOLI²)");
  const auto two_arms = [](auto function) {
    return [function](const MatrixRef& J1, const MatrixRef& J2, const VectorRef& t1_min, const VectorRef& t1_max,
                      const VectorRef& t2_min, const VectorRef& t2_max, const OptionalVector& t1_bias,
                      const OptionalVector& t2_bias, const Vepoli2Options& options) {
      return function(J1, J2, t1_min, t1_max, t2_min, t2_max, or_empty(t1_bias), or_empty(t2_bias), options);
    };
  };
  const auto two_arm_args = [](auto&&... extra) {
    return std::make_tuple(py::arg("J1"), py::arg("J2"), py::arg("t1_min"), py::arg("t1_max"), py::arg("t2_min"),
                           py::arg("t2_max"), py::arg("t1_bias") = py::none(), py::arg("t2_bias") = py::none(),
                           py::arg("options") = Vepoli2Options{}, extra...);
  };
  std::apply([&](auto&&... args) {
    m.def("force_polytope_sum", two_arms(&robot::force_polytope_sum), args...);
  }, two_arm_args(Release(), "the Minkowski sum of two arms' force polytopes"));
  std::apply([&](auto&&... args) {
    m.def("force_polytope_intersection", two_arms(&robot::force_polytope_intersection), args...);
  }, two_arm_args(Release(), "the forces both arms can apply (VEPOLI² on the stacked constraints)"));
}

void bind_ellipsoids(py::module_& m) {
  namespace robot = metrics::robot;
  // the value functions (each has an overload writing into an existing Ellipsoid, for C++ loops)
  m.def("velocity_ellipsoid", py::overload_cast<const MatrixRef&, const VectorRef&>(&robot::velocity_ellipsoid),
        py::arg("J"), py::arg("dq_max"), Release(), "{J dq | |diag(dq_max)^-1 dq| <= 1}");
  m.def("acceleration_ellipsoid",
        py::overload_cast<const MatrixRef&, const MatrixRef&, const VectorRef&>(&robot::acceleration_ellipsoid),
        py::arg("J"), py::arg("M"), py::arg("t_max"), Release(), "{J M^-1 tau | |diag(t_max)^-1 tau| <= 1}");
  m.def("force_ellipsoid", py::overload_cast<const MatrixRef&, const VectorRef&>(&robot::force_ellipsoid),
        py::arg("J"), py::arg("t_max"), Release(),
        "{f | |diag(t_max)^-1 J^T f| <= 1}");
}

void bind_reachable_space(py::module_& m) {
  using Problem = metrics::robot::ReachableSpaceProblem;
  py::class_<Problem>(m, "ReachableSpaceProblem",
                      "the inputs of reachable_space_approximation; empty (None) optional vectors are absent")
      .def(py::init([](Eigen::MatrixXd J, Eigen::MatrixXd M, OptionalVector q0, double horizon, Eigen::VectorXd t_min,
                       Eigen::VectorXd t_max, OptionalVector t_bias, OptionalVector dq_min, OptionalVector dq_max,
                       OptionalVector q_min, OptionalVector q_max, std::optional<Eigen::MatrixXd> A_x,
                       OptionalVector b_x, OptionalVector x0) {
             Problem p;
             p.J = std::move(J);
             p.M = std::move(M);
             p.q0 = or_empty(q0);
             p.horizon = horizon;
             p.t_min = std::move(t_min);
             p.t_max = std::move(t_max);
             p.t_bias = or_empty(t_bias);
             p.dq_min = or_empty(dq_min);
             p.dq_max = or_empty(dq_max);
             p.q_min = or_empty(q_min);
             p.q_max = or_empty(q_max);
             p.A_x = A_x ? *A_x : Eigen::MatrixXd();
             p.b_x = or_empty(b_x);
             p.x0 = or_empty(x0);
             return p;
           }),
           py::arg("J"), py::arg("M"), py::arg("q0") = py::none(), py::arg("horizon"), py::arg("t_min"),
           py::arg("t_max"), py::arg("t_bias") = py::none(), py::arg("dq_min") = py::none(),
           py::arg("dq_max") = py::none(), py::arg("q_min") = py::none(), py::arg("q_max") = py::none(),
           py::arg("A_x") = py::none(), py::arg("b_x") = py::none(), py::arg("x0") = py::none())
      .def_readwrite("J", &Problem::J)
      .def_readwrite("M", &Problem::M)
      .def_readwrite("q0", &Problem::q0)
      .def_readwrite("horizon", &Problem::horizon)
      .def_readwrite("t_min", &Problem::t_min)
      .def_readwrite("t_max", &Problem::t_max)
      .def_readwrite("t_bias", &Problem::t_bias)
      .def_readwrite("dq_min", &Problem::dq_min)
      .def_readwrite("dq_max", &Problem::dq_max)
      .def_readwrite("q_min", &Problem::q_min)
      .def_readwrite("q_max", &Problem::q_max)
      .def_readwrite("A_x", &Problem::A_x)
      .def_readwrite("b_x", &Problem::b_x)
      .def_readwrite("x0", &Problem::x0);
  m.def("reachable_space_problem", &metrics::robot::reachable_space_problem, py::arg("problem"),
        "the reachable space in ICHM's general form (y = dq)");
  m.def(
      "reachable_space_approximation",
      [](const metrics::robot::ReachableSpaceProblem& problem, const IchmOptions& options) {
        return metrics::robot::reachable_space_approximation(problem, options);
      },
      py::arg("problem"),
        py::arg("options") = IchmOptions{}, Release(),
        "the reachable space over the horizon, linearised at q0 (ICHM; Skuric et al., HFR 2022)");
}

}  // namespace

void bind_metric_results(py::module_& m) {
  py::class_<VertexInputs>(m, "VertexInputs",
                           "the joint and muscle quantities at each vertex (a column per vertex; 0 x 0 when the "
                           "set is not made of them)")
      .def_property_readonly("joint_torques", copy_of(&VertexInputs::joint_torques))
      .def_property_readonly("joint_velocities", copy_of(&VertexInputs::joint_velocities))
      .def_property_readonly("joint_accelerations", copy_of(&VertexInputs::joint_accelerations))
      .def_property_readonly("joint_displacements", copy_of(&VertexInputs::joint_displacements))
      .def_property_readonly("muscle_forces", copy_of(&VertexInputs::muscle_forces))
      .def_property_readonly("muscle_velocities", copy_of(&VertexInputs::muscle_velocities));
  bind_polytope_result<CapacityPolytope<HpsmReport>>(m, "HpsmCapacityPolytope", "a capacity polytope computed by HPSM");
  bind_polytope_result<CapacityPolytope<Vepoli2Report>>(m, "Vepoli2CapacityPolytope",
                                                        "a capacity polytope computed by VEPOLI²");
  bind_polytope_result<CapacityPolytope<IchmReport>>(m, "IchmCapacityPolytope",
                                                     "a capacity polytope computed by ICHM (an inner approximation)");
}

void bind_robot_metrics(py::module_& m) {
  bind_polytopes(m);
  bind_ellipsoids(m);
  bind_reachable_space(m);
}

}  // namespace capkit::python
