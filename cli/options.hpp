#pragma once
// A small command-line option reader: --name value pairs, positionals, and a clear error for anything else.
#include <string>
#include <vector>

namespace porter::cli {

class Options {
public:
  Options(std::vector<std::string> args, std::string usage);
  /// The next positional argument; throws with the usage when missing.
  std::string positional(const std::string& what);
  /// Every remaining positional argument.
  std::vector<std::string> positionals();
  std::string value(const std::string& name, const std::string& fallback);
  /// Every value of a repeatable option.
  std::vector<std::string> values(const std::string& name);
  long integer(const std::string& name, long fallback);
  double number(const std::string& name, double fallback);
  bool flag(const std::string& name);
  /// Throws when an argument was not used.
  void finish();

private:
  std::vector<std::string> args_;
  std::vector<bool> used_;
  std::string usage_;
};

}  // namespace porter::cli
