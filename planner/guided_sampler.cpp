#include "planner/guided_sampler.hpp"

#include <cmath>

namespace porter::planner {

VecX GuidedSampler::sample(Rng& rng) {
  VecX q;
  if (!guide_.empty() && rng.uniform() < magic::kGuideShare) {
    const VecX& c = guide_[rng.uniformInt(0, static_cast<int>(guide_.size()) - 1)];
    if (coop_.sampleNear(rng, c, magic::kGuideSpread, magic::kGuideYawSpread, q)) return q;
  }
  if (coop_.sample(rng, q)) return q;
  // The guided sampler failed (a very constrained system): hand back a uniform configuration; it will be
  // rejected by isValid and counted as a failed sample.
  const int n = sys_.dimension();
  q = VecX::Zero(n);
  for (int i = 0; i < n; ++i) {
    const double lo = std::isfinite(sys_.lower()[i]) ? sys_.lower()[i] : -kPi;
    const double hi = std::isfinite(sys_.upper()[i]) ? sys_.upper()[i] : kPi;
    q[i] = rng.uniform(lo, hi);
  }
  return q;
}

}  // namespace porter::planner
