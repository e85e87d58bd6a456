#pragma once
// Checks shared by the tests of the algorithms that assemble their polytopes themselves.

#include <gtest/gtest.h>

#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit::testing {

/// A result an algorithm assembled from its own parts (detail::full_dimensional_polytope)
/// must be what the checked factory derives from the same parts: affine hull, boundary, faces.
inline void expect_equals_factory_of_its_parts(const Polytope& P) {
  const Polytope Q = Polytope::from_vertices_and_halfspaces(P.vertices(), P.H(), P.d(), P.faces());
  EXPECT_EQ(P.affine_dim(), Q.affine_dim());
  EXPECT_LE((P.affine_hull().origin - Q.affine_hull().origin).norm(), 1e-15 * extent(P));
  EXPECT_EQ(P.affine_hull().basis, Q.affine_hull().basis);
  EXPECT_EQ(P.boundary(), Q.boundary());
  EXPECT_EQ(P.faces(), Q.faces());
}

/// Two computations of one set (in place and by value, one thread and several) give the same
/// polytope, matrix for matrix: vertices, H, d, faces, boundary and affine hull basis.
inline void expect_identical(const Polytope& P, const Polytope& Q) {
  EXPECT_EQ(P.vertices(), Q.vertices());
  EXPECT_EQ(P.H(), Q.H());
  EXPECT_EQ(P.d(), Q.d());
  EXPECT_EQ(P.faces(), Q.faces());
  EXPECT_EQ(P.boundary(), Q.boundary());
  EXPECT_EQ(P.affine_hull().basis, Q.affine_hull().basis);
}

}  // namespace capkit::testing
