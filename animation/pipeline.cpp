#include "animation/pipeline.hpp"

#include <chrono>

#include "animation/grasp_feasibility.hpp"

namespace porter::animation {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Pipeline::Pipeline(const Scene& scene, PipelineOptions options) : scene_(scene), options_(std::move(options)) {
  checkHoldingBodies(scene_);  // before planning, not after: a grasp with its hand inside the object is the scene's
  planning_ = std::make_unique<planner::PathPlanning>(scene_, options_.planning);
  if (options_.graspFeasibility && !options_.planning.configurationFilter) {
    library_ = loadLibrary(options_.motions);
    GraspFeasibilityOptions feasibility;
    feasibility.environment = &planning_->space().world();  // one environment BVH for the scene, not two
    options_.planning.configurationFilter = makeGraspFeasibilityFilter(scene_, library_, feasibility);
    if (options_.planning.filterStep == 0) options_.planning.filterStep = magic::kGraspFilterStep;
    planning_->setConfigurationFilter(options_.planning.configurationFilter, options_.planning.filterStep);
  }
}

Pipeline::~Pipeline() = default;

void Pipeline::learn(const planner::StopFn& stop, const std::function<void(double)>& progress) {
  planning_->learn(stop, progress);
  times_.learn = planning_->times().learn;
  stage_ = PipelineStage::Learned;
  times_.total = times_.learn;
}

bool Pipeline::plan(const planner::StopFn& stop) {
  if (stage_ == PipelineStage::None) learn(stop);
  if (!planning_->computePath(stop)) {
    if (stop && stop()) {  // cancelled: the last path, animation and tuning stay
      reason_ = "cancelled";
      return false;
    }
    reason_ = planning_->reason();
    stage_ = PipelineStage::Learned;
    return false;
  }
  planning_->sample(options_.fps);
  times_.path = planning_->times().path;
  times_.trajectory = planning_->times().trajectory;
  stage_ = PipelineStage::Planned;
  return true;
}

bool Pipeline::resample(double fps) {
  if (stage_ < PipelineStage::Planned) {
    reason_ = "resample needs a path";
    return false;
  }
  planning_->sample(fps);
  times_.trajectory = planning_->times().trajectory;
  stage_ = PipelineStage::Planned;
  return true;
}

bool Pipeline::animate(const planner::StopFn& stop) {
  if (stage_ < PipelineStage::Planned) {
    reason_ = "animate needs a planned trajectory";
    return false;
  }
  if (library_.empty()) library_ = loadLibrary(options_.motions);
  GenerateReport report;
  Animation made = generateAnimation(planning_->space().system(), planning_->trajectory(), library_, report, stop);
  if (report.cancelled || (stop && stop())) {
    reason_ = "cancelled";
    return false;
  }
  generate_ = report;
  animation_ = std::move(made);
  untuned_ = animation_;
  times_.locomotion = generate_.locomotionSeconds;
  times_.manipulation = generate_.manipulationSeconds;
  before_ = after_ = ResidualReport{};
  tuning_ = TuningReport{};
  stage_ = PipelineStage::Animated;
  return true;
}

bool Pipeline::tune(const planner::StopFn& stop) {
  if (stage_ < PipelineStage::Animated) {
    reason_ = "tune needs an animation";
    return false;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Animation tuned = untuned_;  // rerunnable: always tune what GENERATEANIMATION made
  world_ = std::make_unique<BodyWorld>(scene_, planning_->space().world());  // the planner's environment BVH
  ResidualReport before = findResidualCollisions(*world_, tuned);
  // Each retry tunes with its own stream of the one seed.
  TuningReport report =
      tuneAnimation(*world_, tuned, before, planning_->seed() * 1000003ULL + retries_, options_.tuning, stop);
  if (stop && stop()) {  // cancelled: the last tuning's results stay
    reason_ = "cancelled";
    return false;
  }
  animation_ = std::move(tuned);
  before_ = std::move(before);
  tuning_ = std::move(report);
  // TUNING re-checks every frame it wrote, and left the others as they were: on success nothing collides, and
  // only a failure needs the whole animation checked again (for the report and the studio's timeline).
  after_ = tuning_.success ? ResidualReport{} : findResidualCollisions(*world_, animation_);
  times_.residual = since(t0);
  if (after_.collidingFrames > 0) {
    if (tuning_.failedFrame < 0 && !after_.collisions.empty()) tuning_.failedFrame = after_.collisions.front().frame;
    reason_ = tuning_.reason.empty() ? std::to_string(after_.collidingFrames) + " frames still collide after tuning"
                                     : tuning_.reason;
    return false;
  }
  stage_ = PipelineStage::Tuned;
  return true;
}

bool Pipeline::removeFailedEdge() {
  const planner::Trajectory& t = planning_->trajectory();
  const int k = tuning_.failedFrame;
  if (k < 0 || k >= static_cast<int>(t.frames.size())) return false;
  const bool edge = planning_->removeEdgeOfSegment(planning_->rawSegmentAt(t.frames[k]));
  return planning_->avoid(t.frames[k]) > 0 || edge;
}

bool Pipeline::run(const planner::StopFn& stop, const std::function<void(double)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const double learnedBefore = stage_ == PipelineStage::None ? 0.0 : times_.learn;
  retries_ = 0;
  // Learning is the first half of the progress bar; each attempt of the loop shares the rest.
  if (stage_ == PipelineStage::None)
    learn(stop, progress ? std::function<void(double)>([&](double f) { progress(0.5 * f); }) : nullptr);
  bool ok = false;
  attempts_.clear();
  for (;;) {
    if (stop && stop()) {
      reason_ = "cancelled";
      break;
    }
    if (!plan(stop)) {
      attempts_.push_back("no path: " + reason_);
      break;
    }
    if (!animate(stop)) {
      attempts_.push_back("cancelled");
      break;
    }
    if (tune(stop)) {
      attempts_.push_back("tuned: " + std::to_string(before_.collidingFrames) + " colliding frames cleared");
      ok = true;
      break;
    }
    if (stop && stop()) {  // tune() said "cancelled"
      attempts_.push_back("cancelled");
      break;
    }
    // Algorithm 3: drop the edge where tuning failed and search again, up to ntry times.
    const std::string why = reason_;
    attempts_.push_back("tuning failed at frame " + std::to_string(tuning_.failedFrame) + ": " + why);
    if (retries_ >= ntry()) {
      reason_ = "tuning failed after " + std::to_string(retries_) + " replanning attempts: " + why;
      break;
    }
    if (!removeFailedEdge()) {
      reason_ = "tuning failed and no roadmap edge could be removed: " + why;
      break;
    }
    ++retries_;
    if (progress) progress(0.5 + 0.5 * retries_ / (ntry() + 1.0));
  }
  if (progress) progress(1.0);
  times_.total = since(t0) + learnedBefore;
  if (!ok && stage_ == PipelineStage::Tuned) stage_ = PipelineStage::Animated;
  return ok;
}

}  // namespace porter::animation
