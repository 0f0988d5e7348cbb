#pragma once
// Runs the porter binary and captures what it prints.
#include <string>

struct CliResult {
  int status = -1;   ///< exit status
  std::string out;   ///< standard output
  std::string err;   ///< standard error
};

/// Runs `porter ARGS` (ARGS already quoted for the shell).
CliResult runPorter(const std::string& args);
/// A fresh, empty temporary directory.
std::string freshDir(const std::string& name);
std::string readFile(const std::string& path);
