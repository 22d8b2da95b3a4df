#include "veer/perception/obstacle_set.hpp"

#include <octomap/OcTree.h>

#include <atomic>
#include <chrono>

#include "veer/perception/voxel_octree.hpp"

namespace veer::perception {

const char* frame_status_name(FrameStatus status) {
  switch (status) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kHullFallback:
      return "hull_fallback";
    case FrameStatus::kNoValidPoints:
      return "no_valid_points";
    case FrameStatus::kBadInput:
      return "bad_input";
    case FrameStatus::kBlind:
      return "blind";
    case FrameStatus::kRejectedTimestamp:
      return "rejected_timestamp";
  }
  return "?";
}

namespace {
std::uint64_t next_frame_id() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}
}  // namespace

ObstacleSet::ObstacleSet() : frame_id_(next_frame_id()) {}
ObstacleSet::~ObstacleSet() = default;
ObstacleSet::ObstacleSet(ObstacleSet&&) noexcept = default;
ObstacleSet& ObstacleSet::operator=(ObstacleSet&&) noexcept = default;

std::shared_ptr<const octomap::OcTree> ObstacleSet::octree() const {
  if (!octree_ && resolution_m > 0.0) {
    const auto start = std::chrono::steady_clock::now();
    octree_ = build_octree(voxels, resolution_m);
    octree_build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return octree_;
}

void ObstacleSet::invalidate_octree() {
  frame_id_ = next_frame_id();
  octree_.reset();
  octree_build_s_ = 0.0;
}

}  // namespace veer::perception
