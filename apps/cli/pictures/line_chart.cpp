#include "cli/pictures/line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "capkit/capacity/errors.hpp"
#include "cli/pictures/plot_axes.hpp"

namespace capkit::cli {
namespace {

constexpr PlotArea kArea{90, 60, 620, 420};

}  // namespace

Svg line_chart(const LineChart& chart) {
  if (chart.x.size() == 0) throw InvalidArgument("line_chart: argument 'chart.x' is empty, expected the x values");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const LineSeries& s : chart.series) {
    if (s.y.size() != chart.x.size())
      throw InvalidArgument("line_chart: series '" + s.label + "' has " + std::to_string(s.y.size()) + " values for " +
                            std::to_string(chart.x.size()) + " x values");
    for (Eigen::Index i = 0; i < s.y.size(); ++i)
      if (std::isfinite(s.y(i))) lo = std::min(lo, s.y(i)), hi = std::max(hi, s.y(i));
  }
  if (!(lo <= hi)) throw InvalidArgument("line_chart: argument 'chart' has no finite value to draw");
  lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);  // the zero line in view
  const double pad = 0.05 * (hi > lo ? hi - lo : 1.0);
  lo -= pad, hi += pad;
  double x0 = chart.x.minCoeff(), x1 = chart.x.maxCoeff();
  if (!(x1 > x0)) x0 -= 0.5, x1 += 0.5;
  const auto at = [&](double x, double y) {
    return Eigen::Vector2d(kArea.left + (x - x0) / (x1 - x0) * kArea.width,
                           kArea.top + (1 - (y - lo) / (hi - lo)) * kArea.height);
  };
  Svg svg(760, 560);
  svg.title(chart.title);
  svg.text({380, 30}, chart.title, {15, "middle", "black", true});
  svg.rect({kArea.left, kArea.top}, kArea.width, kArea.height, {"black", 1});
  svg.line(at(x0, 0.0), at(x1, 0.0), {"#999999", 1, "none", 1, 1, "4 3"});
  axis_ticks(svg, kArea, x0, x1, true);
  axis_ticks(svg, kArea, lo, hi, false);
  svg.text({kArea.left + kArea.width / 2, kArea.top + kArea.height + 42}, chart.x_label, {12, "middle"});
  svg.text({28, kArea.top + kArea.height / 2}, chart.y_label, {12, "middle", "black", false, -90});
  for (std::size_t k = 0; k < chart.series.size(); ++k) {
    const LineSeries& s = chart.series[k];
    std::vector<Eigen::Vector2d> run;
    const auto flush = [&] {
      if (run.size() >= 2) {
        Eigen::Matrix2Xd points(2, static_cast<Eigen::Index>(run.size()));
        for (std::size_t i = 0; i < run.size(); ++i) points.col(static_cast<Eigen::Index>(i)) = run[i];
        svg.polygon(points, {s.colour, 2, "none", 1, 1, s.dash}, false);
      }
      run.clear();
    };
    for (Eigen::Index i = 0; i < s.y.size(); ++i) {
      if (std::isfinite(s.y(i))) run.push_back(at(chart.x(i), s.y(i)));
      else flush();
    }
    flush();
    const double y = kArea.top + 16 + 18 * static_cast<double>(k);
    svg.line({kArea.left + 12, y - 4}, {kArea.left + 42, y - 4}, {s.colour, 2, "none", 1, 1, s.dash});
    svg.text({kArea.left + 48, y}, s.label, {11});
  }
  return svg;
}

}  // namespace capkit::cli
