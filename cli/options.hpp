#pragma once
// A small command-line option reader: --name value pairs, positionals, and a clear error for anything else.
#include <string>
#include <vector>

namespace porter::cli {

/// Thrown by Options when the arguments ask for --help (or -h): main prints the text and exits 0.
struct HelpRequested {
  std::string text;
};

class Options {
public:
  /// usage: the one-line synopsis (also in errors); help: what each option means, for --help.
  Options(std::vector<std::string> args, std::string usage, std::string help = "");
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
  /// A time limit in seconds: a number > 0 (fallback when absent).
  double seconds(const std::string& name, double fallback);
  /// Throws when an argument was not used.
  void finish();

private:
  std::vector<std::string> args_;
  std::vector<bool> used_;
  std::string usage_;
};

}  // namespace porter::cli
