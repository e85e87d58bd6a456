#pragma once
/// A small SVG 1.1 writer: a canvas of width × height user units (pixels when rendered at 96 dpi)
/// with the y axis downwards, as SVG has it, and a few shapes with flat styles. Text is escaped;
/// numbers are written with 2 decimals. Enough for capkit's pictures (arm_picture.hpp, heat_map.hpp)
/// without any dependency; every SVG viewer and browser shows the result.

#include <Eigen/Core>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace capkit::cli {

/// How a shape is drawn: colours as SVG colour strings ("#1f77b4", "none"), widths in user units.
struct SvgStyle {
  std::string stroke = "black";
  double stroke_width = 1.0;
  std::string fill = "none";
  double fill_opacity = 1.0;
  double stroke_opacity = 1.0;
  std::string dash{};  ///< stroke-dasharray, e.g. "4 3"; empty for a solid line
};

struct SvgText {
  double size = 12.0;
  std::string anchor = "start";  ///< text-anchor: start, middle, end
  std::string colour = "black";
  bool bold = false;
  double rotate = 0.0;  ///< degrees, clockwise, about the anchor point
};

class Svg {
 public:
  /// @throws std::invalid_argument unless width and height are > 0.
  Svg(double width, double height);

  [[nodiscard]] double width() const { return width_; }
  [[nodiscard]] double height() const { return height_; }

  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const SvgStyle& style);
  /// A closed polygon (polygon) or an open one (polyline) through the columns of `points` (2 × n).
  void polygon(const Eigen::Matrix2Xd& points, const SvgStyle& style, bool closed = true);
  void rect(const Eigen::Vector2d& corner, double width, double height, const SvgStyle& style);
  void circle(const Eigen::Vector2d& centre, double radius, const SvgStyle& style);
  /// An ellipse with semi-axes rx (along the direction `angle_deg` from the x axis, clockwise as on
  /// screen) and ry.
  void ellipse(const Eigen::Vector2d& centre, double rx, double ry, double angle_deg, const SvgStyle& style);
  void text(const Eigen::Vector2d& at, const std::string& text, const SvgText& style = {});
  /// A title shown by viewers as a tooltip / accessible name (the first call only).
  void title(const std::string& text);

  /// The document.
  [[nodiscard]] std::string str() const;
  /// Writes str() to `path`, whole or not at all (atomic_file.hpp).
  /// @throws std::runtime_error naming the path when it cannot be written.
  void write(const std::filesystem::path& path) const;

 private:
  double width_, height_;
  std::string title_;
  std::ostringstream body_;
};

/// `text` with &, <, >, " and ' escaped for XML.
[[nodiscard]] std::string xml_escape(const std::string& text);

}  // namespace capkit::cli
