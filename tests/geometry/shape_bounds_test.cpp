// Shape bounds against closed forms and dense surface samples, the box polytope against its corners,
// and the one dimension rule.
#include "veer/geometry/shape_bounds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "veer/error.hpp"
#include "veer/geometry/point_containment.hpp"

namespace veer::geometry {
namespace {

using Eigen::Vector3d;

// Points on (or in) each shape: the surface features where a bound is reached.
std::vector<Vector3d> samples(const Shape& shape) {
  std::vector<Vector3d> out;
  constexpr int kAngles = 720;
  const auto ring = [&](double r, double z) {
    for (int i = 0; i < kAngles; ++i) {
      const double t = 2.0 * std::numbers::pi * i / kAngles;
      out.emplace_back(r * std::cos(t), r * std::sin(t), z);
    }
  };
  if (const auto* s = std::get_if<Sphere>(&shape)) {
    for (int k = 0; k <= 90; ++k) {
      const double phi = std::numbers::pi * k / 90.0;
      ring(s->radius * std::sin(phi), s->radius * std::cos(phi));
    }
  } else if (const auto* c = std::get_if<Capsule>(&shape)) {
    for (int k = 0; k <= 90; ++k) {
      const double phi = std::numbers::pi * k / 90.0;
      const double z = c->radius * std::cos(phi) + (phi < 0.5 * std::numbers::pi ? 0.5 : -0.5) * c->length;
      ring(c->radius * std::sin(phi), z);
    }
  } else if (const auto* y = std::get_if<Cylinder>(&shape)) {
    ring(y->radius, 0.5 * y->length);
    ring(y->radius, -0.5 * y->length);
  } else if (const auto* b = std::get_if<Box>(&shape)) {
    for (int i = 0; i < 8; ++i) {
      const Vector3d& h = b->half_extents;
      out.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    }
  } else {
    for (const Vector3d& v : std::get<ConvexPolytope>(shape).vertices()) out.push_back(v);
  }
  return out;
}

std::vector<Shape> shapes() {
  return {Sphere{0.25}, Capsule{0.1, 0.4}, Cylinder{0.3, 0.8}, Box{Vector3d(0.1, 0.2, 0.2)},
          ConvexPolytope({{0.3, -0.1, 0.2}, {-0.2, 0.4, 0.1}, {0.1, 0.1, -0.5}, {-0.1, -0.3, 0.05}},
                         {{0, 1, 3}, {0, 2, 1}, {0, 3, 2}, {1, 2, 3}})};
}

TEST(BoundingRadius, MatchesClosedForms) {
  EXPECT_DOUBLE_EQ(bounding_radius(Sphere{0.25}), 0.25);
  EXPECT_DOUBLE_EQ(bounding_radius(Capsule{0.1, 0.4}), 0.3);
  EXPECT_DOUBLE_EQ(bounding_radius(Cylinder{0.3, 0.8}), 0.5);
  EXPECT_DOUBLE_EQ(bounding_radius(Box{Vector3d(0.1, 0.2, 0.2)}), 0.3);
}

TEST(BoundingRadius, ContainsEverySampleAndIsReached) {
  for (const Shape& shape : shapes()) {
    const double r = bounding_radius(shape);
    double farthest = 0.0;
    for (const Vector3d& p : samples(shape)) farthest = std::max(farthest, p.norm());
    EXPECT_LE(farthest, r + 1e-12) << shape_type_name(shape);
    EXPECT_NEAR(farthest, r, 1e-12) << shape_type_name(shape);  // samples include the farthest points
  }
}

TEST(LocalHalfExtents, MatchesClosedForms) {
  EXPECT_EQ(local_half_extents(Sphere{0.25}), Vector3d(0.25, 0.25, 0.25));
  EXPECT_LT((local_half_extents(Capsule{0.1, 0.4}) - Vector3d(0.1, 0.1, 0.3)).norm(), 1e-15);  // 0.2 + 0.1
  EXPECT_EQ(local_half_extents(Cylinder{0.3, 0.8}), Vector3d(0.3, 0.3, 0.4));
  EXPECT_EQ(local_half_extents(Box{Vector3d(0.1, 0.2, 0.3)}), Vector3d(0.1, 0.2, 0.3));
}

TEST(LocalHalfExtents, IsTheSmallestCentredBoxAroundTheSamples) {
  for (const Shape& shape : shapes()) {
    const Vector3d h = local_half_extents(shape);
    Vector3d reach = Vector3d::Zero();
    for (const Vector3d& p : samples(shape)) reach = reach.cwiseMax(p.cwiseAbs());
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(reach[k], h[k] + 1e-12) << shape_type_name(shape) << " axis " << k;
      EXPECT_NEAR(reach[k], h[k], 1e-12) << shape_type_name(shape) << " axis " << k;
    }
  }
}

TEST(BoxPolytope, HasThePlacedCornersAndContainsExactlyTheBox) {
  constexpr unsigned kSeed = 41;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vector3d h(0.1, 0.25, 0.4);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Vector3d(0.5, -0.2, 1.0);
  const ConvexPolytope p = box_polytope(X, h);
  ASSERT_EQ(p.vertex_count(), 8);
  EXPECT_EQ(p.triangles().size(), 12u);
  for (int i = 0; i < 8; ++i) {
    const Vector3d corner((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    EXPECT_EQ(p.vertices()[i], X * corner) << "corner " << i;
  }
  // The polytope (world coordinates) and the placed box agree on points inside and outside.
  const PlacedShape box{Box{h}, X};
  const PlacedShape hull{p, Eigen::Isometry3d::Identity()};
  for (int k = 0; k < 2000; ++k) {
    const Vector3d q = X * Vector3d(0.6 * unit(rng), 0.6 * unit(rng), 0.6 * unit(rng));
    EXPECT_NEAR(distance_to_shape(hull.shape, q), distance_to_shape(box.shape, X.inverse() * q), 1e-12)
        << "seed " << kSeed << " case " << k;
  }
}

TEST(BoxPolytope, OfAnAlignedBoxSpansIt) {
  const Eigen::AlignedBox3d box(Vector3d(-1.0, 0.5, 2.0), Vector3d(3.0, 1.5, 2.25));
  const ConvexPolytope p = box_polytope(box);
  ASSERT_EQ(p.vertex_count(), 8);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(p.vertices()[i], box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i))) << "corner " << i;
  }
}

TEST(DimensionProblem, NamesTheFirstBadField) {
  EXPECT_FALSE(dimension_problem(Capsule{0.1, 0.0}));  // a capsule may have length 0
  EXPECT_FALSE(dimension_problem(ConvexPolytope({{0, 0, 0}}, {})));
  auto p = dimension_problem(Sphere{-1.0});
  ASSERT_TRUE(p);
  EXPECT_EQ(std::string(p->field), "radius");
  EXPECT_EQ(p->value, -1.0);
  EXPECT_FALSE(p->zero_allowed);
  p = dimension_problem(Capsule{0.1, -0.5});
  ASSERT_TRUE(p);
  EXPECT_EQ(std::string(p->field), "length");
  EXPECT_TRUE(p->zero_allowed);
  p = dimension_problem(Cylinder{0.0, std::nan("")});
  ASSERT_TRUE(p);
  EXPECT_EQ(std::string(p->field), "radius");  // radius before length
  p = dimension_problem(Cylinder{0.1, INFINITY});
  ASSERT_TRUE(p);
  EXPECT_EQ(std::string(p->field), "length");
  p = dimension_problem(Box{Vector3d(0.1, -0.2, 0.0)});
  ASSERT_TRUE(p);
  EXPECT_EQ(std::string(p->field), "size");
  EXPECT_EQ(p->value, -0.4);  // the size, twice the half extent
}

TEST(DimensionProblem, IsWhatValidateReports) {
  try {
    validate(Shape(Cylinder{0.1, -2.0}), "scene.yaml: shapes[3]");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "scene.yaml: shapes[3]: cylinder length must be finite and > 0 (got -2)");
  }
  try {
    validate(Shape(Capsule{0.1, -1.0}), "w");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "w: capsule length must be finite and >= 0 (got -1)");
  }
  EXPECT_NO_THROW(validate(Shape(Box{Vector3d(0.1, 0.2, 0.3)}), "w"));
}

}  // namespace
}  // namespace veer::geometry
