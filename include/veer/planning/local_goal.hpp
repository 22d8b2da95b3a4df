#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>

#include "veer/planning/joint_path.hpp"

namespace veer::planning {

/// Clearance of the robot at configuration q from every obstacle grown by its uncertainty, m
/// (negative when overlapping). Must be deterministic and must not throw.
using ClearanceFunction = std::function<double(const Eigen::VectorXd& q)>;

/// Motion bound for skipping ahead: the arc length (joint-space, rad) along any joint path from
/// `q` within which no point of the robot moves more than `distance_m`. The collision layer's
/// motion bound supplies it; it must never overestimate.
using SafeStepFunction = std::function<double(const Eigen::VectorXd& q, double distance_m)>;

/// Parameters of the local-goal search.
struct LocalGoalOptions {
  double safe_distance_m{0.10};  ///< clearance the method keeps from every obstacle, m, >= 0
  double margin_m{0.05};         ///< extra clearance demanded of the local goal, m, >= 0
  /// Smallest step along the path, rad, > 0: the resolution at which the first clear configuration
  /// is located when the motion bound cannot prove a longer skip (or none is given).
  double resolution{0.01};
  std::size_t max_samples{100000};  ///< bound on clearance evaluations, > 0
};

/// How the search ended.
enum class LocalGoalStatus {
  kFound,        ///< a clear configuration before the path's goal
  kGoal,         ///< none before the goal; the goal itself is clear and is the candidate
  kGoalBlocked,  ///< none before the goal and the goal is not clear either (it is still returned)
  kSampleLimit,  ///< max_samples ran out first; `position` is the last sample, not a goal
};

/// Name of a status, e.g. "found".
[[nodiscard]] const char* to_string(LocalGoalStatus status);

/// Result of find_local_goal(); every field is filled on every exit.
struct LocalGoal {
  LocalGoalStatus status{LocalGoalStatus::kSampleLimit};  ///< see LocalGoalStatus
  PathPosition position;                                  ///< where on the global path
  double s{0.0};                                          ///< arc length of `position`, rad
  Eigen::VectorXd q;                                      ///< configuration at `position`
  double clearance_m{0.0};                                ///< clearance there, m
  std::size_t samples{0};                                 ///< clearance evaluations made
};

/// The local goal: the first configuration on `path` after `collision` (the predicted collision)
/// whose clearance is at least safe_distance_m + margin_m; when there is none before the end, the
/// path's goal is the candidate: kGoal when its clearance is at least safe_distance_m (the arm stops there, so it
/// needs no margin to move on), kGoalBlocked otherwise.
///
/// Rule: walk forward from the collision. At a sample with clearance d below the required
/// r = safe_distance + margin, every robot point must move by at least r - d before the clearance
/// can reach r (clearance changes no faster than the robot's points move), so the next
/// max_safe_step(q, r - d) of arc length cannot hold a clear configuration and is skipped without
/// sampling. Steps never go below `resolution`, so without a motion bound (or where it proves
/// less) the search samples every `resolution`: the result is then the first clear configuration
/// to within `resolution`. A NaN clearance counts as not clear. Throws veer::InputError on invalid
/// options or a position outside the path.
[[nodiscard]] LocalGoal find_local_goal(const JointPath& path, const PathPosition& collision,
                                        const ClearanceFunction& clearance, const LocalGoalOptions& options,
                                        const SafeStepFunction& max_safe_step = {});

}  // namespace veer::planning
