#include "cli/options.hpp"

#include <cmath>
#include <cstdlib>

#include "core/error.hpp"

namespace porter::cli {

Options::Options(std::vector<std::string> args, std::string usage, std::string help)
    : args_(std::move(args)), used_(args_.size(), false), usage_(std::move(usage)) {
  for (const std::string& a : args_)
    if (a == "--help" || a == "-h") throw HelpRequested{"usage: " + usage_ + "\n" + (help.empty() ? "" : "\n" + help)};
}

std::string Options::positional(const std::string& what) {
  for (std::size_t i = 0; i < args_.size(); ++i) {
    if (used_[i]) continue;
    if (args_[i].rfind("--", 0) == 0) {
      ++i;  // skip an option's value; flags are consumed before positionals are read
      continue;
    }
    used_[i] = true;
    return args_[i];
  }
  throw Error("missing " + what + " (usage: " + usage_ + ")");
}

std::vector<std::string> Options::positionals() {
  std::vector<std::string> r;
  for (std::size_t i = 0; i < args_.size(); ++i) {
    if (used_[i] || args_[i].rfind("--", 0) == 0) continue;
    used_[i] = true;
    r.push_back(args_[i]);
  }
  return r;
}

std::vector<std::string> Options::values(const std::string& name) {
  std::vector<std::string> r;
  for (std::size_t i = 0; i < args_.size(); ++i) {
    if (used_[i] || args_[i] != name) continue;
    if (i + 1 >= args_.size()) throw Error(name + " needs a value (usage: " + usage_ + ")");
    used_[i] = used_[i + 1] = true;
    r.push_back(args_[i + 1]);
  }
  return r;
}

std::string Options::value(const std::string& name, const std::string& fallback) {
  const auto v = values(name);
  return v.empty() ? fallback : v.back();
}

long Options::integer(const std::string& name, long fallback) {
  const std::string v = value(name, "");
  if (v.empty()) return fallback;
  char* end = nullptr;
  const long r = std::strtol(v.c_str(), &end, 10);
  if (!end || *end) throw Error(name + ": expected an integer, got '" + v + "'");
  return r;
}

double Options::number(const std::string& name, double fallback) {
  const std::string v = value(name, "");
  if (v.empty()) return fallback;
  char* end = nullptr;
  const double r = std::strtod(v.c_str(), &end);
  if (!end || *end) throw Error(name + ": expected a number, got '" + v + "'");
  return r;
}

double Options::seconds(const std::string& name, double fallback) {
  const std::string v = value(name, "");
  if (v.empty()) return fallback;
  char* end = nullptr;
  const double r = std::strtod(v.c_str(), &end);
  if (!end || *end || v.empty()) throw Error(name + ": expected a number of seconds, got '" + v + "'");
  if (!(r > 0) || !std::isfinite(r)) throw Error(name + ": expected a number of seconds > 0, got '" + v + "'");
  return r;
}

bool Options::flag(const std::string& name) {
  bool found = false;
  for (std::size_t i = 0; i < args_.size(); ++i)
    if (!used_[i] && args_[i] == name) used_[i] = found = true;
  return found;
}

void Options::finish() {
  for (std::size_t i = 0; i < args_.size(); ++i)
    if (!used_[i]) throw Error("unexpected argument '" + args_[i] + "' (usage: " + usage_ + ")");
}

}  // namespace porter::cli
