// The pipeline's outcomes as values: one describe() gives every message, and the names written to report.json
// are distinct.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "animation/pipeline_outcome.hpp"

using namespace porter::animation;

TEST(PipelineOutcome, RunsGivingUpNameTheTuningFailureTheyGaveUpOn) {
  Failure tune;
  tune.stage = Stage::Tune;
  tune.kind = FailureKind::TuningFailed;
  tune.block = {1, Chain::Grasp, 40, 52};
  tune.frame = 44;
  tune.tuning = "no collision-free closure of the arms of right_carrier in frames 40-52";
  EXPECT_EQ(describe(tune), tune.tuning);
  const Attempt attempt{AttemptOutcome::TuningFailed, 0, tune};
  EXPECT_EQ(describe(attempt), "tuning failed at frame 44: " + tune.tuning);

  Failure exhausted = tune;
  exhausted.stage = Stage::Run;
  exhausted.kind = FailureKind::ReplanningExhausted;
  exhausted.cause = FailureKind::TuningFailed;
  exhausted.retries = 3;
  EXPECT_EQ(describe(exhausted), "tuning failed after 3 replanning attempts: " + tune.tuning);

  Failure noEdge = exhausted;
  noEdge.kind = FailureKind::NoEdgeToRemove;
  noEdge.cause = FailureKind::StillColliding;
  noEdge.collidingFrames = 7;
  EXPECT_EQ(describe(noEdge), "tuning failed and no roadmap edge could be removed: 7 frames still collide after tuning");
}

TEST(PipelineOutcome, PathFailuresKeepThePlannersWords) {
  Failure f;
  f.stage = Stage::Plan;
  f.kind = FailureKind::GoalInvalid;
  f.path = {porter::planner::PathFailureKind::GoalInvalid, "the goal configuration is not valid", "object in wall"};
  EXPECT_EQ(describe(f), "the goal configuration is not valid: object in wall");
  EXPECT_EQ(describe(Attempt{AttemptOutcome::NoPath, 0, f}), "no path: " + describe(f));
  f.kind = FailureKind::OutOfOrder;
  f.stage = Stage::Tune;
  EXPECT_EQ(describe(f), "tune needs an animation");
  EXPECT_EQ(describe(Failure{}), "");
}

TEST(PipelineOutcome, OpenGraspsSayWhereAndAreReplannedOn) {
  Failure f;
  f.stage = Stage::Tune;
  f.kind = FailureKind::GraspsOpen;
  f.frame = 120;
  f.ikFailures = 9;
  EXPECT_EQ(describe(f), "the arms could not close every grasp (9 frames x grasps from frame 120; the path must change)");
  Failure exhausted = f;
  exhausted.stage = Stage::Run;
  exhausted.kind = FailureKind::ReplanningExhausted;
  exhausted.cause = FailureKind::GraspsOpen;
  exhausted.retries = 5;
  EXPECT_EQ(describe(exhausted), "tuning failed after 5 replanning attempts: " + describe(f));
  EXPECT_STREQ(name(FailureKind::GraspsOpen), "grasps_open");
}

TEST(PipelineOutcome, NamesAreDistinct) {
  std::set<std::string> kinds;
  for (FailureKind k : {FailureKind::None, FailureKind::Cancelled, FailureKind::OutOfOrder, FailureKind::StartInvalid,
                        FailureKind::GoalInvalid, FailureKind::NotConnected, FailureKind::Stopped,
                        FailureKind::TimedOut, FailureKind::TuningFailed, FailureKind::StillColliding,
                        FailureKind::GraspsOpen, FailureKind::ReplanningExhausted, FailureKind::NoEdgeToRemove})
    EXPECT_TRUE(kinds.insert(name(k)).second) << name(k);
  std::set<std::string> stages;
  for (Stage s : {Stage::Learn, Stage::Plan, Stage::Resample, Stage::Animate, Stage::Tune, Stage::Run})
    EXPECT_TRUE(stages.insert(name(s)).second) << name(s);
  std::set<std::string> outcomes;
  for (AttemptOutcome o : {AttemptOutcome::Tuned, AttemptOutcome::NoPath, AttemptOutcome::Cancelled,
                           AttemptOutcome::TuningFailed})
    EXPECT_TRUE(outcomes.insert(name(o)).second) << name(o);
}
