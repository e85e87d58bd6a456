#pragma once
/// The posture and end-effector frame of a musculoskeletal model chosen on the command line
/// (--posture NAME | --q "v1 ...", --frame NAME), shared by `capkit analyse` and `capkit compare`.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "capkit/multibody/default_end_effector.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"

namespace capkit::cli {

struct HumanPosture {
  Eigen::VectorXd q;
  std::string name;   ///< the posture's name, "q" for --q, "default" otherwise
  std::string frame;  ///< --frame, else the model's default end effector (multibody::default_end_effector)
  std::string frame_note;  ///< how the frame was chosen (frame_note)
};

/// How the end effector was chosen, in the words of the command line: "frame: marker
/// 'r_radius_styloid' (a marker named for the hand; --frame to choose)", "frame: body 'hand' (--frame)".
[[nodiscard]] std::string frame_note(const multibody::EndEffectorChoice& end_effector);

/// q checked against the coordinate ranges of the model (studies/posture_range.hpp): returned as
/// it is, or with its clamped coordinates at their bound and a warning on stderr.
/// @throws InvalidArgument "<option>: posture '<name>': coordinate '...' = ... is outside its range
///         [...]" when a coordinate the model does not clamp is outside its range.
[[nodiscard]] Eigen::VectorXd checked_posture(const multibody::Evaluator& evaluator,
                                              const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& name,
                                              const std::string& option);

/// The named posture, or q, or the default posture, checked against the ranges (checked_posture);
/// the frame, or the model's default end effector.
/// @throws UsageError for a q of the wrong size;
///         the evaluator's errors for an unknown posture name; InvalidArgument for a posture out of
///         range.
[[nodiscard]] HumanPosture human_posture(const musculoskeletal::Evaluator& evaluator, const std::string& posture,
                                         const std::optional<Eigen::VectorXd>& q, const std::string& frame);

}  // namespace capkit::cli
