// Cost of the analytic arm IK of stage II (paper §3.2.1, §5.2): one solve per arm per frame.
#include "animation/ik/human_arm_ik.hpp"
#include "animation/ik/robot_arm_ik.hpp"
#include "core/character.hpp"
#include "core/kinematics.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

using namespace porter;
using namespace porter::animation;

namespace {

constexpr int kTargets = 1024;

struct Case {
  VecX q;       // the body, arm angles elsewhere
  Pose target;  // reachable: FK of a random configuration
};

std::vector<Case> makeCases(const Character& c, const Arm& arm, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Case> out(kTargets);
  Data d(c.model);
  for (Case& k : out) {
    VecX q = c.model.sample(rng);
    for (int i = 0; i < 2; ++i) q[i] = rng.uniform(-3, 3);
    forwardKinematics(c.model, d, q);
    k.target = framePose(c.model, d, arm.effector);
    k.q = c.model.sample(rng);
    k.q.head(c.model.joint(0).nq) = q.head(c.model.joint(0).nq);
    for (int j = 1; j < c.model.numJoints(); ++j) {
      const Joint& jt = c.model.joint(j);
      if (std::find(arm.joints.begin(), arm.joints.end(), j) == arm.joints.end())
        k.q.segment(jt.idxQ, jt.nq) = q.segment(jt.idxQ, jt.nq);
    }
  }
  return out;
}

const Character& mannequin() {
  static const Character c = loadBuiltinCharacter("mannequin");
  return c;
}

const Character& robot() {
  static const Character c = loadBuiltinCharacter("mobile_manipulator");
  return c;
}

void BM_HumanArmIK(benchmark::State& state) {
  const Character& c = mannequin();
  const HumanArmIK ik(c.model, c.arms[0]);
  const std::vector<Case> cases = makeCases(c, c.arms[0], 1);
  std::size_t i = 0;
  int ok = 0;
  for (auto _ : state) {
    VecX q = cases[i].q;
    ok += ik.solve(c.model, q, Pose::Identity(), cases[i].target).ok();
    benchmark::DoNotOptimize(q.data());
    i = (i + 1) % cases.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solved"] = static_cast<double>(ok) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_HumanArmIK);

// The arm alone, the shoulder frame given: what the tuner pays per closure of a loop.
void BM_HumanArmIKShoulderFrameGiven(benchmark::State& state) {
  const Character& c = mannequin();
  const HumanArmIK ik(c.model, c.arms[0]);
  const std::vector<Case> cases = makeCases(c, c.arms[0], 2);
  std::vector<Pose> frames;
  for (const Case& k : cases) frames.push_back(ik.shoulderFrame(c.model, k.q, Pose::Identity()));
  std::size_t i = 0;
  VecX arm = VecX::Zero(7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik.solveArm(frames[i], cases[i].target, arm));
    i = (i + 1) % cases.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HumanArmIKShoulderFrameGiven);

void BM_RobotArmIK(benchmark::State& state) {
  const Character& c = robot();
  const RobotArmIK ik(c.model, c.arms[0]);
  const std::vector<Case> cases = makeCases(c, c.arms[0], 3);
  std::size_t i = 0;
  for (auto _ : state) {
    VecX q = cases[i].q;
    benchmark::DoNotOptimize(ik.solve(c.model, q, Pose::Identity(), cases[i].target));
    benchmark::DoNotOptimize(q.data());
    i = (i + 1) % cases.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RobotArmIK);

}  // namespace

BENCHMARK_MAIN();
