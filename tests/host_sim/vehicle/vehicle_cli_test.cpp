// `cpt-sim vehicle-check` as a user meets it: the figures of the current parameters, as a
// table or JSON; a bad parameter gives a message naming it, status 2 and an empty stdout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

using cpt::test::run_cpt_sim;

TEST(VehicleCheckCli, ReportsTheDefaultsAsJson) {
  const auto r = run_cpt_sim({"vehicle-check", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["params"]["cruise_speed_mps"], 2.0);
  EXPECT_NEAR(j["turn"]["port"]["radius_m"].get<double>(), 10.0, 1.0);
  EXPECT_NEAR(j["turn"]["starboard"]["radius_m"].get<double>(), 10.0, 1.0);
  EXPECT_NEAR(j["top_speed_mps"].get<double>(), 2.5, 0.0125);
  EXPECT_LE(j["steps"]["heading_90deg"]["overshoot_pct"].get<double>(), 2.0);
  EXPECT_LE(j["steps"]["speed_rest_to_cruise"]["overshoot_pct"].get<double>(), 5.0);
  EXPECT_GT(j["derived"]["max_rudder_deg"].get<double>(), 0.0);
}

TEST(VehicleCheckCli, ShowsTheEffectOfAChangedParameter) {
  const auto r = run_cpt_sim({"vehicle-check", "--json", "--set", "min_turn_radius_m=7",
                              "--set", "max_speed_mps=2.2"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["turn"]["port"]["radius_m"].get<double>(), 7.0, 0.7);
  EXPECT_NEAR(j["top_speed_mps"].get<double>(), 2.2, 0.011);
}

// A step of nothing (top speed = cruise speed) has no figures to give: it is skipped and
// said so. A depth below 10 m is the deepest the autopilot holds: that step is measured.
TEST(VehicleCheckCli, SkipsAnEmptyStepAndMeasuresTheDepthStepItCanFly) {
  const auto r = run_cpt_sim({"vehicle-check", "--json", "--set", "max_speed_mps=2", "--set",
                              "max_depth_m=5"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["steps"].contains("speed_cruise_to_max")) << j["steps"].dump();
  ASSERT_EQ(j["steps_skipped"].size(), 1u);
  EXPECT_NE(j["steps_skipped"][0].get<std::string>().find("speed_cruise_to_max"),
            std::string::npos);
  ASSERT_TRUE(j["steps"].contains("depth_0_to_5m")) << j["steps"].dump();
  EXPECT_EQ(j["steps"]["depth_0_to_5m"]["target"], 5.0) << j["steps"]["depth_0_to_5m"].dump();
  EXPECT_TRUE(j["steps"]["depth_0_to_5m"]["rise_time_s"].is_number());
  const auto table = run_cpt_sim({"vehicle-check", "--set", "max_speed_mps=2"});
  EXPECT_NE(table.out.find("skipped: speed_cruise_to_max"), std::string::npos) << table.out;
}

TEST(VehicleCheckCli, PrintsATable) {
  const auto r = run_cpt_sim({"vehicle-check"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("turning radius"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("top speed"), std::string::npos);
  EXPECT_NE(r.out.find("heading_90deg"), std::string::npos);
}

TEST(VehicleCheckCli, RejectsBadParametersWithStatus2) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"vehicle-check", "--set", "mass_kg=-3"},
        std::vector<std::string>{"vehicle-check", "--set", "no_such=1"},
        std::vector<std::string>{"vehicle-check", "--set", "mass_kg=heavy"},
        std::vector<std::string>{"vehicle-check", "--set", "mass_kg"}}) {
    const auto r = run_cpt_sim(args);
    EXPECT_EQ(r.status, 2) << args.back();
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(r.err.empty());
  }
  const auto r = run_cpt_sim({"vehicle-check", "--set", "mass_kg=-3"});
  EXPECT_NE(r.err.find("mass_kg"), std::string::npos) << r.err;
}

// A value is a number as a params file writes one, all of it; and a name given twice is
// refused, as a scenario file refuses a key given twice, rather than the last one winning.
TEST(VehicleCheckCli, AValueMustBeAPlainNumberAndANameIsGivenOnce) {
  for (const std::string value : {" 30", "0x1e", "+30", "30 ", "inf", "1e400"}) {
    const auto r = run_cpt_sim({"vehicle-check", "--set", "mass_kg=" + value});
    EXPECT_EQ(r.status, 2) << value;
    EXPECT_EQ(r.err, "cpt-sim: error: --set mass_kg: '" + value +
                         "' is not a plain finite number (as a params file writes one)\n")
        << value;
  }
  const auto twice =
      run_cpt_sim({"vehicle-check", "--set", "mass_kg=30", "--set", "mass_kg=31"});
  EXPECT_EQ(twice.status, 2);
  EXPECT_EQ(twice.err, "cpt-sim: error: --set mass_kg: given twice\n");
}

}  // namespace
