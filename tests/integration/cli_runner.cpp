#include "cli_runner.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string freshDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("porter_it_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

CliResult runPorter(const std::string& args) {
  static int n = 0;
  // ctest runs every test in its own process: the pid keeps their folders apart.
  const std::string dir = freshDir("run" + std::to_string(getpid()) + "_" + std::to_string(++n));
  const std::string cmd = std::string(PORTER_BIN) + " " + args + " >" + dir + "/out 2>" + dir + "/err";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readFile(dir + "/out");
  r.err = readFile(dir + "/err");
  return r;
}
