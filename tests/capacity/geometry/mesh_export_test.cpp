#include "capkit/capacity/geometry/mesh_export.hpp"

#include "geometry/geometry_test_util.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace capkit {
namespace {

using testing::message_of;
namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("capkit_mesh_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// Re-readers: the files are parsed back independently of the writers.
TriangleMesh read_obj(const fs::path& path) {
  std::ifstream in(path);
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      s >> p.x() >> p.y() >> p.z();
      v.push_back(p);
    } else if (tag == "f") {
      Eigen::Vector3i t;
      s >> t.x() >> t.y() >> t.z();
      f.push_back(t.array() - 1);
    }
  }
  TriangleMesh m;
  m.vertices.resize(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t j = 0; j < v.size(); ++j) m.vertices.col(static_cast<Eigen::Index>(j)) = v[j];
  m.faces.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t k = 0; k < f.size(); ++k) m.faces.row(static_cast<Eigen::Index>(k)) = f[k].transpose();
  return m;
}

TriangleMesh read_ply(const fs::path& path) {
  std::ifstream in(path);
  std::string word, line;
  Eigen::Index nv = 0, nf = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    s >> word;
    if (word == "element") {
      std::string what;
      Eigen::Index count = 0;
      s >> what >> count;
      (what == "vertex" ? nv : nf) = count;
    }
  }
  TriangleMesh m;
  m.vertices.resize(3, nv);
  for (Eigen::Index j = 0; j < nv; ++j) in >> m.vertices(0, j) >> m.vertices(1, j) >> m.vertices(2, j);
  m.faces.resize(nf, 3);
  for (Eigen::Index k = 0; k < nf; ++k) {
    int three = 0;
    in >> three >> m.faces(k, 0) >> m.faces(k, 1) >> m.faces(k, 2);
    EXPECT_EQ(three, 3);
  }
  return m;
}

// Binary STL: triangles as 3 × 3k vertex coordinates (floats) and the stored normals.
std::vector<float> read_stl(const fs::path& path, std::uint32_t& count) {
  std::ifstream in(path, std::ios::binary);
  char header[80];
  in.read(header, 80);
  in.read(reinterpret_cast<char*>(&count), 4);
  std::vector<float> data(static_cast<std::size_t>(count) * 12);
  for (std::uint32_t k = 0; k < count; ++k) {
    in.read(reinterpret_cast<char*>(&data[12 * k]), 48);
    char attribute[2];
    in.read(attribute, 2);
  }
  return data;
}

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (Eigen::Index k = 0; k < m.faces.rows(); ++k)
    v += Eigen::Vector3d(m.vertices.col(m.faces(k, 0))).dot(Eigen::Vector3d(m.vertices.col(m.faces(k, 1))).cross(Eigen::Vector3d(m.vertices.col(m.faces(k, 2))))) / 6;
  return v;
}

TEST(MeshExport, PolytopeRoundTripsThroughObjPlyAndStl) {
  std::mt19937 rng(71);
  const Polytope P = Polytope::from_vertices(testing::sphere_points(3, 60, 10, rng));
  const TriangleMesh mesh = triangle_mesh(P);
  ASSERT_EQ(mesh.faces.rows(), P.faces().rows());
  const fs::path obj = temp_path("p.obj"), ply = temp_path("p.ply"), stl = temp_path("p.STL");
  write_mesh(obj.string(), mesh);
  write_mesh(ply.string(), mesh);
  write_mesh(stl.string(), mesh);
  for (const TriangleMesh& back : {read_obj(obj), read_ply(ply)}) {
    EXPECT_EQ(back.vertices.cols(), P.num_vertices());
    EXPECT_EQ(back.faces, mesh.faces);
    EXPECT_TRUE(back.vertices.isApprox(mesh.vertices, 1e-15));
  }
  std::uint32_t count = 0;
  const std::vector<float> tri = read_stl(stl, count);
  EXPECT_EQ(count, mesh.faces.rows());
  EXPECT_EQ(fs::file_size(stl), 84u + 50u * count);
  for (Eigen::Index k = 0; k < mesh.faces.rows(); ++k)
    for (int v = 0; v < 3; ++v) {
      const Eigen::Vector3d p = mesh.vertices.col(mesh.faces(k, v));
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(tri[static_cast<std::size_t>(12 * k + 3 + 3 * v + i)], p(i), 1e-6);
    }
  // Stored normals point outwards (from the centroid).
  const Eigen::Vector3d centre = P.vertices().rowwise().mean();
  for (Eigen::Index k = 0; k < mesh.faces.rows(); ++k) {
    const Eigen::Vector3d n(tri[static_cast<std::size_t>(12 * k)], tri[static_cast<std::size_t>(12 * k + 1)], tri[static_cast<std::size_t>(12 * k + 2)]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    EXPECT_GT(n.dot(Eigen::Vector3d(mesh.vertices.col(mesh.faces(k, 0))) - centre), 0);
  }
  fs::remove_all(obj.parent_path());
}

TEST(MeshExport, EllipsoidTessellationLiesOnTheEllipsoidFacingOutwards) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
  const Eigen::Vector3d c(1, 2, -1), r(3, 2, 0.5);
  for (const Eigen::Matrix3d& axes : {R, Eigen::Matrix3d(-R)}) {  // a rotation and a reflection
    const Ellipsoid E(c, axes, r);
    const TriangleMesh mesh = triangle_mesh(E, 3);
    EXPECT_EQ(mesh.vertices.cols(), 10 * 64 + 2);
    EXPECT_EQ(mesh.faces.rows(), 20 * 64);
    const Eigen::Matrix3d S_inv = E.shape_matrix().inverse();
    for (Eigen::Index j = 0; j < mesh.vertices.cols(); ++j) {
      const Eigen::Vector3d y = mesh.vertices.col(j) - c;
      EXPECT_NEAR(y.dot(S_inv * y), 1.0, 1e-12);
    }
    TriangleMesh centred = mesh;
    centred.vertices = mesh.vertices.colwise() - c;
    const double exact = 4.0 / 3.0 * M_PI * r.prod();
    EXPECT_GT(signed_volume(centred), 0.97 * exact);  // outward, and close to the volume
    EXPECT_LT(signed_volume(centred), exact);
    const fs::path stl = temp_path("e.stl");
    write_mesh(stl.string(), mesh, MeshFormat::stl);
    EXPECT_EQ(fs::file_size(stl), 84u + 50u * 1280u);
    fs::remove_all(stl.parent_path());
  }
}

TEST(MeshExport, ErrorsNameThePathOrTheArgument) {
  const Polytope P = Polytope::from_vertices(Eigen::MatrixXd::Identity(3, 4).leftCols(3).replicate(1, 1) * 1.0 + Eigen::MatrixXd::Zero(3, 3));
  const TriangleMesh mesh = triangle_mesh(P);  // a flat triangle in 3-D: one face
  EXPECT_EQ(mesh.faces.rows(), 1);
  EXPECT_EQ(message_of<InvalidArgument>([&] { write_mesh("/nonexistent-dir/x.obj", mesh); }),
            "write_mesh: argument 'path' '/nonexistent-dir/x.obj' cannot be opened for writing (No such "
            "file or directory)");
  EXPECT_EQ(message_of<InvalidArgument>([&] { write_mesh("mesh.vtk", mesh); }),
            "write_mesh: argument 'path' 'mesh.vtk' has no .obj, .stl or .ply extension");
  TriangleMesh broken = mesh;
  broken.faces(0, 2) = 7;
  EXPECT_EQ(message_of<InvalidArgument>([&] { write_mesh("x.obj", broken); }),
            "write_mesh: argument 'mesh' has face index 7 at (0, 2), expected 0 to 2");
  Eigen::MatrixXd seg(3, 2);
  seg << 0, 1, 0, 1, 0, 1;
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)triangle_mesh(Polytope::from_vertices(seg)); }),
            "triangle_mesh: argument 'P' has no faces (affine dimension 1), expected a polygon or a solid");
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)triangle_mesh(Polytope::from_vertices(Eigen::MatrixXd::Identity(2, 2))); }),
            "triangle_mesh: argument 'P' has dimension 2, expected 3");
  const Ellipsoid E(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones());
  EXPECT_EQ(message_of<InvalidArgument>([&] { (void)triangle_mesh(E, 8); }),
            "triangle_mesh: argument 'subdivisions' is 8, expected 0 to 7");
}

}  // namespace
}  // namespace capkit
