#include "veer/perception/inner_voxel_deletion.hpp"

#include <algorithm>
#include <limits>
#include <map>

namespace veer::perception {
namespace {

std::uint16_t component(const VoxelKey& k, int axis) { return axis == 0 ? k.x : (axis == 1 ? k.y : k.z); }

// One pass of the paper's method: voxels keyed by their (b, c) column in a multimap; per equal
// range the extremes along a survive.
void multimap_pass(const std::vector<VoxelKey>& in, int a, int b, int c, std::vector<VoxelKey>& out) {
  std::multimap<std::uint32_t, VoxelKey> columns;
  for (const VoxelKey& k : in) {
    columns.emplace((static_cast<std::uint32_t>(component(k, b)) << 16) | component(k, c), k);
  }
  out.clear();
  for (auto it = columns.begin(); it != columns.end();) {
    const auto range = columns.equal_range(it->first);
    auto lo = range.first;
    auto hi = range.first;
    for (auto j = range.first; j != range.second; ++j) {
      if (component(j->second, a) < component(lo->second, a)) lo = j;
      if (component(j->second, a) > component(hi->second, a)) hi = j;
    }
    out.push_back(lo->second);
    if (hi != lo) out.push_back(hi->second);
    it = range.second;
  }
}

}  // namespace

const char* inner_deletion_name(InnerDeletion method) {
  switch (method) {
    case InnerDeletion::kPaper:
      return "paper";
    case InnerDeletion::kFast:
      return "fast";
    case InnerDeletion::kNone:
      return "none";
  }
  return "?";
}

void delete_inner_voxels_multimap(std::span<const VoxelKey> voxels, std::vector<VoxelKey>& out) {
  std::vector<VoxelKey> a(voxels.begin(), voxels.end());
  std::vector<VoxelKey> b;
  multimap_pass(a, 2, 0, 1, b);  // z extremes per (x, y) column
  multimap_pass(b, 1, 0, 2, a);  // y extremes per (x, z) column
  multimap_pass(a, 0, 1, 2, b);  // x extremes per (y, z) row
  std::sort(b.begin(), b.end(), [](const VoxelKey& l, const VoxelKey& r) { return l.packed() < r.packed(); });
  out = std::move(b);
}

void InnerVoxelDeletion::pass(std::span<const VoxelKey> in, int a, int b, int c, std::vector<VoxelKey>& out) {
  out.clear();
  if (in.empty()) return;
  int min_b = std::numeric_limits<int>::max();
  int max_b = -1;
  int min_c = std::numeric_limits<int>::max();
  int max_c = -1;
  for (const VoxelKey& k : in) {
    min_b = std::min<int>(min_b, component(k, b));
    max_b = std::max<int>(max_b, component(k, b));
    min_c = std::min<int>(min_c, component(k, c));
    max_c = std::max<int>(max_c, component(k, c));
  }
  const std::size_t width = static_cast<std::size_t>(max_c - min_c + 1);
  const std::size_t cells = static_cast<std::size_t>(max_b - min_b + 1) * width;
  if (lo_.size() < cells) {
    lo_.resize(cells);
    hi_.resize(cells);
  }
  std::fill_n(lo_.begin(), cells, std::numeric_limits<std::uint16_t>::max());
  std::fill_n(hi_.begin(), cells, std::uint16_t{0});
  auto cell = [&](const VoxelKey& k) {
    return static_cast<std::size_t>(component(k, b) - min_b) * width +
           static_cast<std::size_t>(component(k, c) - min_c);
  };
  for (const VoxelKey& k : in) {
    const std::size_t i = cell(k);
    const std::uint16_t v = component(k, a);
    lo_[i] = std::min(lo_[i], v);
    hi_[i] = std::max(hi_[i], v);
  }
  for (const VoxelKey& k : in) {
    const std::size_t i = cell(k);
    const std::uint16_t v = component(k, a);
    if (v == lo_[i] || v == hi_[i]) out.push_back(k);
  }
}

void InnerVoxelDeletion::run(std::span<const VoxelKey> voxels, std::vector<VoxelKey>& out) {
  pass(voxels, 2, 0, 1, scratch_a_);      // z extremes per (x, y) column
  pass(scratch_a_, 1, 0, 2, scratch_b_);  // y extremes per (x, z) column
  pass(scratch_b_, 0, 1, 2, out);         // x extremes per (y, z) row
}

void delete_inner_voxels(InnerDeletion method, std::span<const VoxelKey> voxels, InnerVoxelDeletion& fast,
                         std::vector<VoxelKey>& out) {
  switch (method) {
    case InnerDeletion::kFast:
      fast.run(voxels, out);
      return;
    case InnerDeletion::kPaper:
      delete_inner_voxels_multimap(voxels, out);
      return;
    case InnerDeletion::kNone:
      out.assign(voxels.begin(), voxels.end());
      return;
  }
}

}  // namespace veer::perception
