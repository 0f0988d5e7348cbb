#include <gtest/gtest.h>
#include <string>
namespace porter::animation { const char* moduleName(); }
TEST(AnimationModule, Links) { EXPECT_EQ(std::string(porter::animation::moduleName()), "animation"); }
