#pragma once
/// @file
/// OpenSim's results of a motion checked against a capkit model: the muscle forces F_k of OpenSim's
/// static optimisation (`<model>_StaticOptimization_force.sto`, one column per muscle, N) times
/// capkit's moment arms N(q_k) must give OpenSim's inverse-dynamics generalised forces τ_k
/// (`<model>_InverseDynamics.sto`, columns `<coordinate>_moment` in N·m or `<coordinate>_force` in
/// N) — the identity N F = τ that static optimisation enforces at every frame k. It tests our moment
/// arms (and the model's muscle paths) against OpenSim's along a whole motion. For each independent
/// coordinate i, over the frames k of the motion that both files hold (rows matched by time, within
/// 1 % of the motion's smallest time step):
///
///     figure_i = 100 · max_k |(N(q_k) F_k)_i − τ_k,i| / max_k |τ_k,i|   (% of the peak),
///
/// passing when figure_i ≤ threshold (2 % by default); the RMS difference (N·m or N) is in the detail.
/// Rows of the force file marked `nan` (frames OpenSim's optimiser could not solve) are left out and
/// counted. Columns of the force file that name no muscle of the model (reserve actuators, say) are
/// not used and are named in the detail: with reserves the identity does not hold, and the figure
/// says by how much.
///
/// The postures q_k should be those OpenSim's tools used: the motion, low-pass filtered when their
/// setup filtered it (arm26: 6 Hz, multibody/motion_kinematics.hpp).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "capkit/multibody/storage.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/validation.hpp"

namespace capkit::musculoskeletal {

/// The two result files of OpenSim's tools for one motion.
struct OpenSimResultFiles {
  std::filesystem::path static_optimization_forces;  ///< <model>_StaticOptimization_force.sto
  std::filesystem::path inverse_dynamics;            ///< <model>_InverseDynamics.sto
};

/// The files in `dir` under OpenSim's default names for model `model_name`, each replaced by the
/// one in `given` when that is not empty (a relative given path is taken inside `dir`; an empty dir
/// takes the given paths as they are).
/// @throws InvalidArgument "opensim_result_files: <file>: no such file (OpenSim's static-optimisation
///         muscle forces, expected under OpenSim's name <model>_StaticOptimization_force.sto)" (or
///         "..., given by name)") for the first missing file, naming the file it looked for and what
///         it should hold; naming 'model_name' when it is empty and a default name is needed.
[[nodiscard]] OpenSimResultFiles opensim_result_files(const std::filesystem::path& dir, const std::string& model_name,
                                                      const OpenSimResultFiles& given = {});

/// The two tables, read (multibody::read_storage) and kept with their file names.
struct OpenSimResults {
  OpenSimResultFiles files;
  multibody::Storage static_optimization_forces;
  multibody::Storage inverse_dynamics;
};

/// @throws InvalidArgument "<file>:<line>: ..." from read_storage for a missing or malformed file.
[[nodiscard]] OpenSimResults read_opensim_results(const OpenSimResultFiles& files);

/// The difference of two series, ours − theirs (same length ≥ 1).
struct SeriesDifference {
  double rms = 0;   ///< √(mean (ours − theirs)²)
  double max = 0;   ///< max |ours − theirs|
  double peak = 0;  ///< max |theirs|
};
/// @throws InvalidArgument naming 'theirs' when the sizes differ or are 0.
[[nodiscard]] SeriesDifference series_difference(const Eigen::Ref<const Eigen::VectorXd>& ours,
                                                 const Eigen::Ref<const Eigen::VectorXd>& theirs);

/// The columns labelled `names[j] + suffix` of `table`, in that order (rows × names).
/// @throws InvalidArgument "<source>: no column '<label>' (...)" for the first label it lacks.
[[nodiscard]] Eigen::MatrixXd storage_columns(const multibody::Storage& table, const std::vector<std::string>& names,
                                              const std::string& suffix, const std::string& source);

struct OpenSimMomentsOptions {
  double threshold = 2.0;  ///< %, of each coordinate's peak |τ|
  WrapOptions wrapping;    ///< for the moment arms
};

/// The check of the file comment, one ValidationCheck per independent coordinate (name
/// "OpenSim moments <coordinate>", unit "%", posture empty), at the postures q (n × frames) at
/// `time` (frames, increasing).
/// @throws InvalidArgument naming the file and what is wrong: a muscle of the model without a
///         force column, a coordinate without an inverse-dynamics column, a row whose time matches
///         no frame of the motion (giving both times), no frame in common; or naming 'q' / 'time'
///         for sizes that do not fit the model.
[[nodiscard]] std::vector<ValidationCheck> check_opensim_moments(const Evaluator& evaluator,
                                                                 const Eigen::Ref<const Eigen::VectorXd>& time,
                                                                 const Eigen::Ref<const Eigen::MatrixXd>& q,
                                                                 const OpenSimResults& results,
                                                                 const OpenSimMomentsOptions& options = {});

}  // namespace capkit::musculoskeletal
