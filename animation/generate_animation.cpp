#include "animation/generate_animation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>

#include "animation/ik/human_arm_ik.hpp"
#include "animation/ik/robot_ik.hpp"
#include "animation/locomotion/locomotion_controller.hpp"
#include "core/kinematics.hpp"
#include "core/paths.hpp"

namespace porter::animation {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The arm a mannequin carries with when the grasp leaves the swivel free: its own rest posture (upper arm a little
// out from the flank, elbow a little bent), the wrist weighted less. Comfort at the joints' zero (the arm hanging
// straight, the wrist straight) puts the elbow back along the flank and the forearm of a box held at the waist
// through the belly: on the columns, some 450 frames of residual self-collision, against none with this.
HumanArmComfort carryingComfort(const Character& ch, const Arm& arm) {
  HumanArmComfort c;
  c.posture = armAngles(ch.model, arm, ch.rest);
  c.wristWeight = magic::kCarryWristWeight;
  return c;
}

// 64-bit digest of everything in a motion library that a locomotion controller reads.
class Digest {
public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (; bytes >= 8; p += 8, bytes -= 8) {
      std::uint64_t w;
      std::memcpy(&w, p, 8);
      mix(w);
    }
    std::uint64_t w = 0;
    std::memcpy(&w, p, bytes);
    mix(w ^ (std::uint64_t(bytes) << 56));
  }
  void add(double x) { add(&x, sizeof x); }
  void add(const std::string& s) { add(s.data(), s.size()); }
  std::uint64_t value() const { return h_; }

private:
  void mix(std::uint64_t w) {
    h_ = (h_ ^ w) * 0x9E3779B97F4A7C15ULL;
    h_ ^= h_ >> 29;
  }
  std::uint64_t h_ = 0xCBF29CE484222325ULL;
};

std::uint64_t digestOf(const std::vector<Clip>& library) {
  Digest d;
  for (const Clip& c : library) {
    d.add(c.name);
    d.add(c.frameTime);
    for (const Skeleton::Joint& j : c.skeleton.joints) {
      d.add(j.name);
      d.add(double(j.parent));
      d.add(j.offset.data(), sizeof(Vec3));
      d.add(j.channels.data(), j.channels.size() * sizeof(Channel));
      for (const Vec3& e : j.endSites) d.add(e.data(), sizeof(Vec3));
    }
    for (const Clip::Frame& f : c.frames) {
      d.add(f.translations.data(), f.translations.size() * sizeof(Vec3));
      d.add(f.rotations.data(), f.rotations.size() * sizeof(Quat));
    }
  }
  return d.value();
}

// A controller's tables take 10 ms to prepare from the library's clips, five times what animating a 300-frame
// trajectory takes; the same mannequin walks the same library again at every replanning, frame rate and run.
// Kept by the library's digest, the mannequin (held, so that its address is not reused) and its scale.
std::shared_ptr<const LocomotionController> controllerFor(const std::shared_ptr<const Character>& mannequin,
                                                          const std::vector<Clip>& library, double ratio) {
  struct Entry {
    std::shared_ptr<const Character> mannequin;
    double ratio = 1;
    std::uint64_t digest = 0;
    std::shared_ptr<const LocomotionController> controller;
  };
  static std::mutex mutex;
  static std::vector<Entry> kept;  // most recently used last
  const std::uint64_t digest = digestOf(library);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (std::size_t i = 0; i < kept.size(); ++i)
      if (kept[i].mannequin == mannequin && kept[i].ratio == ratio && kept[i].digest == digest) {
        std::rotate(kept.begin() + i, kept.begin() + i + 1, kept.end());
        return kept.back().controller;
      }
  }
  auto controller = std::make_shared<const LocomotionController>(*mannequin, scaledLibrary(library, ratio));
  const std::lock_guard<std::mutex> lock(mutex);
  if (kept.size() >= magic::kControllersKept) kept.erase(kept.begin());
  kept.push_back({mannequin, ratio, digest, controller});
  return controller;
}

}  // namespace

Shrug shrugOf(const Character& ch, const Arm& arm) {
  const Model& m = ch.model;
  const int clavicle = m.joint(arm.joints[0]).parent;  // body k is moved by joint k
  Shrug best;
  if (clavicle <= 0 || m.joint(clavicle).group != DofGroup::Grasp || m.joint(clavicle).type != JointType::Spherical)
    return best;
  const Joint& jc = m.joint(clavicle);
  Data d(m);
  forwardKinematics(m, d, ch.rest);
  const double z0 = d.jointFrames[arm.joints[0]].translation().z();
  double bestRise = 0;
  for (int i = 0; i < jc.nq; ++i)
    for (double sign : {-1.0, 1.0}) {
      const double rest = ch.rest[jc.idxQ + i];
      const double limit = sign > 0 ? jc.upper[i] : jc.lower[i];
      if (!std::isfinite(limit) || sign * (limit - rest) <= 0) continue;
      VecX q = ch.rest;
      q[jc.idxQ + i] = limit;
      forwardKinematics(m, d, q);
      const double rise = d.jointFrames[arm.joints[0]].translation().z() - z0;
      if (rise > bestRise) bestRise = rise, best = Shrug{clavicle, jc.idxQ + i, rest, limit - rest};
    }
  return best;
}

// Every length scales (stride included, as walking speed scales with leg length at the same Froude number —
// to first order).
std::vector<Clip> scaledLibrary(const std::vector<Clip>& library, double ratio) {
  std::vector<Clip> out = library;
  if (std::abs(ratio - 1) < 1e-12) return out;
  for (Clip& c : out) {
    for (auto& j : c.skeleton.joints) {
      j.offset *= ratio;
      for (Vec3& e : j.endSites) e *= ratio;
    }
    for (auto& f : c.frames)
      for (Vec3& t : f.translations) t *= ratio;
  }
  return out;
}

std::vector<Clip> loadLibrary(const std::string& dir) { return loadMotionLibrary(dir.empty() ? dataDir() + "/motions" : dir); }

Animation generateAnimation(const planner::ReducedSystem& sys, const planner::Trajectory& traj,
                            const std::vector<Clip>& library, GenerateReport& report,
                            const std::function<bool()>& stop) {
  auto stopped = [&] { return stop && (report.cancelled = report.cancelled || stop()); };
  const Scene& scene = sys.scene();
  const int n = static_cast<int>(traj.frames.size());
  Animation anim;
  anim.fps = traj.fps;
  anim.times = traj.times;
  anim.segment = traj.segment;
  for (const VecX& q : traj.frames) anim.object.push_back(sys.objectPose(q));

  // Locomotion: mannequins by the controller, robots' bases straight from the trajectory.
  auto t0 = std::chrono::steady_clock::now();
  int mannequins = 0;
  for (int c = 0; c < sys.numCharacters(); ++c) {
    if (stopped()) return anim;
    const Character& ch = sys.character(c);
    std::vector<VecX> frames;
    if (ch.kind == CharacterKind::Mannequin) {
      PlanarTrajectory pt;
      pt.frameTime = 1.0 / traj.fps;
      for (const VecX& q : traj.frames) pt.poses.push_back(sys.base(q, c));
      // The built-in library is on the 1.75 m mannequin; taller or shorter ones walk it scaled.
      const double ratio = library.empty() ? 1.0 : ch.height / magic::kLibraryStature;
      const auto controller = controllerFor(scene.characters[c].character, library, ratio);
      LocomotionResult r = controller->animate(pt);
      frames = std::move(r.frames);
      report.footSlidingPerStep += r.report.sliding.mean;
      report.outsideHullFraction += r.report.outsideFraction;
      ++mannequins;
    } else {
      for (const VecX& q : traj.frames) {
        VecX full = ch.rest;
        full.segment<3>(ch.model.joint(0).idxQ) = sys.base(q, c);
        frames.push_back(full);
      }
    }
    anim.characters.push_back(std::move(frames));
  }
  if (mannequins) {
    report.footSlidingPerStep /= mannequins;
    report.outsideHullFraction /= mannequins;
  }
  report.locomotionSeconds = since(t0);

  // Manipulation: every grasp closes its loop by IK, frame after frame (the previous frame keeps the branch).
  t0 = std::chrono::steady_clock::now();
  for (const Grasp& g : scene.object.grasps) {
    if (stopped()) return anim;
    const int c = characterIndex(scene, g.character);
    const Character& ch = sys.character(c);
    const Arm* arm = findArm(ch, g.arm);
    std::unique_ptr<HumanArmIK> human;
    std::unique_ptr<RobotIK> robot;  // analytic 6R when the arm fits it, numerical otherwise
    if (ch.kind == CharacterKind::Mannequin) human = std::make_unique<HumanArmIK>(ch.model, *arm, carryingComfort(ch, *arm));
    else robot = std::make_unique<RobotIK>(ch.model, *arm);
    IkOptions opt;
    Data d(ch.model);
    const std::vector<int> toHand = ch.model.chainTo(ch.model.frames()[arm->effector].body);
    const Shrug shrug = human ? shrugOf(ch, *arm) : Shrug{};
    for (int k = 0; k < n; ++k) {
      if (k % magic::kStopCheckFrames == magic::kStopCheckFrames - 1 && stopped()) return anim;
      VecX& q = anim.characters[c][k];
      if (k > 0) {  // start from the previous frame's arm
        for (int j : arm->joints) {
          const Joint& jt = ch.model.joint(j);
          q.segment(jt.idxQ, jt.nq) = anim.characters[c][k - 1].segment(jt.idxQ, jt.nq);
        }
      }
      const Pose target = anim.object[k] * g.frame;
      IkResult r = human ? human->solve(ch.model, q, Pose::Identity(), target, opt)
                         : robot->solve(ch.model, q, Pose::Identity(), target, opt);
      // The arm alone can't: shrug. The clavicle belongs to the grasp group too (§4.2); lifting it by steps
      // of its range raises the shoulder a few centimetres, what the pelvis bob of a walk takes away.
      for (int step = 1; human && !r.ok() && shrug.joint >= 0 && step <= magic::kShrugSteps; ++step) {
        q[shrug.index] = shrug.rest + shrug.range * step / magic::kShrugSteps;
        r = human->solve(ch.model, q, Pose::Identity(), target, opt);
        if (!r.ok()) q[shrug.index] = shrug.rest;
      }
      if (r.ok()) {
        if (human) opt.previousSwivel = r.swivel;
      } else {
        ++report.ikFailures;
        }
      forwardKinematics(ch.model, d, q, toHand);  // the closure needs the hand only
      const Pose reached = framePose(ch.model, d, arm->effector);
      report.closureErrorMax = std::max(report.closureErrorMax, (reached.translation() - target.translation()).norm());
      report.closureAngleMax =
          std::max(report.closureAngleMax, logSO3(reached.linear().transpose() * target.linear()).norm());
    }
  }
  report.manipulationSeconds = since(t0);
  return anim;
}

}  // namespace porter::animation
