#pragma once
// Scene files (JSON; the format is described in data/scenes/README.md). A bad file is refused with a
// porter::Error naming the file, the JSON path of the field and what was expected.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/scene.hpp"

namespace porter {

/// Reads a scene file and loads its assets (tessellations, mesh files, characters; see loadSceneAssets).
Scene loadScene(const std::string& path);
/// Same from text; `name` stands for the file in messages and is the base of relative paths.
Scene parseScene(const std::string& text, const std::string& name);
/// The scene as JSON: primitives with their generator parameters, never triangles; numbers rounded to 1e-9.
nlohmann::json sceneToJson(const Scene& scene);
/// Writes sceneToJson() to `path`, one line per shape. Relative mesh and character paths are rewritten for the
/// new folder when it differs from scene.sourceFile's. Throws porter::Error when the file can't be written.
void saveScene(const Scene& scene, const std::string& path);
/// The text saveScene() writes.
std::string sceneToText(const Scene& scene);

}  // namespace porter
