#pragma once
/// A heat map of a scalar over two parameters (`capkit plot`, the workspace map of a sweep): each
/// point (x_k, y_k) coloured by value_k on a colour scale (viridis, low = dark blue, high = yellow)
/// shown in a colour bar with its unit; missing values (NaN, e.g. a posture whose set failed) in
/// grey. The points are the cells of the grid of their distinct x and y values (cell edges half way
/// to the neighbours), so a regular or irregular grid is drawn without gaps.

#include <Eigen/Core>
#include <string>

#include "cli/pictures/svg.hpp"

namespace capkit::cli {

struct HeatMap {
  std::string title;
  std::string x_label, y_label, value_label;  ///< with their units, e.g. "elbow flexion [rad]"
  Eigen::VectorXd x, y, value;                ///< one entry per point
};

inline constexpr double kHeatMapWidth = 800, kHeatMapHeight = 600;

/// The colour of t ∈ [0, 1] on the viridis scale, "#rrggbb" (t clamped).
[[nodiscard]] std::string viridis(double t);

/// The picture (kHeatMapWidth × kHeatMapHeight).
/// @throws InvalidArgument when x, y and value differ in size or are empty, x or y is not finite,
///         or no value is finite.
[[nodiscard]] Svg heat_map(const HeatMap& map);

}  // namespace capkit::cli
