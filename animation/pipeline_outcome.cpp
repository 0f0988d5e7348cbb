#include "animation/pipeline_outcome.hpp"

namespace porter::animation {

std::string describe(const Failure& f) {
  switch (f.kind) {
    case FailureKind::None: return {};
    case FailureKind::Cancelled: return "cancelled";
    case FailureKind::OutOfOrder:
      switch (f.stage) {
        case Stage::Resample: return "resample needs a path";
        case Stage::Animate: return "animate needs a planned trajectory";
        case Stage::Tune: return "tune needs an animation";
        default: return std::string(name(f.stage)) + " needs the stage before it";
      }
    case FailureKind::StartInvalid:
    case FailureKind::GoalInvalid:
    case FailureKind::NotConnected:
    case FailureKind::TimedOut:
    case FailureKind::Stopped: return planner::describe(f.path);
    case FailureKind::TuningFailed: return f.tuning;
    case FailureKind::StillColliding: return std::to_string(f.collidingFrames) + " frames still collide after tuning";
    case FailureKind::GraspsOpen:
      return "the arms could not close every grasp (" + std::to_string(f.ikFailures) +
             " frames x grasps from frame " + std::to_string(f.frame) + "; the path must change)";
    case FailureKind::ReplanningExhausted:
    case FailureKind::NoEdgeToRemove: {
      Failure why = f;
      why.kind = f.cause;
      return f.kind == FailureKind::ReplanningExhausted
                 ? "tuning failed after " + std::to_string(f.retries) + " replanning attempts: " + describe(why)
                 : "tuning failed and no roadmap edge could be removed: " + describe(why);
    }
  }
  return {};
}

std::string describe(const Attempt& a) {
  switch (a.outcome) {
    case AttemptOutcome::Tuned: return "tuned: " + std::to_string(a.clearedFrames) + " colliding frames cleared";
    case AttemptOutcome::NoPath: return "no path: " + describe(a.failure);
    case AttemptOutcome::Cancelled: return "cancelled";
    case AttemptOutcome::TuningFailed:
      return "tuning failed at frame " + std::to_string(a.failure.frame) + ": " + describe(a.failure);
  }
  return {};
}

const char* name(Stage stage) {
  switch (stage) {
    case Stage::Learn: return "learn";
    case Stage::Plan: return "plan";
    case Stage::Resample: return "resample";
    case Stage::Animate: return "animate";
    case Stage::Tune: return "tune";
    case Stage::Run: return "run";
  }
  return "";
}

const char* name(FailureKind kind) {
  switch (kind) {
    case FailureKind::None: return "none";
    case FailureKind::Cancelled: return "cancelled";
    case FailureKind::OutOfOrder: return "out_of_order";
    case FailureKind::StartInvalid: return "start_invalid";
    case FailureKind::GoalInvalid: return "goal_invalid";
    case FailureKind::NotConnected: return "not_connected";
    case FailureKind::Stopped: return "stopped";
    case FailureKind::TimedOut: return "timed_out";
    case FailureKind::TuningFailed: return "tuning_failed";
    case FailureKind::StillColliding: return "still_colliding";
    case FailureKind::GraspsOpen: return "grasps_open";
    case FailureKind::ReplanningExhausted: return "replanning_exhausted";
    case FailureKind::NoEdgeToRemove: return "no_edge_to_remove";
  }
  return "";
}

const char* name(AttemptOutcome outcome) {
  switch (outcome) {
    case AttemptOutcome::Tuned: return "tuned";
    case AttemptOutcome::NoPath: return "no_path";
    case AttemptOutcome::Cancelled: return "cancelled";
    case AttemptOutcome::TuningFailed: return "tuning_failed";
  }
  return "";
}

}  // namespace porter::animation
