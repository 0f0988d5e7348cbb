#pragma once
// Generated scene families (issue 14): corridors with doors, shelf aisles, furnished rooms, courts with pillars,
// each carried through by a random group of 1-4 carriers. Every scene comes valid at start and goal and feasible
// by construction: the group's footprint fits every passage by a stated margin. Everything follows from the seed.
#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace porter::generators {

/// One place the carrying group must go through, and what it leaves to spare.
struct Passage {
  std::string what;    ///< "door 2", "aisle 1", "turn 1 (aisle 0 into cross aisle 1)"
  double clear = 0;    ///< metres: the passage's clear width, or for a turn the longest group that turns there
  double needed = 0;   ///< metres: the group's footprint width, or for a turn its length
  double margin() const { return clear - needed; }
};

struct GeneratedScene {
  Scene scene;  ///< assets loaded, start and goal checked
  std::string family, layout;  ///< the family; the group ("2 mannequins side by side, plate")
  double groupWidth = 0, groupLength = 0;  ///< footprint of the group in the object frame, metres
  std::vector<Passage> passages;
  double margin() const;  ///< the smallest passage margin (metres)
};

/// Family names, in a fixed order: corridor, aisle, room, court.
const std::vector<std::string>& familyNames();

/// Generates scene `seed` of `family`. Throws porter::Error for an unknown family, for the room family when the
/// AWS small-house meshes are not under sharedDataDir(), and when no valid scene came out of the seed's draws.
GeneratedScene generateScene(const std::string& family, std::uint64_t seed);

/// Where the room family reads its meshes (sharedDataDir()/meshes/aws_small_house), and whether they are there.
std::string houseMeshDir();
bool houseMeshesPresent();

/// Writes the scene file atomically: a temporary file next to `path`, then a rename. Throws porter::Error.
void writeSceneAtomically(const Scene& scene, const std::string& path);

}  // namespace porter::generators
