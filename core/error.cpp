#include "core/error.hpp"

namespace porter {

static std::string compose(const std::string& file, const std::string& where, const std::string& what) {
  std::string s;
  if (!file.empty()) s += file;
  if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
  if (!s.empty()) s += ": ";
  return s + what;
}

Error::Error(std::string file, std::string where, const std::string& what)
    : std::runtime_error(compose(file, where, what)), file_(std::move(file)), where_(std::move(where)), detail_(what) {}

}  // namespace porter
