// capkit::studies (apps/studies/): the sweep's posture sets and its rows, the same code as
// `capkit sweep` (the CLI), so that capkit.sweep returns the same table (same columns, same values,
// same bytes). Compiled when the studies library is part of the build.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include "capkit/musculoskeletal/evaluator.hpp"
#include "studies/posture_set.hpp"
#include "studies/sweep_row.hpp"

namespace capkit::python {

namespace {

namespace msk = musculoskeletal;

// The CSV lines of the postures (labels[k], Q.col(k)), computed with one workspace.
std::vector<std::string> csv_rows(const studies::Sweep& sweep, const std::vector<std::string>& labels,
                                  const Eigen::Ref<const Eigen::MatrixXd>& Q) {
  if (static_cast<Eigen::Index>(labels.size()) != Q.cols())
    throw InvalidArgument("Sweep.csv_rows: argument 'labels' has " + std::to_string(labels.size()) +
                          " entries, expected one per column of 'Q' (" + std::to_string(Q.cols()) + ")");
  msk::Workspace workspace(sweep.evaluator());
  std::vector<std::string> lines;
  lines.reserve(labels.size());
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const studies::Posture posture{labels[k], Q.col(static_cast<Eigen::Index>(k))};
    lines.push_back(sweep.csv_row(sweep.row(workspace, posture)));
  }
  return lines;
}

}  // namespace

void bind_studies(py::module_& m) {
  py::enum_<studies::AngleUnit>(m, "AngleUnit").value("rad", studies::AngleUnit::rad).value("deg", studies::AngleUnit::deg);
  py::class_<studies::PostureSet>(m, "PostureSet", "the postures of a posture file, in file order")
      .def_readonly("label_column", &studies::PostureSet::label_column, "'posture' (names) or 'time_s'")
      .def_property_readonly("labels",
                             [](const studies::PostureSet& set) {
                               std::vector<std::string> out;
                               for (const studies::Posture& p : set.postures) out.push_back(p.label);
                               return out;
                             })
      .def_property_readonly("Q", [](const studies::PostureSet& set) {
        const Eigen::Index n = set.postures.empty() ? 0 : set.postures.front().q.size();
        Eigen::MatrixXd Q(n, static_cast<Eigen::Index>(set.postures.size()));
        for (std::size_t k = 0; k < set.postures.size(); ++k) Q.col(static_cast<Eigen::Index>(k)) = set.postures[k].q;
        return Q;
      }, "n x k, a posture per column");
  m.def(
      "read_postures",
      [](const std::filesystem::path& file, const msk::Evaluator& evaluator, studies::AngleUnit angles) {
        return studies::read_postures(file, evaluator, {angles});
      },
      py::arg("file"), py::arg("evaluator"), py::arg("angles") = studies::AngleUnit::rad, Release(),
      "a posture CSV for the model of evaluator (docs/studies.md)");
  py::enum_<studies::SweepSet>(m, "SweepSet")
      .value("force", studies::SweepSet::force)
      .value("velocity", studies::SweepSet::velocity)
      .value("acceleration", studies::SweepSet::acceleration);
  py::class_<studies::SweepOptions>(m, "SweepOptions", "the sets, their capacity options and the frame of a sweep")
      .def(py::init([](std::vector<studies::SweepSet> sets, const msk::HumanCapacityOptions& capacity, std::string frame,
                       std::vector<std::pair<std::string, Eigen::Vector3d>> directions) {
             return studies::SweepOptions{std::move(sets), capacity, std::move(frame), std::move(directions)};
           }),
           py::arg("sets") = std::vector<studies::SweepSet>{studies::SweepSet::force},
           py::arg("capacity") = msk::HumanCapacityOptions{}, py::arg("frame") = "",
           py::arg("directions") = std::vector<std::pair<std::string, Eigen::Vector3d>>{})
      .def_readwrite("sets", &studies::SweepOptions::sets)
      .def_readwrite("capacity", &studies::SweepOptions::capacity)
      .def_readwrite("frame", &studies::SweepOptions::frame)
      .def_readwrite("directions", &studies::SweepOptions::directions,
                     "[(name, (x, y, z))]: a column force_along_<name>_N each");
  py::class_<studies::Sweep>(m, "Sweep", "the rows of a sweep of one model (studies/sweep_row.hpp)")
      .def(py::init<msk::Evaluator, studies::SweepOptions>(), py::arg("evaluator"), py::arg("options"), Release())
      .def_property_readonly("columns", &studies::Sweep::columns, "the columns after the label column")
      .def_property_readonly("task_space", &studies::Sweep::task_space)
      .def("csv_header", &studies::Sweep::csv_header, py::arg("label_column"), "the header line of capkit sweep")
      .def("csv_rows", &csv_rows, py::arg("labels"), py::arg("Q"), Release(),
           "the CSV lines of capkit sweep for the postures Q (n x k, labels: one per column)");
}

}  // namespace capkit::python
