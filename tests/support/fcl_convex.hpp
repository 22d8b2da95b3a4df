// A veer polytope as FCL's convex shape, for the differential tests and the FCL baselines of the
// benchmarks. Its own header: only the files that talk to FCL pay for FCL's headers.
#pragma once

#include <fcl/geometry/shape/convex.h>

#include <memory>
#include <vector>

#include "veer/geometry/convex_polytope.hpp"

namespace veer::test {

/// The polytope `p` as an fcl::Convexd in the same frame: the same vertices in the same order, one
/// triangular face per triangle of `p` (same order, same winding).
inline std::shared_ptr<fcl::Convexd> to_fcl_convex(const geometry::ConvexPolytope& p) {
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(p.vertices().begin(), p.vertices().end());
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& t : p.triangles()) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(p.triangles().size()), faces);
}

}  // namespace veer::test
