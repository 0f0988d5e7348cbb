#include "animation/locomotion/velocity_space.hpp"

#include "core/error.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace porter::animation {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Delaunay triangles of pts by Qhull ("d Qbb Qt"; "Qz" added if the points are cocircular, which makes the
// lifted points coplanar). Empty on failure.
std::vector<std::array<int, 3>> qhullDelaunay(const std::vector<Vec2>& pts) {
  std::vector<coordT> coords;
  for (const Vec2& p : pts) {
    coords.push_back(p.x());
    coords.push_back(p.y());
  }
  FILE* sink = std::fopen("/dev/null", "w");  // Qhull reports to a stream; its messages are not ours to print
  std::vector<std::array<int, 3>> out;
  for (const char* options : {"qhull d Qbb Qt", "qhull d Qbb Qt Qz"}) {
    qhT qh_qh;
    qhT* qh = &qh_qh;
    qh_zero(qh, sink);
    const int status = qh_new_qhull(qh, 2, int(pts.size()), coords.data(), False, const_cast<char*>(options), nullptr,
                                    sink ? sink : stderr);
    if (status == 0) {
      facetT* facet;
      FORALLfacets {
        if (facet->upperdelaunay) continue;
        std::array<int, 3> t{};
        int n = 0;
        bool ok = true;
        vertexT *vertex, **vertexp;
        FOREACHvertex_(facet->vertices) {
          const int id = qh_pointid(qh, vertex->point);
          if (id < 0 || id >= int(pts.size()) || n >= 3) ok = false;  // the point at infinity of Qz
          else t[size_t(n++)] = id;
        }
        if (ok && n == 3) out.push_back(t);
      }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong, totlong;
    qh_memfreeshort(qh, &curlong, &totlong);
    if (!out.empty()) break;
  }
  if (sink) std::fclose(sink);
  return out;
}

}  // namespace

VelocitySpace::VelocitySpace(std::vector<VelocityPoint> points, const VelocitySpaceOptions& opt)
    : opt_(opt), points_(std::move(points)) {
  if (points_.empty()) throw Error("velocity space: the library has no clip");
  if (!(opt_.omegaScale > 0)) throw Error("velocity space: omegaScale must be positive");
  for (const VelocityPoint& p : points_) {
    if (!std::isfinite(p.v) || !std::isfinite(p.omega)) throw Error("velocity space: a clip's (v, omega) is not finite");
    xy_.push_back(scaled(p.v, p.omega));
  }
  // Coincident clips: the first stands for all.
  std::vector<int> unique;
  for (int i = 0; i < size(); ++i) {
    bool dup = false;
    for (int j : unique) dup = dup || (xy_[size_t(i)] - xy_[size_t(j)]).norm() <= opt_.tolerance;
    if (!dup) unique.push_back(i);
  }
  triangulate(unique);
}

void VelocitySpace::triangulate(const std::vector<int>& unique) {
  // Collinear (or fewer than three) points: segments between neighbours along the line.
  auto segments = [&]() {
    if (unique.size() < 2) return;
    const Vec2 a = xy_[size_t(unique[0])];
    int far = unique[1];
    for (int i : unique)
      if ((xy_[size_t(i)] - a).norm() > (xy_[size_t(far)] - a).norm()) far = i;
    const Vec2 d = (xy_[size_t(far)] - a).normalized();
    std::vector<int> order = unique;
    std::sort(order.begin(), order.end(),
              [&](int i, int j) { return (xy_[size_t(i)] - a).dot(d) < (xy_[size_t(j)] - a).dot(d); });
    for (size_t k = 0; k + 1 < order.size(); ++k) hull_.push_back({order[k], order[k + 1]});
  };
  if (unique.size() < 3) return segments();
  const Vec2 a = xy_[size_t(unique[0])];
  int far = unique[1];
  for (int i : unique)
    if ((xy_[size_t(i)] - a).norm() > (xy_[size_t(far)] - a).norm()) far = i;
  const Vec2 d = (xy_[size_t(far)] - a).normalized();
  double offLine = 0;
  for (int i : unique) offLine = std::max(offLine, std::abs(cross(d, xy_[size_t(i)] - a)));
  const double extent = (xy_[size_t(far)] - a).norm();
  if (offLine <= std::max(opt_.tolerance, 1e-9 * extent)) return segments();

  std::vector<Vec2> pts;
  for (int i : unique) pts.push_back(xy_[size_t(i)]);
  for (std::array<int, 3> t : qhullDelaunay(pts)) {
    for (int& k : t) k = unique[size_t(k)];
    // Counter-clockwise, and skip slivers Qhull may keep on the hull of nearly collinear points.
    const Vec2 p0 = xy_[size_t(t[0])], p1 = xy_[size_t(t[1])], p2 = xy_[size_t(t[2])];
    const double area = cross(p1 - p0, p2 - p0);
    if (std::abs(area) <= 1e-12 * extent * extent) continue;
    if (area < 0) std::swap(t[1], t[2]);
    Eigen::Matrix3d M;
    for (int c = 0; c < 3; ++c) M.col(c) << xy_[size_t(t[size_t(c)])], 1.0;
    triangles_.push_back(t);
    inverse_.push_back(M.inverse());
  }
  if (triangles_.empty()) return segments();
  // Hull edges: those of exactly one triangle.
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : triangles_)
    for (int e = 0; e < 3; ++e) {
      const int i = t[size_t(e)], j = t[size_t((e + 1) % 3)];
      ++count[{std::min(i, j), std::max(i, j)}];
    }
  for (const auto& t : triangles_)
    for (int e = 0; e < 3; ++e) {
      const int i = t[size_t(e)], j = t[size_t((e + 1) % 3)];
      if (count[{std::min(i, j), std::max(i, j)}] == 1) hull_.push_back({i, j});
    }
}

BlendWeights VelocitySpace::nearestOnEdges(const Vec2& q) const {
  BlendWeights b;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& e : hull_) {
    const Vec2 a = xy_[size_t(e[0])], c = xy_[size_t(e[1])];
    const Vec2 ac = c - a;
    const double len2 = ac.squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - a).dot(ac) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + t * ac - q).norm();
    if (d < best) {
      best = d;
      b.count = 2;
      b.clip = {e[0], e[1], -1};
      b.weight = {1 - t, t, 0};
    }
  }
  b.distance = best;
  return b;
}

BlendWeights VelocitySpace::locate(double v, double omega) const {
  const Vec2 q = scaled(v, omega);
  const Eigen::Vector3d rhs(q.x(), q.y(), 1.0);
  BlendWeights b;
  for (size_t k = 0; k < triangles_.size(); ++k) {
    const Eigen::Vector3d w = inverse_[k] * rhs;
    if (w.minCoeff() >= -1e-12) {
      const Eigen::Vector3d c = w.cwiseMax(0.0) / w.cwiseMax(0.0).sum();
      b.count = 3;
      b.clip = triangles_[k];
      b.weight = {c[0], c[1], c[2]};
      b.used = {v, omega};
      return b;
    }
  }
  if (hull_.empty()) {  // one clip
    b.count = 1;
    b.clip = {0, -1, -1};
    b.weight = {1, 0, 0};
    b.distance = (xy_[0] - q).norm();
  } else {
    b = nearestOnEdges(q);
  }
  Vec2 used = Vec2::Zero();
  for (int i = 0; i < b.count; ++i) used += b.weight[size_t(i)] * xy_[size_t(b.clip[size_t(i)])];
  b.used = {used.x(), used.y() / opt_.omegaScale};
  b.outside = b.distance > opt_.tolerance;
  if (!b.outside) b.used = {v, omega};
  return b;
}

}  // namespace porter::animation
