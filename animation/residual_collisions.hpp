#pragma once
// Residual collisions after stage II (§5.3): per frame, which chain of which character collides, and the blocks
// of contiguous colliding frames of one chain that TUNING works on.
#include <string>
#include <vector>

#include "animation/body_world.hpp"

namespace porter::animation {

struct ChainCollision {
  int frame = 0;
  int character = 0;
  Chain chain = Chain::Locomotion;
};

struct CollisionBlock {
  int character = 0;
  Chain chain = Chain::Locomotion;
  int first = 0, last = 0;  ///< frames, inclusive
  int size() const { return last - first + 1; }
};

struct ResidualReport {
  std::vector<ChainCollision> collisions;  ///< one per (frame, character, chain) in collision
  std::vector<CollisionBlock> blocks;
  int collidingFrames = 0;                 ///< frames with at least one collision
};

/// Checks every frame: every body of every character and the object against the environment, characters against
/// each other and the object (all but the body holding a grasp frame: a forearm in the object counts), and
/// non-adjacent bodies of one character.
ResidualReport findResidualCollisions(BodyWorld& world, const Animation& anim);
/// The same per-frame check on frames [first, last] only (inclusive), in frame order.
std::vector<ChainCollision> collisionsInFrames(BodyWorld& world, const Animation& anim, int first, int last);

/// Groups per-frame collisions of one (character, chain) into blocks of contiguous frames.
std::vector<CollisionBlock> groupIntoBlocks(const std::vector<ChainCollision>& collisions);

const char* chainName(Chain c);

}  // namespace porter::animation
