#pragma once
/// The axes of capkit's charts (heat_map.hpp, line_chart.hpp): ticks at 1, 2 or 5 × 10^k, labelled
/// with 4 significant digits, on a rectangular plot area of an Svg.

#include <string>

#include "cli/pictures/svg.hpp"

namespace capkit::cli {

/// The plot area, in the Svg's user units (y downwards).
struct PlotArea {
  double left, top, width, height;
};

/// The smallest of 1, 2, 5 × 10^k at least range / count (range > 0).
[[nodiscard]] double nice_step(double range, int count);
/// A tick's label: 4 significant digits, 0 for a value within 1e-12 step of it.
[[nodiscard]] std::string tick_label(double value, double step);
/// Ticks and their labels along the bottom (horizontal) or the left side of `area`, for data from lo
/// to hi (lo < hi) across it.
void axis_ticks(Svg& svg, const PlotArea& area, double lo, double hi, bool horizontal);

}  // namespace capkit::cli
