// Budgets and progress on the command line: --time-limit and a scene's time_limit, progress on stderr, --help.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

std::string heldOut(const std::string& name) { return std::string(PORTER_DATA_DIR) + "/heldout/" + name + ".json"; }

/// The shelf aisle with a shelf across the aisle: start and goal are valid, but no way joins them.
std::string blockedAisle(const std::string& dir, const nlohmann::json& extraParameters = nlohmann::json::object()) {
  nlohmann::json s = nlohmann::json::parse(readFile(heldOut("shelf_aisle")));
  s["name"] = "blocked_aisle";
  s["environment"].push_back({{"name", "blocking_shelf"},
                              {"shapes", {{{"type", "box"}, {"half_extents", {0.3, 1.4, 1.0}}, {"xyz", {6.0, 0.0, 1.0}}}}}});
  for (const auto& [k, v] : extraParameters.items()) s["parameters"][k] = v;
  const std::string file = dir + "/blocked_aisle.json";
  std::ofstream(file) << s.dump(1);
  return file;
}

}  // namespace

TEST(CliBudget, HelpForEveryCommandExitsZero) {
  const CliResult top = runPorter("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("usage: porter"), std::string::npos) << top.out;
  for (const char* cmd : {"plan", "bench", "verify", "info", "plugins", "import-ompl"}) {
    const CliResult r = runPorter(std::string(cmd) + " --help");
    EXPECT_EQ(r.status, 0) << cmd << ": " << r.err;
    EXPECT_NE(r.out.find(std::string("usage: porter ") + cmd), std::string::npos) << cmd << ": " << r.out;
  }
  EXPECT_NE(runPorter("plan --help").out.find("--time-limit"), std::string::npos);
}

TEST(CliBudget, BadTimeLimitsAreRefusedClearly) {
  const std::string scene = std::string(PORTER_DATA_DIR) + "/scenes/office.json";
  for (const char* bad : {"0", "-2", "abc", "1e999"}) {
    const CliResult r = runPorter("plan " + scene + " --time-limit " + bad + " --out /tmp/porter_it_badlimit");
    EXPECT_EQ(r.status, 1) << bad;
    EXPECT_NE(r.err.find("--time-limit"), std::string::npos) << r.err;
  }
  EXPECT_EQ(runPorter("bench office --runs 1 --time-limit 0").status, 1);
  const std::string dir = freshDir("bad_scene_limit");
  const CliResult r = runPorter("plan " + blockedAisle(dir, {{"time_limit", -1}}) + " --out " + dir + "/out");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/parameters/time_limit"), std::string::npos) << r.err;
}

TEST(CliBudget, TimeLimitEndsAnUnsolvableSceneWithWhatWasTriedAndProgress) {
  const std::string dir = freshDir("budget_blocked");
  const std::string scene = blockedAisle(dir);
  const CliResult r = runPorter("plan " + scene + " --stage plan --time-limit 2.5 --out " + dir + "/out");
  EXPECT_EQ(r.status, 4) << r.err;
  const auto rep = nlohmann::json::parse(readFile(dir + "/out/report.json"));
  EXPECT_FALSE(rep["success"].get<bool>());
  EXPECT_DOUBLE_EQ(rep["time_limit_s"].get<double>(), 2.5);
  const std::string reason = rep["reason"];
  EXPECT_NE(reason.find("time limit (2.5 s)"), std::string::npos) << reason;
  EXPECT_NE(reason.find("components"), std::string::npos) << reason;
  EXPECT_NE(reason.find("lattice expansions"), std::string::npos) << reason;
  EXPECT_EQ(rep["failure"]["kind"], "timed_out") << rep["failure"].dump();
  // Stage I stopped at the limit, not minutes later (loose: the last local path under way finishes first).
  const double stageOne = rep["stages"]["learn"]["seconds"].get<double>() + rep["stages"]["path"]["seconds"].get<double>();
  EXPECT_LT(stageOne, 2.5 + 2.0);
  // Progress lines, about one a second: elapsed time, nodes, components, checks.
  EXPECT_NE(r.err.find("s of 2 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("components"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("checks"), std::string::npos) << r.err;
  // --quiet keeps stderr to the failure itself.
  const CliResult q = runPorter("plan " + scene + " --stage plan --time-limit 1.5 --quiet --out " + dir + "/quiet");
  EXPECT_EQ(q.status, 4);
  EXPECT_EQ(q.err.find("checks,"), std::string::npos) << q.err;
}

TEST(CliBudget, SceneTimeLimitIsTheDefault) {
  const std::string dir = freshDir("budget_scene");
  const CliResult r =
      runPorter("plan " + blockedAisle(dir, {{"time_limit", 1.5}}) + " --stage plan --quiet --out " + dir + "/out");
  EXPECT_EQ(r.status, 4) << r.err;
  const auto rep = nlohmann::json::parse(readFile(dir + "/out/report.json"));
  EXPECT_DOUBLE_EQ(rep["time_limit_s"].get<double>(), 1.5);
  EXPECT_NE(rep["reason"].get<std::string>().find("time limit (1.5 s)"), std::string::npos) << rep["reason"];
}

TEST(CliBudget, EveryPlannerHonoursTheTimeLimit) {
  // Porter's own planners and an OMPL one (when the plugin is built) on the blocked aisle: each gives up at the
  // limit with a reason, none crashes (RRT-Connect once read a node its own tree had moved).
  const std::string dir = freshDir("budget_planners");
  const std::string scene = blockedAisle(dir);
  const bool ompl = runPorter("plugins").out.find("ompl:RRTConnect") != std::string::npos;
  for (const std::string planner : {"visprm", "prm", "rrtconnect", "ompl:RRTConnect"}) {
    if (planner.rfind("ompl:", 0) == 0 && !ompl) continue;
    const CliResult r = runPorter("plan " + scene + " --stage plan --planner " + planner +
                                  " --time-limit 1.5 --quiet --out " + dir + "/" + planner);
    EXPECT_EQ(r.status, 4) << planner << ": " << r.err;
    const auto rep = nlohmann::json::parse(readFile(dir + "/" + planner + "/report.json"));
    EXPECT_EQ(rep["failure"]["kind"], "timed_out") << planner << ": " << rep["failure"].dump();
    const double stageOne = rep["stages"]["learn"]["seconds"].get<double>() + rep["stages"]["path"]["seconds"].get<double>();
    EXPECT_LT(stageOne, 1.5 + 2.0) << planner;
  }
}
