#include "planner/guide_path.hpp"

#include <cmath>
#include <queue>
#include <unordered_map>

namespace porter::planner {

namespace {

struct Key {
  int ix, iy, ih, iz;
  bool operator==(const Key& o) const { return ix == o.ix && iy == o.iy && ih == o.ih && iz == o.iz; }
};

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    return (static_cast<std::size_t>(k.ix) * 73856093u) ^ (static_cast<std::size_t>(k.iy) * 19349663u) ^
           (static_cast<std::size_t>(k.ih) * 83492791u) ^ (static_cast<std::size_t>(k.iz) * 2654435761u);
  }
};

}  // namespace

GuidePath findGuidePath(ReducedSpace& space) {
  const ReducedSystem& sys = space.system();
  const Scene& scene = sys.scene();
  const VecX start = toReducedVector(scene, scene.start);
  const VecX goal = toReducedVector(scene, scene.goal);
  const Pose startObject = sys.objectPose(start);
  const double startYaw = sys.yaw(start);

  // The group's rigid placement: every base in the object's frame at the start.
  std::vector<Vec3> rel;
  for (int c = 0; c < sys.numCharacters(); ++c) {
    const Vec3 b = sys.base(start, c);
    const Vec3 l = startObject.inverse() * Vec3(b.x(), b.y(), 0);
    rel.push_back(Vec3(l.x(), l.y(), wrapAngle(b.z() - startYaw)));
  }
  // Walking direction relative to the object: the mean heading of the walkers (any way for robots alone).
  double walkDir = 0;
  bool anyWalker = false;
  {
    Vec2 h = Vec2::Zero();
    for (int c = 0; c < sys.numCharacters(); ++c)
      if (sys.isMannequin(c)) h += Vec2(std::cos(rel[c].z()), std::sin(rel[c].z())), anyWalker = true;
    if (anyWalker) walkDir = std::atan2(h.y(), h.x());
  }
  const int nh = static_cast<int>(std::lround(2 * kPi / magic::kGuideTurn));
  const double z0 = start[2];
  // The group placed rigidly with its object at (x, y, z, yaw).
  auto placed = [&](double x, double y, double z, double yaw) {
    VecX q = start;
    q[0] = x;
    q[1] = y;
    q[2] = z;
    q[sys.yawIndex()] = yaw;
    const Pose obj = sys.objectPose(q);
    for (int c = 0; c < sys.numCharacters(); ++c) {
      const Vec3 w = obj * Vec3(rel[c].x(), rel[c].y(), 0);
      q.segment<3>(sys.baseIndex(c)) = Vec3(w.x(), w.y(), wrapAngle(yaw + rel[c].z()));
    }
    return q;
  };
  const Vec3 goalPos = goal.head<3>();
  const double goalYaw = sys.yaw(goal);
  auto heuristic = [&](const VecX& q) {
    return (q.head<3>() - goalPos).norm() + 0.3 * std::abs(wrapAngle(sys.yaw(q) - goalYaw));
  };

  // Hybrid A*: states are continuous; the lattice key only merges states that fall in one cell. A turn rotates
  // the whole group about a point on the lead walker's lateral axis, so that walker steps forward along an arc
  // (a forward-only walker can't be dragged sideways); without walkers the group turns about the object.
  int lead = -1;
  for (int c = 0; c < sys.numCharacters() && lead < 0; ++c)
    if (sys.isMannequin(c)) lead = c;
  auto keyOf = [&](const VecX& q) {
    return Key{static_cast<int>(std::lround((q[0] - start[0]) / magic::kGuideStep)),
               static_cast<int>(std::lround((q[1] - start[1]) / magic::kGuideStep)),
               ((static_cast<int>(std::lround(wrapAngle(sys.yaw(q) - startYaw) / magic::kGuideTurn)) % nh) + nh) % nh,
               static_cast<int>(std::lround((q[2] - z0) / magic::kGuideLift))};
  };
  auto move = [&](const VecX& q, int dh, int dz, int dir) {
    const double yaw = sys.yaw(q);
    const double dpsi = dh * magic::kGuideTurn;
    Vec2 pivot, forward;
    if (lead >= 0) {
      const Vec3 b = sys.base(q, lead);
      pivot = b.head<2>();
      forward = Vec2(std::cos(b.z()), std::sin(b.z()));
    } else {
      pivot = q.head<2>();
      forward = Vec2(std::cos(yaw + walkDir), std::sin(yaw + walkDir));
    }
    Vec2 obj = q.head<2>();
    if (dh == 0) {
      obj += dir * magic::kGuideStep * forward;
    } else {
      // Arc of length kGuideStep for the pivot point: centre on its left (dpsi > 0) or right.
      const double R = magic::kGuideStep / magic::kGuideTurn;
      const Vec2 left(-forward.y(), forward.x());
      const Vec2 centre = pivot + (dpsi > 0 ? R : -R) * left;
      const double a = dir * dpsi;
      const Eigen::Rotation2Dd rot(a);
      obj = centre + rot * (obj - centre);
      return placed(obj.x(), obj.y(), q[2] + dz * magic::kGuideLift, wrapAngle(yaw + a));
    }
    return placed(obj.x(), obj.y(), q[2] + dz * magic::kGuideLift, yaw);
  };

  GuidePath out;
  std::unordered_map<Key, Key, KeyHash> parent;
  std::unordered_map<Key, double, KeyHash> cost;
  std::unordered_map<Key, VecX, KeyHash> state;
  using Item = std::pair<double, Key>;
  auto cmp = [](const Item& a, const Item& b) { return a.first > b.first; };
  std::priority_queue<Item, std::vector<Item>, decltype(cmp)> open(cmp);
  const Key k0 = keyOf(start);
  cost[k0] = 0;
  parent[k0] = k0;
  state[k0] = start;
  open.push({heuristic(start), k0});
  while (!open.empty() && out.expansions < magic::kGuideMaxExpansions) {
    const auto [f, k] = open.top();
    open.pop();
    const double g = cost[k];
    const VecX q = state[k];
    if (f > g + heuristic(q) + 1e-9) continue;  // stale entry
    ++out.expansions;
    if ((q.head<3>() - goalPos).norm() < 0.5 && std::abs(wrapAngle(sys.yaw(q) - goalYaw)) < 0.5) {
      std::vector<VecX> rev;
      for (Key c = k;; c = parent[c]) {
        rev.push_back(state[c]);
        if (c == k0) break;
      }
      // Every step was checked as a local path when it was expanded.
      out.configurations.assign(rev.rbegin(), rev.rend());
      out.found = true;
      return out;
    }
    for (int dh : {-1, 0, 1})
      for (int dz : {-1, 0, 1})
        for (int dir : {1, -1}) {
          if (dir < 0 && anyWalker) continue;  // walkers go forward only
          const VecX qn = move(q, dh, dz, dir);
          const Key n = keyOf(qn);
          if (n == k) continue;
          const double step = (qn.head<3>() - q.head<3>()).norm() + 0.3 * std::abs(dh) * magic::kGuideTurn;
          const double gn = g + step;
          auto it = cost.find(n);
          if (it != cost.end() && it->second <= gn) continue;
          if (!space.isValid(qn) || !space.checkMotion(q, qn)) continue;
          cost[n] = gn;
          parent[n] = k;
          state[n] = qn;
          open.push({gn + heuristic(qn), n});
        }
  }
  return out;
}

}  // namespace porter::planner
