#pragma once
// Character readers by file extension, so that a plugin can add a format (".urdf") that scenes then reference
// like any character file. The JSON reader of core/character.cpp handles everything not registered here.
#include <functional>
#include <string>
#include <vector>

#include "core/character.hpp"

namespace porter {

/// Reads the character at `path`; height as loadCharacter's (0 keeps the file's). Throws porter::Error.
using CharacterLoader = std::function<Character(const std::string& path, double height)>;

/// Registers a reader for files ending in `extension` (with its dot, ".urdf"; case-insensitive). A second
/// registration of the same extension replaces the first.
void registerCharacterLoader(const std::string& extension, CharacterLoader loader);
/// The reader registered for path's extension, or nullptr.
const CharacterLoader* findCharacterLoader(const std::string& path);
/// Extensions with a registered reader, sorted.
std::vector<std::string> characterLoaderExtensions();

}  // namespace porter
