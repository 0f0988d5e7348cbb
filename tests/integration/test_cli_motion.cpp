// The motion measures of report.json on shipped scenes: no joint pops (every chain of every character below the
// pop speed, a human joint's), and foot skating per stance with the source clips' figures beside it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "animation/joint_motion.hpp"
#include "cli_runner.hpp"

namespace {

nlohmann::json planReport(const std::string& scene, int seed) {
  const std::string out = freshDir("motion_" + scene);
  const CliResult r = runPorter("plan " + std::string(PORTER_DATA_DIR) + "/scenes/" + scene + ".json --seed " +
                                std::to_string(seed) + " --quiet --out " + out);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(readFile(out + "/report.json"));
}

void expectNoPop(const nlohmann::json& rep) {
  const auto& jm = rep.at("joint_motion");
  EXPECT_EQ(jm.at("pop_speed_rad_s").get<double>(), porter::animation::magic::kPopSpeed);
  int chains = 0;
  for (const auto& [name, character] : jm.at("per_character").items())
    for (const auto& [chain, peak] : character.items()) {
      ++chains;
      EXPECT_LT(peak.at("max_speed").get<double>(), porter::animation::magic::kPopSpeed)
          << name << "/" << chain << "/" << peak.at("joint").get<std::string>() << " at frame "
          << peak.at("frame").get<int>();
      EXPECT_GE(peak.at("frame").get<int>(), 1);
    }
  EXPECT_GE(chains, 3);
}

void expectSkating(const nlohmann::json& rep, int mannequins) {
  const auto& fs = rep.at("foot_skating");
  EXPECT_EQ(fs.at("per_character").size(), size_t(mannequins));
  for (const nlohmann::json* s : {&fs, &fs.at("clips")}) {
    EXPECT_GT(s->at("stances").get<int>(), 4);
    EXPECT_LE(s->at("median_m").get<double>(), s->at("p95_m").get<double>());
    EXPECT_LE(s->at("p95_m").get<double>(), s->at("max_m").get<double>());
    EXPECT_GE(s->at("median_m").get<double>(), 0.0);
  }
  int stances = 0;
  for (const auto& [name, c] : fs.at("per_character").items()) stances += c.at("stances").get<int>();
  EXPECT_EQ(stances, fs.at("stances").get<int>());
}

}  // namespace

TEST(CliMotion, OfficeHasNoPopAndReportsSkating) {
  const nlohmann::json rep = planReport("office", 1);
  expectNoPop(rep);
  expectSkating(rep, 1);
}

TEST(CliMotion, ColumnsHasNoPopAndReportsSkating) {
  const nlohmann::json rep = planReport("columns", 1);
  expectNoPop(rep);
  expectSkating(rep, 2);
}
