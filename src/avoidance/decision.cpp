#include "veer/avoidance/decision.hpp"

namespace veer::avoidance {

const char* to_string(Action action) {
  switch (action) {
    case Action::kFollow:
      return "follow";
    case Action::kNewPath:
      return "replan";
    case Action::kScaleSpeed:
      return "slow";
    case Action::kStop:
      return "stop";
  }
  return "stop";
}

const char* to_string(Reason reason) {
  switch (reason) {
    case Reason::kClear:
      return "clear";
    case Reason::kPathFree:
      return "path_free";
    case Reason::kApproaching:
      return "approaching";
    case Reason::kReplanned:
      return "replanned";
    case Reason::kEvading:
      return "evading";
    case Reason::kTooClose:
      return "too_close";
    case Reason::kNoObstacleData:
      return "no_obstacle_data";
    case Reason::kUnusableFrame:
      return "unusable_frame";
    case Reason::kStaleData:
      return "stale_data";
    case Reason::kInvalidState:
      return "invalid_state";
    case Reason::kLocalGoalBlocked:
      return "local_goal_blocked";
    case Reason::kNoLocalPath:
      return "no_local_path";
    case Reason::kDeadlineOverrun:
      return "deadline_overrun";
    case Reason::kSeparation:
      return "separation";
  }
  return "invalid_state";
}

}  // namespace veer::avoidance
