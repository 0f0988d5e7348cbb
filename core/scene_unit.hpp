#pragma once
// A scene file may give its lengths in another unit than the metre ("unit": "cm"): every length is turned into
// metres as the file is read, so that the rest of Porter works in SI units whatever the file's scale.
#include <string>

#include "core/scene.hpp"

namespace porter {

/// Metres per unit for "m", "dm", "cm", "mm"; 0 for any other name.
double metresPerUnit(const std::string& unit);
/// The names metresPerUnit knows, for errors ("m, dm, cm, mm").
std::string knownUnits();

/// Multiplies every length of the scene's geometry by `metres` (placements, shape dimensions and copy steps, mesh
/// scales, grasp frames, start and goal positions, characters' heights, bounds). Angles and counts stay, and so
/// do the parameters (the reader scales those the file gives: defaults are in metres already). Before
/// loadSceneAssets.
void scaleSceneLengths(Scene& scene, double metres);

}  // namespace porter
