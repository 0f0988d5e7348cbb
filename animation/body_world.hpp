#pragma once
// The full-body collision world of stages II–III: the environment, every rigid body of every character and the
// carried object, with the pairs that can never matter filtered out (adjacent links, pairs already touching in
// the character's rest pose, and each grasping hand with the object it holds).
#include <memory>
#include <vector>

#include "animation/animation.hpp"
#include "core/collision_world.hpp"

namespace porter::animation {

/// The behaviour chain a body belongs to (§4.2); the object counts with the grasp chain (§5.3).
using Chain = DofGroup;

class BodyWorld {
public:
  /// scene: with assets loaded; kept by reference.
  explicit BodyWorld(const Scene& scene);

  /// Places character c at configuration q (size model.nq()).
  void placeCharacter(int c, const VecX& q);
  void placeObject(const Pose& pose);
  /// Places everything as at frame k of the animation.
  void placeFrame(const Animation& anim, int k);

  /// Group of body b of character c, and of the object.
  GroupId group(int c, int b) const { return groups_[c][b]; }
  GroupId objectGroup() const { return object_; }
  int numCharacters() const { return static_cast<int>(groups_.size()); }
  int numBodies(int c) const { return static_cast<int>(groups_[c].size()); }
  Chain chainOf(int c, int b) const;

  /// True when any body of character c in `chain` collides with anything (environment, other characters, the
  /// object, its own non-adjacent bodies). The chain's bodies as placed now.
  bool chainCollides(int c, Chain chain);
  /// Bodies of character c in the given chain.
  const std::vector<int>& chainBodies(int c, Chain chain) const;
  /// True when any of the given bodies of character c collides with anything (each other too) but the bodies of c
  /// in `except` (TUNING asks this of one arm, or of the spine leaving its own arms to the grasp chain). The
  /// bodies as placed now.
  bool bodiesCollide(int c, const std::vector<int>& bodies, const std::vector<int>& except = {});

  const Scene& scene() const { return scene_; }

  CollisionWorld& world() { return *world_; }
  std::uint64_t checks() const { return world_->checkCount(); }

private:
  const Scene& scene_;
  std::unique_ptr<CollisionWorld> world_;
  std::vector<std::vector<GroupId>> groups_;
  std::vector<std::vector<std::vector<int>>> chainBodies_;  // [c][chain][i]
  std::vector<GroupId> everything_;
  GroupId object_ = -1;
};

}  // namespace porter::animation
