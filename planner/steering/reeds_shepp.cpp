#include "planner/steering/reeds_shepp.hpp"

#include "core/error.hpp"
#include "core/math.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace porter::planner {

namespace {

// Lengths within this of zero (in units of r) still count as having the sign a word asks for, so that
// boundary cases such as a pure straight line or a single arc are not lost to rounding.
constexpr double kSignTol = 1e-10;
constexpr double kHalfPi = kPi / 2;

// Angle into (-pi, pi]; the solvers' sign tests need +pi rather than -pi for a half turn.
double mod2pi(double a) {
  a = std::fmod(a, 2 * kPi);
  if (a <= -kPi) a += 2 * kPi;
  else if (a > kPi) a -= 2 * kPi;
  return a;
}

using Lengths = std::array<double, ReedsSheppPath::kMaxSegments>;

// A normalised goal with sin and cos of phi computed once: the symmetries only change their signs.
struct Goal {
  double x, y, phi, sinPhi, cosPhi;
};

// Each solver finds the lengths (in units of r) of one canonical word that takes the unit-radius car
// from the origin, heading 0, to (x, y, phi), or returns false. With e(a) = (sin a, -cos a) a left arc
// moves the car by e(theta') - e(theta) and a right arc by -(e(theta') - e(theta)); summing these gives
// one vector equation per word, solved below. Formula numbers are those of Reeds and Shepp (1990).

// (8.1) L+S+L+
bool solveLSL(const Goal& g, Lengths& l) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x - g.sinPhi, eta = y - 1 + g.cosPhi;
  const double u = std::hypot(xi, eta), t = std::atan2(eta, xi), v = mod2pi(phi - t);
  l = {t, u, v};
  return t >= -kSignTol && v >= -kSignTol;
}

// (8.2) L+S+R+: (xi, eta) is (u, -2) rotated by t.
bool solveLSR(const Goal& g, Lengths& l) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x + g.sinPhi, eta = y - 1 - g.cosPhi;
  const double rho2 = xi * xi + eta * eta;
  if (rho2 < 4) return false;
  const double u = std::sqrt(rho2 - 4);
  const double t = mod2pi(std::atan2(eta, xi) + std::atan2(2.0, u)), v = mod2pi(t - phi);
  l = {t, u, v};
  return t >= -kSignTol && v >= -kSignTol;
}

// (8.3) L+R-L, last arc either way (covers C|C|C and C|CC): (xi, eta) = 4 sin(u/2) e(t - u/2).
bool solveLRL(const Goal& g, Lengths& l) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x - g.sinPhi, eta = y - 1 + g.cosPhi;
  const double rho = std::hypot(xi, eta);
  if (rho > 4) return false;
  const double u = -2 * std::asin(rho / 4);
  const double t = mod2pi(std::atan2(eta, xi) + kPi + u / 2), v = mod2pi(phi - t + u);
  l = {t, u, v};
  return t >= -kSignTol;
}

// (8.7) L+R+L-R- with equal middle arcs u: (xi, eta) = 2 (2 cos u - 1) e(t - u), branch u <= pi/3.
bool solveLRLRe(const Goal& g, Lengths& l) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x + g.sinPhi, eta = y - 1 - g.cosPhi;
  const double c = (2 + std::hypot(xi, eta)) / 4;
  if (c > 1) return false;
  const double u = std::acos(c);
  const double t = mod2pi(std::atan2(eta, xi) + u + kHalfPi), v = mod2pi(t - 2 * u - phi);
  l = {t, u, -u, v};
  return t >= -kSignTol && v <= kSignTol;
}

// (8.8) L+R-L-R+ with equal middle arcs: (xi, eta) = 4 e(t) - 2 e(t + u), u in [0, pi/2].
bool solveLRLRf(const Goal& g, Lengths& l) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x + g.sinPhi, eta = y - 1 - g.cosPhi;
  const double c = (20 - xi * xi - eta * eta) / 16;
  if (c < 0 || c > 1) return false;
  const double u = std::acos(c);
  const double alpha = std::atan2(-4 + 2 * std::cos(u), -2 * std::sin(u));
  const double t = mod2pi(std::atan2(eta, xi) - alpha), v = mod2pi(t - phi);
  l = {t, -u, -u, v};
  return t >= -kSignTol && v >= -kSignTol;
}

// (8.9) L+R-(pi/2)S-L-: (xi, eta) is (-2, u - 2) rotated by t.
bool solveLRSL(const Goal& g, Lengths& l) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x - g.sinPhi, eta = y - 1 + g.cosPhi;
  const double rho2 = xi * xi + eta * eta;
  if (rho2 < 4) return false;
  const double u = 2 - std::sqrt(rho2 - 4);
  const double t = mod2pi(std::atan2(eta, xi) - std::atan2(u - 2, -2.0)), v = mod2pi(phi - t - kHalfPi);
  l = {t, -kHalfPi, u, v};
  return t >= -kSignTol && u <= kSignTol && v <= kSignTol;
}

// (8.10) L+R-(pi/2)S-R-: (xi, eta) = (2 - u) e(t).
bool solveLRSR(const Goal& g, Lengths& l) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x + g.sinPhi, eta = y - 1 - g.cosPhi;
  const double u = 2 - std::hypot(xi, eta);
  const double t = mod2pi(std::atan2(eta, xi) + kHalfPi), v = mod2pi(t + kHalfPi - phi);
  l = {t, -kHalfPi, u, v};
  return t >= -kSignTol && u <= kSignTol && v <= kSignTol;
}

// (8.11) L+R-(pi/2)S-L-(pi/2)R+: (xi, eta) is (-2, u - 4) rotated by t.
bool solveLRSLR(const Goal& g, Lengths& l) {
  const double x = g.x, y = g.y, phi = g.phi;
  const double xi = x + g.sinPhi, eta = y - 1 - g.cosPhi;
  const double rho2 = xi * xi + eta * eta;
  if (rho2 < 4) return false;
  const double u = 4 - std::sqrt(rho2 - 4);
  const double t = mod2pi(std::atan2(eta, xi) - std::atan2(u - 4, -2.0)), v = mod2pi(t - phi);
  l = {t, -kHalfPi, u, -kHalfPi, v};
  return t >= -kSignTol && u <= kSignTol && v >= -kSignTol;
}

struct Family {
  const char* letters;
  bool (*solve)(const Goal&, Lengths&);
  bool backwards;  // also solve the reversed word (words that are not their own reversal)
};

constexpr Family kFamilies[] = {
    {"LSL", solveLSL, false},       {"LSR", solveLSR, false},   {"LRL", solveLRL, true},
    {"LRLR", solveLRLRe, false},    {"LRLR", solveLRLRf, false}, {"LRSL", solveLRSL, true},
    {"LRSR", solveLRSR, true},      {"LRSLR", solveLRSLR, false},
};

struct Word {
  std::array<SegmentType, ReedsSheppPath::kMaxSegments> types{};
  Lengths lengths{};  // units of r
  int count = 0;
};

// Calls emit(word) for every solution of the normalised query (x, y, phi). The symmetries of
// Reeds and Shepp turn each canonical word into up to eight: timeflip (drive every segment the
// other way) maps the goal to (-x, y, -phi); reflect (swap L and R) maps it to (x, -y, -phi);
// backwards (reverse the order of the segments) maps it to
// (x cos phi + y sin phi, x sin phi - y cos phi, phi).
template <class Emit>
void forEachWord(const Goal& g, Emit&& emit) {
  for (const Family& f : kFamilies) {
    const int n = static_cast<int>(std::char_traits<char>::length(f.letters));
    for (int k = 0; k < (f.backwards ? 8 : 4); ++k) {
      const bool timeflip = k & 1, reflect = k & 2, backwards = k & 4;
      Goal q = g;
      if (backwards) {
        q.x = g.x * g.cosPhi + g.y * g.sinPhi;
        q.y = g.x * g.sinPhi - g.y * g.cosPhi;
      }
      if (timeflip) q.x = -q.x, q.phi = -q.phi, q.sinPhi = -q.sinPhi;
      if (reflect) q.y = -q.y, q.phi = -q.phi, q.sinPhi = -q.sinPhi;
      Lengths l{};
      if (!f.solve(q, l)) continue;
      Word w;
      w.count = n;
      for (int i = 0; i < n; ++i) {
        const int j = backwards ? n - 1 - i : i;
        SegmentType type = static_cast<SegmentType>(f.letters[j]);
        if (reflect && type != SegmentType::Straight)
          type = type == SegmentType::Left ? SegmentType::Right : SegmentType::Left;
        w.types[i] = type;
        w.lengths[i] = timeflip ? -l[j] : l[j];
      }
      emit(w);
    }
  }
}

double totalLength(const Word& w) {
  double sum = 0;
  for (int i = 0; i < w.count; ++i) sum += std::abs(w.lengths[i]);
  return sum;
}

void checkQuery(const PlanarConfig& a, const PlanarConfig& b, double r) {
  if (!(r > 0) || !std::isfinite(r)) throw Error("reedsShepp: turning radius must be positive and finite");
  for (double v : {a.x, a.y, a.theta, b.x, b.y, b.theta})
    if (!std::isfinite(v)) throw Error("reedsShepp: configurations must be finite");
}

// The goal in the start's frame, in units of r.
Goal normalise(const PlanarConfig& a, const PlanarConfig& b, double r) {
  checkQuery(a, b, r);
  const double dx = b.x - a.x, dy = b.y - a.y, c = std::cos(a.theta), s = std::sin(a.theta);
  const double phi = mod2pi(b.theta - a.theta);
  return {(c * dx + s * dy) / r, (-s * dx + c * dy) / r, phi, std::sin(phi), std::cos(phi)};
}

ReedsSheppPath toPath(const PlanarConfig& a, double r, const Word& w) {
  std::array<RsSegment, ReedsSheppPath::kMaxSegments> segs{};
  for (int i = 0; i < w.count; ++i) segs[i] = {w.types[i], w.lengths[i] * r};
  return ReedsSheppPath(a, r, std::span<const RsSegment>(segs.data(), w.count));
}

// Moves c by a signed distance ds along one segment. Chord form (2 r sin(phi/2) at the mid heading)
// keeps short arcs accurate.
PlanarConfig advance(const PlanarConfig& c, SegmentType type, double ds, double r) {
  if (type == SegmentType::Straight) return {c.x + ds * std::cos(c.theta), c.y + ds * std::sin(c.theta), c.theta};
  const double turn = (type == SegmentType::Left ? 1.0 : -1.0) * ds / r;
  const double chord = 2 * r * std::sin(ds / (2 * r));
  const double mid = c.theta + turn / 2;
  return {c.x + chord * std::cos(mid), c.y + chord * std::sin(mid), wrapAngle(c.theta + turn)};
}

}  // namespace

ReedsSheppPath::ReedsSheppPath(const PlanarConfig& start, double radius, std::span<const RsSegment> segments)
    : start_(start), radius_(radius), count_(static_cast<int>(segments.size())) {
  if (segments.size() > kMaxSegments) throw Error("ReedsSheppPath: at most 5 segments");
  if (!(radius > 0)) throw Error("ReedsSheppPath: turning radius must be positive");
  start_.theta = wrapAngle(start_.theta);
  PlanarConfig c = start_;
  for (int i = 0; i < count_; ++i) {
    segments_[i] = segments[i];
    segmentStart_[i] = c;
    segmentOffset_[i] = length_;
    c = advance(c, segments_[i].type, segments_[i].length, radius_);
    length_ += std::abs(segments_[i].length);
  }
}

// The segment that s lies in, half-open [begin, end) except at the very end; zero-length segments are
// skipped so that forwardAt() reads the direction actually driven.
int ReedsSheppPath::segmentAt(double s) const {
  int last = 0;
  for (int i = 0; i < count_; ++i) {
    if (segments_[i].length == 0) continue;
    if (s < segmentOffset_[i] + std::abs(segments_[i].length)) return i;
    last = i;
  }
  return last;
}

PlanarConfig ReedsSheppPath::eval(double s) const {
  if (count_ == 0) return start_;
  s = std::clamp(s, 0.0, length_);
  const int i = segmentAt(s);
  const RsSegment& seg = segments_[i];
  const double ds = std::min(s - segmentOffset_[i], std::abs(seg.length));
  return advance(segmentStart_[i], seg.type, std::copysign(ds, seg.length), radius_);
}

bool ReedsSheppPath::forwardAt(double s) const {
  if (count_ == 0) return true;
  return segments_[segmentAt(std::clamp(s, 0.0, length_))].length >= 0;
}

double ReedsSheppPath::curvature(double s) const {
  if (count_ == 0) return 0;
  const RsSegment& seg = segments_[segmentAt(std::clamp(s, 0.0, length_))];
  if (seg.type == SegmentType::Straight) return 0;
  const double k = (seg.type == SegmentType::Left ? 1.0 : -1.0) / radius_;
  return seg.length >= 0 ? k : -k;
}

std::unique_ptr<PlanarPath> ReedsSheppPath::clone() const { return std::make_unique<ReedsSheppPath>(*this); }

std::unique_ptr<PlanarPath> ReedsSheppPath::reversed() const {
  return std::make_unique<ReedsSheppPath>(reversedPath());
}

ReedsSheppPath ReedsSheppPath::reversedPath() const {
  std::array<RsSegment, kMaxSegments> segs{};
  for (int i = 0; i < count_; ++i) segs[i] = {segments_[count_ - 1 - i].type, -segments_[count_ - 1 - i].length};
  return ReedsSheppPath(end(), radius_, std::span<const RsSegment>(segs.data(), count_));
}

std::string ReedsSheppPath::word() const {
  std::string w;
  for (int i = 0; i < count_; ++i) {
    w += static_cast<char>(segments_[i].type);
    w += segments_[i].length < 0 ? '-' : '+';
  }
  return w;
}

int ReedsSheppPath::cusps() const {
  int n = 0, previous = 0;
  for (int i = 0; i < count_; ++i) {
    if (segments_[i].length == 0) continue;
    const int sign = segments_[i].length > 0 ? 1 : -1;
    if (previous != 0 && sign != previous) ++n;
    previous = sign;
  }
  return n;
}

ReedsSheppPath reedsShepp(const PlanarConfig& a, const PlanarConfig& b, double r) {
  const Goal q = normalise(a, b, r);
  Word best;
  double bestLength = std::numeric_limits<double>::infinity();
  forEachWord(q, [&](const Word& w) {
    const double len = totalLength(w);
    if (len < bestLength) bestLength = len, best = w;
  });
  // Reeds and Shepp prove one of the 48 words is optimal for every query, so some word solves it.
  assert(best.count > 0);
  return toPath(a, r, best);
}

double reedsSheppDistance(const PlanarConfig& a, const PlanarConfig& b, double r) {
  const Goal q = normalise(a, b, r);
  double best = std::numeric_limits<double>::infinity();
  forEachWord(q, [&](const Word& w) { best = std::min(best, totalLength(w)); });
  return best * r;
}

std::vector<ReedsSheppPath> reedsSheppCandidates(const PlanarConfig& a, const PlanarConfig& b, double r) {
  const Goal q = normalise(a, b, r);
  std::vector<ReedsSheppPath> out;
  forEachWord(q, [&](const Word& w) { out.push_back(toPath(a, r, w)); });
  return out;
}

const std::array<std::string, 48>& reedsSheppWords() {
  static const std::array<std::string, 48> words = {
      // CSC
      "L+S+L+", "L-S-L-", "R+S+R+", "R-S-R-", "L+S+R+", "L-S-R-", "R+S+L+", "R-S-L-",
      // C|C|C
      "L+R-L+", "L-R+L-", "R+L-R+", "R-L+R-",
      // C|CC
      "L+R-L-", "L-R+L+", "R+L-R-", "R-L+R+",
      // CC|C
      "L+R+L-", "L-R-L+", "R+L+R-", "R-L-R+",
      // CCu|CuC
      "L+R+L-R-", "L-R-L+R+", "R+L+R-L-", "R-L-R+L+",
      // C|CuCu|C
      "L+R-L-R+", "L-R+L+R-", "R+L-R-L+", "R-L+R+L-",
      // C|C(pi/2)SC
      "L+R-S-L-", "L-R+S+L+", "R+L-S-R-", "R-L+S+R+", "L+R-S-R-", "L-R+S+R+", "R+L-S-L-", "R-L+S+L+",
      // CSC(pi/2)|C
      "L-S-R-L+", "L+S+R+L-", "R-S-L-R+", "R+S+L+R-", "R-S-R-L+", "R+S+R+L-", "L-S-L-R+", "L+S+L+R-",
      // C|C(pi/2)SC(pi/2)|C
      "L+R-S-L-R+", "L-R+S+L+R-", "R+L-S-R-L+", "R-L+S+R+L-",
  };
  return words;
}

ReedsSheppSteering::ReedsSheppSteering(double radius) : radius_(radius) {
  if (!(radius > 0) || !std::isfinite(radius)) throw Error("ReedsSheppSteering: radius must be positive");
}

std::unique_ptr<PlanarPath> ReedsSheppSteering::steer(const PlanarConfig& from, const PlanarConfig& to) const {
  return std::make_unique<ReedsSheppPath>(reedsShepp(from, to, radius_));
}

}  // namespace porter::planner
