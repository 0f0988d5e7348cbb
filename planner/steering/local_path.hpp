#pragma once
// Planar local paths: what a steering method returns for a character's root (x, y, theta), paper §5.1.
// A path is parameterised by the distance travelled along it; time-parameterisation is a separate object.
#include <memory>

namespace porter::planner {

/// A character's planar configuration: position x, y (metres) and heading theta (radians, 0 = +X).
struct PlanarConfig {
  double x = 0;
  double y = 0;
  double theta = 0;
};

/// A curve in (x, y, theta) from start() to end(), parameterised by arc length s in [0, length()] (metres).
/// Arguments outside that range are clamped. Implementations are immutable, so paths may be shared
/// between threads.
class PlanarPath {
public:
  virtual ~PlanarPath() = default;

  /// Distance travelled by the root point, metres (driving backwards counts positively).
  virtual double length() const = 0;
  /// Configuration after travelling s metres; theta is wrapped into [-pi, pi).
  virtual PlanarConfig eval(double s) const = 0;
  /// True where the character moves along its heading, false where it moves backwards.
  virtual bool forwardAt(double s) const = 0;
  /// d(theta)/ds at s, radians per metre travelled; angular velocity = curvature * speed.
  virtual double curvature(double s) const = 0;
  virtual std::unique_ptr<PlanarPath> clone() const = 0;
  /// The same curve traversed from end() to start(). The default wraps a copy of this path; a path
  /// driven forwards then reads as driven backwards.
  virtual std::unique_ptr<PlanarPath> reversed() const;

  PlanarConfig start() const { return eval(0); }
  PlanarConfig end() const { return eval(length()); }
};

/// A path traversed backwards: eval(s) = original.eval(length - s).
class ReversedPath final : public PlanarPath {
public:
  explicit ReversedPath(std::unique_ptr<PlanarPath> original);

  double length() const override { return original_->length(); }
  PlanarConfig eval(double s) const override;
  bool forwardAt(double s) const override;
  double curvature(double s) const override;
  std::unique_ptr<PlanarPath> clone() const override;
  /// Reversing twice gives back a copy of the original path.
  std::unique_ptr<PlanarPath> reversed() const override { return original_->clone(); }

private:
  std::unique_ptr<PlanarPath> original_;
};

/// A steering method for one character: the local path between two of its planar configurations.
class PlanarSteering {
public:
  virtual ~PlanarSteering() = default;
  virtual std::unique_ptr<PlanarPath> steer(const PlanarConfig& from, const PlanarConfig& to) const = 0;
};

}  // namespace porter::planner
