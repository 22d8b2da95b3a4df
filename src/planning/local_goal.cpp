#include "veer/planning/local_goal.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "veer/error.hpp"

namespace veer::planning {
namespace {

void check(const LocalGoalOptions& o, const ClearanceFunction& clearance) {
  const auto non_negative = [](double v, const char* field) {
    if (!std::isfinite(v) || v < 0.0) {
      throw InputError(std::string("local goal: ") + field + " must be finite and >= 0, got " + std::to_string(v));
    }
  };
  non_negative(o.safe_distance_m, "safe_distance_m");
  non_negative(o.margin_m, "margin_m");
  if (!std::isfinite(o.resolution) || o.resolution <= 0.0) {
    throw InputError("local goal: resolution must be positive, got " + std::to_string(o.resolution));
  }
  if (o.max_samples == 0) throw InputError("local goal: max_samples must be positive");
  if (!clearance) throw InputError("local goal: no clearance function");
}

}  // namespace

const char* to_string(LocalGoalStatus status) {
  switch (status) {
    case LocalGoalStatus::kFound:
      return "found";
    case LocalGoalStatus::kGoal:
      return "goal";
    case LocalGoalStatus::kGoalBlocked:
      return "goal blocked";
    case LocalGoalStatus::kSampleLimit:
      return "sample limit";
  }
  return "unknown";
}

LocalGoal find_local_goal(const JointPath& path, const PathPosition& collision, const ClearanceFunction& clearance,
                          const LocalGoalOptions& options, const SafeStepFunction& max_safe_step) {
  check(options, clearance);
  const double required = options.safe_distance_m + options.margin_m;
  const double end = path.length();
  double s = path.arc_length(collision);
  LocalGoal out;
  out.position = collision;
  out.s = s;
  out.q = path.at(collision);
  out.clearance_m = std::nan("");
  // Bounded by max_samples; each pass advances s by at least `resolution` until the goal.
  while (out.samples < options.max_samples) {
    out.position = path.position_at(s);
    out.s = s;
    out.q = path.at(out.position);
    out.clearance_m = clearance(out.q);
    ++out.samples;
    const bool clear = out.clearance_m >= required;  // false for NaN: unknown is not clear
    if (s >= end) {
      // The arm stops at the path's goal: the margin, room to move on from a local goal, is not needed there.
      out.status = out.clearance_m >= options.safe_distance_m ? LocalGoalStatus::kGoal : LocalGoalStatus::kGoalBlocked;
      return out;
    }
    if (clear) {
      out.status = LocalGoalStatus::kFound;
      return out;
    }
    // Skip what provably cannot be clear: the clearance must grow by `deficit`, which takes at
    // least max_safe_step(q, deficit) of arc length. Never less than the resolution.
    double step = options.resolution;
    if (max_safe_step && std::isfinite(out.clearance_m)) {
      const double proven = max_safe_step(out.q, required - out.clearance_m);
      if (std::isfinite(proven) && proven > step) step = proven;
    }
    s = std::min(s + step, end);
  }
  out.status = LocalGoalStatus::kSampleLimit;
  return out;
}

}  // namespace veer::planning
