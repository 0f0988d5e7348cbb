#include "animation/motion/bvh.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace porter::animation {

namespace {

// Deeper hierarchies are refused rather than risking the stack on a hostile file.
constexpr int kMaxDepth = 512;
constexpr double kDegToRad = kPi / 180.0;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool isBrace(char c) { return c == '{' || c == '}'; }

char lower(char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; }

bool equalsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

// A token as it may appear in a message: short and printable, whatever the file holds.
std::string quote(std::string_view s) {
  std::string q = "'";
  for (size_t i = 0; i < s.size() && i < 32; ++i) q += (s[i] >= 32 && s[i] < 127) ? s[i] : '?';
  if (s.size() > 32) q += "...";
  return q + "'";
}

std::optional<double> toNumber(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);  // from_chars refuses '+'
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<long long> toInteger(std::string_view s) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<Channel> toChannel(std::string_view s) {
  static constexpr std::array<Channel, 6> all = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                                 Channel::Xrotation, Channel::Yrotation, Channel::Zrotation};
  for (Channel c : all)
    if (equalsNoCase(s, channelName(c))) return c;
  return std::nullopt;
}

bool isRotation(Channel c) { return c == Channel::Xrotation || c == Channel::Yrotation || c == Channel::Zrotation; }
int axisOf(Channel c) { return isRotation(c) ? int(c) - 3 : int(c); }

Vec3 axisVector(Axis a) {
  switch (a) {
    case Axis::PosX: return Vec3::UnitX();
    case Axis::NegX: return -Vec3::UnitX();
    case Axis::PosY: return Vec3::UnitY();
    case Axis::NegY: return -Vec3::UnitY();
    case Axis::PosZ: return Vec3::UnitZ();
    case Axis::NegZ: return -Vec3::UnitZ();
  }
  return Vec3::UnitZ();
}

// Euler angles (radians) of R = R_i(a) R_j(b) R_k(c) for distinct axes i, j, k — BVH's channel convention.
std::array<double, 3> decomposeEuler(const Mat3& R, int i, int j, int k) {
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;  // +1 for the cyclic orders XYZ, YZX, ZXY
  // cos(b) from the two other entries of row i keeps b accurate near +-90 deg, where asin is not.
  const double cb = std::hypot(R(i, i), R(i, j));
  const double b = std::atan2(s * R(i, k), cb);
  if (cb > 1e-7) return {std::atan2(-s * R(j, k), R(k, k)), b, std::atan2(-s * R(i, j), R(i, i))};
  return {std::atan2(s * R(k, j), R(j, j)), b, 0.0};  // gimbal lock: the first angle takes the whole twist
}

// Reads the hierarchy as tokens across lines; names are the rest of their line.
class Parser {
public:
  Parser(const std::string& text, const std::string& file) : file_(file) {
    std::string_view t(text);
    if (t.substr(0, 3) == "\xEF\xBB\xBF") t.remove_prefix(3);  // UTF-8 byte order mark
    size_t start = 0;
    for (size_t i = 0; i <= t.size(); ++i) {
      if (i == t.size() || t[i] == '\n') {
        if (i > start || i < t.size()) lines_.push_back(t.substr(start, i - start));
        start = i + 1;
      }
    }
    if (lines_.empty()) lines_.push_back({});
  }

  struct RawJoint {
    std::string name;
    int parent = -1;
    Vec3 offset = Vec3::Zero();
    std::vector<Channel> channels;
    std::vector<Vec3> endSites;
    int line = 0;
  };

  std::vector<RawJoint> joints;
  long long frameCount = 0;
  double frameTime = 0;
  size_t motionLine = 0;  // index of the first line after "Frame Time:"

  void parseHeader() {
    Token t = next();
    if (!equalsNoCase(t.text, "HIERARCHY")) fail(t.line, "expected HIERARCHY, found " + describe(t));
    for (;;) {
      t = next();
      if (equalsNoCase(t.text, "ROOT")) {
        parseJoint(-1, t.line, 0);
      } else if (equalsNoCase(t.text, "MOTION")) {
        if (joints.empty()) fail(t.line, "expected ROOT before MOTION");
        if (!trim(restOfLine()).empty()) fail(t.line, "expected nothing after MOTION on its line");
        break;
      } else {
        fail(t.line, "expected ROOT or MOTION, found " + describe(t));
      }
    }
    parseMotionHeader();
  }

  // Values of frame lines, converted by `convert` one line at a time.
  template <class F>
  void parseFrames(int channelCount, F&& convert) {
    std::vector<double> values(static_cast<size_t>(channelCount));
    long long found = 0;
    for (size_t li = motionLine; li < lines_.size(); ++li) {
      std::string_view l = lines_[li];
      if (trim(l).empty()) continue;
      const int lineNo = int(li) + 1;
      if (found == frameCount)
        fail(lineNo, "more frame lines than 'Frames: " + std::to_string(frameCount) + "'");
      size_t n = 0, pos = 0;
      while (true) {
        while (pos < l.size() && isSpace(l[pos])) ++pos;
        if (pos == l.size()) break;
        const size_t start = pos;
        while (pos < l.size() && !isSpace(l[pos])) ++pos;
        const std::string_view tok = l.substr(start, pos - start);
        if (n == size_t(channelCount))
          fail(lineNo, "expected " + std::to_string(channelCount) + " values, found more");
        const auto v = toNumber(tok);
        if (!v) fail(lineNo, "expected a number for value " + std::to_string(n + 1) + ", found " + quote(tok));
        if (!std::isfinite(*v))
          fail(lineNo, "value " + std::to_string(n + 1) + " is not a finite number (" + quote(tok) + ")");
        values[n++] = *v;
      }
      if (n != size_t(channelCount))
        fail(lineNo, "expected " + std::to_string(channelCount) + " values, found " + std::to_string(n));
      convert(values);
      ++found;
    }
    if (found != frameCount)
      fail(int(lines_.size()), "truncated MOTION: 'Frames: " + std::to_string(frameCount) + "' but " +
                                   std::to_string(found) + " frame lines");
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw Error(file_, "line " + std::to_string(line), what);
  }

private:
  struct Token {
    std::string_view text;  // empty at the end of the text
    int line;
  };

  const std::string& file_;
  std::vector<std::string_view> lines_;
  size_t li_ = 0, pos_ = 0;

  int lastLine() const { return int(lines_.size()); }

  static std::string describe(const Token& t) { return t.text.empty() ? "the end of the file" : quote(t.text); }

  Token next() {
    while (li_ < lines_.size()) {
      const std::string_view l = lines_[li_];
      while (pos_ < l.size() && isSpace(l[pos_])) ++pos_;
      if (pos_ < l.size()) {
        const size_t start = pos_;
        if (isBrace(l[pos_])) {
          ++pos_;
        } else {
          while (pos_ < l.size() && !isSpace(l[pos_]) && !isBrace(l[pos_])) ++pos_;
        }
        return {l.substr(start, pos_ - start), int(li_) + 1};
      }
      ++li_;
      pos_ = 0;
    }
    return {{}, lastLine()};
  }

  // The rest of the current line up to a brace; the brace stays for next().
  std::string_view restOfLine() {
    if (li_ >= lines_.size()) return {};
    const std::string_view l = lines_[li_];
    size_t end = pos_;
    while (end < l.size() && !isBrace(l[end])) ++end;
    const std::string_view r = l.substr(pos_, end - pos_);
    pos_ = end;
    return r;
  }

  // The next token if it is on `line`; otherwise nothing is consumed and the token is empty. The values of
  // OFFSET and CHANNELS belong on their keyword's line, so a short list is reported there.
  Token nextOnLine(int line) {
    const size_t li = li_, pos = pos_;
    const Token t = next();
    if (t.line == line && !t.text.empty()) return t;
    li_ = li;
    pos_ = pos;
    return {{}, line};
  }

  Vec3 offset(int line) {
    Vec3 o;
    for (int a = 0; a < 3; ++a) {
      const Token t = nextOnLine(line);
      if (t.text.empty()) fail(line, "expected 3 numbers after OFFSET, found " + std::to_string(a));
      const auto v = toNumber(t.text);
      if (!v) fail(line, "expected a number for OFFSET, found " + quote(t.text));
      if (!std::isfinite(*v)) fail(line, "expected a finite number for OFFSET, found " + quote(t.text));
      o[a] = *v;
    }
    return o;
  }

  void expect(std::string_view word, const std::string& context) {
    const Token t = next();
    if (t.text != word) fail(t.line, "expected '" + std::string(word) + "' " + context + ", found " + describe(t));
  }

  void parseJoint(int parent, int line, int depth) {
    if (depth >= kMaxDepth) fail(line, "hierarchy nested deeper than " + std::to_string(kMaxDepth) + " joints");
    const std::string name(trim(restOfLine()));
    if (name.empty()) fail(line, "expected a joint name");
    const int index = int(joints.size());
    joints.push_back({name, parent, Vec3::Zero(), {}, {}, line});
    expect("{", "after joint '" + name + "'");
    bool haveOffset = false, haveChannels = false;
    for (;;) {
      const Token t = next();
      if (t.text.empty()) {
        fail(t.line, "unexpected end of file: expected '}' closing joint '" + name + "' (line " +
                         std::to_string(line) + ")");
      } else if (t.text == "}") {
        break;
      } else if (equalsNoCase(t.text, "OFFSET")) {
        if (haveOffset) fail(t.line, "second OFFSET in joint '" + name + "'");
        joints[size_t(index)].offset = offset(t.line);
        haveOffset = true;
      } else if (equalsNoCase(t.text, "CHANNELS")) {
        if (haveChannels) fail(t.line, "second CHANNELS in joint '" + name + "'");
        parseChannels(index, t.line);
        haveChannels = true;
      } else if (equalsNoCase(t.text, "JOINT")) {
        if (!haveOffset) fail(t.line, "expected OFFSET in joint '" + name + "' before its children");
        parseJoint(index, t.line, depth + 1);
      } else if (equalsNoCase(t.text, "End")) {
        const Token site = next();
        if (!equalsNoCase(site.text, "Site")) fail(site.line, "expected 'Site' after 'End', found " + describe(site));
        expect("{", "after End Site");
        const Token o = next();
        if (!equalsNoCase(o.text, "OFFSET")) fail(o.line, "expected OFFSET in End Site, found " + describe(o));
        joints[size_t(index)].endSites.push_back(offset(o.line));
        expect("}", "closing End Site");
      } else {
        fail(t.line, "unknown keyword " + quote(t.text) + " in joint '" + name +
                         "': expected OFFSET, CHANNELS, JOINT, End Site or '}'");
      }
    }
    if (!haveOffset) fail(line, "joint '" + name + "' has no OFFSET");
  }

  void parseChannels(int index, int line) {
    const Token c = nextOnLine(line);
    const auto n = toInteger(c.text);
    if (!n || *n < 0 || *n > 6)
      fail(line, "expected a channel count from 0 to 6 after CHANNELS, found " +
                     (c.text.empty() ? std::string("nothing") : quote(c.text)));
    auto& channels = joints[size_t(index)].channels;
    for (long long i = 0; i < *n; ++i) {
      const Token t = nextOnLine(line);
      if (t.text.empty())
        fail(line, "CHANNELS " + std::to_string(*n) + " lists " + std::to_string(i) + " channels");
      const auto ch = toChannel(t.text);
      if (!ch) fail(line, "expected a channel name (Xposition ... Zrotation), found " + quote(t.text));
      for (Channel prev : channels)
        if (prev == *ch) fail(line, std::string("channel ") + channelName(*ch) + " listed twice");
      channels.push_back(*ch);
    }
    if (const Token extra = nextOnLine(line); !extra.text.empty())
      fail(line, "CHANNELS " + std::to_string(*n) + " lists more channels (" + quote(extra.text) + ")");
  }

  // "Frames: N" and "Frame Time: t", each on its own line after MOTION.
  void parseMotionHeader() {
    size_t li = li_ + 1;
    auto nextLine = [&](const char* expected) -> std::string_view {
      while (li < lines_.size() && trim(lines_[li]).empty()) ++li;
      if (li >= lines_.size()) fail(lastLine(), std::string("truncated MOTION: expected '") + expected + "'");
      return trim(lines_[li++]);
    };
    auto value = [&](std::string_view l, std::string_view label, const char* expected) -> std::string_view {
      // label words may be separated by any blanks, the colon may touch either side
      size_t p = 0;
      for (size_t w = 0; w < label.size();) {
        if (label[w] == ' ') {
          if (p >= l.size() || !isSpace(l[p])) fail(int(li), std::string("expected '") + expected + "'");
          while (p < l.size() && isSpace(l[p])) ++p;
          ++w;
        } else {
          if (p >= l.size() || lower(l[p]) != lower(label[w])) fail(int(li), std::string("expected '") + expected + "'");
          ++p;
          ++w;
        }
      }
      while (p < l.size() && isSpace(l[p])) ++p;
      if (p >= l.size() || l[p] != ':') fail(int(li), std::string("expected '") + expected + "'");
      return trim(l.substr(p + 1));
    };
    const std::string_view fl = nextLine("Frames: <count>");
    const std::string_view fv = value(fl, "Frames", "Frames: <count>");
    const auto n = toInteger(fv);
    if (!n || *n < 0) fail(int(li), "expected a frame count for 'Frames:', found " + quote(fv));
    frameCount = *n;
    const std::string_view tl = nextLine("Frame Time: <seconds>");
    const std::string_view tv = value(tl, "Frame Time", "Frame Time: <seconds>");
    const auto t = toNumber(tv);
    if (!t || !std::isfinite(*t) || *t <= 0)
      fail(int(li), "expected a positive number of seconds for 'Frame Time:', found " + quote(tv));
    frameTime = *t;
    motionLine = li;
  }
};

void appendNumber(std::string& out, double v, int precision) {
  char buf[64];
  if (v == 0) v = 0;  // no "-0"
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  out.append(buf, r.ptr);
}

}  // namespace

const char* channelName(Channel c) {
  switch (c) {
    case Channel::Xposition: return "Xposition";
    case Channel::Yposition: return "Yposition";
    case Channel::Zposition: return "Zposition";
    case Channel::Xrotation: return "Xrotation";
    case Channel::Yrotation: return "Yrotation";
    case Channel::Zrotation: return "Zrotation";
  }
  return "?";
}

int Skeleton::find(std::string_view name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return int(i);
  return -1;
}

int Skeleton::channelCount() const {
  int n = 0;
  for (const auto& j : joints) n += int(j.channels.size());
  return n;
}

Mat3 bvhToPorterFrame(const BvhOptions& opt) {
  const Vec3 u = axisVector(opt.up);
  Vec3 f;
  if (opt.forward) {
    f = axisVector(*opt.forward);
  } else if (opt.up == Axis::PosY || opt.up == Axis::NegY) {
    f = Vec3::UnitZ();
  } else if (opt.up == Axis::PosZ || opt.up == Axis::NegZ) {
    f = Vec3::UnitX();
  } else {
    f = Vec3::UnitY();
  }
  if (std::abs(u.dot(f)) > 0.5) throw Error("", "", "BVH options: the forward axis must be perpendicular to up");
  Mat3 M;
  M.row(0) = f.transpose();
  M.row(1) = u.cross(f).transpose();
  M.row(2) = u.transpose();
  return M;
}

Clip parseBvh(std::string text, std::string name, const BvhOptions& opt) {
  if (!(opt.unitScale >= 0) || !std::isfinite(opt.unitScale))
    throw Error(name, "", "BVH options: unitScale must be a positive number of metres per unit, or 0 for auto");
  const Mat3 M = bvhToPorterFrame(opt);
  const Quat qM(M);

  Parser p(text, name);
  p.parseHeader();

  // Unit: the rest skeleton's size in file units (end sites included, as they reach the head and toes).
  double scale = opt.unitScale;
  if (scale == 0) {
    std::vector<Vec3> rest(p.joints.size());
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    for (size_t j = 0; j < p.joints.size(); ++j) {
      const auto& raw = p.joints[j];
      rest[j] = (raw.parent < 0 ? Vec3::Zero() : rest[size_t(raw.parent)]) + raw.offset;
      lo = lo.cwiseMin(rest[j]);
      hi = hi.cwiseMax(rest[j]);
      for (const Vec3& e : raw.endSites) {
        lo = lo.cwiseMin(rest[j] + e);
        hi = hi.cwiseMax(rest[j] + e);
      }
    }
    scale = (hi - lo).maxCoeff() > kBvhCentimetreThreshold ? 0.01 : 1.0;
  }

  Clip clip;
  clip.name = name;
  clip.frameTime = p.frameTime;
  for (const auto& raw : p.joints) {
    Skeleton::Joint j;
    j.name = raw.name;
    j.parent = raw.parent;
    j.offset = scale * (M * raw.offset);
    j.channels = raw.channels;
    for (const Vec3& e : raw.endSites) j.endSites.push_back(scale * (M * e));
    clip.skeleton.joints.push_back(std::move(j));
  }

  const size_t nj = p.joints.size();
  clip.frames.reserve(size_t(std::min<long long>(p.frameCount, 100000)));
  p.parseFrames(clip.skeleton.channelCount(), [&](const std::vector<double>& values) {
    Clip::Frame f;
    f.translations.resize(nj);
    f.rotations.resize(nj);
    size_t k = 0;
    for (size_t j = 0; j < nj; ++j) {
      const auto& raw = p.joints[j];
      Vec3 t = raw.offset;
      Quat q = Quat::Identity();
      for (Channel c : raw.channels) {
        const double v = values[k++];
        if (isRotation(c))
          q = q * Quat(Eigen::AngleAxisd(v * kDegToRad, Vec3::Unit(axisOf(c))));
        else
          t[axisOf(c)] = v;
      }
      f.translations[j] = scale * (M * t);
      f.rotations[j] = (qM * q * qM.conjugate()).normalized();
    }
    clip.frames.push_back(std::move(f));
  });
  return clip;
}

Clip readBvh(const std::string& path, const BvhOptions& opt) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "", "cannot open the BVH file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(path, "", "cannot read the BVH file");
  return parseBvh(ss.str(), path, opt);
}

std::string formatBvh(const Clip& clip, const BvhOptions& opt) {
  const auto& joints = clip.skeleton.joints;
  const size_t nj = joints.size();
  auto bad = [&](const std::string& what) { throw Error(clip.name, "", "cannot write BVH: " + what); };
  if (nj == 0) bad("the skeleton has no joints");
  if (!(clip.frameTime > 0) || !std::isfinite(clip.frameTime)) bad("the frame time must be positive");
  if (!(opt.unitScale >= 0) || !std::isfinite(opt.unitScale)) bad("unitScale must be positive, or 0 for centimetres");
  if (opt.precision < 1 || opt.precision > 17) bad("precision must be 1 to 17 digits");
  for (size_t j = 0; j < nj; ++j) {
    const auto& jt = joints[j];
    if (jt.parent < -1 || jt.parent >= int(j)) bad("joint '" + jt.name + "' has an invalid parent");
    if (trim(jt.name).size() != jt.name.size() || jt.name.empty() ||
        jt.name.find_first_of("\n{}") != std::string::npos)
      bad("joint name " + quote(jt.name) + " cannot be written");
    for (size_t a = 0; a < jt.channels.size(); ++a)
      for (size_t b = a + 1; b < jt.channels.size(); ++b)
        if (jt.channels[a] == jt.channels[b]) bad("joint '" + jt.name + "' lists a channel twice");
  }
  if (!clip.frames.empty() && clip.skeleton.channelCount() == 0) bad("the skeleton has no channels to hold frames");
  for (size_t f = 0; f < clip.frames.size(); ++f)
    if (clip.frames[f].translations.size() != nj || clip.frames[f].rotations.size() != nj)
      bad("frame " + std::to_string(f) + " does not have one translation and rotation per joint");

  const double inv = 1.0 / (opt.unitScale > 0 ? opt.unitScale : 0.01);
  const Mat3 Mt = bvhToPorterFrame(opt).transpose();
  const int prec = opt.precision;

  std::vector<std::vector<int>> children(nj);
  for (size_t j = 0; j < nj; ++j)
    if (joints[j].parent >= 0) children[size_t(joints[j].parent)].push_back(int(j));

  std::string out = "HIERARCHY\n";
  std::vector<int> order;  // joints as written, which is the order of the motion values
  auto vec = [&](const Vec3& v) {
    const Vec3 w = inv * (Mt * v);
    for (int a = 0; a < 3; ++a) {
      out += ' ';
      appendNumber(out, w[a], prec);
    }
    out += '\n';
  };
  // Iterative depth-first walk: a clip can be deeper than the stack allows.
  struct Item {
    int joint;
    size_t next;  // next child to visit
  };
  for (size_t r = 0; r < nj; ++r) {
    if (joints[r].parent >= 0) continue;
    std::vector<Item> stack;
    auto open = [&](int j) {
      const std::string ind(stack.size(), '\t');
      out += ind + (joints[size_t(j)].parent < 0 ? "ROOT " : "JOINT ") + joints[size_t(j)].name + "\n" + ind + "{\n";
      out += ind + "\tOFFSET";
      vec(joints[size_t(j)].offset);
      if (!joints[size_t(j)].channels.empty()) {
        out += ind + "\tCHANNELS " + std::to_string(joints[size_t(j)].channels.size());
        for (Channel c : joints[size_t(j)].channels) out += std::string(" ") + channelName(c);
        out += '\n';
      }
      order.push_back(j);
      stack.push_back({j, 0});
    };
    open(int(r));
    while (!stack.empty()) {
      Item& top = stack.back();
      const auto& kids = children[size_t(top.joint)];
      if (top.next < kids.size()) {
        open(kids[top.next++]);
        continue;
      }
      const std::string ind(stack.size() - 1, '\t');
      for (const Vec3& e : joints[size_t(top.joint)].endSites) {
        out += ind + "\tEnd Site\n" + ind + "\t{\n" + ind + "\t\tOFFSET";
        vec(e);
        out += ind + "\t}\n";
      }
      out += ind + "}\n";
      stack.pop_back();
    }
  }

  out += "MOTION\nFrames: " + std::to_string(clip.frames.size()) + "\nFrame Time: ";
  appendNumber(out, clip.frameTime, 10);
  out += '\n';
  const Mat3 M = Mt.transpose();
  for (const auto& frame : clip.frames) {
    bool first = true;
    for (int j : order) {
      const auto& jt = joints[size_t(j)];
      if (jt.channels.empty()) continue;
      const Vec3 t = inv * (Mt * frame.translations[size_t(j)]);
      const Mat3 R = Mt * frame.rotations[size_t(j)].normalized().toRotationMatrix() * M;
      // Complete the joint's rotation order with its missing axes, so a partial set still decomposes.
      std::array<int, 3> axes{};
      int n = 0;
      bool used[3] = {false, false, false};
      for (Channel c : jt.channels)
        if (isRotation(c)) {
          axes[size_t(n++)] = axisOf(c);
          used[axisOf(c)] = true;
        }
      for (int a = 0; a < 3; ++a)
        if (!used[a]) axes[size_t(n++)] = a;
      const auto angles = decomposeEuler(R, axes[0], axes[1], axes[2]);
      for (Channel c : jt.channels) {
        double v = 0;
        if (isRotation(c)) {
          for (int a = 0; a < 3; ++a)
            if (axes[size_t(a)] == axisOf(c)) v = angles[size_t(a)] / kDegToRad;
        } else {
          v = t[axisOf(c)];
        }
        if (!std::isfinite(v)) bad("joint '" + jt.name + "' has a non-finite value");
        if (!first) out += ' ';
        appendNumber(out, v, prec);
        first = false;
      }
    }
    out += '\n';
  }
  return out;
}

void writeBvh(const Clip& clip, const std::string& path, const BvhOptions& opt) {
  writeFileAtomically(path, formatBvh(clip, opt));
}

std::vector<Pose> forwardKinematics(const Skeleton& skeleton, const Clip::Frame& frame) {
  const size_t n = skeleton.joints.size();
  std::vector<Pose> world(n, Pose::Identity());
  for (size_t j = 0; j < n && j < frame.translations.size() && j < frame.rotations.size(); ++j) {
    Pose local = Pose::Identity();
    local.linear() = frame.rotations[j].toRotationMatrix();
    local.translation() = frame.translations[j];
    const int p = skeleton.joints[j].parent;
    world[j] = p < 0 ? local : world[size_t(p)] * local;
  }
  return world;
}

}  // namespace porter::animation
