#include "plugins/ompl_planners/ompl_space.hpp"

#include <algorithm>
#include <cmath>

namespace porter::plugins::ompl_planners {

namespace {

/// Draws from the Space's own (guided) sampler; "near" samples are pulled along the local path towards near.
class Sampler final : public ob::StateSampler {
public:
  explicit Sampler(const SpaceAdapter* s) : ob::StateSampler(s), s_(*s) {}
  void sampleUniform(ob::State* state) override {
    s_.countSample();
    if (const VecX* q = s_.nextFirstSample()) s_.fromVec(*q, state);
    else s_.fromVec(s_.space().sample(s_.rng()), state);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    s_.countSample();
    const VecX c = s_.toVec(near);
    const VecX q = s_.space().sample(s_.rng());
    const double d = s_.space().distance(c, q);
    s_.fromVec(d <= distance || d <= 0 ? q : s_.space().steer(c, q)->eval(distance / d), state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    sampleUniformNear(state, mean, std::abs(s_.rng().normal() * stdDev));
  }

private:
  const SpaceAdapter& s_;
};

/// The first (up to) two coordinates: the object's x and y in the reduced system, the grid KPIECE explores.
class Projection final : public ob::ProjectionEvaluator {
public:
  Projection(const SpaceAdapter* s, const VecX& lo, const VecX& hi)
      : ob::ProjectionEvaluator(s), dims_(std::min(2, s->space().dimension())), lo_(lo), hi_(hi) {}
  unsigned int getDimension() const override { return dims_; }
  void defaultCellSizes() override {
    cellSizes_.resize(dims_);
    for (int i = 0; i < dims_; ++i) cellSizes_[i] = std::max(1e-3, (hi_[i] - lo_[i]) / magic::kCellsPerExtent);
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> out) const override {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < dims_; ++i) out[i] = v[i];
  }

private:
  int dims_;
  VecX lo_, hi_;
};

class Validity final : public ob::StateValidityChecker {
public:
  Validity(const ob::SpaceInformationPtr& si, const SpaceAdapter& s) : ob::StateValidityChecker(si), s_(s) {}
  bool isValid(const ob::State* state) const override { return s_.space().isValid(s_.toVec(state)); }

private:
  const SpaceAdapter& s_;
};

class Motion final : public ob::MotionValidator {
public:
  Motion(const ob::SpaceInformationPtr& si, const SpaceAdapter& s, bool bothWays)
      : ob::MotionValidator(si), s_(s), bothWays_(bothWays) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const VecX qa = s_.toVec(a), qb = s_.toVec(b);
    return s_.space().checkMotion(qa, qb) && (!bothWays_ || s_.space().checkMotion(qb, qa));
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& lastValid) const override {
    const VecX qa = s_.toVec(a), qb = s_.toVec(b);
    const planner::LocalPathPtr ab = s_.space().steer(qa, qb);
    if (s_.space().checkMotion(*ab) && (!bothWays_ || s_.space().checkMotion(qb, qa))) return true;
    // The Space only answers for whole local paths: the last valid point is found on the same path, checking
    // the path up to each step.
    double last = 0;
    for (int k = 1; k < magic::kLastValidSteps; ++k) {
      const double t = static_cast<double>(k) / magic::kLastValidSteps;
      const VecX q = ab->eval(t);
      if (!s_.space().isValid(q) || !s_.space().checkMotion(qa, q)) break;
      last = t;
    }
    if (lastValid.first) s_.fromVec(ab->eval(last), lastValid.first);
    lastValid.second = last;
    return false;
  }

private:
  const SpaceAdapter& s_;
  bool bothWays_;
};

}  // namespace

SpaceAdapter::SpaceAdapter(planner::Space& space, Rng& rng)
    : ob::RealVectorStateSpace(space.dimension()), space_(space), rng_(rng) {
  setName("porter");
  // Size the space from its own sampler, on a stream of its own so the planner's samples stay those of its seed.
  Rng sizing = rng.split();
  const int n = space.dimension();
  std::vector<VecX> qs;
  for (int i = 0; i < magic::kSizingSamples; ++i) qs.push_back(space.sample(sizing));
  lowSample_ = qs[0];
  highSample_ = qs[0];
  extent_ = 0;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    lowSample_ = lowSample_.cwiseMin(qs[i]);
    highSample_ = highSample_.cwiseMax(qs[i]);
    for (std::size_t j = 0; j < i; ++j) extent_ = std::max(extent_, space.distance(qs[i], qs[j]));
  }
  if (!(extent_ > 0) || !std::isfinite(extent_)) extent_ = 1;
  ob::RealVectorBounds b(n);
  for (int i = 0; i < n; ++i) {
    b.setLow(i, lowSample_[i] - 1);
    b.setHigh(i, highSample_[i] + 1);
  }
  setBounds(b);
}

VecX SpaceAdapter::toVec(const ob::State* s) const {
  const double* v = s->as<StateType>()->values;
  return Eigen::Map<const VecX>(v, dimension_);
}

void SpaceAdapter::fromVec(const VecX& q, ob::State* s) const {
  Eigen::Map<VecX>(s->as<StateType>()->values, dimension_) = q;
}

double SpaceAdapter::distance(const ob::State* a, const ob::State* b) const { return space_.distance(toVec(a), toVec(b)); }

void SpaceAdapter::interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const {
  fromVec(space_.steer(toVec(from), toVec(to))->eval(t), state);
}

ob::StateSamplerPtr SpaceAdapter::allocDefaultStateSampler() const { return std::make_shared<Sampler>(this); }

void SpaceAdapter::registerProjections() {
  registerDefaultProjection(std::make_shared<Projection>(this, lowSample_, highSample_));
}

ob::SpaceInformationPtr makeSpaceInformation(planner::Space& space, Rng& rng, bool bothWays) {
  auto adapter = std::make_shared<SpaceAdapter>(space, rng);
  auto si = std::make_shared<ob::SpaceInformation>(adapter);
  si->setStateValidityChecker(std::make_shared<Validity>(si, *adapter));
  si->setMotionValidator(std::make_shared<Motion>(si, *adapter, bothWays && !space.symmetric()));
  si->setup();
  return si;
}

}  // namespace porter::plugins::ompl_planners
