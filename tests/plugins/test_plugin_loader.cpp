// The plugin loader: good plugins register into the host, broken ones are reported and skipped, never fatal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "planner/planner.hpp"
#include "planner/steering/steering_registry.hpp"
#include "plugins/host/plugin_api.hpp"
#include "plugins/host/plugin_loader.hpp"

using namespace porter;

namespace {

bool hasPlanner(const std::string& n) {
  const auto names = planner::plannerNames();
  return std::find(names.begin(), names.end(), n) != names.end();
}

std::string fixture(const std::string& name) { return std::string(PORTER_TEST_PLUGIN_DIR) + "/" + name + ".so"; }

}  // namespace

TEST(PluginLoader, AnotherApiVersionIsReportedAndSkipped) {
  const plugins::PluginRecord r = plugins::loadPlugin(fixture("test_wrong_version_plugin"));
  EXPECT_FALSE(r.loaded);
  EXPECT_EQ(r.name, "wrong_version");
  EXPECT_NE(r.error.find("API version " + std::to_string(plugins::kPluginApiVersion - 1)), std::string::npos)
      << r.error;
  EXPECT_TRUE(r.planners.empty());
}

TEST(PluginLoader, FailingInitIsReportedAndLeavesNoRegistration) {
  const plugins::PluginRecord r = plugins::loadPlugin(fixture("test_failing_plugin"));
  EXPECT_FALSE(r.loaded);
  EXPECT_NE(r.error.find("refuses to start"), std::string::npos) << r.error;
  EXPECT_FALSE(hasPlanner("failing:Never"));
  EXPECT_EQ(planner::findSteeringMethod("failing:steer"), nullptr);
  EXPECT_TRUE(r.steeringMethods.empty());
}

TEST(PluginLoader, LibraryWithoutEntryPointsIsNotAPlugin) {
  const plugins::PluginRecord r = plugins::loadPlugin(fixture("test_not_a_plugin"));
  EXPECT_FALSE(r.loaded);
  EXPECT_NE(r.error.find("not a Porter plugin"), std::string::npos) << r.error;
}

TEST(PluginLoader, MissingOrCorruptFileIsReported) {
  EXPECT_NE(plugins::loadPlugin("/nonexistent/dir/x.so").error.find("could not be opened"), std::string::npos);
  const std::string bad = ::testing::TempDir() + "/garbage_plugin.so";
  FILE* f = std::fopen(bad.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("not an ELF file", f);
  std::fclose(f);
  const plugins::PluginRecord r = plugins::loadPlugin(bad);
  EXPECT_FALSE(r.loaded);
  EXPECT_NE(r.error.find("could not be opened"), std::string::npos) << r.error;
}

TEST(PluginLoader, SearchPathStartsWithTheEnvironmentAndHoldsTheBuildDirectory) {
  ::setenv("PORTER_PLUGIN_PATH", (std::string(PORTER_TEST_PLUGIN_DIR) + "::/nonexistent").c_str(), 1);
  const auto dirs = plugins::pluginSearchPath();
  ::unsetenv("PORTER_PLUGIN_PATH");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], PORTER_TEST_PLUGIN_DIR);
  EXPECT_EQ(dirs[1], "/nonexistent");
  EXPECT_NE(std::find(dirs.begin(), dirs.end(), std::string(PORTER_PLUGIN_DIR)), dirs.end());
}

TEST(PluginLoader, LoadsEveryPluginOfThePathAndSkipsTheBrokenOnes) {
  ::setenv("PORTER_PLUGIN_PATH", PORTER_TEST_PLUGIN_DIR, 1);
  const auto& records = plugins::loadPlugins();
  ::unsetenv("PORTER_PLUGIN_PATH");
  int broken = 0;
  for (const auto& r : records) {
    if (r.path.rfind(PORTER_TEST_PLUGIN_DIR, 0) == 0) {
      EXPECT_FALSE(r.loaded) << r.path;
      EXPECT_FALSE(r.error.empty()) << r.path;
      ++broken;
    }
  }
  EXPECT_EQ(broken, 3);
#if PORTER_HAVE_OMPL
  const auto ompl = std::find_if(records.begin(), records.end(), [](const auto& r) { return r.name == "ompl_planners"; });
  ASSERT_NE(ompl, records.end());
  EXPECT_TRUE(ompl->loaded) << ompl->error;
  EXPECT_EQ(ompl->planners.size(), 7u);
  EXPECT_TRUE(hasPlanner("ompl:RRTConnect"));
#endif
}
