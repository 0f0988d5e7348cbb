#include <gtest/gtest.h>

#include <limits>

#include "core/error.hpp"
#include "core/joint.hpp"
#include "core/model.hpp"

using namespace porter;

namespace {

Joint make(JointType t) {
  Joint j;
  j.type = t;
  j.nq = jointNq(t);
  j.nv = jointNv(t);
  const double inf = std::numeric_limits<double>::infinity();
  j.lower = VecX::Constant(j.nq, -inf);
  j.upper = VecX::Constant(j.nq, inf);
  switch (t) {
    case JointType::FreeFlyer:
      j.lower.head(3) << -2, -3, 0;
      j.upper.head(3) << 2, 3, 1;
      break;
    case JointType::Planar:
      j.lower.head(2) << -5, -5;
      j.upper.head(2) << 5, 5;
      break;
    case JointType::Revolute:
      j.lower << -1;
      j.upper << 2;
      j.axis = Vec3(1, 2, 3).normalized();
      break;
    case JointType::Prismatic:
      j.lower << 0;
      j.upper << 0.5;
      j.axis = Vec3::UnitY();
      break;
    case JointType::Spherical:
      j.lower << -1, -1.2, -0.5;
      j.upper << 1, 1.2, 0.5;
      break;
  }
  return j;
}

const JointType kAll[] = {JointType::FreeFlyer, JointType::Planar, JointType::Revolute, JointType::Prismatic,
                          JointType::Spherical};

}  // namespace

class JointKinds : public ::testing::TestWithParam<JointType> {};

TEST_P(JointKinds, SamplesStayWithinLimits) {
  const Joint j = make(GetParam());
  Rng rng(1);
  for (int i = 0; i < 500; ++i) {
    const VecX q = j.sample(rng);
    ASSERT_EQ(q.size(), j.nq);
    EXPECT_TRUE(j.withinLimits(q));
  }
}

TEST_P(JointKinds, IntegrateDifferenceRoundTrip) {
  const Joint j = make(GetParam());
  Rng rng(2);
  for (int i = 0; i < 200; ++i) {
    const VecX q0 = j.sample(rng), q1 = j.sample(rng);
    const VecX v = j.difference(q0, q1);
    ASSERT_EQ(v.size(), j.nv);
    const VecX back = j.integrate(q0, v);
    EXPECT_TRUE(j.motion(back).isApprox(j.motion(q1), 1e-9));
    EXPECT_NEAR(j.distance(q1, back), 0, 1e-9);
  }
}

TEST_P(JointKinds, InterpolateEndsAndMidpoint) {
  const Joint j = make(GetParam());
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    const VecX q0 = j.sample(rng), q1 = j.sample(rng);
    EXPECT_TRUE(j.motion(j.interpolate(q0, q1, 0)).isApprox(j.motion(q0), 1e-9));
    EXPECT_TRUE(j.motion(j.interpolate(q0, q1, 1)).isApprox(j.motion(q1), 1e-9));
    const VecX mid = j.interpolate(q0, q1, 0.5);
    EXPECT_TRUE(j.withinLimits(mid));
    if (GetParam() != JointType::Spherical) {  // Euler lines are not geodesics; only their ends are exact.
      EXPECT_NEAR(j.distance(q0, mid), j.distance(mid, q1), 1e-7);
      EXPECT_NEAR(j.distance(q0, mid) + j.distance(mid, q1), j.distance(q0, q1), 1e-7);
    }
  }
}

TEST_P(JointKinds, DistanceIsAMetricOnSamples) {
  const Joint j = make(GetParam());
  Rng rng(4);
  for (int i = 0; i < 100; ++i) {
    const VecX a = j.sample(rng), b = j.sample(rng), c = j.sample(rng);
    EXPECT_NEAR(j.distance(a, a), 0, 1e-9);
    EXPECT_NEAR(j.distance(a, b), j.distance(b, a), 1e-9);
    EXPECT_LE(j.distance(a, c), j.distance(a, b) + j.distance(b, c) + 1e-9);
  }
}

TEST_P(JointKinds, ClampBringsIntoLimits) {
  const Joint j = make(GetParam());
  VecX q = j.neutral();
  q.setConstant(100);
  if (GetParam() == JointType::FreeFlyer) q.tail(4) << 0, 0, 0, 1;
  EXPECT_TRUE(j.withinLimits(j.clamp(q)));
  EXPECT_TRUE(j.withinLimits(j.neutral()));
}

INSTANTIATE_TEST_SUITE_P(All, JointKinds, ::testing::ValuesIn(kAll),
                         [](const auto& info) { return std::string(jointTypeName(info.param)); });

TEST(Joint, RevoluteMotionIsRotationAboutAxis) {
  Joint j = make(JointType::Revolute);
  j.axis = Vec3::UnitZ();
  VecX q(1);
  q << kPi / 2;
  EXPECT_TRUE((j.motion(q) * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
}

TEST(Joint, PrismaticMovesAlongAxis) {
  Joint j = make(JointType::Prismatic);
  VecX q(1);
  q << 0.3;
  EXPECT_TRUE(j.motion(q).translation().isApprox(Vec3(0, 0.3, 0)));
}

TEST(Joint, PlanarAngleWrapsTheShortWay) {
  const Joint j = make(JointType::Planar);
  VecX a(3), b(3);
  a << 0, 0, 3.0;
  b << 0, 0, -3.0;
  EXPECT_NEAR(j.distance(a, b), 2 * kPi - 6.0, 1e-12);
  const VecX mid = j.interpolate(a, b, 0.5);
  EXPECT_NEAR(std::abs(mid[2]), kPi, 1e-9);
}

TEST(Joint, SphericalEulerOrder) {
  const Joint j = make(JointType::Spherical);
  VecX q(3);
  q << 0.2, -0.3, 0.4;
  const Mat3 expected = (Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.3, Vec3::UnitY()) *
                         Eigen::AngleAxisd(0.2, Vec3::UnitX())).toRotationMatrix();
  EXPECT_TRUE(j.motion(q).linear().isApprox(expected, 1e-12));
}

TEST(Joint, NamesRoundTripAndUnknownNamesThrow) {
  for (JointType t : kAll) EXPECT_EQ(jointTypeFromName(jointTypeName(t)), t);
  EXPECT_THROW(jointTypeFromName("hinge"), Error);
  EXPECT_EQ(dofGroupFromName("grasp"), DofGroup::Grasp);
  EXPECT_THROW(dofGroupFromName("legs"), Error);
}
