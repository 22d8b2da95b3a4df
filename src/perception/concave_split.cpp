#include "veer/perception/concave_split.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>

#include "voxel_extent.hpp"

namespace veer::perception {
namespace {

// A coarse grid cell (edge `cell` metres) of point p, packed into one integer (21 bits per axis).
std::uint64_t cell_of(const Eigen::Vector3d& p, double cell) {
  std::uint64_t packed = 0;
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::int64_t>(std::floor(p[i] / cell)) + (std::int64_t{1} << 20);
    packed = (packed << 21) | (static_cast<std::uint64_t>(k) & ((std::uint64_t{1} << 21) - 1));
  }
  return packed;
}

// Distance from point p to the axis-aligned cube of half edge h centred at c.
double cube_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& c, double h) {
  return ((p - c).cwiseAbs().array() - h).max(0.0).matrix().norm();
}

}  // namespace

ConcaveSplit::ConcaveSplit(InnerDeletion deletion, HullMethod hull_method)
    : deletion_(deletion), hull_method_(hull_method) {}

bool ConcaveSplit::concave(const geometry::ConvexPolytope& hull, std::span<const VoxelKey> voxels,
                           std::span<const VoxelKey> occluders, double resolution_m, const SplitOptions& options) {
  set_occluders(occluders, resolution_m);
  return judge(hull, voxels, resolution_m, options);
}

void ConcaveSplit::set_occluders(std::span<const VoxelKey> occluders, double resolution_m) {
  occluders_.clear();
  occluder_box_.setEmpty();
  // Each voxel with its 26 neighbours: voxels missing from a seen surface (noise, a coarse camera) are no window.
  for (const VoxelKey& k : occluders) {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          occluders_.push_back(VoxelKey{static_cast<std::uint16_t>(k.x + dx), static_cast<std::uint16_t>(k.y + dy),
                                        static_cast<std::uint16_t>(k.z + dz)}
                                   .packed());
        }
    occluder_box_.extend(voxel_centre(k, resolution_m));
  }
  std::sort(occluders_.begin(), occluders_.end());
  occluders_.erase(std::unique(occluders_.begin(), occluders_.end()), occluders_.end());
  if (!occluder_box_.isEmpty()) {
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(1.5 * resolution_m);  // the grown voxels' cubes
    occluder_box_ = Eigen::AlignedBox3d(occluder_box_.min() - half, occluder_box_.max() + half);
  }
}

bool ConcaveSplit::occluded(const Eigen::Vector3d& p, const SplitOptions& options, double resolution_m) const {
  const Eigen::Vector3d towards = *options.viewpoint_W - p;
  const double length = towards.norm();
  if (!(length > 0.0)) return false;
  const Eigen::Vector3d d = towards / length;
  // The cluster can hide p only inside its box (slab test); a hiding shape anywhere on the way.
  double t_box = length;
  for (int i = 0; i < 3; ++i) {
    if (d[i] > 0.0) t_box = std::min(t_box, (occluder_box_.max()[i] - p[i]) / d[i]);
    if (d[i] < 0.0) t_box = std::min(t_box, (occluder_box_.min()[i] - p[i]) / d[i]);
  }
  const double t_end = options.hiding != nullptr ? length : t_box;
  const double inverse = 1.0 / resolution_m;
  auto occupied = [&](VoxelKey k) { return std::binary_search(occluders_.begin(), occluders_.end(), k.packed()); };
  for (double t = 0.0; t <= t_end; t += 0.5 * resolution_m) {
    const Eigen::Vector3d x = p + t * d;
    if (options.hiding != nullptr && options.hiding->contains(x)) return true;
    VoxelKey key;
    if (t > t_box || !voxel_key(x.cast<float>(), inverse, key)) continue;
    if (occupied(key)) return true;
  }
  return false;
}

bool ConcaveSplit::judge(const geometry::ConvexPolytope& hull, std::span<const VoxelKey> voxels, double resolution_m,
                         const SplitOptions& options) {
  const double max_gap_m = options.max_gap_m;
  if (!(max_gap_m < std::numeric_limits<double>::infinity()) || voxels.empty()) return false;
  // Points of the hull's surface far from its vertices: triangle centroids and edge midpoints.
  const auto vertices = hull.vertices();
  samples_.clear();
  for (const auto& t : hull.triangles()) {
    const Eigen::Vector3d &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
    samples_.push_back((a + b + c) / 3.0);
    samples_.push_back(0.5 * (a + b));
    samples_.push_back(0.5 * (b + c));
    samples_.push_back(0.5 * (c + a));
  }
  // Voxels bucketed in cells of the gap's size: a voxel within the gap of a point lies in the point's cell or one
  // of its 26 neighbours.
  const double cell = std::max(max_gap_m, resolution_m);
  cells_.clear();
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    cells_.emplace_back(cell_of(voxel_centre(voxels[i], resolution_m), cell), static_cast<int>(i));
  }
  std::sort(cells_.begin(), cells_.end());
  const double h = 0.5 * resolution_m;
  for (const Eigen::Vector3d& p : samples_) {
    bool near = false;
    for (int dx = -1; dx <= 1 && !near; ++dx) {
      for (int dy = -1; dy <= 1 && !near; ++dy) {
        for (int dz = -1; dz <= 1 && !near; ++dz) {
          const std::uint64_t key = cell_of(p + cell * Eigen::Vector3d(dx, dy, dz), cell);
          auto it = std::lower_bound(cells_.begin(), cells_.end(), std::pair<std::uint64_t, int>{key, -1});
          for (; it != cells_.end() && it->first == key; ++it) {
            if (cube_distance(p, voxel_centre(voxels[static_cast<std::size_t>(it->second)], resolution_m), h) <=
                max_gap_m) {
              near = true;
              break;
            }
          }
        }
      }
    }
    if (near) continue;
    if (!options.viewpoint_W || !occluded(p, options, resolution_m)) return true;
  }
  return false;
}

ClusterPart ConcaveSplit::make_part(std::span<const VoxelKey> voxels, Range r, double resolution_m) {
  const std::span<const VoxelKey> members =
      voxels.subspan(static_cast<std::size_t>(r.first), static_cast<std::size_t>(r.count));
  delete_inner_voxels(deletion_, members, fast_deletion_, survivors_);
  const detail::VoxelExtent extent = detail::voxel_extent(members, resolution_m);
  std::optional<geometry::ConvexPolytope> hull = try_voxel_hull(survivors_, resolution_m, hull_method_);
  const bool fallback = !hull.has_value();
  if (fallback) hull = box_hull(extent.aabb_W);  // still conservative: the box contains every voxel cube
  const int survivors = static_cast<int>(survivors_.size());
  return ClusterPart{std::move(*hull), r.first, r.count, survivors, extent.centroid_W, extent.aabb_W, fallback};
}

bool ConcaveSplit::cut(std::span<VoxelKey> voxels, Range r, double resolution_m) {
  const std::span<VoxelKey> members =
      voxels.subspan(static_cast<std::size_t>(r.first), static_cast<std::size_t>(r.count));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const VoxelKey& v : members) mean += voxel_centre(v, resolution_m);
  mean /= static_cast<double>(members.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const VoxelKey& v : members) {
    const Eigen::Vector3d d = voxel_centre(v, resolution_m) - mean;
    scatter += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(scatter);
  const Eigen::Vector3d axis = solver.eigenvectors().col(2);  // the largest spread
  const auto middle = std::partition(members.begin(), members.end(), [&](const VoxelKey& v) {
    return (voxel_centre(v, resolution_m) - mean).dot(axis) < 0.0;
  });
  const int below = static_cast<int>(middle - members.begin());
  if (below == 0 || below == r.count) return false;
  // Each half into its connected components, each a contiguous range.
  for (const Range half : {Range{r.first, below}, Range{r.first + below, r.count - below}}) {
    const std::span<VoxelKey> side =
        voxels.subspan(static_cast<std::size_t>(half.first), static_cast<std::size_t>(half.count));
    clustering_.run(side);
    scratch_.clear();
    int offset = half.first;
    for (int c = 0; c < clustering_.cluster_count(); ++c) {
      const std::span<const int> component = clustering_.cluster(c);
      for (int i : component) scratch_.push_back(side[static_cast<std::size_t>(i)]);
      pending_.push_back({offset, static_cast<int>(component.size())});
      offset += static_cast<int>(component.size());
    }
    std::copy(scratch_.begin(), scratch_.end(), side.begin());
  }
  return true;
}

void ConcaveSplit::run(std::span<VoxelKey> voxels, double resolution_m, const SplitOptions& options,
                       std::vector<ClusterPart>& parts) {
  parts.clear();
  pending_.clear();
  const Range whole{0, static_cast<int>(voxels.size())};
  if (voxels.empty()) return;
  set_occluders(voxels, resolution_m);  // the whole cluster hides what lies behind it from every part
  if (!cut(voxels, whole, resolution_m)) {
    parts.push_back(make_part(voxels, whole, resolution_m));
    return;
  }
  // Depth first, in order: the parts come out in the order of their voxels, so the result is deterministic.
  std::reverse(pending_.begin(), pending_.end());
  while (!pending_.empty()) {
    const Range r = pending_.back();
    pending_.pop_back();
    ClusterPart part = make_part(voxels, r, resolution_m);
    const bool room = static_cast<int>(parts.size() + pending_.size()) + 2 <= options.max_parts;
    if (room && r.count >= 2 * options.min_part_voxels &&
        judge(part.hull_W, voxels.subspan(static_cast<std::size_t>(r.first), static_cast<std::size_t>(r.count)),
              resolution_m, options)) {
      const std::size_t before = pending_.size();
      if (cut(voxels, r, resolution_m)) {
        std::reverse(pending_.begin() + static_cast<std::ptrdiff_t>(before), pending_.end());
        continue;
      }
    }
    parts.push_back(std::move(part));
  }
  std::sort(parts.begin(), parts.end(),
            [](const ClusterPart& a, const ClusterPart& b) { return a.first_voxel < b.first_voxel; });
}

}  // namespace veer::perception
