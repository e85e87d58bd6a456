#pragma once
/// The options of `capkit analyse`, for both model kinds: a musculoskeletal model (.yaml, .osim;
/// analyse_command.cpp) and a robot (.urdf; analyse_robot.hpp).

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "cli/pictures/picture_output.hpp"

namespace capkit::cli {

struct AnalyseArguments {
  std::filesystem::path model, out;
  std::string posture, frame;                 ///< musculoskeletal models
  std::optional<Eigen::VectorXd> q;
  std::optional<std::vector<int>> task_axes;  ///< musculoskeletal models
  std::string base_link, tip_link;            ///< robots: the chain (robots::UrdfChainOptions)
  Eigen::Vector3d tool_offset = Eigen::Vector3d::Zero();
  std::optional<double> horizon;              ///< robots: the reachable spaces' time horizon, s
  bool wrap_reachable = false;                ///< robots: --reachable wrap (also the alpha wrap)
  PictureOptions pictures;
};

/// Parses the arguments after `analyse`. @throws UsageError for a bad command line, or an option of
/// the other model kind (--posture, --frame, --task-axes for a robot; --base, --tip, --tool,
/// --horizon, --reachable for a musculoskeletal model).
[[nodiscard]] AnalyseArguments parse_analyse_arguments(const std::vector<std::string>& args);

}  // namespace capkit::cli
