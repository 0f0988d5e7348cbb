#pragma once
// The animation: what GENERATEANIMATION produces (§5.2) and TUNING modifies (§5.3) — for every frame, the full
// configuration of every character and the pose of the carried object.
#include <array>
#include <vector>

#include "core/scene.hpp"

namespace porter::animation {

struct Animation {
  double fps = 25;
  std::vector<double> times;  ///< seconds, per frame
  std::vector<Pose> object;   ///< world pose of the carried object, per frame
  /// characters[c][k]: full configuration (size model.nq()) of scene character c at frame k. The root joint holds
  /// the world placement (free-flyer for mannequins, planar base for robots); FK uses the identity base.
  std::vector<std::vector<VecX>> characters;
  /// footContact[c][k]: left and right foot of mannequin c in contact at frame k according to its clips
  /// (LocomotionResult::contact); empty for a robot.
  std::vector<std::vector<std::array<bool, 2>>> footContact;
  /// Per frame, the trajectory segment it came from (failure recovery maps a frame back to a roadmap edge).
  std::vector<int> segment;

  int numFrames() const { return static_cast<int>(times.size()); }
  int numCharacters() const { return static_cast<int>(characters.size()); }
};

/// World pose of every body of character c at frame k (size model.numBodies()).
std::vector<Pose> bodyPoses(const Scene& scene, const Animation& anim, int c, int k);

}  // namespace porter::animation
