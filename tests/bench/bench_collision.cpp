// Boolean collision queries of a 15-capsule human figure against a ~150,000-triangle static scene
// (an industrial floor with pipes, elbows and tanks). items_per_second is queries per second.
//
//   Free/Open     nothing near the figure: BVH descent only
//   Free/Near     pipes, a ring and a tank 3 cm from the figure, feet 1 mm over the floor: many triangle tests
//   Colliding     the figure's chest 2 cm into the pipe in front of it
//   Random        poses spread over the whole scene (counter "colliding" = fraction in contact)
// Each is run with the figure as one group of 15 capsules (collidesWithEnvironment) and as 15 groups, one per
// body, each moved by setPose before anyCollision (what a planner does per configuration).
#include <benchmark/benchmark.h>

#include "core/collision_world.hpp"
#include "core/primitives.hpp"

using namespace porter;

namespace {

/// The figure in its own frame: feet at z = 0, facing +X. 15 capsules.
std::vector<Shape> figureShapes() {
  const Pose alongY = makePose(Vec3::Zero(), kPi / 2, 0, 0), alongX = makePose(Vec3::Zero(), 0, kPi / 2, 0);
  auto at = [](const Vec3& t, const Pose& r = Pose::Identity()) {
    Pose p = r;
    p.translation() = t;
    return p;
  };
  std::vector<Shape> s;
  s.push_back(makeCapsule(0.12, 0.20, at(Vec3(0, 0, 0.95), alongY)));  // pelvis
  s.push_back(makeCapsule(0.15, 0.20, at(Vec3(0, 0, 1.30), alongY)));  // chest
  s.push_back(makeCapsule(0.10, 0.08, at(Vec3(0, 0, 1.62))));          // head
  for (double side : {-1.0, 1.0}) {
    s.push_back(makeCapsule(0.050, 0.25, at(Vec3(0, side * 0.22, 1.25))));          // upper arm
    s.push_back(makeCapsule(0.045, 0.22, at(Vec3(0, side * 0.22, 0.98))));          // forearm
    s.push_back(makeCapsule(0.040, 0.08, at(Vec3(0, side * 0.22, 0.80))));          // hand
    s.push_back(makeCapsule(0.070, 0.35, at(Vec3(0, side * 0.10, 0.68))));          // thigh
    s.push_back(makeCapsule(0.055, 0.35, at(Vec3(0, side * 0.10, 0.30))));          // shin
    s.push_back(makeCapsule(0.045, 0.15, at(Vec3(0.05, side * 0.10, 0.05), alongX)));  // foot
  }
  return s;
}

/// Gently uneven floor (+-4 mm) of 2 * n * n triangles over [-15, 15]^2.
TriangleMesh floorMesh(int n) {
  TriangleMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = -15 + 30.0 * i / n, y = -15 + 30.0 * j / n;
      m.vertices.emplace_back(x, y, 0.004 * std::sin(1.7 * x) * std::cos(1.3 * y));
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + n + 1;
      m.triangles.push_back({a, b, b + 1});
      m.triangles.push_back({a, b + 1, a + 1});
    }
  return m;
}

struct Scene {
  CollisionWorld world;
  GroupId figure = -1;            ///< one group, 15 capsules
  std::vector<GroupId> bodies;    ///< one group per capsule
  std::vector<Pose> bodyOffsets;  ///< capsule offsets in the figure frame
  Pose open, near, colliding;
  std::vector<Pose> random;

  Scene() {
    TriangleMesh env = floorMesh(60);  // 7,200
    // Around the spot `near` = origin, 3 cm clear of the figure (its feet are 5 mm above z = 0).
    const Pose alongY = makePose(Vec3::Zero(), kPi / 2, 0, 0);
    env.append(tubeMesh(0.15, 0.12, 4.0, 48), makePose(Vec3(0.33, 0, 1.30), kPi / 2, 0, 0));  // in front of the chest
    env.append(torusMesh(0.45, 0.12, 96, 24), makePose(Vec3(0, 0, 0.95)));  // a ring around the waist, inner 0.33
    env.append(sphereMesh(0.8, 96, 48), makePose(Vec3(0, -(0.27 + 0.03 + 0.8), 1.25)));      // tank by the arm
    env.append(tubeMesh(0.1, 0.08, 4.0, 48), makePose(Vec3(-0.15 - 0.03 - 0.10, 0, 1.30)) * alongY);  // behind
    // The rest of the plant, away from the two measured spots.
    Rng rng(7);
    while (env.polygonCount() < 150000) {
      const Vec3 p(rng.uniform(-14, 14), rng.uniform(-14, 14), rng.uniform(0.2, 2.5));
      if (p.head<2>().norm() < 4.5 || (p.head<2>() - Vec3(8, 8, 0).head<2>()).norm() < 4.5) continue;
      switch (rng.uniformInt(0, 3)) {
        case 0: env.append(tubeMesh(0.15, 0.12, 6.0, 48), makePose(p, kPi / 2, 0, rng.uniform(0, kPi))); break;
        case 1: env.append(torusMesh(0.6, 0.15, 64, 24, kPi / 2), makePose(p, rng.uniform(0, kPi), 0, 0)); break;
        case 2: env.append(sphereMesh(0.9, 64, 32), makePose(Vec3(p.x(), p.y(), 0.9))); break;
        default: env.append(cylinderMesh(0.3, 2.5, 64), makePose(Vec3(p.x(), p.y(), 1.25))); break;
      }
    }
    world.addStatic(env);
    world.finalize();

    const std::vector<Shape> shapes = figureShapes();
    figure = world.addGroup(shapes, "figure");
    for (const Shape& s : shapes) {
      Shape local = s;
      bodyOffsets.push_back(s.offset);
      local.offset = Pose::Identity();
      bodies.push_back(world.addGroup({local}));
    }
    open = planarPose(8, 8, 0.3);
    near = planarPose(0, 0, 0);
    colliding = planarPose(0.05, 0, 0);
    Rng r(3);
    for (int i = 0; i < 4096; ++i) random.push_back(planarPose(r.uniform(-14, 14), r.uniform(-14, 14), r.uniform(-kPi, kPi)));
  }

  void placeBodies(const Pose& p) {
    for (std::size_t i = 0; i < bodies.size(); ++i) world.setPose(bodies[i], p * bodyOffsets[i]);
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

void onePose(benchmark::State& state, Pose Scene::*which, bool perBody) {
  Scene& s = scene();
  const Pose p = s.*which;
  s.world.setEnabled(s.figure, !perBody);
  for (GroupId b : s.bodies) s.world.setEnabled(b, perBody);
  if (!perBody) s.world.setPose(s.figure, p);
  bool hit = false;
  for (auto _ : state) {
    if (perBody) {
      s.placeBodies(p);
      hit = s.world.anyCollision(s.bodies, {});
    } else {
      s.world.setPose(s.figure, p);  // marks the pose changed, as a planner would
      hit = s.world.collidesWithEnvironment(s.figure);
    }
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["colliding"] = hit;
  state.counters["triangles"] = double(s.world.staticPolygonCount());
}

void randomPoses(benchmark::State& state, bool perBody) {
  Scene& s = scene();
  s.world.setEnabled(s.figure, !perBody);
  for (GroupId b : s.bodies) s.world.setEnabled(b, perBody);
  std::size_t i = 0, hits = 0, n = 0;
  for (auto _ : state) {
    const Pose& p = s.random[i++ % s.random.size()];
    bool hit;
    if (perBody) {
      s.placeBodies(p);
      hit = s.world.anyCollision(s.bodies, {});
    } else {
      s.world.setPose(s.figure, p);
      hit = s.world.collidesWithEnvironment(s.figure);
    }
    hits += hit;
    ++n;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["colliding"] = n ? double(hits) / n : 0;
}

void contactsNear(benchmark::State& state) {
  Scene& s = scene();
  s.world.setEnabled(s.figure, true);
  for (GroupId b : s.bodies) s.world.setEnabled(b, false);
  s.world.setPose(s.figure, s.colliding);
  std::size_t found = 0;
  for (auto _ : state) found = s.world.allContacts().size();
  state.SetItemsProcessed(state.iterations());
  state.counters["contacts"] = double(found);
}

}  // namespace

BENCHMARK_CAPTURE(onePose, Free_Open_OneGroup, &Scene::open, false);
BENCHMARK_CAPTURE(onePose, Free_Open_15Groups, &Scene::open, true);
BENCHMARK_CAPTURE(onePose, Free_Near_OneGroup, &Scene::near, false);
BENCHMARK_CAPTURE(onePose, Free_Near_15Groups, &Scene::near, true);
BENCHMARK_CAPTURE(onePose, Colliding_OneGroup, &Scene::colliding, false);
BENCHMARK_CAPTURE(onePose, Colliding_15Groups, &Scene::colliding, true);
BENCHMARK_CAPTURE(randomPoses, Random_OneGroup, false);
BENCHMARK_CAPTURE(randomPoses, Random_15Groups, true);
BENCHMARK(contactsNear);

BENCHMARK_MAIN();
