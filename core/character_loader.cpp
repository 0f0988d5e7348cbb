#include "core/character_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

namespace porter {

namespace {

std::map<std::string, CharacterLoader>& loaders() {
  static std::map<std::string, CharacterLoader> r;
  return r;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

void registerCharacterLoader(const std::string& extension, CharacterLoader loader) {
  loaders()[lower(extension)] = std::move(loader);
}

const CharacterLoader* findCharacterLoader(const std::string& path) {
  const auto it = loaders().find(lower(std::filesystem::path(path).extension().string()));
  return it == loaders().end() ? nullptr : &it->second;
}

std::vector<std::string> characterLoaderExtensions() {
  std::vector<std::string> r;
  for (const auto& [e, l] : loaders()) r.push_back(e);
  return r;
}

}  // namespace porter
