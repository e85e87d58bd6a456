#pragma once
// Oracles for closed triangle meshes, independent of the library that built them: the directed-edge
// test of a closed, consistently oriented 2-manifold, the enclosed volume by the divergence theorem,
// and the winding number of a point (the solid angles of the triangles, Van Oosterom & Strackee 1983).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "capkit/capacity/geometry/mesh_export.hpp"

namespace capkit::testing {

/// "" when every directed edge (i, j) of the faces occurs exactly once and (j, i) exactly once (closed,
/// every edge shared by two faces, consistently oriented) and V − E + F = 2 (a sphere's topology);
/// otherwise what fails.
inline std::string closed_oriented_sphere(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.faces(f, k), j = mesh.faces(f, (k + 1) % 3);
      if (i < 0 || i >= mesh.vertices.cols() || i == j) return "face " + std::to_string(f) + " is degenerate";
      if (++directed[{i, j}] > 1) return "edge " + std::to_string(i) + "-" + std::to_string(j) + " twice";
    }
  for (const auto& [edge, count] : directed)
    if (!directed.count({edge.second, edge.first}))
      return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " has no twin";
  const long long euler = mesh.vertices.cols() - static_cast<long long>(directed.size()) / 2 + mesh.faces.rows();
  if (euler != 2) return "Euler characteristic " + std::to_string(euler) + ", expected 2";
  return "";
}

/// Σ (a · (b × c)) / 6 over the faces (a, b, c): the enclosed volume, positive for outward faces.
inline double signed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(f, 0)), b = mesh.vertices.col(mesh.faces(f, 1)),
                          c = mesh.vertices.col(mesh.faces(f, 2));
    v += a.dot(b.cross(c)) / 6;
  }
  return v;
}

/// The winding number of the mesh about p: 1 inside a closed outward mesh, 0 outside.
inline double winding_number(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double omega = 0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(f, 0)) - p, b = mesh.vertices.col(mesh.faces(f, 1)) - p,
                          c = mesh.vertices.col(mesh.faces(f, 2)) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    omega += 2 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb);
  }
  return omega / (4 * M_PI);
}

}  // namespace capkit::testing
