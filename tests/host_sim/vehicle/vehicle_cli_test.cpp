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

}  // namespace
