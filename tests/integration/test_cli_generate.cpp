#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

bool houseMeshes() {
  return std::filesystem::is_directory(std::string(PORTER_SHARED_DIR) + "/data/meshes/aws_small_house");
}

}  // namespace

TEST(CliGenerate, WritesTheSameBytesForTheSameSeedAndPrintsTheMargin) {
  const std::string dir = freshDir("generate_same");
  for (const char* family : {"corridor", "aisle", "room", "court"}) {
    if (std::string(family) == "room" && !houseMeshes()) continue;
    SCOPED_TRACE(family);
    const std::string a = dir + "/" + family + "_a.json", b = dir + "/" + family + "_b.json";
    const CliResult r = runPorter(std::string("generate ") + family + " --seed 11 --out " + a);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("smallest margin"), std::string::npos) << r.out;
    ASSERT_EQ(runPorter(std::string("generate ") + family + " --seed 11 --out " + b).status, 0);
    EXPECT_EQ(readFile(a), readFile(b));
    const auto j = nlohmann::json::parse(readFile(a));
    EXPECT_NE(j["description"].get<std::string>().find("smallest margin"), std::string::npos);
    // The scene loads like any other.
    const CliResult info = runPorter("info " + a);
    EXPECT_EQ(info.status, 0) << info.err;
  }
}

TEST(CliGenerate, BadInputIsRefusedClearly) {
  const std::string dir = freshDir("generate_bad");
  const CliResult unknown = runPorter("generate cathedral --seed 1 --out " + dir + "/x.json");
  EXPECT_NE(unknown.status, 0);
  EXPECT_NE(unknown.err.find("unknown scene family 'cathedral'"), std::string::npos) << unknown.err;
  const CliResult noOut = runPorter("generate corridor --seed 1");
  EXPECT_NE(noOut.status, 0);
  EXPECT_NE(noOut.err.find("--out"), std::string::npos) << noOut.err;
  const CliResult noFamily = runPorter("generate --out " + dir + "/x.json");
  EXPECT_NE(noFamily.status, 0);
  EXPECT_NE(noFamily.err.find("FAMILY"), std::string::npos) << noFamily.err;
  const CliResult badSeed = runPorter("generate court --seed x --out " + dir + "/x.json");
  EXPECT_NE(badSeed.status, 0);
  EXPECT_NE(badSeed.err.find("--seed"), std::string::npos) << badSeed.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.json"));

  const CliResult zero = runPorter("bench --family corridor --count 0");
  EXPECT_NE(zero.status, 0);
  EXPECT_NE(zero.err.find("--count must be a positive"), std::string::npos) << zero.err;
  const CliResult negative = runPorter("bench --family corridor --count -3");
  EXPECT_NE(negative.status, 0);
  EXPECT_NE(negative.err.find("--count"), std::string::npos) << negative.err;
  const CliResult family = runPorter("bench --family cathedral --count 2");
  EXPECT_NE(family.status, 0);
  EXPECT_NE(family.err.find("unknown scene family 'cathedral'"), std::string::npos) << family.err;
}

// A generated corridor plans (two mannequins and a plate through a door with 8 cm to spare, three turns).
TEST(CliGenerate, AGeneratedCorridorPlans) {
  const std::string dir = freshDir("generate_plan");
  ASSERT_EQ(runPorter("generate corridor --seed 1 --out " + dir + "/corridor.json").status, 0);
  const CliResult r = runPorter("plan " + dir + "/corridor.json --stage plan --out " + dir + "/out");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rep = nlohmann::json::parse(readFile(dir + "/out/report.json"));
  EXPECT_TRUE(rep["success"].get<bool>());
  EXPECT_GT(rep["frames"].get<int>(), 0);
}
