#include "cli/pictures/svg.hpp"

#include <iomanip>
#include <stdexcept>

#include "cli/output/atomic_file.hpp"

namespace capkit::cli {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << v;
  std::string out = s.str();
  return out == "-0.00" ? "0.00" : out;
}

std::string style_attributes(const SvgStyle& s) {
  std::string a = " stroke=\"" + xml_escape(s.stroke) + "\" stroke-width=\"" + num(s.stroke_width) + "\" fill=\"" +
                  xml_escape(s.fill) + "\"";
  if (s.fill_opacity < 1.0) a += " fill-opacity=\"" + num(s.fill_opacity) + "\"";
  if (s.stroke_opacity < 1.0) a += " stroke-opacity=\"" + num(s.stroke_opacity) + "\"";
  if (!s.dash.empty()) a += " stroke-dasharray=\"" + xml_escape(s.dash) + "\"";
  return a + " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

Svg::Svg(double width, double height) : width_(width), height_(height) {
  if (!(width > 0) || !(height > 0))
    throw std::invalid_argument("Svg: width and height must be > 0, got " + num(width) + " x " + num(height));
}

void Svg::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const SvgStyle& style) {
  body_ << "<line x1=\"" << num(a.x()) << "\" y1=\"" << num(a.y()) << "\" x2=\"" << num(b.x()) << "\" y2=\""
        << num(b.y()) << "\"" << style_attributes(style) << "/>\n";
}

void Svg::polygon(const Eigen::Matrix2Xd& points, const SvgStyle& style, bool closed) {
  body_ << (closed ? "<polygon" : "<polyline") << " points=\"";
  for (Eigen::Index j = 0; j < points.cols(); ++j)
    body_ << (j ? " " : "") << num(points(0, j)) << "," << num(points(1, j));
  body_ << "\"" << style_attributes(style) << "/>\n";
}

void Svg::rect(const Eigen::Vector2d& corner, double width, double height, const SvgStyle& style) {
  body_ << "<rect x=\"" << num(corner.x()) << "\" y=\"" << num(corner.y()) << "\" width=\"" << num(width)
        << "\" height=\"" << num(height) << "\"" << style_attributes(style) << "/>\n";
}

void Svg::circle(const Eigen::Vector2d& centre, double radius, const SvgStyle& style) {
  body_ << "<circle cx=\"" << num(centre.x()) << "\" cy=\"" << num(centre.y()) << "\" r=\"" << num(radius) << "\""
        << style_attributes(style) << "/>\n";
}

void Svg::ellipse(const Eigen::Vector2d& centre, double rx, double ry, double angle_deg, const SvgStyle& style) {
  body_ << "<ellipse cx=\"0\" cy=\"0\" rx=\"" << num(rx) << "\" ry=\"" << num(ry) << "\" transform=\"translate("
        << num(centre.x()) << " " << num(centre.y()) << ") rotate(" << num(angle_deg) << ")\""
        << style_attributes(style) << "/>\n";
}

void Svg::text(const Eigen::Vector2d& at, const std::string& text, const SvgText& s) {
  body_ << "<text x=\"" << num(at.x()) << "\" y=\"" << num(at.y()) << "\" font-family=\"DejaVu Sans, sans-serif\""
        << " font-size=\"" << num(s.size) << "\" text-anchor=\"" << xml_escape(s.anchor) << "\" fill=\""
        << xml_escape(s.colour) << "\"" << (s.bold ? " font-weight=\"bold\"" : "");
  if (s.rotate != 0.0) body_ << " transform=\"rotate(" << num(s.rotate) << " " << num(at.x()) << " " << num(at.y()) << ")\"";
  body_ << ">" << xml_escape(text) << "</text>\n";
}

void Svg::title(const std::string& text) {
  if (title_.empty()) title_ = text;
}

std::string Svg::str() const {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\""
    << num(width_) << "\" height=\"" << num(height_) << "\" viewBox=\"0 0 " << num(width_) << " " << num(height_)
    << "\">\n";
  if (!title_.empty()) s << "<title>" << xml_escape(title_) << "</title>\n";
  s << "<rect x=\"0\" y=\"0\" width=\"" << num(width_) << "\" height=\"" << num(height_) << "\" fill=\"white\"/>\n"
    << body_.str() << "</svg>\n";
  return s.str();
}

void Svg::write(const std::filesystem::path& path) const { write_file_atomically(path, str()); }

}  // namespace capkit::cli
