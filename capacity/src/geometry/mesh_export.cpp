#include "capkit/capacity/geometry/mesh_export.hpp"

#include "capkit/capacity/checks.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <utility>

namespace capkit {
namespace {

/// The icosahedron subdivided `subdivisions` times, vertices on the unit sphere.
TriangleMesh unit_icosphere(int subdivisions) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    const auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoint.find(key);
      if (found != midpoint.end()) return found->second;
      v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<Eigen::Vector3i> next;
    next.reserve(4 * f.size());
    for (const auto& tri : f) {
      const int a = middle(tri(0), tri(1)), b = middle(tri(1), tri(2)), c = middle(tri(2), tri(0));
      next.emplace_back(tri(0), a, c);
      next.emplace_back(tri(1), b, a);
      next.emplace_back(tri(2), c, b);
      next.emplace_back(a, b, c);
    }
    f = std::move(next);
  }
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t j = 0; j < v.size(); ++j) mesh.vertices.col(static_cast<Eigen::Index>(j)) = v[j];
  mesh.faces.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t k = 0; k < f.size(); ++k) mesh.faces.row(static_cast<Eigen::Index>(k)) = f[k].transpose();
  return mesh;
}

void check_mesh(const std::string& where, const TriangleMesh& mesh) {
  if (mesh.vertices.rows() != 3) {
    std::ostringstream s;
    s << "has vertices of dimension " << mesh.vertices.rows() << ", expected 3";
    checks::fail(where, "mesh", s.str());
  }
  checks::finite(where, "mesh.vertices", mesh.vertices);
  if (mesh.faces.cols() != 3) checks::fail(where, "mesh", "has faces with " + std::to_string(mesh.faces.cols()) + " columns, expected 3");
  for (Eigen::Index k = 0; k < mesh.faces.rows(); ++k)
    for (Eigen::Index i = 0; i < 3; ++i)
      if (mesh.faces(k, i) < 0 || mesh.faces(k, i) >= mesh.vertices.cols()) {
        std::ostringstream s;
        s << "has face index " << mesh.faces(k, i) << " at (" << k << ", " << i << "), expected 0 to "
          << mesh.vertices.cols() - 1;
        checks::fail(where, "mesh", s.str());
      }
}

std::ofstream open_for_writing(const std::string& where, const std::string& path, bool binary) {
  std::ofstream out(path, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
  if (!out) checks::fail(where, "path", "'" + path + "' cannot be opened for writing (" + std::strerror(errno) + ")");
  return out;
}

void put_u32(std::ostream& out, std::uint32_t value) {
  const char bytes[4] = {static_cast<char>(value & 0xff), static_cast<char>((value >> 8) & 0xff),
                         static_cast<char>((value >> 16) & 0xff), static_cast<char>((value >> 24) & 0xff)};
  out.write(bytes, 4);
}

void put_f32(std::ostream& out, double value) {
  const float f = static_cast<float>(value);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, 4);
  put_u32(out, bits);
}

void write_obj(std::ostream& out, const TriangleMesh& mesh) {
  out << "# capkit triangle mesh: " << mesh.vertices.cols() << " vertices, " << mesh.faces.rows()
      << " triangles\n"
      << std::setprecision(17);
  for (Eigen::Index j = 0; j < mesh.vertices.cols(); ++j)
    out << "v " << mesh.vertices(0, j) << ' ' << mesh.vertices(1, j) << ' ' << mesh.vertices(2, j) << '\n';
  for (Eigen::Index k = 0; k < mesh.faces.rows(); ++k)
    out << "f " << mesh.faces(k, 0) + 1 << ' ' << mesh.faces(k, 1) + 1 << ' ' << mesh.faces(k, 2) + 1 << '\n';
}

void write_stl(std::ostream& out, const TriangleMesh& mesh) {
  char header[80] = {};
  std::snprintf(header, sizeof header, "capkit binary STL, %ld triangles", static_cast<long>(mesh.faces.rows()));
  out.write(header, 80);
  put_u32(out, static_cast<std::uint32_t>(mesh.faces.rows()));
  for (Eigen::Index k = 0; k < mesh.faces.rows(); ++k) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(k, 0)), b = mesh.vertices.col(mesh.faces(k, 1)),
                          c = mesh.vertices.col(mesh.faces(k, 2));
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() > 0) n.normalize();
    for (const Eigen::Vector3d& p : {n, a, b, c})
      for (int i = 0; i < 3; ++i) put_f32(out, p(i));
    out.write("\0\0", 2);
  }
}

void write_ply(std::ostream& out, const TriangleMesh& mesh) {
  out << "ply\nformat ascii 1.0\ncomment capkit triangle mesh\nelement vertex " << mesh.vertices.cols()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.faces.rows()
      << "\nproperty list uchar int vertex_indices\nend_header\n"
      << std::setprecision(17);
  for (Eigen::Index j = 0; j < mesh.vertices.cols(); ++j)
    out << mesh.vertices(0, j) << ' ' << mesh.vertices(1, j) << ' ' << mesh.vertices(2, j) << '\n';
  for (Eigen::Index k = 0; k < mesh.faces.rows(); ++k)
    out << "3 " << mesh.faces(k, 0) << ' ' << mesh.faces(k, 1) << ' ' << mesh.faces(k, 2) << '\n';
}

}  // namespace

TriangleMesh triangle_mesh(const Polytope& P) {
  if (P.dim() != 3) checks::fail("triangle_mesh", "P", "has dimension " + std::to_string(P.dim()) + ", expected 3");
  if (P.faces().rows() == 0)
    checks::fail("triangle_mesh", "P", "has no faces (affine dimension " + std::to_string(P.affine_dim()) +
                                           "), expected a polygon or a solid");
  return TriangleMesh{P.vertices(), P.faces()};
}

TriangleMesh triangle_mesh(const Ellipsoid& E, int subdivisions) {
  if (E.dim() != 3) checks::fail("triangle_mesh", "E", "has dimension " + std::to_string(E.dim()) + ", expected 3");
  if (subdivisions < 0 || subdivisions > 7)
    checks::fail("triangle_mesh", "subdivisions", "is " + std::to_string(subdivisions) + ", expected 0 to 7");
  TriangleMesh mesh = unit_icosphere(subdivisions);
  const Eigen::Matrix3d A = E.axes() * E.radii().asDiagonal();
  mesh.vertices = (A * mesh.vertices).colwise() + E.center();
  if (E.axes().determinant() < 0) mesh.faces.col(1).swap(mesh.faces.col(2));  // keep outward
  return mesh;
}

void write_mesh(const std::string& path, const TriangleMesh& mesh, MeshFormat format) {
  const std::string where = "write_mesh";
  check_mesh(where, mesh);
  std::ofstream out = open_for_writing(where, path, format == MeshFormat::stl);
  switch (format) {
    case MeshFormat::obj: write_obj(out, mesh); break;
    case MeshFormat::stl: write_stl(out, mesh); break;
    case MeshFormat::ply: write_ply(out, mesh); break;
  }
  out.close();
  if (!out) checks::fail(where, "path", "'" + path + "' could not be written completely");
}

void write_mesh(const std::string& path, const TriangleMesh& mesh) {
  const std::size_t dot = path.find_last_of('.');
  std::string extension = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == "obj") return write_mesh(path, mesh, MeshFormat::obj);
  if (extension == "stl") return write_mesh(path, mesh, MeshFormat::stl);
  if (extension == "ply") return write_mesh(path, mesh, MeshFormat::ply);
  checks::fail("write_mesh", "path", "'" + path + "' has no .obj, .stl or .ply extension");
}

}  // namespace capkit
