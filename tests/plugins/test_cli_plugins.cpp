// The real `porter` binary with plugins: listing them, planning with an OMPL planner, importing an OMPL.app
// problem; broken plugins on the path are reported and never stop a command.
#include <gtest/gtest.h>

#include <cstdlib>
#include <array>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

using Vec3d = std::array<double, 3>;

/// Sets PORTER_PLUGIN_PATH for the commands run in this scope.
struct PluginPath {
  explicit PluginPath(const std::string& p) { ::setenv("PORTER_PLUGIN_PATH", p.c_str(), 1); }
  ~PluginPath() { ::unsetenv("PORTER_PLUGIN_PATH"); }
};

}  // namespace

TEST(CliPlugins, ListsThePluginsAndWhatTheyRegistered) {
  const CliResult r = runPorter("plugins --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  bool urdf = false;
  for (const auto& p : j["plugins"]) {
    EXPECT_TRUE(p["loaded"].get<bool>()) << p.dump();
    if (p["name"] == "urdf_character") urdf = p["character_loaders"] == nlohmann::json::array({".urdf"});
#if PORTER_HAVE_OMPL
    if (p["name"] == "ompl_planners") {
      EXPECT_EQ(p["planners"].size(), 7u);
    }
#endif
  }
  EXPECT_TRUE(urdf) << r.out;
  const auto& names = j["planners"];
  EXPECT_NE(std::find(names.begin(), names.end(), "visprm"), names.end());
#if PORTER_HAVE_OMPL
  EXPECT_NE(std::find(names.begin(), names.end(), "ompl:SPARS"), names.end());
#endif
  EXPECT_EQ(j["steering_methods"], nlohmann::json::array({"bezier", "reeds_shepp", "straight_line"}));
}

TEST(CliPlugins, ListsAPluginsSteeringMethods) {
  const PluginPath env(PORTER_TEST_STEERING_DIR);
  const CliResult r = runPorter("plugins");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("test_steering  loaded"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  steering methods: test:manhattan"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("steering methods: bezier reeds_shepp straight_line test:manhattan"), std::string::npos)
      << r.out;
}

TEST(CliPlugins, BrokenPluginsAreReportedAndNeverFatal) {
  const PluginPath env(PORTER_TEST_PLUGIN_DIR);
  const CliResult r = runPorter("plugins");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrong_version  SKIPPED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("API version"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("refuses to start"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not a Porter plugin"), std::string::npos) << r.out;
  // Other commands run as usual next to them.
  EXPECT_EQ(runPorter("info " + std::string(PORTER_DATA_DIR) + "/scenes/office.json").status, 0);
}

#if PORTER_HAVE_OMPL
TEST(CliPlugins, PlanWithAnOmplPlanner) {
  const std::string out = freshDir("plugins_plan_ompl");
  const CliResult r = runPorter("plan " + std::string(PORTER_DATA_DIR) + "/scenes/office.json --stage plan --seed 3 "
                                "--planner ompl:RRTConnect --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rep = nlohmann::json::parse(readFile(out + "/report.json"));
  EXPECT_TRUE(rep["success"].get<bool>());
  EXPECT_EQ(rep["planner"], "ompl:RRTConnect");
  EXPECT_GT(rep["collision_checks"].get<long>(), 0);
}
#endif

TEST(CliPlugins, ImportOmplWritesAScenePorterPlans) {
  const std::string d = freshDir("plugins_import");
  std::ofstream(d + "/box.stl") << "solid b\n"
                                   "facet normal 0 0 1\nouter loop\nvertex -0.1 -0.1 0\nvertex 0.1 -0.1 0\nvertex 0.1 0.1 0\n"
                                   "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex -0.1 -0.1 0\nvertex 0.1 0.1 0\n"
                                   "vertex -0.1 0.1 0\nendloop\nendfacet\nendsolid b\n";
  // An SE(2) world: a pen of four walls and a pillar between start and goal (the robot is a flat square at z 0).
  auto boxes = [](std::ostream& o, const std::vector<std::pair<Vec3d, Vec3d>>& bs) {
    o << "solid w\n";
    for (const auto& [lo, hi] : bs) {
      const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
      for (const auto& t : f) {
        o << "facet normal 0 0 0\nouter loop\n";
        for (int k : t)
          o << "vertex " << ((k & 1) ? hi[0] : lo[0]) << " " << ((k & 2) ? hi[1] : lo[1]) << " "
            << ((k & 4) ? hi[2] : lo[2]) << "\n";
        o << "endloop\nendfacet\n";
      }
    }
    o << "endsolid w\n";
  };
  std::ofstream world(d + "/pen.stl");
  boxes(world, {{{-3, -3, -1}, {3, -2.9, 1}}, {{-3, 2.9, -1}, {3, 3, 1}}, {{-3, -3, -1}, {-2.9, 3, 1}},
                {{2.9, -3, -1}, {3, 3, 1}}, {{-0.2, -0.2, -1}, {0.2, 0.2, 1}}});
  world.close();
  std::ofstream(d + "/p.cfg") << "[problem]\nworld = pen.stl\nrobot = box.stl\nstart.x = -1\nstart.y = 0\n"
                                 "start.theta = 0\ngoal.x = 1\ngoal.y = 0\ngoal.theta = 1.2\n";
  const CliResult r = runPorter("import-ompl " + d + "/p.cfg --out " + d + "/scene/p.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("SE(2)"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;  // the free height of an SE(2) problem
  const CliResult info = runPorter("info " + d + "/scene/p.json --json");
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["characters"].size(), 0u);
  const CliResult plan = runPorter("plan " + d + "/scene/p.json --stage plan --planner rrtconnect --out " + d + "/o");
  EXPECT_EQ(plan.status, 0) << plan.err;
  // Broken problems: a clear message and a non-zero status.
  std::ofstream(d + "/bad.cfg") << "[problem]\nworld = pen.stl\nrobot = box.stl\nstart.x = one\n";
  const CliResult bad = runPorter("import-ompl " + d + "/bad.cfg --out " + d + "/bad.json");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("bad.cfg: line 4"), std::string::npos) << bad.err;
  EXPECT_NE(runPorter("import-ompl " + d + "/p.cfg").status, 0);  // no --out
}
