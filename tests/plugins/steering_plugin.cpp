// A test plugin registering a steering method "test:manhattan": the base drives along x, then along y, keeping
// its heading, then turns on the spot. Its shape is unlike any built-in method, so a test can see in a plan's
// frames that it was used; porter_test_steering_calls() counts the paths it made.
#include <atomic>
#include <cmath>

#include "core/math.hpp"
#include "plugins/host/plugin_api.hpp"

namespace {

std::atomic<long> calls{0};

/// Metres of path length per radian of the final turn.
constexpr double kTurnLength = 0.5;

class ManhattanPath final : public porter::planner::PlanarPath {
public:
  ManhattanPath(const porter::planner::PlanarConfig& a, const porter::planner::PlanarConfig& b)
      : a_(a), b_(b), dx_(std::abs(b.x - a.x)), dy_(std::abs(b.y - a.y)),
        turn_(porter::wrapAngle(b.theta - a.theta)) {}
  double length() const override { return dx_ + dy_ + kTurnLength * std::abs(turn_); }
  porter::planner::PlanarConfig eval(double s) const override {
    s = std::clamp(s, 0.0, length());
    if (s <= dx_) return {a_.x + (dx_ > 0 ? (b_.x - a_.x) * s / dx_ : 0), a_.y, a_.theta};
    if (s <= dx_ + dy_) return {b_.x, a_.y + (dy_ > 0 ? (b_.y - a_.y) * (s - dx_) / dy_ : 0), a_.theta};
    const double u = turn_ != 0 ? (s - dx_ - dy_) / (kTurnLength * std::abs(turn_)) : 1;
    return {b_.x, b_.y, porter::wrapAngle(a_.theta + std::min(u, 1.0) * turn_)};
  }
  bool forwardAt(double) const override { return true; }
  double curvature(double s) const override { return s > dx_ + dy_ && turn_ != 0 ? 1e9 : 0; }
  std::unique_ptr<porter::planner::PlanarPath> clone() const override {
    return std::make_unique<ManhattanPath>(*this);
  }

private:
  porter::planner::PlanarConfig a_, b_;
  double dx_, dy_, turn_;
};

class Manhattan final : public porter::planner::PlanarSteering {
public:
  std::unique_ptr<porter::planner::PlanarPath> steer(const porter::planner::PlanarConfig& a,
                                                     const porter::planner::PlanarConfig& b) const override {
    ++calls;
    return std::make_unique<ManhattanPath>(a, b);
  }
};

void init(porter::plugins::PluginHost& host) {
  porter::planner::SteeringMethod m;
  m.make = [](const porter::planner::SteeringContext&) { return std::make_unique<Manhattan>(); };
  m.symmetric = false;  // the path b -> a turns at the other corner
  host.registerSteeringMethod("test:manhattan", std::move(m));
}

}  // namespace

PORTER_PLUGIN("test_steering", init)

extern "C" __attribute__((visibility("default"))) long porter_test_steering_calls() { return calls.load(); }
