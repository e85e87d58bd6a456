#pragma once
/// @file
/// Triangle meshes of 3-D polytopes and ellipsoids, and their export to OBJ, binary STL and PLY.
///
/// A TriangleMesh holds vertices (3 × n, one column per vertex) and faces (k × 3 vertex indices,
/// counter-clockwise seen from outside). A polytope's mesh is its vertices and faces() (a flat
/// polygon in 3-D gives a single-sided sheet); an ellipsoid {c + R diag(r) u | ‖u‖ <= 1} is
/// tessellated as the image of an icosphere (subdivisions s: 10·4^s + 2 vertices, 20·4^s triangles).
/// Coordinates are written as they are (SI units); STL stores 32-bit floats, OBJ and PLY 17
/// significant digits.

#include "capkit/capacity/geometry/ellipsoid.hpp"
#include "capkit/capacity/geometry/polytope.hpp"

#include <Eigen/Core>
#include <string>

namespace capkit {

struct TriangleMesh {
  Eigen::MatrixXd vertices = Eigen::MatrixXd(3, 0);  ///< 3 × n
  Eigen::MatrixXi faces = Eigen::MatrixXi(0, 3);     ///< k × 3, indices into the columns of vertices
};

enum class MeshFormat { obj, stl, ply };

/// The mesh of a 3-D polytope (vertices() and faces()).
/// @throws InvalidArgument when P is not 3-D or has no faces (a segment or a point).
[[nodiscard]] TriangleMesh triangle_mesh(const Polytope& P);

/// The tessellated boundary of a 3-D ellipsoid (subdivisions 0 to 7 of an icosahedron).
/// @throws InvalidArgument when E is not 3-D or subdivisions is out of range.
[[nodiscard]] TriangleMesh triangle_mesh(const Ellipsoid& E, int subdivisions = 3);

/// Writes `mesh` to `path` in `format`: OBJ (text, "v x y z" / "f i j k", 1-based), binary STL
/// (80-byte header, little-endian, 84 + 50·k bytes, facet normals from the triangles), PLY (ASCII,
/// double vertices, uchar/int face lists).
/// @throws InvalidArgument naming the path when it cannot be written, or on an inconsistent mesh.
void write_mesh(const std::string& path, const TriangleMesh& mesh, MeshFormat format);

/// As write_mesh, the format from the extension of `path` (.obj, .stl, .ply; case-insensitive).
/// @throws InvalidArgument for another extension.
void write_mesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace capkit
