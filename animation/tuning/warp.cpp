#include "animation/tuning/warp.hpp"

#include <algorithm>
#include <cmath>

namespace porter::animation::tuning {

double minFeasibleAlpha(const WarpProblem& p, int k, double from) {
  from = std::clamp(from, 0.0, 1.0);
  const double step = 1.0 / magic::kAlphaSteps;
  double prev = from, a = from;
  // alpha = 0 is the original frame, known to collide inside the block; outside it may be free.
  bool found = from > 0 ? p.feasible(k, from) : false;
  if (found) return from;
  while (!found && a < 1.0) {
    prev = a;
    a = std::min(1.0, a + step);
    found = p.feasible(k, a);
  }
  if (!found) return -1;
  return refineAlpha(p, k, prev, a);
}

double refineAlpha(const WarpProblem& p, int k, double prev, double a) {
  // The contact lies between prev (colliding) and a (free): bisect towards it.
  double lo = prev, hi = a;
  for (int i = 0; i < magic::kAlphaBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid > 0 && p.feasible(k, mid)) hi = mid;
    else lo = mid;
  }
  const double withMargin = std::min(1.0, hi + magic::kAlphaMargin);
  if (withMargin > hi && p.feasible(k, withMargin)) return withMargin;
  return hi;
}

double minFeasibleAlphaNear(const WarpProblem& p, int k, double hint) {
  const int n = magic::kAlphaSteps;
  const double step = 1.0 / n;  // i * step are the very grid points minFeasibleAlpha steps through
  const int g = std::clamp(static_cast<int>(std::ceil(hint * n)), 1, n);
  if (p.feasible(k, g * step)) {
    int i = g;  // down to the first free grid point of the run that holds g
    while (i > 1 && p.feasible(k, (i - 1) * step)) --i;
    return refineAlpha(p, k, (i - 1) * step, i * step);
  }
  for (int i = g + 1; i <= n; ++i)
    if (p.feasible(k, i * step)) return refineAlpha(p, k, (i - 1) * step, i * step);
  // Nothing free above the hint: what lies below it, as minFeasibleAlpha would look.
  for (int i = 1; i < g; ++i)
    if (p.feasible(k, i * step)) return refineAlpha(p, k, (i - 1) * step, i * step);
  return -1;
}

std::vector<double> spreadProfile(const std::vector<double>& req, const std::function<double(int)>& slope) {
  std::vector<double> a = req;
  const int n = static_cast<int>(a.size());
  for (int k = 1; k < n; ++k) a[k] = std::max(a[k], a[k - 1] - slope(k - 1));
  for (int k = n - 2; k >= 0; --k) a[k] = std::max(a[k], a[k + 1] - slope(k));
  return a;
}

void rememberFailure(WarpProblem& p, const WarpResult& w) {
  if (w.ok || w.badFrame < 0) return;
  std::vector<int>& h = p.hardFrames;
  h.erase(std::remove(h.begin(), h.end(), w.badFrame), h.end());
  h.insert(h.begin(), w.badFrame);
  if (h.size() > std::size_t(magic::kHardFramesKept)) h.resize(magic::kHardFramesKept);
}

namespace {

// Frames lo..hi, p.hardFrames among them first.
std::vector<int> examinationOrder(const WarpProblem& p, int lo, int hi) {
  std::vector<int> order;
  order.reserve(std::max(0, hi - lo + 1));
  for (int k : p.hardFrames)
    if (k >= lo && k <= hi && std::find(order.begin(), order.end(), k) == order.end()) order.push_back(k);
  const std::size_t hard = order.size();
  for (int k = lo; k <= hi; ++k)
    if (std::find(order.begin(), order.begin() + hard, k) == order.begin() + hard) order.push_back(k);
  return order;
}

}  // namespace

WarpResult solveWarp(const WarpProblem& p) {
  WarpResult r;
  const int n = p.numFrames;
  const std::vector<int> block = examinationOrder(p, p.first, p.last), all = examinationOrder(p, 0, n - 1);
  std::vector<double> req(n, 0.0);
  std::vector<double> checked(n, -1.0);  // the alpha each frame was last found acceptable at
  r.unsolved.assign(n, false);
  const int maxUnsolved = static_cast<int>(p.maxUnsolvedFraction * (p.last - p.first + 1));
  // Slopes are evaluated once: they depend on the frame, not on the profile.
  std::vector<double> slopes(std::max(0, n - 1));
  for (int k = 0; k + 1 < n; ++k) slopes[k] = std::max(1e-6, p.slope(k));
  const auto slope = [&](int k) { return slopes[k]; };
  // The final profile is at least the spread of what is required so far, and costs at least as much: once that
  // reaches what the caller already has, the candidate can only lose.
  const auto dominated = [&](const std::vector<double>& profile) {
    if (!p.cost || !(p.cost(profile, r.numUnsolved) >= p.giveUpAt)) return false;
    r.dominated = true;
    r.badFrame = -1;
    return true;
  };
  // Case 1 of §5.3: the modified block itself (alpha = 1) must be free of collisions on the chain, or the
  // candidate is rejected before any warping; one check per frame.
  int failsAtOne = 0;
  for (std::size_t i = 0; i < block.size() && p.requireFullBlend; ++i)
    if (const int k = block[i]; !p.feasible(k, 1.0) && ++failsAtOne > maxUnsolved) {
      r.badFrame = k;
      return r;
    }
  int examined = 0, previous = -1;
  for (const int k : block) {
    // The frame before's contact, where this one's usually is too (frames examined in order).
    const double hint = previous == k - 1 && previous >= 0 ? req[previous] : 0.0;
    previous = k;
    if (++examined % magic::kDominanceEvery == 0 && p.cost && dominated(spreadProfile(req, slope))) return r;
    // Frames inside the block that are already free (between two contacts) need no blend of their own.
    if (p.feasible(k, 0.0)) {
      checked[k] = 0;
      continue;
    }
    req[k] = hint > 0 ? minFeasibleAlphaNear(p, k, hint) : minFeasibleAlpha(p, k, 0.0);
    if (req[k] < 0) {
      if (r.numUnsolved < maxUnsolved) {
        r.unsolved[k] = true;
        ++r.numUnsolved;
        req[k] = 0;
        continue;
      }
      r.badFrame = k;
      return r;
    }
    checked[k] = req[k];
  }
  if (r.numUnsolved == p.last - p.first + 1) {
    r.badFrame = p.first;
    return r;
  }
  for (int pass = 0; pass < magic::kWarpPasses; ++pass) {
    r.alpha = spreadProfile(req, slope);
    if (dominated(r.alpha)) return r;
    bool raised = false;
    for (const int k : all) {
      const double a = r.alpha[k];
      if (a <= 0 || a == checked[k] || r.unsolved[k]) continue;
      if (p.feasible(k, a) || (p.mayStayColliding && (k < p.first || k > p.last) && p.mayStayColliding(k))) {
        checked[k] = a;
        continue;
      }
      const double up = minFeasibleAlpha(p, k, a);
      if (up < 0) {
        r.badFrame = k;
        return r;
      }
      req[k] = up;
      checked[k] = up;
      raised = true;
    }
    if (raised) continue;
    if ((p.pinStart && r.alpha.front() > 0) || (p.pinEnd && r.alpha.back() > 0)) {
      r.badFrame = p.pinStart && r.alpha.front() > 0 ? 0 : n - 1;
      return r;
    }
    for (int k = 0; k < n; ++k)
      if (r.alpha[k] > 0) {
        if (r.lo < 0) r.lo = k;
        r.hi = k;
      }
    r.ok = true;
    return r;
  }
  r.badFrame = p.first;
  return r;
}

}  // namespace porter::animation::tuning
