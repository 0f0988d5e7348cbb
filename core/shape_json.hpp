#pragma once
// Shapes in data files: {"type": "box"|"sphere"|"capsule"|"cylinder"|"mesh", ..., "xyz": [..], "rpy": [..]}.
#include <nlohmann/json_fwd.hpp>

#include "core/json_reader.hpp"
#include "core/mesh.hpp"

namespace porter {

/// Reads one shape, every length multiplied by `scale`. Mesh files are resolved against the JSON file's folder.
Shape readShape(const JsonNode& node, double scale = 1.0);
/// Writes a primitive shape back (mesh shapes are written with their "file" when they have one).
nlohmann::json writeShape(const Shape& shape);

}  // namespace porter
