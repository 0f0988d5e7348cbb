#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

struct Expect {
  const char* scene;
  int dofs;
  long polygons;  // Table I of the paper; 0 when it gives none
  int characters;
};

const Expect kScenes[] = {{"office", 7, 148977, 1},
                          {"factory", 12, 159698, 2},
                          {"columns", 10, 44392, 2},
                          {"living_room", 15, 19077, 3},
                          {"workout", 12, 0, 2}};

}  // namespace

TEST(CliInfo, EveryShippedSceneAsTableI) {
  for (const Expect& e : kScenes) {
    const std::string scene = std::string(PORTER_DATA_DIR) + "/scenes/" + e.scene + ".json";
    const CliResult r = runPorter("info " + scene + " --json");
    ASSERT_EQ(r.status, 0) << e.scene << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["reduced_dofs"], e.dofs) << e.scene;
    if (e.polygons) {
      const double p = j["environment"]["polygons"].get<double>();
      EXPECT_NEAR(p / e.polygons, 1.0, 0.05) << e.scene << " " << p;
    }
    EXPECT_GT(j["system"]["polygons"].get<long>(), 0);
    ASSERT_EQ(j["characters"].size(), static_cast<std::size_t>(e.characters));
    for (const auto& c : j["characters"]) {
      const std::string type = c["type"];
      EXPECT_TRUE(type == "mannequin" || type == "robot");
      EXPECT_EQ(c["dofs"].get<int>(), type == "mannequin" ? 53 : 9);
      EXPECT_EQ(c["bodies"].get<int>(), type == "mannequin" ? 20 : 7);
      EXPECT_FALSE(c["name"].get<std::string>().empty());
    }
    // The plain-text form says the same.
    const CliResult t = runPorter("info " + scene);
    EXPECT_EQ(t.status, 0);
    EXPECT_NE(t.out.find("reduced DOFs " + std::to_string(e.dofs)), std::string::npos) << t.out;
  }
}

TEST(CliInfo, MissingOrMalformedSceneIsAClearError) {
  CliResult r = runPorter("info /nonexistent/scene.json");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("/nonexistent/scene.json"), std::string::npos) << r.err;
  const std::string dir = freshDir("badscene");
  std::ofstream(dir + "/bad.json") << "{ \"name\": \"x\", \"environment\": [ }";
  r = runPorter("info " + dir + "/bad.json");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line"), std::string::npos) << r.err;
  r = runPorter("info");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("usage"), std::string::npos);
  r = runPorter("frobnicate");
  EXPECT_EQ(r.status, 2);
}
