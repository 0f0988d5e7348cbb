#include "animation/residual_collisions.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace porter::animation {

const char* chainName(Chain c) { return dofGroupName(c); }

std::vector<CollisionBlock> groupIntoBlocks(const std::vector<ChainCollision>& collisions) {
  std::map<std::pair<int, int>, std::set<int>> frames;  // (character, chain) -> frames
  for (const ChainCollision& c : collisions) frames[{c.character, static_cast<int>(c.chain)}].insert(c.frame);
  std::vector<CollisionBlock> blocks;
  for (const auto& [key, fs] : frames) {
    CollisionBlock b{key.first, static_cast<Chain>(key.second), -1, -1};
    for (int f : fs) {
      if (b.first >= 0 && f == b.last + 1) {
        b.last = f;
        continue;
      }
      if (b.first >= 0) blocks.push_back(b);
      b.first = b.last = f;
    }
    if (b.first >= 0) blocks.push_back(b);
  }
  std::sort(blocks.begin(), blocks.end(), [](const CollisionBlock& a, const CollisionBlock& b) {
    return std::tie(a.first, a.character) < std::tie(b.first, b.character);
  });
  return blocks;
}

std::vector<ChainCollision> collisionsInFrames(BodyWorld& world, const Animation& anim, int first, int last) {
  std::vector<ChainCollision> out;
  for (int k = first; k <= last; ++k) {
    world.placeFrame(anim, k);
    for (int c = 0; c < world.numCharacters(); ++c) {
      if (!world.characterCollides(c)) continue;  // most frames of most characters: one query for all chains
      for (Chain chain : {Chain::Locomotion, Chain::Grasp, Chain::Adaptability})
        if (world.chainCollides(c, chain)) out.push_back({k, c, chain});
    }
    // The object against the environment: stage I checked it at its resolution only; charge it to the grasp
    // chain of the first carrier.
    if (world.numCharacters() > 0 && world.world().collidesWithEnvironment(world.objectGroup()))
      out.push_back({k, 0, Chain::Grasp});
  }
  return out;
}

ResidualReport findResidualCollisions(BodyWorld& world, const Animation& anim) {
  ResidualReport r;
  r.collisions = collisionsInFrames(world, anim, 0, anim.numFrames() - 1);
  int last = -1;
  for (const ChainCollision& c : r.collisions)
    if (c.frame != last) {
      ++r.collidingFrames;
      last = c.frame;
    }
  r.blocks = groupIntoBlocks(r.collisions);
  return r;
}

}  // namespace porter::animation
