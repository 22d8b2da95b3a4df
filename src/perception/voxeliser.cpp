#include "veer/perception/voxeliser.hpp"

#include <array>
#include <cmath>

#include "voxel_hash_set.hpp"

namespace veer::perception {

Voxeliser::Voxeliser(const Eigen::AlignedBox3d& crop_W, double resolution_m)
    : index_(std::make_unique<detail::VoxelHashSet>()) {
  const double inverse_resolution = 1.0 / resolution_m;
  // A point p kept by the crop test has lo <= p <= hi per axis, so its key component
  // floor(p / r) + offset, computed by voxel_key as floor(p * (1 / r)) (rounded products are
  // monotone), lies between those of lo and hi computed the same way.
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    auto key_of = [&](double c) { return static_cast<int>(std::floor(inverse_resolution * c)) + kVoxelKeyOffset; };
    key_min_[a] = key_of(crop_W.min()[a]);
    key_dims_[a] = static_cast<std::size_t>(key_of(crop_W.max()[a]) - key_min_[a] + 1);
    cells *= key_dims_[a];
  }
  // Up to 8 MB; a larger crop box (fine resolution, big cell) keeps the hash set.
  if (cells <= (std::size_t{1} << 26)) seen_.assign((cells + 63) / 64, 0);
}

Voxeliser::~Voxeliser() = default;
Voxeliser::Voxeliser(Voxeliser&&) noexcept = default;
Voxeliser& Voxeliser::operator=(Voxeliser&&) noexcept = default;

void Voxeliser::run(std::span<const VoxelKey> point_keys, std::vector<VoxelKey>& voxels) {
  voxels.clear();
  if (!run_bitmap(point_keys, voxels)) run_hashed(point_keys, voxels);
}

bool Voxeliser::run_bitmap(std::span<const VoxelKey> point_keys, std::vector<VoxelKey>& voxels) {
  if (seen_.empty()) return false;
  const std::size_t nx = key_dims_[0];
  const std::size_t ny = key_dims_[1];
  const std::size_t nz = key_dims_[2];
  // Unsigned: a component below the box wraps to a large value.
  auto offsets = [&](const VoxelKey& k) {
    return std::array<std::size_t, 3>{static_cast<std::size_t>(k.x - key_min_[0]),
                                      static_cast<std::size_t>(k.y - key_min_[1]),
                                      static_cast<std::size_t>(k.z - key_min_[2])};
  };
  auto seen_bit = [&](const std::array<std::size_t, 3>& o) { return (o[0] * ny + o[1]) * nz + o[2]; };
  auto clear_seen = [&] {
    for (const VoxelKey& k : voxels) seen_[seen_bit(offsets(k)) >> 6] = 0;
  };
  for (const VoxelKey& k : point_keys) {
    const std::array<std::size_t, 3> o = offsets(k);
    if (o[0] >= nx || o[1] >= ny || o[2] >= nz) {
      // Not expected for points inside the crop box (see the constructor); the hash set takes any key.
      clear_seen();
      voxels.clear();
      return false;
    }
    const std::size_t b = seen_bit(o);
    const std::uint64_t bit = std::uint64_t{1} << (b & 63);
    std::uint64_t& word = seen_[b >> 6];
    if ((word & bit) != 0) continue;
    word |= bit;
    voxels.push_back(k);
  }
  // All clear again for the next frame: only the words of this frame's voxels were touched.
  clear_seen();
  return true;
}

void Voxeliser::run_hashed(std::span<const VoxelKey> point_keys, std::vector<VoxelKey>& voxels) {
  index_->clear();
  index_->reserve(point_keys.size());
  // Neighbouring pixels often fall into one voxel: a repeat of the previous key is skipped
  // before the hash look-up (the order of first hits is unchanged).
  std::uint64_t previous = ~std::uint64_t{0};
  for (const VoxelKey& k : point_keys) {
    const std::uint64_t p = k.packed();
    if (p == previous) continue;
    previous = p;
    bool inserted = false;
    index_->insert(p, inserted);
  }
  for (std::uint64_t p : index_->keys()) voxels.push_back(VoxelKey::unpack(p));
}

}  // namespace veer::perception
