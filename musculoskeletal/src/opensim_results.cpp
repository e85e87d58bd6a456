// OpenSim's static-optimisation forces times our moment arms against its inverse dynamics
// (opensim_results.hpp).
#include "capkit/musculoskeletal/opensim_results.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "capkit/capacity/checks.hpp"

namespace capkit::musculoskeletal {
namespace {

using checks::formatted;

std::filesystem::path result_file(const std::filesystem::path& dir, const std::string& model_name,
                                  const std::filesystem::path& given, const std::string& suffix,
                                  const std::string& what) {
  const std::string where = "opensim_result_files";
  std::filesystem::path path;
  if (!given.empty()) {
    path = given.is_relative() && !dir.empty() ? dir / given : given;
  } else {
    if (model_name.empty())
      checks::fail(where, "model_name", "is empty: give the " + what + " file by its name");
    path = dir / (model_name + "_" + suffix + ".sto");
  }
  if (!std::filesystem::is_regular_file(path))
    throw InvalidArgument(where + ": " + path.string() + ": no such file (OpenSim's " + what + ", " +
                          (given.empty() ? "expected under OpenSim's name <model>_" + suffix + ".sto" : "given by name") +
                          ")");
  return path;
}

// For each row of `table`, the frame of `time` at the same time (within `tolerance`).
std::vector<Eigen::Index> matching_frames(const multibody::Storage& table, const std::string& source,
                                          const Eigen::Ref<const Eigen::VectorXd>& time, double tolerance) {
  std::vector<Eigen::Index> frames(static_cast<std::size_t>(table.time.size()));
  const double* begin = time.data();
  const double* end = begin + time.size();
  for (Eigen::Index r = 0; r < table.time.size(); ++r) {
    const double t = table.time(r);
    const double* next = std::lower_bound(begin, end, t);
    Eigen::Index best = -1;
    for (const double* c : {next - 1, next})
      if (c >= begin && c < end && (best < 0 || std::abs(*c - t) < std::abs(time(best) - t))) best = c - begin;
    if (best < 0 || std::abs(time(best) - t) > tolerance)
      throw InvalidArgument(source + ": row " + std::to_string(r + 1) + " at time " + formatted(t) +
                            " s matches no frame of the motion (nearest: " +
                            (best < 0 ? std::string("none") : formatted(time(best)) + " s") +
                            "): the results are not of this motion");
    frames[static_cast<std::size_t>(r)] = best;
  }
  return frames;
}

// "<coordinate>_moment" or "<coordinate>_force": the inverse-dynamics column of each coordinate.
Eigen::MatrixXd generalised_forces(const multibody::Storage& id, const std::vector<std::string>& coordinates,
                                   const std::string& source) {
  Eigen::MatrixXd out(id.data.rows(), static_cast<Eigen::Index>(coordinates.size()));
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    Eigen::Index c = id.column(coordinates[i] + "_moment");
    if (c < 0) c = id.column(coordinates[i] + "_force");
    if (c < 0)
      throw InvalidArgument(source + ": no column '" + coordinates[i] + "_moment' or '" + coordinates[i] +
                            "_force' (the inverse dynamics of coordinate '" + coordinates[i] + "')");
    out.col(static_cast<Eigen::Index>(i)) = id.data.col(c);
  }
  return out;
}

ValidationCheck coordinate_check(const std::string& coordinate, const SeriesDifference& d, std::size_t frames,
                                 const std::string& unit, const std::string& notes, double threshold) {
  ValidationCheck c{"OpenSim moments " + coordinate, ""};
  c.figure = d.peak > 0 ? 100 * d.max / d.peak : (d.max > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  c.threshold = threshold;
  c.unit = "%";
  c.passed = c.figure <= threshold;
  c.detail = "OpenSim's static-optimisation forces x our moment arms vs OpenSim's inverse dynamics over " +
             std::to_string(frames) + " frames: max difference " + formatted(d.max) + " " + unit + " = " +
             formatted(c.figure) + " % of the peak " + formatted(d.peak) + " " + unit + ", RMS " +
             formatted(d.rms) + " " + unit + notes;
  return c;
}

}  // namespace

OpenSimResultFiles opensim_result_files(const std::filesystem::path& dir, const std::string& model_name,
                                        const OpenSimResultFiles& given) {
  return {result_file(dir, model_name, given.static_optimization_forces, "StaticOptimization_force",
                      "static-optimisation muscle forces"),
          result_file(dir, model_name, given.inverse_dynamics, "InverseDynamics", "inverse-dynamics moments")};
}

OpenSimResults read_opensim_results(const OpenSimResultFiles& files) {
  return {files, multibody::read_storage(files.static_optimization_forces),
          multibody::read_storage(files.inverse_dynamics)};
}

SeriesDifference series_difference(const Eigen::Ref<const Eigen::VectorXd>& ours,
                                   const Eigen::Ref<const Eigen::VectorXd>& theirs) {
  if (theirs.size() == 0 || theirs.size() != ours.size())
    checks::fail("series_difference", "theirs", "has " + std::to_string(theirs.size()) + " values, expected " +
                                                    std::to_string(ours.size()) + " (those of 'ours', at least one)");
  const Eigen::VectorXd d = ours - theirs;
  return {std::sqrt(d.squaredNorm() / static_cast<double>(d.size())), d.cwiseAbs().maxCoeff(),
          theirs.cwiseAbs().maxCoeff()};
}

Eigen::MatrixXd storage_columns(const multibody::Storage& table, const std::vector<std::string>& names,
                                const std::string& suffix, const std::string& source) {
  Eigen::MatrixXd out(table.data.rows(), static_cast<Eigen::Index>(names.size()));
  for (std::size_t j = 0; j < names.size(); ++j) {
    const Eigen::Index c = table.column(names[j] + suffix);
    if (c < 0)
      throw InvalidArgument(source + ": no column '" + names[j] + suffix + "' (" + std::to_string(table.labels.size()) +
                            " columns: expected one per name of the model)");
    out.col(static_cast<Eigen::Index>(j)) = table.data.col(c);
  }
  return out;
}

std::vector<ValidationCheck> check_opensim_moments(const Evaluator& evaluator,
                                                   const Eigen::Ref<const Eigen::VectorXd>& time,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& q,
                                                   const OpenSimResults& results,
                                                   const OpenSimMomentsOptions& options) {
  const std::string where = "check_opensim_moments";
  const Eigen::Index n = evaluator.dof(), frames = time.size();
  checks::shape(where, "q", q, n, frames, "(one row per independent coordinate, one column per time)");
  checks::finite(where, "time", time);
  for (Eigen::Index k = 1; k < frames; ++k)
    if (!(time(k) > time(k - 1))) checks::fail(where, "time", "does not increase at frame " + std::to_string(k + 1));
  if (!(options.threshold > 0)) checks::fail(where, "options.threshold", "is " + formatted(options.threshold) + ", expected > 0 %");
  const std::string so_file = results.files.static_optimization_forces.string();
  const std::string id_file = results.files.inverse_dynamics.string();
  const std::vector<std::string> muscles = evaluator.muscle_names(), &coordinates = evaluator.coordinate_names();
  const Eigen::MatrixXd F = storage_columns(results.static_optimization_forces, muscles, "", so_file);
  const Eigen::MatrixXd tau = generalised_forces(results.inverse_dynamics, coordinates, id_file);

  double step = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 1; k < frames; ++k) step = std::min(step, time(k) - time(k - 1));
  const double tolerance = std::isfinite(step) ? 0.01 * step : 1e-6;
  const std::vector<Eigen::Index> so_frames =
      matching_frames(results.static_optimization_forces, so_file, time, tolerance);
  const std::vector<Eigen::Index> id_frames = matching_frames(results.inverse_dynamics, id_file, time, tolerance);

  // The frames both files hold, the force rows that are not nan.
  std::vector<Eigen::Index> id_row_of_frame(static_cast<std::size_t>(frames), -1);
  for (std::size_t r = 0; r < id_frames.size(); ++r) id_row_of_frame[static_cast<std::size_t>(id_frames[r])] = static_cast<Eigen::Index>(r);
  std::vector<std::array<Eigen::Index, 3>> compared;  // frame, force row, ID row
  std::size_t unsolved = 0;
  for (std::size_t r = 0; r < so_frames.size(); ++r) {
    const Eigen::Index frame = so_frames[r], id_row = id_row_of_frame[static_cast<std::size_t>(frame)];
    if (id_row < 0) continue;
    if (!F.row(static_cast<Eigen::Index>(r)).allFinite() || !tau.row(id_row).allFinite()) {
      ++unsolved;
      continue;
    }
    compared.push_back({frame, static_cast<Eigen::Index>(r), id_row});
  }
  if (compared.empty())
    throw InvalidArgument(where + ": " + so_file + " and " + id_file +
                          " have no frame of the motion in common (with numbers in every column)");

  const auto m = static_cast<Eigen::Index>(compared.size());
  Eigen::MatrixXd ours(m, n), theirs(m, n);
  EvaluationOptions eval;
  eval.mass_matrix = false;
  eval.wrapping = options.wrapping;
  Workspace workspace(evaluator);
  for (Eigen::Index j = 0; j < m; ++j) {
    const auto& [frame, so_row, id_row] = compared[static_cast<std::size_t>(j)];
    const Evaluation e = evaluate(evaluator, workspace, q.col(frame), {multibody::ground_body}, eval);
    ours.row(j) = (e.N * F.row(so_row).transpose()).transpose();
    theirs.row(j) = tau.row(id_row);
  }

  std::string notes;
  if (unsolved) notes += "; " + std::to_string(unsolved) + " frames left out (nan: not solved by OpenSim)";
  std::vector<std::string> unused;
  for (std::size_t c = 1; c < results.static_optimization_forces.labels.size(); ++c) {
    const std::string& label = results.static_optimization_forces.labels[c];
    if (std::find(muscles.begin(), muscles.end(), label) == muscles.end()) unused.push_back(label);
  }
  if (!unused.empty()) {
    notes += "; force columns of no muscle, not used (reserve actuators?):";
    for (std::size_t k = 0; k < unused.size(); ++k) notes += (k ? ", " : " ") + unused[k];
  }
  std::vector<ValidationCheck> out;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string& name = coordinates[static_cast<std::size_t>(i)];
    const bool rotational = results.inverse_dynamics.column(name + "_moment") >= 0;
    out.push_back(coordinate_check(name, series_difference(ours.col(i), theirs.col(i)), compared.size(),
                                   rotational ? "N m" : "N", notes, options.threshold));
  }
  return out;
}

}  // namespace capkit::musculoskeletal
