#pragma once
/// A line chart: one or more curves y(x) over a common x, with axes, ticks, units, the zero line
/// and a legend (top left) — the joint strength curves of `capkit strength-curves`.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cli/pictures/svg.hpp"

namespace capkit::cli {

struct LineSeries {
  std::string label;
  Eigen::VectorXd y;  ///< one value per x (NaN: a gap)
  std::string colour = "#1f77b4";
  std::string dash{};
};

struct LineChart {
  std::string title, x_label, y_label;  ///< the labels with their units, e.g. "elbow_flexion (deg)"
  Eigen::VectorXd x;                    ///< increasing
  std::vector<LineSeries> series;
};

/// The chart, 760 × 560. @throws InvalidArgument for no x, a series of another length, or no
/// finite value at all.
[[nodiscard]] Svg line_chart(const LineChart& chart);

}  // namespace capkit::cli
