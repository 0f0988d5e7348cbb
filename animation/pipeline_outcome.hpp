#pragma once
// What became of a stage of the pipeline and of each attempt of Algorithm 3, as values: the command line writes
// them into report.json and the studio reads them. describe() gives the words for people, in one place.
#include <string>

#include "animation/residual_collisions.hpp"
#include "planner/path_failure.hpp"

namespace porter::animation {

/// The pipeline's calls, in the order Algorithm 3 makes them (run() chains them).
enum class Stage { Learn, Plan, Resample, Animate, Tune, Run };

enum class FailureKind {
  None,
  Cancelled,            ///< stop() said so; the last results stay
  OutOfOrder,           ///< the stage needs the one before it (resample a path, animate a trajectory, tune an
                        ///< animation)
  StartInvalid,         ///< COMPUTEPATH: the start configuration is not valid (path)
  GoalInvalid,          ///< the goal configuration is not valid (path)
  NotConnected,         ///< the planner found no way from start to goal (path)
  Stopped,              ///< the planner was stopped before start and goal were connected (path)
  TimedOut,             ///< stage I's time limit ran out before start and goal were connected (path)
  TuningFailed,         ///< TUNING could not clear a block (block, frame, tuning)
  StillColliding,       ///< frames still collide after TUNING (collidingFrames)
  GraspsOpen,           ///< GENERATEANIMATION's arms could not close every grasp (frame, ikFailures): the path
                        ///< must change, as for a tuning failure
  ReplanningExhausted,  ///< run(): tuning failed (cause) and the replanning attempts were spent (retries)
  NoEdgeToRemove,       ///< run(): tuning failed (cause) and no roadmap edge was under the failed frame
};

struct Failure {
  Stage stage = Stage::Learn;
  FailureKind kind = FailureKind::None;
  planner::PathFailure path;        ///< StartInvalid ... Stopped: the planner's failure
  /// TuningFailed, StillColliding, and run()'s two that give up on them: the first block TUNING could not clear
  /// (character -1 when no block failed), the frame failure recovery removes the roadmap edge under, the frames
  /// colliding after tuning and TUNING's own words.
  CollisionBlock block{-1, Chain::Locomotion, -1, -1};
  int frame = -1;
  int collidingFrames = 0;
  int ikFailures = 0;  ///< GraspsOpen: frames x grasps the IK could not close
  std::string tuning;
  FailureKind cause = FailureKind::None;  ///< ReplanningExhausted, NoEdgeToRemove: TuningFailed or StillColliding
  int retries = 0;                        ///< ReplanningExhausted: the replanning attempts made

  bool failed() const { return kind != FailureKind::None; }
};

/// What became of one attempt of run().
enum class AttemptOutcome { Tuned, NoPath, Cancelled, TuningFailed };

struct Attempt {
  AttemptOutcome outcome = AttemptOutcome::Tuned;
  int clearedFrames = 0;  ///< Tuned: the colliding frames TUNING cleared
  Failure failure;        ///< NoPath, TuningFailed: why
};

/// The human message of a failure ("" for none) and of an attempt.
std::string describe(const Failure& failure);
std::string describe(const Attempt& attempt);

/// Stable names for files: "learn", "plan", ...; "cancelled", "tuning_failed", ...; "tuned", "no_path", ...
const char* name(Stage stage);
const char* name(FailureKind kind);
const char* name(AttemptOutcome outcome);

}  // namespace porter::animation
