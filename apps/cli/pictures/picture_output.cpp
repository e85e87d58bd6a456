#include "cli/pictures/picture_output.hpp"

#include <cmath>

#include "cli/arguments.hpp"
#include "cli/command.hpp"
#include "cli/view/viewer_page.hpp"

namespace capkit::cli {

void picture_options(CommandLine& line, PictureOptions& options, const std::string& what) {
  line.option("--svg", "FILE.svg|off", "the picture: " + what + " (default DIR/picture.svg; off: none)",
              [&options](const std::string& value) {
                if (value == "off") options.svg_off = true;
                else if (std::filesystem::path(value).extension() != ".svg")
                  throw UsageError("--svg takes a file name ending in .svg, or off; got '" + value + "'");
                else options.svg = value;
              });
  line.option("--svg-scale", "S", "the picture's scale, N per m > 0 (default: a round number that fits)",
              [&options](const std::string& value) {
                const Eigen::VectorXd s = parse_vector("--svg-scale", value, 1);
                if (!(s(0) > 0) || !std::isfinite(s(0)))
                  throw UsageError("--svg-scale takes one number > 0 (set units per metre of the picture, e.g. N per m)");
                options.scale = s(0);
              });
  line.path("--meshes", "DIR2", "also write every 3-D polytope as a triangle mesh DIR2/<set>.<ext>", options.meshes);
  line.option("--mesh-format", "obj|stl|ply", "the meshes' format (default obj; needs --meshes)",
              [&options](const std::string& value) {
                if (value == "obj") options.mesh_format = MeshFormat::obj;
                else if (value == "stl") options.mesh_format = MeshFormat::stl;
                else if (value == "ply") options.mesh_format = MeshFormat::ply;
                else throw UsageError("--mesh-format takes obj, stl or ply, got '" + value + "'");
              })
      .needs("--meshes", "--mesh-format needs --meshes DIR");
  line.option("--html", "FILE.html|off", "the 3-D viewer page of the result (default DIR/view.html; off: none)",
              [&options](const std::string& value) {
                if (value == "off") options.html_off = true;
                else if (std::filesystem::path(value).extension() != ".html")
                  throw UsageError("--html takes a file name ending in .html, or off; got '" + value + "'");
                else options.html = value;
              });
}

void check_picture_options(const PictureOptions& options) {
  if (options.svg_off && options.scale > 0) throw UsageError("--svg-scale with --svg off: no picture to scale");
}

ArmPicture human_picture(const musculoskeletal::Evaluator& evaluator, const HumanPosture& posture,
                         const musculoskeletal::HumanCapacity& capacity) {
  ArmPicture picture;
  picture.title = "model " + evaluator.model().name + ", posture " + posture.name + ": force capacity at " +
                  posture.frame + " (task space " +
                  (capacity.task.axes.empty() ? std::string("in the plane or line of the hand's motion")
                                              : musculoskeletal::task_space_name(capacity.task)) + ")";
  picture.arms.push_back({evaluator.model().name + " (posture " + posture.name + ")", "#555555",
                          skeleton(evaluator, posture.q, {posture.frame})});
  picture.anchor = capacity.evaluation.position;
  if (capacity.force_polytope)
    picture.sets.push_back(polytope_set("force polytope (ICHM, with gravity)", "#1f77b4",
                                        capacity.force_polytope->polytope, capacity.task.basis));
  if (capacity.force_ellipsoid)
    picture.sets.push_back(ellipsoid_set("force ellipsoid (without gravity)", "#ff7f0e", *capacity.force_ellipsoid,
                                         capacity.task.basis));
  return picture;
}

std::filesystem::path write_picture(const PictureOptions& options, const std::filesystem::path& out_dir,
                                    ArmPicture picture) {
  if (options.svg_off) return {};
  const std::filesystem::path path = options.svg ? *options.svg : out_dir / "picture.svg";
  picture.scale = options.scale;
  arm_picture(picture).write(path);
  return path;
}

std::filesystem::path write_view(const PictureOptions& options, const std::filesystem::path& out_dir,
                                 const nlohmann::json& result, std::ostream& warnings) {
  if (options.html_off) return {};
  const std::filesystem::path path = options.html ? *options.html : out_dir / "view.html";
  ViewerLibrary library;
  try {
    library = find_viewer_library();
  } catch (const std::runtime_error& e) {
    if (options.html) throw;
    warnings << "note: " << path.string() << " not written: " << e.what() << "\n";
    return {};
  }
  write_viewer_page(path, result, (out_dir / "result.json").string(), library);
  return path;
}

std::vector<std::filesystem::path> write_meshes(
    const PictureOptions& options, const std::vector<std::pair<std::string, const Polytope*>>& polytopes) {
  std::vector<std::filesystem::path> written;
  if (options.meshes.empty()) return written;
  const MeshFormat format = options.mesh_format.value_or(MeshFormat::obj);
  const char* extension = format == MeshFormat::obj ? ".obj" : format == MeshFormat::stl ? ".stl" : ".ply";
  std::filesystem::create_directories(options.meshes);
  for (const auto& [name, polytope] : polytopes) {
    if (!polytope || polytope->dim() != 3 || polytope->faces().rows() == 0) continue;
    const std::filesystem::path path = options.meshes / (name + extension);
    write_mesh(path.string(), triangle_mesh(*polytope), format);
    written.push_back(path);
  }
  return written;
}

}  // namespace capkit::cli
