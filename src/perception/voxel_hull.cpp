#include "veer/perception/voxel_hull.hpp"

#include "veer/geometry/shape_bounds.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lattice_hull.hpp"
#include "qhull_hull.hpp"
#include "veer/error.hpp"
#include "voxel_hull_candidates.hpp"

namespace veer::perception {
namespace {

using Corner = std::array<int, 3>;  // voxel units: the cube of key k spans [k - offset, k - offset + 1]

int component(const VoxelKey& k, int axis) { return axis == 0 ? k.x : (axis == 1 ? k.y : k.z); }

// Per voxel, along axis a, bit 2a set when the voxel is the lowest of its line (the voxels that
// share its other two components) and bit 2a + 1 when it is the highest. Sorting (line, a) pairs
// finds both in O(n log n) for any voxel set, however sparse.
void mark_line_extremes(std::span<const VoxelKey> voxels, int a, std::vector<std::pair<std::uint64_t, int>>& order,
                        std::vector<std::uint8_t>& marks) {
  const int b = (a + 1) % 3;
  const int c = (a + 2) % 3;
  order.clear();
  for (int i = 0; i < static_cast<int>(voxels.size()); ++i) {
    const VoxelKey& k = voxels[i];
    order.emplace_back((static_cast<std::uint64_t>(component(k, b)) << 32) |
                           (static_cast<std::uint64_t>(component(k, c)) << 16) |
                           static_cast<std::uint64_t>(component(k, a)),
                       i);
  }
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::uint64_t line = order[i].first >> 16;
    if (i == 0 || (order[i - 1].first >> 16) != line) marks[order[i].second] |= std::uint8_t(1u << (2 * a));
    if (i + 1 == order.size() || (order[i + 1].first >> 16) != line) {
      marks[order[i].second] |= std::uint8_t(2u << (2 * a));
    }
  }
}

// A corner packed for sorting: its components in the order (a, b, c), each offset to 17 bits,
// above 3 mark bits; sorting packed corners orders them by (a, b, c).
constexpr int kBits = 17;
constexpr std::uint64_t kMask = (std::uint64_t{1} << kBits) - 1;

std::uint64_t pack(const Corner& p, int a, std::uint8_t marks) {
  const int b = (a + 1) % 3;
  const int c = (a + 2) % 3;
  auto field = [](int v) { return static_cast<std::uint64_t>(v + kVoxelKeyOffset) & kMask; };
  return (field(p[a]) << (2 * kBits + 3)) | (field(p[b]) << (kBits + 3)) | (field(p[c]) << 3) | marks;
}

Corner unpack(std::uint64_t key, int a) {
  const int b = (a + 1) % 3;
  const int c = (a + 2) % 3;
  Corner p{};
  p[a] = static_cast<int>((key >> (2 * kBits + 3)) & kMask) - kVoxelKeyOffset;
  p[b] = static_cast<int>((key >> (kBits + 3)) & kMask) - kVoxelKeyOffset;
  p[c] = static_cast<int>((key >> 3) & kMask) - kVoxelKeyOffset;
  return p;
}

// z of the 2-D cross product (p - o) x (q - o) of points (b, c); exact in 64 bits.
std::int64_t cross(std::int64_t ob, std::int64_t oc, std::int64_t pb, std::int64_t pc, std::int64_t qb,
                   std::int64_t qc) {
  return (pb - ob) * (qc - oc) - (pc - oc) * (qb - ob);
}

// `keys` are corners packed for axis a, unique and sorted. Sets mark bit `bit` on those that
// are vertices of the 2-D hull of the corners in their plane normal to axis a: Andrew's monotone
// chain per plane, collinear points dropped, exact on integers.
void mark_plane_vertices(std::vector<std::uint64_t>& keys, std::uint64_t bit, std::vector<int>& chain) {
  auto plane = [](std::uint64_t k) { return k >> (2 * kBits + 3); };
  auto b_of = [](std::uint64_t k) { return static_cast<std::int64_t>((k >> (kBits + 3)) & kMask); };
  auto c_of = [](std::uint64_t k) { return static_cast<std::int64_t>((k >> 3) & kMask); };
  for (std::size_t first = 0; first < keys.size();) {
    std::size_t last = first + 1;
    while (last < keys.size() && plane(keys[last]) == plane(keys[first])) ++last;
    if (last - first <= 2) {
      for (std::size_t i = first; i < last; ++i) keys[i] |= bit;
    } else {
      chain.clear();
      auto push = [&](std::size_t i, std::size_t floor) {
        while (chain.size() >= floor + 2) {
          const std::uint64_t o = keys[chain[chain.size() - 2]];
          const std::uint64_t p = keys[chain.back()];
          if (cross(b_of(o), c_of(o), b_of(p), c_of(p), b_of(keys[i]), c_of(keys[i])) > 0) break;
          chain.pop_back();
        }
        chain.push_back(static_cast<int>(i));
      };
      for (std::size_t i = first; i < last; ++i) push(i, 0);
      const std::size_t lower = chain.size() - 1;
      for (std::size_t i = last - 1; i-- > first;) push(i, lower);
      for (int i : chain) keys[i] |= bit;
    }
    first = last;
  }
}

// Dense variant of mark_line_extremes for all three axes, for a voxel set whose bounding box
// starts at `lo` with sides `dims`: per line, the least and greatest component on a 2-D grid of
// the line's other two components. Same marks (the voxels are unique, so the lowest of a line is
// the one at its least component).
void mark_line_extremes_dense(std::span<const VoxelKey> voxels, const int lo[3], const int dims[3],
                              std::vector<std::uint16_t>& least, std::vector<std::uint16_t>& greatest,
                              std::vector<std::uint8_t>& marks) {
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3;
    const int c = (a + 2) % 3;
    const std::size_t cells = static_cast<std::size_t>(dims[b]) * static_cast<std::size_t>(dims[c]);
    least.assign(cells, 0xffff);
    greatest.assign(cells, 0);
    auto cell = [&](const VoxelKey& k) {
      return static_cast<std::size_t>(component(k, b) - lo[b]) * static_cast<std::size_t>(dims[c]) +
             static_cast<std::size_t>(component(k, c) - lo[c]);
    };
    for (const VoxelKey& k : voxels) {
      const std::size_t i = cell(k);
      const auto v = static_cast<std::uint16_t>(component(k, a));
      least[i] = std::min(least[i], v);
      greatest[i] = std::max(greatest[i], v);
    }
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      const std::size_t j = cell(voxels[i]);
      const int v = component(voxels[i], a);
      if (v == least[j]) marks[i] |= std::uint8_t(1u << (2 * a));
      if (v == greatest[j]) marks[i] |= std::uint8_t(2u << (2 * a));
    }
  }
}

}  // namespace

namespace detail {

int voxel_hull_candidates(std::span<const VoxelKey> voxels, std::vector<Eigen::Vector3d>& corners,
                          CandidateSearch search) {
  corners.clear();
  if (voxels.empty()) return 0;
  int lo[3] = {0xffff, 0xffff, 0xffff};
  int hi[3] = {0, 0, 0};
  for (const VoxelKey& k : voxels) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], component(k, a));
      hi[a] = std::max(hi[a], component(k, a));
    }
  }
  const int dims[3] = {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1};
  // Corners span one more than the voxels along each axis.
  const std::size_t corner_cells = static_cast<std::size_t>(dims[0] + 1) * static_cast<std::size_t>(dims[1] + 1) *
                                   static_cast<std::size_t>(dims[2] + 1);
  if (search == CandidateSearch::kAuto) {
    // Grids (line extremes) and a bitmap (corners) over the bounding box when that box is small
    // next to the voxel count, as it is for a cluster of surface voxels; sorting otherwise.
    const std::size_t n = voxels.size();
    search = corner_cells <= 256 * n + (std::size_t{1} << 16) ? CandidateSearch::kDense : CandidateSearch::kSorted;
  }
  const bool dense = search == CandidateSearch::kDense;
  std::vector<std::uint8_t> marks(voxels.size(), 0);
  if (dense) {
    std::vector<std::uint16_t> least;
    std::vector<std::uint16_t> greatest;
    mark_line_extremes_dense(voxels, lo, dims, least, greatest, marks);
  } else {
    std::vector<std::pair<std::uint64_t, int>> order;
    order.reserve(voxels.size());
    for (int a = 0; a < 3; ++a) mark_line_extremes(voxels, a, order, marks);
  }
  // Dense: a bitmap of the candidate corners, bit ((z nx) + x) ny + y relative to the box, so that
  // reading its set bits in order gives them sorted by (z, x, y), the order of keys packed for
  // axis 2.
  const std::size_t cx = static_cast<std::size_t>(dims[0] + 1);
  const std::size_t cy = static_cast<std::size_t>(dims[1] + 1);
  std::vector<std::uint64_t> bitmap(dense ? (corner_cells + 63) / 64 : 0, 0);
  // A corner can be a hull vertex only if its voxel is the extreme of its line on the corner's
  // side along every axis: otherwise the same corner of the next voxel of that line, or the
  // opposite corner of the same voxel, lies farther out in every direction that selects it.
  std::vector<std::uint64_t> keys;  // corners packed for axis 2
  int kept = 0;
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const std::uint8_t m = marks[i];
    if ((m & 0x03) == 0 || (m & 0x0c) == 0 || (m & 0x30) == 0) continue;
    ++kept;
    const VoxelKey& k = voxels[i];
    for (int s = 0; s < 8; ++s) {
      bool allowed = true;
      for (int a = 0; a < 3 && allowed; ++a) allowed = ((m >> (2 * a)) & (((s >> a) & 1) != 0 ? 2 : 1)) != 0;
      if (!allowed) continue;
      const int x = k.x + (s & 1);
      const int y = k.y + ((s >> 1) & 1);
      const int z = k.z + ((s >> 2) & 1);
      if (dense) {
        const std::size_t b = (static_cast<std::size_t>(z - lo[2]) * cx + static_cast<std::size_t>(x - lo[0])) * cy +
                              static_cast<std::size_t>(y - lo[1]);
        bitmap[b >> 6] |= std::uint64_t{1} << (b & 63);
      } else {
        keys.push_back(pack({x - kVoxelKeyOffset, y - kVoxelKeyOffset, z - kVoxelKeyOffset}, 2, 0));
      }
    }
  }
  if (dense) {
    for (std::size_t w = 0; w < bitmap.size(); ++w) {
      for (std::uint64_t bits = bitmap[w]; bits != 0; bits &= bits - 1) {
        const std::size_t b = 64 * w + static_cast<std::size_t>(std::countr_zero(bits));
        const int y = static_cast<int>(b % cy) + lo[1];
        const int x = static_cast<int>((b / cy) % cx) + lo[0];
        const int z = static_cast<int>(b / (cy * cx)) + lo[2];
        keys.push_back(pack({x - kVoxelKeyOffset, y - kVoxelKeyOffset, z - kVoxelKeyOffset}, 2, 0));
      }
    }
  } else {
    // Neighbouring voxels share corners.
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  }
  // A hull vertex is an extreme point of every subset that holds it, so in particular a vertex of
  // the 2-D hull of the candidates in its plane normal to z. (The same test in the x and y planes
  // removes fewer corners than its two more sorts cost the exact hull that follows: measured on
  // the benchmark's frames.) Keys packed for axis 2 sort by (z, x, y).
  std::vector<int> chain;
  mark_plane_vertices(keys, 1, chain);
  for (std::uint64_t k : keys) {
    if ((k & 1) == 0) continue;
    const Corner p = unpack(k, 2);
    corners.emplace_back(p[0], p[1], p[2]);
  }
  return kept;
}

}  // namespace detail

int voxel_hull_candidates(std::span<const VoxelKey> voxels, std::vector<Eigen::Vector3d>& corners) {
  return detail::voxel_hull_candidates(voxels, corners, detail::CandidateSearch::kAuto);
}

namespace {

// voxel_hull() of non-empty `voxels`, without the throw: nothing when QuickHull fails, with its
// message in `error` when given.
std::optional<geometry::ConvexPolytope> hull_of_voxels(std::span<const VoxelKey> voxels, double resolution,
                                                       int* hull_points, HullMethod method, std::string* error) {
  std::vector<Eigen::Vector3d> corners;
  voxel_hull_candidates(voxels, corners);
  if (hull_points != nullptr) *hull_points = static_cast<int>(corners.size());
  // The candidates are lattice points: an exact integer hull, several times faster than Qhull on
  // this input (its many coplanar points cost Qhull facet merging) and with the same vertices.
  // The candidates hold every vertex of a solid (at least one whole cube), so they span 3-D; Qhull
  // stays as the fallback should the exact construction ever report an inconsistency.
  if (method == HullMethod::kQhull) return detail::try_solid_hull(corners, resolution, error);
  std::vector<std::array<int, 3>> lattice;
  lattice.reserve(corners.size());
  for (const Eigen::Vector3d& c : corners) {
    lattice.push_back({static_cast<int>(c.x()), static_cast<int>(c.y()), static_cast<int>(c.z())});
  }
  if (auto hull = detail::lattice_hull(lattice, resolution)) return hull;
  return detail::try_solid_hull(corners, resolution, error);
}

}  // namespace

geometry::ConvexPolytope voxel_hull(std::span<const VoxelKey> voxels, double resolution, int* hull_points,
                                    HullMethod method) {
  if (voxels.empty()) throw InputError("voxel hull: no voxels");
  std::string error;
  if (auto hull = hull_of_voxels(voxels, resolution, hull_points, method, &error)) return std::move(*hull);
  throw InputError(error);
}

std::optional<geometry::ConvexPolytope> try_voxel_hull(std::span<const VoxelKey> voxels, double resolution,
                                                       HullMethod method) {
  if (voxels.empty()) return std::nullopt;
  return hull_of_voxels(voxels, resolution, nullptr, method, nullptr);
}

geometry::ConvexPolytope box_hull(const Eigen::AlignedBox3d& box) { return geometry::box_polytope(box); }

}  // namespace veer::perception
