#include "planner/path_failure.hpp"

namespace porter::planner {

std::string describe(const PathFailure& f) {
  switch (f.kind) {
    case PathFailureKind::None: return {};
    case PathFailureKind::StartInvalid:
    case PathFailureKind::GoalInvalid: return f.query + ": " + f.invalid;
    case PathFailureKind::Stopped:
    case PathFailureKind::TimedOut:
    case PathFailureKind::NotConnected: return f.query;
  }
  return f.query;
}

const char* name(PathFailureKind kind) {
  switch (kind) {
    case PathFailureKind::None: return "none";
    case PathFailureKind::StartInvalid: return "start_invalid";
    case PathFailureKind::GoalInvalid: return "goal_invalid";
    case PathFailureKind::Stopped: return "stopped";
    case PathFailureKind::TimedOut: return "timed_out";
    case PathFailureKind::NotConnected: return "not_connected";
  }
  return "none";
}

}  // namespace porter::planner
