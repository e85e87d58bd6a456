#include "cli/pictures/heat_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "capkit/capacity/errors.hpp"
#include "cli/pictures/plot_axes.hpp"

namespace capkit::cli {
namespace {

// Plot area and colour bar, px.
constexpr double kLeft = 90, kTop = 60, kWidth = 560, kHeight = 460, kBarLeft = 690, kBarWidth = 22;
constexpr PlotArea kArea{kLeft, kTop, kWidth, kHeight};

// The distinct values of v (sorted) and the edges of their cells (one more than the values).
struct Cells {
  std::vector<double> values, edges;
  [[nodiscard]] std::size_t index(double x) const {
    return static_cast<std::size_t>(std::lower_bound(values.begin(), values.end(), x - 1e-9 * scale()) - values.begin());
  }
  [[nodiscard]] double scale() const { return std::max({1e-300, std::abs(values.front()), std::abs(values.back())}); }
};

Cells cells(const Eigen::VectorXd& v) {
  Cells c;
  c.values.assign(v.data(), v.data() + v.size());
  std::sort(c.values.begin(), c.values.end());
  const double tol = 1e-9 * std::max({1e-300, std::abs(c.values.front()), std::abs(c.values.back())});
  c.values.erase(std::unique(c.values.begin(), c.values.end(), [&](double a, double b) { return b - a <= tol; }),
                 c.values.end());
  const std::size_t n = c.values.size();
  const double half = n > 1 ? 0.0 : 0.5 * std::max(1e-6, 0.1 * std::abs(c.values[0]));
  c.edges.resize(n + 1);
  for (std::size_t i = 1; i < n; ++i) c.edges[i] = 0.5 * (c.values[i - 1] + c.values[i]);
  c.edges[0] = n > 1 ? c.values[0] - (c.edges[1] - c.values[0]) : c.values[0] - half;
  c.edges[n] = n > 1 ? c.values[n - 1] + (c.values[n - 1] - c.edges[n - 1]) : c.values[0] + half;
  return c;
}

void colour_bar(Svg& svg, double lo, double hi, const std::string& label) {
  constexpr int kSteps = 64;
  for (int k = 0; k < kSteps; ++k) {
    const double y = kTop + kHeight * (1 - (k + 1.0) / kSteps);
    svg.rect({kBarLeft, y}, kBarWidth, kHeight / kSteps + 0.5, {"none", 0, viridis((k + 0.5) / kSteps)});
  }
  svg.rect({kBarLeft, kTop}, kBarWidth, kHeight, {"black", 1});
  const double range = hi > lo ? hi - lo : 1.0;
  const double step = nice_step(range, 6);
  for (double t = std::ceil(lo / step) * step; t <= lo + range + 1e-9 * step; t += step) {
    const double y = kTop + kHeight * (1 - (t - lo) / range);
    svg.line({kBarLeft + kBarWidth, y}, {kBarLeft + kBarWidth + 5, y}, {"black", 1});
    svg.text({kBarLeft + kBarWidth + 8, y + 4}, tick_label(t, step), {11});
  }
  svg.text({kBarLeft + kBarWidth + 70, kTop + kHeight / 2}, label, {12, "middle", "black", false, -90});
}

}  // namespace

std::string viridis(double t) {
  static const std::array<std::array<double, 3>, 9> anchors{{{68, 1, 84},
                                                             {71, 44, 122},
                                                             {59, 81, 139},
                                                             {44, 113, 142},
                                                             {33, 144, 141},
                                                             {39, 173, 129},
                                                             {92, 200, 99},
                                                             {170, 220, 50},
                                                             {253, 231, 37}}};
  const double s = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (anchors.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(s), anchors.size() - 2);
  const double f = s - static_cast<double>(i);
  char out[8];
  int rgb[3];
  for (int c = 0; c < 3; ++c) rgb[c] = static_cast<int>(std::lround(anchors[i][c] * (1 - f) + anchors[i + 1][c] * f));
  std::snprintf(out, sizeof out, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return out;
}

Svg heat_map(const HeatMap& m) {
  if (m.x.size() == 0 || m.x.size() != m.y.size() || m.x.size() != m.value.size())
    throw InvalidArgument("heat_map: arguments 'x', 'y' and 'value' must have the same size > 0, got " +
                          std::to_string(m.x.size()) + ", " + std::to_string(m.y.size()) + " and " +
                          std::to_string(m.value.size()));
  if (!m.x.allFinite() || !m.y.allFinite()) throw InvalidArgument("heat_map: arguments 'x' and 'y' must be finite");
  double lo = INFINITY, hi = -INFINITY;
  for (Eigen::Index k = 0; k < m.value.size(); ++k)
    if (std::isfinite(m.value(k))) lo = std::min(lo, m.value(k)), hi = std::max(hi, m.value(k));
  if (!(lo <= hi)) throw InvalidArgument("heat_map: argument 'value' has no finite entry");

  const Cells cx = cells(m.x), cy = cells(m.y);
  const double x0 = cx.edges.front(), x1 = cx.edges.back(), y0 = cy.edges.front(), y1 = cy.edges.back();
  const auto px = [&](double x, double y) {
    return Eigen::Vector2d(kLeft + (x - x0) / (x1 - x0) * kWidth, kTop + (1 - (y - y0) / (y1 - y0)) * kHeight);
  };
  Svg svg(kHeatMapWidth, kHeatMapHeight);
  svg.title(m.title);
  svg.text({kHeatMapWidth / 2, 30}, m.title, {15, "middle", "black", true});
  svg.rect({kLeft, kTop}, kWidth, kHeight, {"none", 0, "#dddddd"});
  for (Eigen::Index k = 0; k < m.x.size(); ++k) {
    const std::size_t i = cx.index(m.x(k)), j = cy.index(m.y(k));
    const Eigen::Vector2d a = px(cx.edges[i], cy.edges[j + 1]), b = px(cx.edges[i + 1], cy.edges[j]);
    const bool missing = !std::isfinite(m.value(k));
    const std::string colour = missing ? "#bbbbbb" : viridis(hi > lo ? (m.value(k) - lo) / (hi - lo) : 0.5);
    svg.rect(a, b.x() - a.x() + 0.4, b.y() - a.y() + 0.4, {"none", 0, colour});
    if (missing) svg.line(a, b, {"#888888", 1});
  }
  svg.rect({kLeft, kTop}, kWidth, kHeight, {"black", 1});
  axis_ticks(svg, kArea, x0, x1, true);
  axis_ticks(svg, kArea, y0, y1, false);
  svg.text({kLeft + kWidth / 2, kTop + kHeight + 42}, m.x_label, {13, "middle"});
  svg.text({kLeft - 58, kTop + kHeight / 2}, m.y_label, {13, "middle", "black", false, -90});
  colour_bar(svg, lo, hi, m.value_label);
  return svg;
}

}  // namespace capkit::cli
