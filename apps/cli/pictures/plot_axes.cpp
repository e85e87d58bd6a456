#include "cli/pictures/plot_axes.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace capkit::cli {

double nice_step(double range, int count) {
  const double raw = range / count, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string tick_label(double value, double step) {
  std::ostringstream s;
  s << std::setprecision(4) << (std::abs(value) < 1e-12 * step ? 0.0 : value);
  return s.str();
}

void axis_ticks(Svg& svg, const PlotArea& area, double lo, double hi, bool horizontal) {
  const double step = nice_step(hi - lo, 6);
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) {
    const double f = (t - lo) / (hi - lo);
    if (horizontal) {
      const double x = area.left + f * area.width, bottom = area.top + area.height;
      svg.line({x, bottom}, {x, bottom + 5}, {"black", 1});
      svg.text({x, bottom + 18}, tick_label(t, step), {11, "middle"});
    } else {
      const double y = area.top + (1 - f) * area.height;
      svg.line({area.left - 5, y}, {area.left, y}, {"black", 1});
      svg.text({area.left - 8, y + 4}, tick_label(t, step), {11, "end"});
    }
  }
}

}  // namespace capkit::cli
