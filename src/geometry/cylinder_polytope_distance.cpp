// The distance kernel for a cylinder against a polytope, instantiated alone in this translation
// unit (see the extern template declaration in distance.hpp).
#include "veer/geometry/distance.hpp"

namespace veer::geometry {

template DistanceResult distance(const CylinderSupport&, const Eigen::Isometry3d&, const PolytopeSupport&,
                                 const Eigen::Isometry3d&, const DistanceOptions&, DistanceCache&);

}  // namespace veer::geometry
