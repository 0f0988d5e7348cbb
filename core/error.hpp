#pragma once
// The one exception type of the project: bad input at an API boundary.
// Expected outcomes (no path, out of reach) are return values, never exceptions.
#include <stdexcept>
#include <string>

namespace porter {

class Error : public std::runtime_error {
public:
  /// file: the input file (may be empty); where: a line ("line 12") or a JSON path ("/object/grasps/0/frame");
  /// what: what was expected or what went wrong.
  Error(std::string file, std::string where, const std::string& what);
  explicit Error(const std::string& what) : Error("", "", what) {}

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& detail() const { return detail_; }

private:
  std::string file_, where_, detail_;
};

}  // namespace porter
