#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>

#include "veer/geometry/box.hpp"
#include "veer/geometry/capsule.hpp"
#include "veer/geometry/convex_polytope.hpp"
#include "veer/geometry/cylinder.hpp"
#include "veer/geometry/detail/spine.hpp"
#include "veer/geometry/sphere.hpp"

namespace veer::geometry {

/// A convex shape described to GJK as a core set plus a margin: the shape is every point within
/// `margin()` metres of the core. `support(d, hint)` returns a farthest point of the core (local
/// frame) in direction `d` (need not be unit, may be zero); `hint` is the caller's per-shape scratch
/// integer (the polytope keeps its last support vertex there; other maps ignore it; -1 = none).
/// `spine()` is a segment along the core's length (see Spine), used to choose a first search direction.
template <class S>
concept SupportMap = requires(const S& s, const Eigen::Vector3d& d, int& hint) {
  { s.support(d, hint) } -> std::convertible_to<Eigen::Vector3d>;
  { s.margin() } -> std::convertible_to<double>;
  { s.spine() } -> std::convertible_to<Spine>;
};

/// The end-disc rims of a cylinder core: circles of `radius` about the local z axis at
/// z = ±half_length (metres). Every support point of such a core lies on one of them (or is a disc
/// centre), which lets GJK replace its chord iterations there by an exact cylinder step
/// (detail/cylinder_step.hpp).
struct Rim {
  double radius{0.0};       ///< metres
  double half_length{0.0};  ///< metres, |z| of the end discs
};

/// The point of the solid cylinder bounded by `rim` nearest to `q` (local frame, metres): q pulled
/// radially onto the lateral surface when outside it and clamped between the end discs.
[[nodiscard]] inline Eigen::Vector3d closest_point_of_cylinder(const Rim& rim, const Eigen::Vector3d& q) {
  const double radial_sq = q.x() * q.x() + q.y() * q.y();
  const double s = radial_sq > rim.radius * rim.radius ? rim.radius / std::sqrt(radial_sq) : 1.0;
  return {s * q.x(), s * q.y(), std::clamp(q.z(), -rim.half_length, rim.half_length)};
}

/// Support maps whose core is a cylinder: `rim()` describes its end-disc rims.
template <class S>
concept HasRim = requires(const S& s) {
  { s.rim() } -> std::same_as<Rim>;
};

/// Support maps whose core has a closed-form closest point: `closest_point(q)` is the point of the
/// core nearest to `q` (both local frame, metres; `q` itself when inside). GJK projects its first
/// support point with it, which starts the search from a far better direction than a support pair.
template <class S>
concept HasClosestPoint = requires(const S& s, const Eigen::Vector3d& q) {
  { s.closest_point(q) } -> std::convertible_to<Eigen::Vector3d>;
};

/// A vertex, edge or triangle of a shape (its 1-3 vertices, local frame) and the point of it nearest
/// to a query point, as weights of those vertices.
struct NearestFeature {
  int count{1};
  std::array<Eigen::Vector3d, 3> point;
  std::array<double, 3> weight{1.0, 0.0, 0.0};
};

/// Support maps that can find a feature near a point: `nearest_feature(q, hint)` searches from the
/// vertex `hint` names (a support hint) for the feature nearest to `q` (local frame, metres) and sets
/// `hint` to a vertex of it. GJK uses it once per cold query, to replace its first vertex by the
/// feature nearest to the other shape's point.
template <class S>
concept HasNearestFeature = requires(const S& s, const Eigen::Vector3d& q, int& hint) {
  { s.nearest_feature(q, hint) } -> std::same_as<NearestFeature>;
};

/// The single point at the local origin: the core of a sphere.
struct PointSupport {
  /// Always the origin.
  [[nodiscard]] Eigen::Vector3d support(const Eigen::Vector3d& /*d*/, int& /*hint*/) const {
    return Eigen::Vector3d::Zero();
  }
  /// No margin.
  [[nodiscard]] double margin() const { return 0.0; }
  /// The origin (a point).
  [[nodiscard]] Spine spine() const { return {}; }
};

/// The segment from (0, 0, -half_length) to (0, 0, +half_length): the core of a capsule.
struct SegmentSupport {
  double half_length{0.0};  ///< metres, >= 0

  /// The end whose z has the sign of d.z (the +z end when d.z = 0).
  [[nodiscard]] Eigen::Vector3d support(const Eigen::Vector3d& d, int& /*hint*/) const {
    return {0.0, 0.0, d.z() >= 0.0 ? half_length : -half_length};
  }
  /// No margin.
  [[nodiscard]] double margin() const { return 0.0; }
  /// The segment itself.
  [[nodiscard]] Spine spine() const { return {{0.0, 0.0, -half_length}, {0.0, 0.0, half_length}}; }
  /// The axis point at q's height, clamped to the segment.
  [[nodiscard]] Eigen::Vector3d closest_point(const Eigen::Vector3d& q) const {
    return {0.0, 0.0, std::clamp(q.z(), -half_length, half_length)};
  }
};

/// A solid cylinder along local z, centred at the origin (see Cylinder).
struct CylinderSupport {
  double radius{0.0};       ///< metres, > 0
  double half_length{0.0};  ///< metres, > 0, half the distance between the end discs

  /// The rim point of the end disc facing `d` (the disc centre when `d` is along the axis), as
  /// Cylinder::support.
  [[nodiscard]] Eigen::Vector3d support(const Eigen::Vector3d& d, int& /*hint*/) const {
    const double z = d.z() >= 0.0 ? half_length : -half_length;
    const double radial_sq = d.x() * d.x() + d.y() * d.y();
    if (radial_sq == 0.0) return {0.0, 0.0, z};
    const double s = radius / std::sqrt(radial_sq);
    return {s * d.x(), s * d.y(), z};
  }
  /// No margin.
  [[nodiscard]] double margin() const { return 0.0; }
  /// The axis between the end-disc centres.
  [[nodiscard]] Spine spine() const { return {{0.0, 0.0, -half_length}, {0.0, 0.0, half_length}}; }
  /// The end-disc rims.
  [[nodiscard]] Rim rim() const { return {radius, half_length}; }
  /// See closest_point_of_cylinder().
  [[nodiscard]] Eigen::Vector3d closest_point(const Eigen::Vector3d& q) const {
    return closest_point_of_cylinder(rim(), q);
  }
};

/// A box centred at the origin, axis-aligned in its local frame (see Box).
struct BoxSupport {
  Eigen::Vector3d half_extents{Eigen::Vector3d::Zero()};  ///< metres, each > 0

  /// The corner whose coordinates have the signs of `d` (+ where a component is 0).
  [[nodiscard]] Eigen::Vector3d support(const Eigen::Vector3d& d, int& /*hint*/) const {
    return {d.x() >= 0.0 ? half_extents.x() : -half_extents.x(), d.y() >= 0.0 ? half_extents.y() : -half_extents.y(),
            d.z() >= 0.0 ? half_extents.z() : -half_extents.z()};
  }
  /// No margin.
  [[nodiscard]] double margin() const { return 0.0; }
  /// Along the longest side, shortened at each end by half the middle side (the axis of the capsule
  /// that spans the box's length and width; the centre for a cube).
  [[nodiscard]] Spine spine() const {
    const Eigen::Vector3d& h = half_extents;
    const int longest = h.x() >= h.y() && h.x() >= h.z() ? 0 : (h.y() >= h.z() ? 1 : 2);
    const double middle = std::max(std::min(h.x(), h.y()), std::min(std::max(h.x(), h.y()), h.z()));
    Spine s;
    s.b[longest] = std::max(0.0, h[longest] - middle);
    s.a[longest] = -s.b[longest];
    return s;
  }
  /// q clamped to the box.
  [[nodiscard]] Eigen::Vector3d closest_point(const Eigen::Vector3d& q) const {
    return q.cwiseMax(-half_extents).cwiseMin(half_extents);
  }
};

/// Polytopes with at most this many vertices are searched by a plain scan, larger ones by hill
/// climbing. Measured on the benchmark scene (work per GJK query, cylinder vs hulls of 8-32
/// vertices): scanning wins at 8 vertices, climbing at 16 and 32.
inline constexpr int kPolytopeScanThreshold = 12;

/// A convex polytope, referenced (not copied): the polytope must outlive the support map.
struct PolytopeSupport {
  const ConvexPolytope* polytope{nullptr};  ///< never null when used

  /// A farthest vertex in direction `d`; `hint` is read as a start vertex of the climb (the better
  /// of it and the polytope's direction table is used) and set to the vertex returned.
  [[nodiscard]] Eigen::Vector3d support(const Eigen::Vector3d& d, int& hint) const {
    const ConvexPolytope& p = *polytope;
    hint = p.vertex_count() <= kPolytopeScanThreshold ? p.support_index(d) : p.climb_support_index(d, hint);
    return p.vertices()[hint];
  }
  /// As support(), for a direction close to the one `hint` answered last (a warm start): climbs
  /// from `hint` alone, skipping the direction table. Same answer.
  [[nodiscard]] Eigen::Vector3d support_near(const Eigen::Vector3d& d, int& hint) const {
    const ConvexPolytope& p = *polytope;
    hint = p.vertex_count() <= kPolytopeScanThreshold ? p.support_index(d) : p.climb_support_index_near(d, hint);
    return p.vertices()[hint];
  }
  /// A vertex near the farthest one in direction `d`, from the polytope's direction table alone (no
  /// climb; ConvexPolytope::start_vertex()); `hint` is set to it. A cold query's first point, which
  /// the nearest-feature walk moves on at once.
  [[nodiscard]] Eigen::Vector3d rough_support(const Eigen::Vector3d& d, int& hint) const {
    hint = polytope->start_vertex(d);
    return polytope->vertices()[hint];
  }
  /// No margin.
  [[nodiscard]] double margin() const { return 0.0; }
  /// The polytope's spine (ConvexPolytope::spine()).
  [[nodiscard]] Spine spine() const { return polytope->spine(); }
  /// ConvexPolytope::nearest_feature() from vertex `hint` (vertex 0 when out of range); `hint` is
  /// set to a vertex of the feature found.
  [[nodiscard]] NearestFeature nearest_feature(const Eigen::Vector3d& q, int& hint) const {
    const ConvexPolytope& p = *polytope;
    const ConvexPolytope::Feature f = p.nearest_feature(q, hint >= 0 && hint < p.vertex_count() ? hint : 0);
    hint = f.vertex[0];
    NearestFeature out;
    out.count = f.count;
    for (int k = 0; k < f.count; ++k) out.point[k] = p.vertices()[f.vertex[k]], out.weight[k] = f.weight[k];
    return out;
  }
};

/// The support of `s` in direction `d` when `hint` answered a nearby direction last (a warm start):
/// the map's `support_near(d, hint)` where it has one (it may skip work a far direction needs),
/// else `support(d, hint)`. Same answer either way.
template <SupportMap S>
[[nodiscard]] Eigen::Vector3d near_support(const S& s, const Eigen::Vector3d& d, int& hint) {
  if constexpr (requires { s.support_near(d, hint); }) {
    return s.support_near(d, hint);
  } else {
    return s.support(d, hint);
  }
}

/// A cold query's first point of `s` for direction `d`: the map's `rough_support(d, hint)` where it
/// has one (a point near the support, cheaper to find; any point of the shape is a valid GJK start),
/// else `support(d, hint)`.
template <SupportMap S>
[[nodiscard]] Eigen::Vector3d start_support(const S& s, const Eigen::Vector3d& d, int& hint) {
  if constexpr (requires { s.rough_support(d, hint); }) {
    return s.rough_support(d, hint);
  } else {
    return s.support(d, hint);
  }
}

/// A support map grown by `radius` metres in every direction (Minkowski sum with a ball): a sphere
/// is an inflated point, a capsule an inflated segment, a padded link an inflated cylinder. GJK
/// works on the core and adds the margin in closed form, which is exact and converges faster than
/// sampling the round surface.
template <SupportMap Core>
struct Inflated {
  Core core;           ///< the shape being inflated
  double radius{0.0};  ///< metres, >= 0, added on top of the core's own margin

  /// The core's support point (the margin is not included; see SupportMap).
  [[nodiscard]] Eigen::Vector3d support(const Eigen::Vector3d& d, int& hint) const { return core.support(d, hint); }
  /// The core's support_near() (see near_support()), when it has one.
  [[nodiscard]] Eigen::Vector3d support_near(const Eigen::Vector3d& d, int& hint) const requires
      requires(const Core& c, int& h) {
    c.support_near(d, h);
  }
  { return core.support_near(d, hint); }
  /// The core's margin plus `radius`.
  [[nodiscard]] double margin() const { return core.margin() + radius; }
  /// The core's spine.
  [[nodiscard]] Spine spine() const { return core.spine(); }
  /// The core's rims, when it has them (an inflated cylinder).
  [[nodiscard]] Rim rim() const requires HasRim<Core> { return core.rim(); }
  /// The core's closest point, when it has one (the margin is not included; see SupportMap).
  [[nodiscard]] Eigen::Vector3d closest_point(const Eigen::Vector3d& q) const requires HasClosestPoint<Core> {
    return core.closest_point(q);
  }
  /// The core's nearest feature, when it has one (the margin is not included; see SupportMap).
  [[nodiscard]] NearestFeature nearest_feature(const Eigen::Vector3d& q,
                                               int& hint) const requires HasNearestFeature<Core> {
    return core.nearest_feature(q, hint);
  }
  /// The core's rough_support() (see start_support()), when it has one.
  [[nodiscard]] Eigen::Vector3d rough_support(const Eigen::Vector3d& d, int& hint) const requires
      requires(const Core& c, int& h) {
    c.rough_support(d, h);
  }
  { return core.rough_support(d, hint); }
};

/// `core` grown by `radius` metres (inflating an inflated map adds the radii).
template <SupportMap Core>
[[nodiscard]] Inflated<Core> inflate(const Core& core, double radius) {
  return {core, radius};
}
/// Inflating an inflated map adds the radii instead of nesting wrappers.
template <SupportMap Core>
[[nodiscard]] Inflated<Core> inflate(const Inflated<Core>& shape, double radius) {
  return {shape.core, shape.radius + radius};
}

/// The support map of each shape type: spheres and capsules as point and segment cores plus radius.
[[nodiscard]] inline Inflated<PointSupport> support_map(const Sphere& s) { return {PointSupport{}, s.radius}; }
/// A capsule as its segment core plus its radius.
[[nodiscard]] inline Inflated<SegmentSupport> support_map(const Capsule& c) {
  return {SegmentSupport{0.5 * c.length}, c.radius};
}
/// A cylinder (no margin).
[[nodiscard]] inline CylinderSupport support_map(const Cylinder& c) { return {c.radius, 0.5 * c.length}; }
/// A box (no margin).
[[nodiscard]] inline BoxSupport support_map(const Box& b) { return {b.half_extents}; }
/// A convex polytope, by reference: `p` must outlive the returned map.
[[nodiscard]] inline PolytopeSupport support_map(const ConvexPolytope& p) { return {&p}; }

static_assert(SupportMap<PointSupport> && SupportMap<SegmentSupport> && SupportMap<CylinderSupport> &&
              SupportMap<BoxSupport> && SupportMap<PolytopeSupport> && SupportMap<Inflated<CylinderSupport>>);
static_assert(HasRim<CylinderSupport> && HasRim<Inflated<CylinderSupport>> && !HasRim<Inflated<SegmentSupport>>);
static_assert(HasClosestPoint<Inflated<SegmentSupport>> && HasClosestPoint<CylinderSupport> &&
              HasClosestPoint<BoxSupport> && !HasClosestPoint<PolytopeSupport>);
static_assert(HasNearestFeature<PolytopeSupport> && HasNearestFeature<Inflated<PolytopeSupport>> &&
              !HasNearestFeature<CylinderSupport>);

}  // namespace veer::geometry
