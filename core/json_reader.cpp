#include "core/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"

namespace porter {

using nlohmann::json;

JsonNode::JsonNode(const json& value, std::string file, std::string path)
    : v_(&value), file_(std::move(file)), path_(std::move(path)) {}

json JsonNode::parseText(const std::string& text, const std::string& file) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // Byte offset to line number for the message.
    const std::size_t upto = std::min<std::size_t>(e.byte, text.size());
    const long line = 1 + std::count(text.begin(), text.begin() + upto, '\n');
    std::string what = e.what();
    const auto p = what.find("syntax error");
    throw Error(file, "line " + std::to_string(line), "invalid JSON: " + (p == std::string::npos ? what : what.substr(p)));
  } catch (const json::exception& e) {
    // Errors outside parse_error (a number literal that overflows a double: "1e999") carry no position; find
    // the literal they quote.
    const std::string what = e.what();
    std::string where;
    const auto q0 = what.find('\''), q1 = q0 == std::string::npos ? q0 : what.find('\'', q0 + 1);
    if (q1 != std::string::npos) {
      const auto at = text.find(what.substr(q0 + 1, q1 - q0 - 1));
      if (at != std::string::npos) where = "line " + std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n'));
    }
    const auto p = what.find("] ");
    throw Error(file, where, (p == std::string::npos ? what : what.substr(p + 2)) + " (expected a finite number)");
  }
}

json JsonNode::parseFile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file, "", "cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseText(ss.str(), file);
}

static const char* typeName(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

void JsonNode::fail(const std::string& expected) const {
  throw Error(file_, path_.empty() ? "/" : path_, "expected " + expected + ", found " + typeName(*v_));
}

void JsonNode::requireObject() const {
  if (!v_->is_object()) fail("an object");
}
void JsonNode::requireArray() const {
  if (!v_->is_array()) fail("an array");
}

bool JsonNode::has(const std::string& key) const { return v_->is_object() && v_->contains(key); }

JsonNode JsonNode::operator[](const std::string& key) const {
  requireObject();
  auto it = v_->find(key);
  if (it == v_->end()) throw Error(file_, path_ + "/" + key, "missing required field");
  return JsonNode(*it, file_, path_ + "/" + key);
}

JsonNode JsonNode::operator[](std::size_t i) const {
  requireArray();
  if (i >= v_->size()) throw Error(file_, path_ + "/" + std::to_string(i), "missing array element");
  return JsonNode((*v_)[i], file_, path_ + "/" + std::to_string(i));
}

std::size_t JsonNode::size() const {
  requireArray();
  return v_->size();
}

std::vector<std::string> JsonNode::keys() const {
  requireObject();
  std::vector<std::string> k;
  for (auto it = v_->begin(); it != v_->end(); ++it) k.push_back(it.key());
  return k;
}

bool JsonNode::isObject() const { return v_->is_object(); }
bool JsonNode::isArray() const { return v_->is_array(); }
bool JsonNode::isNull() const { return v_->is_null(); }

double JsonNode::number() const {
  if (!v_->is_number()) fail("a number");
  const double d = v_->get<double>();
  if (!std::isfinite(d)) fail("a finite number");
  return d;
}

double JsonNode::positive() const {
  const double d = number();
  if (d <= 0) throw Error(file_, path_, "expected a positive number, found " + std::to_string(d));
  return d;
}

int JsonNode::integer() const {
  if (!v_->is_number_integer()) fail("an integer");
  return v_->get<int>();
}

bool JsonNode::boolean() const {
  if (!v_->is_boolean()) fail("true or false");
  return v_->get<bool>();
}

std::string JsonNode::string() const {
  if (!v_->is_string()) fail("a string");
  return v_->get<std::string>();
}

VecX JsonNode::vector() const {
  if (!v_->is_array()) fail("an array of numbers");
  VecX r(v_->size());
  for (std::size_t i = 0; i < v_->size(); ++i) r[i] = (*this)[i].number();
  return r;
}

VecX JsonNode::vector(int n) const {
  if (!v_->is_array() || static_cast<int>(v_->size()) != n) fail("an array of " + std::to_string(n) + " numbers");
  return vector();
}

Vec3 JsonNode::vec3() const { return vector(3); }

double JsonNode::number(const std::string& key, double fallback) const {
  return has(key) ? (*this)[key].number() : fallback;
}
std::string JsonNode::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*this)[key].string() : fallback;
}
bool JsonNode::boolean(const std::string& key, bool fallback) const {
  return has(key) ? (*this)[key].boolean() : fallback;
}

Pose JsonNode::pose() const {
  requireObject();
  Vec3 t = has("xyz") ? (*this)["xyz"].vec3() : Vec3::Zero();
  Vec3 rpy = Vec3::Zero();
  if (has("rpy")) rpy = (*this)["rpy"].vec3();
  else if (has("rpy_deg")) rpy = (*this)["rpy_deg"].vec3() * (kPi / 180);
  return makePose(t, rpy[0], rpy[1], rpy[2]);
}

}  // namespace porter
