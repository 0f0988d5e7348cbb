#pragma once
// Reeds–Shepp steering for the mobile manipulators' bases (paper §5.1, [Reeds and Shepp 1990]):
// the shortest path of a car that drives forwards and backwards with minimum turning radius r.
// The optimum is one of 48 words of the 9 families C|C|C, CC|C, C|CC, CSC, CC|CC, C|CC|C, C|CSC, CSC|C,
// C|CSC|C (C = arc L or R, S = straight, | = change of direction); each is solved in closed form.
#include "planner/steering/local_path.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace porter::planner {

enum class SegmentType : char { Left = 'L', Straight = 'S', Right = 'R' };

/// One piece of a Reeds–Shepp path. length: signed distance travelled, metres; negative = backwards.
struct RsSegment {
  SegmentType type = SegmentType::Straight;
  double length = 0;
};

/// A sequence of at most 5 arcs of radius r and straight segments, starting at a given configuration.
/// Evaluation integrates each segment in closed form, so the end point is exact to rounding.
class ReedsSheppPath final : public PlanarPath {
public:
  static constexpr int kMaxSegments = 5;

  /// The empty path at the origin.
  ReedsSheppPath() = default;
  /// start: first configuration; radius: turning radius r > 0, metres; segments: at most kMaxSegments.
  ReedsSheppPath(const PlanarConfig& start, double radius, std::span<const RsSegment> segments);

  double length() const override { return length_; }
  PlanarConfig eval(double s) const override;
  bool forwardAt(double s) const override;
  /// +1/r on a forward left arc, -1/r on a backward left arc, the opposite on right arcs, 0 on S.
  double curvature(double s) const override;
  std::unique_ptr<PlanarPath> clone() const override;
  /// The time-reversed path (segments in reverse order, lengths negated); also a shortest path.
  std::unique_ptr<PlanarPath> reversed() const override;
  ReedsSheppPath reversedPath() const;

  std::span<const RsSegment> segments() const { return {segments_.data(), static_cast<size_t>(count_)}; }
  /// Letters and directions, e.g. "L+S+R+" or "L+R-L-" (a zero length reads as '+').
  std::string word() const;
  /// Number of changes between forward and backward driving.
  int cusps() const;
  double radius() const { return radius_; }

private:
  int segmentAt(double s) const;

  PlanarConfig start_{};
  double radius_ = 1;
  std::array<RsSegment, kMaxSegments> segments_{};
  std::array<PlanarConfig, kMaxSegments> segmentStart_{};  // configuration where each segment begins
  std::array<double, kMaxSegments> segmentOffset_{};       // arc length where each segment begins
  int count_ = 0;
  double length_ = 0;
};

/// The shortest Reeds–Shepp path from a to b with turning radius r (metres). Throws porter::Error if
/// r <= 0 or an input is not finite.
ReedsSheppPath reedsShepp(const PlanarConfig& a, const PlanarConfig& b, double r);
/// Length of reedsShepp(a, b, r) without building the path: the planner's metric for robot bases.
double reedsSheppDistance(const PlanarConfig& a, const PlanarConfig& b, double r);
/// Every word that solves the query, with its lengths (several may share a word); the shortest is
/// what reedsShepp() returns. For tests and for drawing the alternatives.
std::vector<ReedsSheppPath> reedsSheppCandidates(const PlanarConfig& a, const PlanarConfig& b, double r);
/// The 48 words, written as ReedsSheppPath::word() writes them.
const std::array<std::string, 48>& reedsSheppWords();

/// Steering object for a robot base with a fixed turning radius.
class ReedsSheppSteering final : public PlanarSteering {
public:
  /// radius: minimum turning radius, metres, > 0.
  explicit ReedsSheppSteering(double radius);
  std::unique_ptr<PlanarPath> steer(const PlanarConfig& from, const PlanarConfig& to) const override;
  double radius() const { return radius_; }

private:
  double radius_;
};

}  // namespace porter::planner
