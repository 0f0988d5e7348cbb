#pragma once
// Why COMPUTEPATH found no path, as a value: the pipeline, the report and the studio read the kind; the words are
// for people.
#include <string>

namespace porter::planner {

enum class PathFailureKind {
  None,
  StartInvalid,  ///< the start configuration collides or breaks a constraint
  GoalInvalid,   ///< the goal configuration does
  Stopped,       ///< stop() said so before start and goal were connected
  TimedOut,      ///< the time limit ran out before start and goal were connected
  NotConnected,  ///< the planner gave up with start and goal in different components
};

struct PathFailure {
  PathFailureKind kind = PathFailureKind::None;
  std::string query;    ///< the planner's own words (QueryResult::reason)
  std::string invalid;  ///< StartInvalid, GoalInvalid: what the configuration breaks (Space::whyInvalid)
};

/// The human message: the planner's words, then what the invalid configuration breaks.
std::string describe(const PathFailure& failure);
/// A stable name for files: "start_invalid", "goal_invalid", "stopped", "not_connected" ("none").
const char* name(PathFailureKind kind);

}  // namespace porter::planner
