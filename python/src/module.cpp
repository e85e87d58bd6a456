// capkit._core: the compiled part of the Python module capkit (see bindings.hpp). Its submodules
// follow the C++ layers (docs/conventions.md, "Names: each says its layer"):
//   capkit._core                     geometry (Polytope, Ellipsoid, ...) and algorithms (hpsm, vepoli2, ichm)
//   capkit._core.metrics.robot       metrics::robot, capkit's argument order (min before max)
//   capkit._core.metrics.human       metrics::human
//   capkit._core.multibody           multibody evaluation results
//   capkit._core.musculoskeletal     musculoskeletal models: load_model, Evaluator, human_capacity
//   capkit._core.robots              URDF robots: load_urdf, Robot, robot_capacity
//   capkit._core.studies             the sweep's table of metrics per posture
#include "bindings.hpp"

namespace capkit::python {

std::string attribute_repr(const py::handle& self, const char* name, std::initializer_list<const char*> fields) {
  std::string text = std::string(name) + "(";
  bool first = true;
  for (const char* field : fields) {
    text += (first ? "" : ", ") + std::string(field) + "=" + py::repr(self.attr(field)).cast<std::string>();
    first = false;
  }
  return text + ")";
}

}  // namespace capkit::python

PYBIND11_MODULE(_core, m) {
  namespace cp = capkit::python;
  m.doc() = "capkit's C++ library: sets on matrices, the algorithms, and the model layers";
  m.attr("__version__") = CAPKIT_VERSION;  // CMakeLists.txt's project(VERSION)
  cp::bind_errors(m);
  cp::bind_geometry(m);
  cp::bind_algorithms(m);
  auto metrics = m.def_submodule("metrics", "capacity metrics on matrices (capkit::metrics)");
  cp::bind_metric_results(metrics);
  auto robot = metrics.def_submodule("robot", "robot arm metrics on matrices (capkit::metrics::robot)");
  cp::bind_robot_metrics(robot);
  auto human = metrics.def_submodule("human", "human musculoskeletal metrics on matrices (capkit::metrics::human)");
  cp::bind_human_metrics(human);
#ifdef CAPKIT_WITH_MUSCULOSKELETAL
  auto multibody = m.def_submodule("multibody", "multibody evaluation (capkit::multibody)");
  cp::bind_multibody(multibody);
  auto msk = m.def_submodule("musculoskeletal", "musculoskeletal models (capkit::musculoskeletal)");
  cp::bind_musculoskeletal(msk);
#endif
#ifdef CAPKIT_WITH_ROBOTS
  auto robots = m.def_submodule("robots", "URDF robots (capkit::robots)");
  cp::bind_robots(robots);
#endif
#ifdef CAPKIT_WITH_STUDIES
  auto studies = m.def_submodule("studies", "sweeps of a model over postures (capkit::studies)");
  cp::bind_studies(studies);
#endif
}
