#pragma once
// Reading JSON with errors that name the file, the JSON path of the field and what was expected.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace porter {

/// A read-only view of one JSON value and where it sits ("/object/grasps/0/frame") in which file.
class JsonNode {
public:
  JsonNode(const nlohmann::json& value, std::string file, std::string path = "");

  /// Parses a file; throws porter::Error with the file and line on a syntax error or when it can't be read.
  static nlohmann::json parseFile(const std::string& file);
  /// Parses text; `file` only names the source in error messages.
  static nlohmann::json parseText(const std::string& text, const std::string& file);

  const nlohmann::json& raw() const { return *v_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  bool has(const std::string& key) const;
  JsonNode operator[](const std::string& key) const;  ///< required member
  JsonNode operator[](std::size_t i) const;           ///< required element
  std::size_t size() const;                           ///< array length (throws unless an array)
  std::vector<std::string> keys() const;              ///< object keys (throws unless an object)

  bool isObject() const;
  bool isArray() const;
  bool isNull() const;
  double number() const;
  double positive() const;  ///< a number > 0
  int integer() const;
  bool boolean() const;
  std::string string() const;
  Vec3 vec3() const;
  VecX vector() const;      ///< array of numbers
  VecX vector(int n) const; ///< array of exactly n numbers

  double number(const std::string& key, double fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  bool boolean(const std::string& key, bool fallback) const;

  /// {"xyz": [..], "rpy": [..]} (both optional); rpy in radians, or "rpy_deg" in degrees.
  Pose pose() const;

  [[noreturn]] void fail(const std::string& expected) const;
  void requireObject() const;
  void requireArray() const;

private:
  const nlohmann::json* v_;
  std::string file_, path_;
};

}  // namespace porter
