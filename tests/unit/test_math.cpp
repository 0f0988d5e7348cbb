#include <gtest/gtest.h>

#include "core/math.hpp"

using namespace porter;

TEST(Math, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(0.3), 0.3, 1e-12);
}

TEST(Math, RpyRoundTrip) {
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const Vec3 rpy(rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3));
    const Vec3 back = matrixToRpy(rpyToMatrix(rpy[0], rpy[1], rpy[2]));
    EXPECT_TRUE(rpyToMatrix(back[0], back[1], back[2]).isApprox(rpyToMatrix(rpy[0], rpy[1], rpy[2]), 1e-10));
  }
}

TEST(Math, ExpLogSO3) {
  Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    Vec3 w(rng.normal(), rng.normal(), rng.normal());
    if (w.norm() > 3) w *= 3 / w.norm();
    EXPECT_TRUE(logSO3(expSO3(w)).isApprox(w, 1e-9));
  }
}

TEST(Math, RngIsDeterministicPerSeed) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 10; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
  Rng r(7);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0);
    ASSERT_LT(u, 1);
    sum += u;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.02);
}
