#include "veer/planning/joint_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "veer/error.hpp"

namespace veer::planning {
namespace {

std::string describe(const PathPosition& p) {
  return "{segment " + std::to_string(p.segment) + ", t " + std::to_string(p.t) + "}";
}

// Closest parameter in [0, 1] on segment a-b to q (0 for a zero-length segment).
double closest_parameter(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& q) {
  const auto ab = b - a;  // an expression, evaluated in place (no allocation)
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return 0.0;
  return std::clamp((q - a).dot(ab) / len2, 0.0, 1.0);
}

}  // namespace

namespace {
std::uint64_t next_path_id() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}
}  // namespace

JointPath::JointPath(std::vector<Eigen::VectorXd> waypoints) : id_(next_path_id()), waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) throw InputError("joint path: no waypoints");
  const Eigen::Index n = waypoints_.front().size();
  if (n == 0) throw InputError("joint path: waypoint 0 has no joints");
  cumulative_.reserve(waypoints_.size());
  for (std::size_t i = 0; i < waypoints_.size(); ++i) {
    const Eigen::VectorXd& w = waypoints_[i];
    if (w.size() != n) {
      throw InputError("joint path: waypoint " + std::to_string(i) + " has " + std::to_string(w.size()) +
                       " joints, waypoint 0 has " + std::to_string(n));
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!std::isfinite(w(j))) {
        throw InputError("joint path: waypoint " + std::to_string(i) + " joint " + std::to_string(j) +
                         " is not finite");
      }
    }
    cumulative_.push_back(i == 0 ? 0.0 : cumulative_.back() + (w - waypoints_[i - 1]).norm());
  }
}

const Eigen::VectorXd& JointPath::waypoint(int i) const {
  if (i < 0 || i >= waypoint_count()) {
    throw InputError("joint path: waypoint " + std::to_string(i) + " out of range (" +
                     std::to_string(waypoint_count()) + " waypoints)");
  }
  return waypoints_[i];
}

double JointPath::arc_length_at_waypoint(int i) const {
  (void)waypoint(i);
  return cumulative_[i];
}

double JointPath::segment_length(int i) const {
  if (i < 0 || i >= segment_count()) {
    throw InputError("joint path: segment " + std::to_string(i) + " out of range (" + std::to_string(segment_count()) +
                     " segments)");
  }
  return cumulative_[i + 1] - cumulative_[i];
}

bool JointPath::contains(const PathPosition& p) const {
  const int last = std::max(segment_count() - 1, 0);
  return p.segment >= 0 && p.segment <= last && p.t >= 0.0 && p.t <= 1.0;
}

void JointPath::check(const PathPosition& p) const {
  if (!contains(p)) {
    throw InputError("joint path: position " + describe(p) + " out of range (" + std::to_string(segment_count()) +
                     " segments, t in [0, 1])");
  }
}

Eigen::VectorXd JointPath::at(const PathPosition& p) const {
  check(p);
  if (segment_count() == 0 || p.t == 0.0) return waypoints_[p.segment];
  if (p.t == 1.0) return waypoints_[p.segment + 1];
  const Eigen::VectorXd& a = waypoints_[p.segment];
  return a + p.t * (waypoints_[p.segment + 1] - a);
}

Eigen::VectorXd JointPath::at(double s) const { return at(position_at(s)); }

PathPosition JointPath::position_at(double s) const {
  const std::optional<PathPosition> p = find_position_at(s);
  if (!p) throw InputError("joint path: arc length is NaN");
  return *p;
}

std::optional<PathPosition> JointPath::find_position_at(double s) const {
  if (std::isnan(s)) return std::nullopt;
  if (segment_count() == 0) return PathPosition{0, 0.0};
  const int last = segment_count() - 1;
  if (s >= length()) {
    // The last segment of non-zero length ends at the goal; trailing zero-length segments follow.
    int k = last;
    while (k > 0 && cumulative_[k + 1] - cumulative_[k] == 0.0) --k;
    return length() == 0.0 ? PathPosition{last, 1.0} : PathPosition{k, 1.0};
  }
  s = std::max(s, 0.0);
  // First segment whose end lies beyond s: s is in [cumulative_[k], cumulative_[k + 1]).
  const auto it = std::upper_bound(cumulative_.begin() + 1, cumulative_.end(), s);
  const int k = static_cast<int>(it - cumulative_.begin()) - 1;
  const double t = (s - cumulative_[k]) / (cumulative_[k + 1] - cumulative_[k]);
  return PathPosition{k, std::clamp(t, 0.0, 1.0)};
}

double JointPath::arc_length(const PathPosition& p) const {
  check(p);
  if (segment_count() == 0) return 0.0;
  if (p.t == 1.0) return cumulative_[p.segment + 1];
  return cumulative_[p.segment] + p.t * (cumulative_[p.segment + 1] - cumulative_[p.segment]);
}

PathPosition JointPath::closest_position(const Eigen::VectorXd& q) const {
  if (q.size() != dimension()) {
    throw InputError("joint path: configuration has " + std::to_string(q.size()) + " joints, path has " +
                     std::to_string(dimension()));
  }
  if (!q.allFinite()) throw InputError("joint path: configuration is not finite");
  return *find_closest_position(q);
}

std::optional<PathPosition> JointPath::find_closest_position(const Eigen::VectorXd& q) const {
  if (q.size() != dimension() || !q.allFinite()) return std::nullopt;
  if (segment_count() == 0) return PathPosition{0, 0.0};
  PathPosition best{0, 0.0};
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < segment_count(); ++k) {
    const Eigen::VectorXd& a = waypoints_[k];
    const Eigen::VectorXd& b = waypoints_[k + 1];
    const double t = closest_parameter(a, b, q);
    // The distance to at({k, t}), evaluated in place (the same arithmetic, no temporary vector).
    const double d2 = t == 0.0   ? (a - q).squaredNorm()
                      : t == 1.0 ? (b - q).squaredNorm()
                                 : (a + t * (b - a) - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = {k, t};
    }
  }
  return best;
}

JointPath JointPath::sub_path(const PathPosition& from) const {
  check(from);
  std::vector<Eigen::VectorXd> out;
  out.reserve(waypoints_.size() - from.segment);
  out.push_back(at(from));
  // at(from) is waypoint `segment + 1` itself when t == 1: do not repeat it.
  const int next = from.t == 1.0 ? from.segment + 2 : from.segment + 1;
  for (int i = next; i < waypoint_count(); ++i) out.push_back(waypoints_[i]);
  return JointPath(std::move(out));
}

JointPath JointPath::splice(const PathPosition& from, const PathPosition& to, const JointPath& local,
                            double tolerance) const {
  check(from);
  check(to);
  if (local.dimension() != dimension()) {
    throw InputError("joint path splice: local path has " + std::to_string(local.dimension()) + " joints, path has " +
                     std::to_string(dimension()));
  }
  if (arc_length(to) < arc_length(from)) {
    throw InputError("joint path splice: position " + describe(to) + " lies before " + describe(from));
  }
  const Eigen::VectorXd q_from = at(from);
  const Eigen::VectorXd q_to = at(to);
  const double gap_front = (local.front() - q_from).cwiseAbs().maxCoeff();
  const double gap_back = (local.back() - q_to).cwiseAbs().maxCoeff();
  if (!(gap_front <= tolerance) || !(gap_back <= tolerance)) {
    throw InputError("joint path splice: local path endpoints are " + std::to_string(gap_front) + " and " +
                     std::to_string(gap_back) + " rad from the splice positions (tolerance " +
                     std::to_string(tolerance) + ")");
  }
  std::vector<Eigen::VectorXd> out;
  out.reserve(waypoints_.size() + local.waypoints_.size());
  // Waypoints before `from`; waypoint `from.segment` itself is at(from) when t == 0.
  const int prefix_end = from.t == 0.0 ? from.segment : from.segment + 1;
  for (int i = 0; i < prefix_end && i < waypoint_count(); ++i) out.push_back(waypoints_[i]);
  out.push_back(q_from);
  for (int i = 1; i + 1 < local.waypoint_count(); ++i) out.push_back(local.waypoints_[i]);
  out.push_back(q_to);
  const int suffix_begin = to.t == 1.0 ? to.segment + 2 : to.segment + 1;
  for (int i = suffix_begin; i < waypoint_count(); ++i) out.push_back(waypoints_[i]);
  return JointPath(std::move(out));
}

}  // namespace veer::planning
