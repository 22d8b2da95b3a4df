#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "veer/collision/path_position.hpp"

namespace veer::planning {

/// A place on a JointPath: the path checker's position type (one type for both layers).
using PathPosition = collision::PathPosition;

/// A piecewise-linear path in joint space: waypoints of one dimension, followed by straight
/// segments. Arc length s is the Euclidean length in joint space (rad for revolute joints),
/// s = 0 at the first waypoint and s = length() at the last. Consecutive equal waypoints are kept
/// (zero-length segments). Immutable value type.
class JointPath {
 public:
  /// Takes the waypoints; throws veer::InputError when there are none, a waypoint has dimension 0
  /// or a different dimension from the first, or a value is NaN or infinite (the message names
  /// the waypoint and the joint).
  explicit JointPath(std::vector<Eigen::VectorXd> waypoints);

  /// Identifies the path: unique in the process for every constructed path, kept by copies (same waypoints).
  /// The controller tells paths apart by it, not by their address.
  [[nodiscard]] std::uint64_t id() const { return id_; }
  /// Number of joints.
  [[nodiscard]] int dimension() const { return static_cast<int>(waypoints_.front().size()); }
  /// Number of waypoints, >= 1.
  [[nodiscard]] int waypoint_count() const { return static_cast<int>(waypoints_.size()); }
  /// Number of segments, waypoint_count() - 1 (0 for a single waypoint).
  [[nodiscard]] int segment_count() const { return waypoint_count() - 1; }
  /// All waypoints, in order.
  [[nodiscard]] const std::vector<Eigen::VectorXd>& waypoints() const { return waypoints_; }
  /// Waypoint `i`; throws veer::InputError when `i` is out of range.
  [[nodiscard]] const Eigen::VectorXd& waypoint(int i) const;
  /// First waypoint (start configuration).
  [[nodiscard]] const Eigen::VectorXd& front() const { return waypoints_.front(); }
  /// Last waypoint (goal configuration).
  [[nodiscard]] const Eigen::VectorXd& back() const { return waypoints_.back(); }

  /// Total arc length (joint-space Euclidean, rad).
  [[nodiscard]] double length() const { return cumulative_.back(); }
  /// Arc length from the start to waypoint `i`; throws veer::InputError when `i` is out of range.
  [[nodiscard]] double arc_length_at_waypoint(int i) const;
  /// Length of segment `i`; throws veer::InputError when `i` is out of range.
  [[nodiscard]] double segment_length(int i) const;

  /// Configuration at arc length `s`; s is clamped to [0, length()]. Waypoints are returned
  /// exactly (bit for bit). Throws veer::InputError when `s` is NaN.
  [[nodiscard]] Eigen::VectorXd at(double s) const;
  /// Configuration at `position`: waypoints exactly for t = 0 and t = 1, linear interpolation
  /// between. Throws veer::InputError when the position is out of range.
  [[nodiscard]] Eigen::VectorXd at(const PathPosition& position) const;
  /// Position at arc length `s` (clamped to [0, length()]). A waypoint between two segments maps
  /// to the later segment at t = 0, the last waypoint to the last segment at t = 1; zero-length
  /// segments are never returned unless the whole path has length 0. Throws on NaN.
  [[nodiscard]] PathPosition position_at(double s) const;
  /// Arc length of `position`; throws veer::InputError when the position is out of range.
  [[nodiscard]] double arc_length(const PathPosition& position) const;
  /// Position on the path nearest to `q` (Euclidean in joint space; the earliest one on ties),
  /// e.g. to find "the index and parameter where the arm is now". Throws veer::InputError on a
  /// dimension mismatch or a non-finite `q`.
  [[nodiscard]] PathPosition closest_position(const Eigen::VectorXd& q) const;

  // The same queries for per-frame code: a status (an empty optional) instead of an exception.
  /// True when `position` lies on the path (segment in range, t in [0, 1]). Never throws.
  [[nodiscard]] bool contains(const PathPosition& position) const;
  /// position_at(s), or none when `s` is NaN. Never throws, never allocates.
  [[nodiscard]] std::optional<PathPosition> find_position_at(double s) const;
  /// closest_position(q), or none on a dimension mismatch or a non-finite `q`. Never throws, never allocates.
  [[nodiscard]] std::optional<PathPosition> find_closest_position(const Eigen::VectorXd& q) const;

  /// The rest of the path from `from` to the end; its first waypoint is at(from).
  [[nodiscard]] JointPath sub_path(const PathPosition& from) const;
  /// This path with the part between `from` and `to` (from <= to) replaced by `local`, whose first
  /// and last waypoints must lie within `tolerance` (max-norm, rad) of at(from) and at(to). The
  /// junctions are at(from) and at(to) exactly, so the result is continuous and rejoins this path
  /// exactly at `to`. Throws veer::InputError on a dimension mismatch, positions out of order or
  /// out of range, or endpoints farther than `tolerance`.
  [[nodiscard]] JointPath splice(const PathPosition& from, const PathPosition& to, const JointPath& local,
                                 double tolerance = 1e-9) const;

 private:
  void check(const PathPosition& position) const;

  std::uint64_t id_;
  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<double> cumulative_;  // arc length at each waypoint
};

}  // namespace veer::planning
