#include "core/paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace porter {

std::string dataDir() {
  if (const char* e = std::getenv("PORTER_DATA_DIR"); e && *e) return e;
  return PORTER_DATA_DIR;
}

std::string sharedDataDir() {
  if (const char* e = std::getenv("PORTER_SHARED_DATA"); e && *e) return e;
  return std::string(PORTER_SHARED_DIR) + "/data";
}

std::string resolvePath(const std::string& relative, const std::string& baseFile) {
  namespace fs = std::filesystem;
  fs::path p(relative);
  if (p.is_absolute() || baseFile.empty()) return p.lexically_normal().string();
  return (fs::path(baseFile).parent_path() / p).lexically_normal().string();
}

}  // namespace porter
