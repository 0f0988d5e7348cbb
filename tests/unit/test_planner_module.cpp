#include <gtest/gtest.h>
#include <string>
namespace porter::planner { const char* moduleName(); }
TEST(PlannerModule, Links) { EXPECT_EQ(std::string(porter::planner::moduleName()), "planner"); }
