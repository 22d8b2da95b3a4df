// The FCL conversion keeps every vertex and every face, and FCL sees the same solid.
#include "support/fcl_convex.hpp"

#include <gtest/gtest.h>

#include "support/forearm_scene.hpp"

namespace veer::test {
namespace {

TEST(FclConvex, KeepsVerticesAndFacesInOrder) {
  for (int n : {8, 128}) {
    const geometry::ConvexPolytope hull = forearm_hull(n, 1000 + n);
    const auto convex = to_fcl_convex(hull);
    const auto& vertices = convex->getVertices();
    ASSERT_EQ(vertices.size(), hull.vertices().size());
    for (std::size_t i = 0; i < vertices.size(); ++i) EXPECT_EQ(vertices[i], hull.vertices()[i]) << "vertex " << i;
    ASSERT_EQ(convex->getFaceCount(), static_cast<int>(hull.triangles().size()));
    const auto& faces = convex->getFaces();
    ASSERT_EQ(faces.size(), 4 * hull.triangles().size());
    for (std::size_t t = 0; t < hull.triangles().size(); ++t) {
      EXPECT_EQ(faces[4 * t], 3) << "face " << t;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(faces[4 * t + 1 + k], hull.triangles()[t][k]) << "face " << t;
    }
    // FCL computes the same solid from the faces (outward winding kept: a positive volume).
    EXPECT_NEAR(convex->computeVolume(), hull.volume(), 1e-12 * hull.volume()) << "n " << n;
  }
}

}  // namespace
}  // namespace veer::test
