// `cpt-sim run` as a user meets it.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

using cpt::test::run_cpt_sim;
using cpt::test::write_temp_file;

TEST(RunCli, JsonHasEveryDocumentedKey) {
  const auto r = run_cpt_sim({"run", "--seed", "2", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"outcome", "source", "declared_by", "error_m", "identification_time_s",
                          "lcdps", "distance_m", "home_reached", "mission_time_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const std::string outcome = j["outcome"];
  EXPECT_TRUE(outcome == "success" || outcome == "declared_wrong" || outcome == "over_time" ||
              outcome == "aborted");
  EXPECT_EQ(j["source"].is_null(), j["error_m"].is_null());
  EXPECT_EQ(j["source"].is_null(), j["declared_by"].is_null());
  if (!j["declared_by"].is_null()) {
    const std::string by = j["declared_by"];
    EXPECT_TRUE(by == "siz_f" || by == "near_source" || by == "deadline") << by;
  }
}

TEST(RunCli, WritesTheFigureAndTheTrace) {
  const std::string svg = write_temp_file("mission.svg", "");
  const std::string csv = write_temp_file("mission.csv", "");
  const auto r = run_cpt_sim({"run", "--seed", "1", "--svg", svg, "--csv", csv});
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream s(svg), c(csv);
  std::string first;
  std::getline(s, first);
  EXPECT_EQ(first.rfind("<svg", 0), 0u);
  std::getline(c, first);
  EXPECT_EQ(first.rfind("time_s,x_m,y_m", 0), 0u);
  EXPECT_NE(r.out.find("outcome:"), std::string::npos);
}

TEST(RunCli, ABadScenarioIsAnErrorNamingTheKey) {
  const std::string file = write_temp_file("bad.json", R"({"firmware": {"siz": {"eps": 1}}})");
  const auto r = run_cpt_sim({"run", "--scenario", file});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("firmware.siz.eps: unknown key"), std::string::npos) << r.err;
  const std::string broken = write_temp_file("broken.json", "{");
  EXPECT_EQ(run_cpt_sim({"run", "--params", broken}).status, 2);
  EXPECT_EQ(run_cpt_sim({"run", "--scenario", "/nonexistent.json"}).status, 2);
}

}  // namespace
