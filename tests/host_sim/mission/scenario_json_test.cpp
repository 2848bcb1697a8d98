// Scenario files: every key optional, unknown keys / wrong types / out-of-range values are
// errors naming the key, and what is written reads back to the same scenario.
#include "firmware/config/key_units.hpp"
#include "host_sim/mission/scenario_json.hpp"
#include "host_sim/scenario/firmware_params_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace {

using cpt::sim::Scenario;
using cpt::sim::ScenarioError;
using nlohmann::json;

std::string error_of(const json& j) {
  try {
    (void)cpt::sim::scenario_from_json(j);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioJson, AnEmptyObjectIsThePaperScenario) {
  const Scenario s = cpt::sim::scenario_from_json(json::object());
  const Scenario d;
  EXPECT_EQ(s.plume.source_m, d.plume.source_m);
  EXPECT_EQ(s.plume.source_m, (cpt::hal::Vec2{10, 0}));
  EXPECT_EQ(s.firmware.mission.home_m, (cpt::hal::Vec2{110, 40}));
  EXPECT_DOUBLE_EQ(s.world.dt_s, 0.01);
  EXPECT_DOUBLE_EQ(s.firmware.behaviour.t_max_s, 1000.0);
  EXPECT_DOUBLE_EQ(s.plume.release_rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(s.success_radius_m, 5.0);
}

TEST(ScenarioJson, KeysOverrideTheDefaultsInTheirUnits) {
  const Scenario s = cpt::sim::scenario_from_json(json::parse(R"({
      "dt_s": 0.005,
      "plume": {"release_mode": "poisson", "mean_flow_dir_deg": 90},
      "dvl": {"dropout_probability": 0.1},
      "firmware": {"siz": {"eps_f_m": 3.5, "n_min": 4, "n_ini": 7},
                   "behaviour": {"beta_deg": 30},
                   "mission": {"home_m": [105, 45]}}})"));
  EXPECT_DOUBLE_EQ(s.world.dt_s, 0.005);
  EXPECT_EQ(s.plume.release_mode, cpt::sim::ReleaseMode::kPoisson);
  EXPECT_NEAR(s.plume.mean_flow_dir_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.world.dvl.dropout_probability, 0.1);
  EXPECT_DOUBLE_EQ(s.firmware.siz.eps_f_m, 3.5);
  EXPECT_EQ(s.firmware.siz.n_min, 4);
  EXPECT_NEAR(s.firmware.behaviour.beta_rad, 30 * std::numbers::pi / 180, 1e-12);
  // The vehicle starts at the firmware's home.
  EXPECT_EQ(s.world.initial_pose.position_m, (cpt::hal::Vec2{105, 45}));
}

TEST(ScenarioJson, TheSizExtensionsAreKeysOfTheirOwn) {
  const Scenario d;
  ASSERT_TRUE(d.firmware.siz.hold_while_front_advances);  // the paper scenario's choice
  ASSERT_DOUBLE_EQ(d.firmware.siz.endpoint_gap_fraction, 0.35);
  ASSERT_EQ(d.firmware.siz.cross_flow_front_count, 3);
  const Scenario s = cpt::sim::scenario_from_json(json::parse(R"({"firmware": {"siz": {
      "hold_while_front_advances": false, "endpoint_gap_fraction": 0,
      "endpoint_max_shift_m": 3.5, "cross_flow_front_count": 1}}})"));
  EXPECT_EQ(s.firmware.siz.cross_flow_front_count, 1);  // the paper's rule
  EXPECT_FALSE(s.firmware.siz.hold_while_front_advances);
  EXPECT_EQ(s.firmware.siz.endpoint_gap_fraction, 0.0);  // the paper's rule
  EXPECT_DOUBLE_EQ(s.firmware.siz.endpoint_max_shift_m, 3.5);
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"endpoint_gap_fraction": 2.5}}})")),
            "firmware.siz.endpoint_gap_fraction: must be in [0, 2], got 2.5");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"endpoint_max_shift_m": -1}}})")),
            "firmware.siz.endpoint_max_shift_m: must be in [0, 100], got -1");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"hold_while_front_advances": 1}}})")),
            "firmware.siz.hold_while_front_advances: must be true or false");
  EXPECT_NE(error_of(json::parse(R"({"firmware": {"siz": {"cross_flow_front_count": 0}}})"))
                .find("firmware.siz.cross_flow_front_count: must be"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"firmware": {"siz": {"cross_flow_front_count": 129}}})"))
                .find("firmware.siz.cross_flow_front_count: must be"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"firmware": {"siz": {"cross_flow_front_count": 2.5}}})"))
                .find("firmware.siz.cross_flow_front_count: must be"),
            std::string::npos);
}

TEST(ScenarioJson, TheSizPeakAnchorIsTwoKeys) {
  const Scenario d;
  ASSERT_DOUBLE_EQ(d.firmware.siz.anchor_radius_m, 6.0);  // the paper scenario's
  ASSERT_DOUBLE_EQ(d.firmware.siz.anchor_shift_m, 5.0);
  EXPECT_EQ(cpt::app::PayloadParams{}.siz.anchor_radius_m, 0.0);  // the firmware's: off
  const Scenario s = cpt::sim::scenario_from_json(json::parse(
      R"({"firmware": {"siz": {"anchor_radius_m": 0, "anchor_shift_m": 1.5}}})"));
  EXPECT_EQ(s.firmware.siz.anchor_radius_m, 0.0);
  EXPECT_DOUBLE_EQ(s.firmware.siz.anchor_shift_m, 1.5);
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"anchor_radius_m": -1}}})")),
            "firmware.siz.anchor_radius_m: must be in [0, 1000], got -1");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"anchor_shift_m": 101}}})")),
            "firmware.siz.anchor_shift_m: must be in [0, 100], got 101");
}

TEST(ScenarioJson, TheNearSourceRuleIsASectionOfItsOwn) {
  const Scenario d;
  ASSERT_DOUBLE_EQ(d.firmware.near_source.concentration, 3.5e10);  // the paper scenario's
  ASSERT_DOUBLE_EQ(d.firmware.near_source.upflow_shift_m, 2.5);
  ASSERT_EQ(d.firmware.near_source.confirm_samples, 2);
  EXPECT_FALSE(cpt::app::PayloadParams{}.near_source.enabled());  // the firmware's: off
  const Scenario off = cpt::sim::scenario_from_json(
      json::parse(R"({"firmware": {"near_source": {"concentration": 0}}})"));
  EXPECT_FALSE(off.firmware.near_source.enabled());
  const Scenario s = cpt::sim::scenario_from_json(json::parse(
      R"({"firmware": {"near_source": {"concentration": 5e10, "upflow_shift_m": 1.5,
                                       "confirm_samples": 1}}})"));
  EXPECT_DOUBLE_EQ(s.firmware.near_source.concentration, 5e10);
  EXPECT_DOUBLE_EQ(s.firmware.near_source.upflow_shift_m, 1.5);
  EXPECT_EQ(s.firmware.near_source.confirm_samples, 1);
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"near_source": {"confirm_samples": 0}}})")),
            "firmware.near_source.confirm_samples: must be in [1, 20], got 0");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"near_source": {"upflow_shift_m": 101}}})")),
            "firmware.near_source.upflow_shift_m: must be in [0, 100], got 101");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"near_source": {"concentration": -1}}})")),
            "firmware.near_source.concentration: must be in [0, 1e+30], got -1");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"near_source": {"concentration": 5e9}}})")),
            "firmware.near_source.concentration: must be above detector.threshold (or 0: off)");
  // The detector refuses a reading above its full scale: a rule waiting for one never fires.
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"detector": {"full_scale": 1e11},
                                                  "near_source": {"concentration": 1e11}}})")),
            "firmware.near_source.concentration: must be below detector.full_scale (a reading "
            "above it is refused, so the rule could not fire)");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"near_source": {"shift": 1}}})")),
            "firmware.near_source.shift: unknown key");
}

TEST(ScenarioJson, TheDeadlineRuleIsASectionOfItsOwn) {
  const Scenario d;
  ASSERT_DOUBLE_EQ(d.firmware.deadline.lead_s, 10.0);  // the paper scenario's
  ASSERT_DOUBLE_EQ(d.firmware.deadline.min_concentration, 1.5e10);
  EXPECT_FALSE(cpt::app::PayloadParams{}.deadline.enabled());  // the firmware's: off
  const Scenario off =
      cpt::sim::scenario_from_json(json::parse(R"({"firmware": {"deadline": {"lead_s": 0}}})"));
  EXPECT_FALSE(off.firmware.deadline.enabled());
  const Scenario s = cpt::sim::scenario_from_json(json::parse(
      R"({"firmware": {"deadline": {"lead_s": 30, "min_concentration": 2e10}}})"));
  EXPECT_DOUBLE_EQ(s.firmware.deadline.lead_s, 30.0);
  EXPECT_DOUBLE_EQ(s.firmware.deadline.min_concentration, 2e10);
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"deadline": {"lead_s": -1}}})")),
            "firmware.deadline.lead_s: must be in [0, 3600], got -1");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"deadline": {"min_concentration": -1}}})")),
            "firmware.deadline.min_concentration: must be in [0, 1e+30], got -1");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"detector": {"full_scale": 1e10},
                                                  "near_source": {"concentration": 0},
                                                  "deadline": {"min_concentration": 1e10}}})")),
            "firmware.deadline.min_concentration: must be below detector.full_scale when "
            "deadline.lead_s is set (a reading above it is refused, so the rule could not fire)");
  // The lead must leave some of the mission: T_max is 1000 s.
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"deadline": {"lead_s": 1000}}})")),
            "firmware.deadline.lead_s: must be below behaviour.t_max_s");
  EXPECT_EQ(error_of(json::parse(
                R"({"firmware": {"deadline": {"lead_s": 100}, "behaviour": {"t_max_s": 90}}})")),
            "firmware.deadline.lead_s: must be below behaviour.t_max_s");
}

// An angle in a file is degrees, in the fields radians: written and read back, every field
// is the same to the bit (the plain rad * 180 / pi wrote 17.3's radians as 17.299999999999997,
// which read back an ulp away), for the firmware's angles and the scenario's alike.
TEST(ScenarioJson, AnglesWrittenAndReadBackAreTheSameRadians) {
  for (int tenths = 1; tenths <= 900; ++tenths) {  // the cast must exceed beta
    Scenario s;
    s.firmware.behaviour.beta_rad = cpt::config::degrees_to_rad(tenths / 20.0);
    s.firmware.behaviour.cast_rad = cpt::config::degrees_to_rad(tenths / 10.0);
    s.plume.mean_flow_dir_rad = cpt::config::degrees_to_rad(-tenths / 10.0);
    const Scenario back =
        cpt::sim::scenario_from_json(json::parse(cpt::sim::scenario_to_json(s).dump()));
    EXPECT_EQ(back.firmware.behaviour.beta_rad, s.firmware.behaviour.beta_rad) << tenths;
    EXPECT_EQ(back.firmware.behaviour.cast_rad, s.firmware.behaviour.cast_rad) << tenths;
    EXPECT_EQ(back.plume.mean_flow_dir_rad, s.plume.mean_flow_dir_rad) << tenths;
  }
}

TEST(ScenarioJson, UnknownKeysAreErrorsNamingThem) {
  EXPECT_EQ(error_of(json::parse(R"({"dtt_s": 0.01})")), "dtt_s: unknown key");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"epsf": 1}}})")),
            "firmware.siz.epsf: unknown key");
  EXPECT_EQ(error_of(json::parse(R"({"vehicle": {"mass": 1}})")), "vehicle.mass: unknown key");
}

TEST(ScenarioJson, WrongTypesAreErrorsNamingTheKey) {
  EXPECT_EQ(error_of(json::parse(R"({"dt_s": "fast"})")), "dt_s: must be a number");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"n_min": 2.5}}})")),
            "firmware.siz.n_min: must be an integer");
  EXPECT_EQ(error_of(json::parse(R"({"plume": 3})")), "plume: must be a JSON object");
  EXPECT_EQ(error_of(json::parse(R"({"plume": {"source_m": [1]}})")),
            "plume.source_m: must be [x, y]");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"mission": {"auto_start": 1}}})")),
            "firmware.mission.auto_start: must be true or false");
  EXPECT_NE(error_of(json::parse(R"({"plume": {"release_mode": "bursty"}})"))
                .find("plume.release_mode: must be one of"),
            std::string::npos);
}

TEST(ScenarioJson, OutOfRangeValuesAreErrorsNamingTheKey) {
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"eps_f_m": -1}}})")),
            "firmware.siz.eps_f_m: must be in (0, 1000], got -1");
  // Every digit it takes to show the value that broke the bound.
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"eps_f_m": 1000.0001}}})")),
            "firmware.siz.eps_f_m: must be in (0, 1000], got 1000.0001");
  EXPECT_EQ(error_of(json::parse(R"({"dvl": {"dropout_probability": 1.5}})")).substr(0, 24),
            "dvl.dropout_probability:");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"siz": {"n_min": 9, "n_ini": 4}}})")),
            "firmware.siz.n_min: must be <= siz.n_ini");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"cloverleaf": {"leaf_length_m": 5}}})"))
                .substr(0, 20),
            "firmware.cloverleaf:");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"cloverleaf": {"first_leaf": 3}}})")),
            "firmware.cloverleaf.first_leaf: must be < cloverleaf.leaves (the leaves are "
            "counted from 0)");  // the paper scenario's cloverleaf has 3
  // The detector's full scale: the top of the instrument's range, above its threshold.
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"detector": {"full_scale": 2e30}}})")),
            "firmware.detector.full_scale: must be in (0, 1e+30], got 2e+30");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"detector": {"full_scale": 6e9}}})")),
            "firmware.detector.full_scale: must be above detector.threshold");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"detector": {"full_scale": 1e12}}})")), "");
  // The mission's points within 1000 km of the origin on both axes.
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"mission": {"home_m": [5, -2e6]}}})")),
            "firmware.mission.home_m: must be in [-1e+06, 1e+06] on both axes, got [5, -2e+06]");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"mission": {"area_min_m": [-1e6, -1e6]}}})")),
            "");
  // A range only the struct's own validate() knows still names the section and field.
  EXPECT_NE(error_of(json::parse(R"({"vehicle": {"max_speed_mps": -3}})")).find("vehicle"),
            std::string::npos);
  // Keys that only fail together name the key to change (these used to pass loading and
  // fail at mission start, or say only "inconsistent").
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"find_plume": {"edge_margin_m": 60}}})"))
                .substr(0, 34),
            "firmware.find_plume.edge_margin_m:");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"flow": {"min_mean_flow_mps": 9}}})"))
                .substr(0, 29),
            "firmware.flow.min_mean_flow_m");
  EXPECT_EQ(error_of(json::parse(
                R"({"firmware": {"detector": {"threshold": 5e9},
                                 "find_plume": {"trace_threshold": 6e9}}})")),
            "firmware.find_plume.trace_threshold: must be below detector.threshold (or 0: no "
            "focus)");
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"find_plume": {
                                    "go_to_suspected_source": true,
                                    "suspected_source_m": [-1, 0]}}})")),
            "firmware.find_plume.suspected_source_m: must lie in the operation area (when "
            "find_plume.go_to_suspected_source is set)");
  EXPECT_EQ(error_of(json::parse(
                R"({"firmware": {"find_plume": {"suspected_source_m": [-1, 0]}}})")),
            "");  // not flown to: not checked
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"find_plume": {"trace_threshold": 1e9,
                                    "square_to_area": true, "focus_half_width_m": 15,
                                    "focus_widen_m": 5}}})")),
            "");
  // A physics step the integrators cannot take, or one off the firmware's 10 ms grid, is
  // refused up front (0.5 s used to blow the vehicle state up to NaN).
  EXPECT_NE(error_of(json::parse(R"({"dt_s": 0.5})")).find("dt_s"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"dt_s": 0.003})")).find("dt_s"), std::string::npos);
  EXPECT_EQ(error_of(json::parse(R"({"dt_s": 0.0025})")), "");
}

TEST(ScenarioJson, WhatIsWrittenReadsBackTheSame) {
  Scenario s;
  s.firmware.siz.eps_f_m = 2.25;
  s.firmware.behaviour.lambda_s = 6.5;
  s.firmware.detector.full_scale = 1e12;
  s.world.navigation.dropout_probability = 0.01;
  s.plume.tide_rotation_rad_s = 0.001;
  s.source_placement.mode = cpt::sim::SourcePlacement::Mode::kUniform;
  s.source_placement.min_m = {5, -40};
  s.source_placement.tell_firmware = true;
  // A told firmware's point is replaced when read (it is each run's source): the reader's.
  s.firmware.find_plume.suspected_source_m = s.source_placement.any_source(s.plume);
  const json written = json::parse(cpt::sim::scenario_to_json(s).dump());
  const Scenario back = cpt::sim::scenario_from_json(written);
  EXPECT_EQ(cpt::sim::scenario_to_json(back).dump(), cpt::sim::scenario_to_json(s).dump());
  EXPECT_DOUBLE_EQ(back.firmware.siz.eps_f_m, 2.25);
  EXPECT_EQ(back.firmware.detector.full_scale, 1e12);
  EXPECT_EQ(written["firmware"]["detector"]["full_scale"], 1e12);  // every key is written
}

TEST(ScenarioJson, TheSourcePlacementIsASectionOfItsOwn) {
  using Mode = cpt::sim::SourcePlacement::Mode;
  EXPECT_EQ(Scenario{}.source_placement.mode, Mode::kFixed);
  const Scenario s = cpt::sim::scenario_from_json(json::parse(
      R"({"source_placement": {"mode": "uniform", "min_m": [5, -40], "max_m": [50, 40]}})"));
  EXPECT_EQ(s.source_placement.mode, Mode::kUniform);
  EXPECT_EQ(s.source_placement.min_m, (cpt::hal::Vec2{5, -40}));
  EXPECT_EQ(s.source_placement.max_m, (cpt::hal::Vec2{50, 40}));
  EXPECT_EQ(s.plume.source_m, (cpt::hal::Vec2{10, 0}));  // kept, but no run flies it
  EXPECT_FALSE(s.source_placement.tell_firmware);
  EXPECT_TRUE(cpt::sim::scenario_from_json(
                  json::parse(R"({"source_placement": {"tell_firmware": true}})"))
                  .source_placement.tell_firmware);
  EXPECT_EQ(error_of(json::parse(R"({"source_placement": {"tell_firmware": 1}})")),
            "source_placement.tell_firmware: must be true or false");
  EXPECT_EQ(error_of(json::parse(R"({"source_placement": {"mode": "uniform", "tell_firmware": true},
                                     "firmware": {"mission": {"area_min_m": [20, -50]}}})")),
            "source_placement.tell_firmware: min_m and max_m must lie in firmware.mission's "
            "operation area");
  EXPECT_NE(error_of(json::parse(R"({"source_placement": {"mode": "random"}})"))
                .find("source_placement.mode: must be one of"),
            std::string::npos);
  EXPECT_EQ(error_of(json::parse(R"({"source_placement": {"mode": "uniform",
                                      "min_m": [50, -40], "max_m": [5, 40]}})")),
            "source_placement.max_m: must be >= min_m on both axes");
  EXPECT_EQ(error_of(json::parse(R"({"source_placement": {"mode": "uniform",
                                      "max_m": [120, 40]}})")),
            "source_placement.max_m: must lie inside the filament domain (area plus "
            "plume.filament_margin_m)");
  EXPECT_NE(error_of(json::parse(R"({"source_placement": {"centre_m": [1, 2]}})"))
                .find("source_placement.centre_m"),
            std::string::npos);
}

TEST(ParamsFile, AMissingOrBrokenFileIsAnErrorNamingIt) {
  try {
    (void)cpt::sim::load_params_file("/nonexistent/params.json", {});
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/params.json"), std::string::npos);
  }
}

// A number beyond a double is not valid JSON to nlohmann, but it is the value of a key: the
// message names it, as the board's reader does.
TEST(ParamsFile, ANumberBeyondADoubleNamesItsKey) {
  const auto error_of_text = [](const std::string& text) {
    try {
      (void)cpt::sim::load_params_text(text, "p.json", {});
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of_text(R"({"siz": {"eps_f_m": 1e400}})"),
            "p.json: siz.eps_f_m: out of range, beyond a double ([json.exception.out_of_range.406] "
            "number overflow parsing '1e400')");
  EXPECT_EQ(error_of_text(R"({"mission": {"depth_m": 1, "home_m": [0, -1e400]}})").substr(0, 24),
            "p.json: mission.home_m: ");
  EXPECT_EQ(error_of_text(R"({"siz": {"x": {"a": [1], "b": {"c": [1e309]}}}})").substr(0, 20),
            "p.json: siz.x.b.c: o");
  EXPECT_EQ(error_of_text("1e400").substr(0, 22), "p.json: not valid JSON");  // no key
}

}  // namespace

TEST(ScenarioJson, AParamsFileThatMovesHomeMovesTheVehiclesStartToo) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "cpt_scenario_json_test_home_params.json";
  {
    std::ofstream out(file);
    out << R"({"mission": {"home_m": [105, 30], "depth_m": 3}})";
  }
  const cpt::sim::Scenario s = cpt::sim::load_scenario("", file.string());
  std::filesystem::remove(file);
  EXPECT_EQ(s.firmware.mission.home_m, (cpt::hal::Vec2{105, 30}));
  EXPECT_EQ(s.world.initial_pose.position_m, (cpt::hal::Vec2{105, 30}));
  EXPECT_DOUBLE_EQ(s.world.initial_pose.depth_m, 3.0);
}

// The vehicle starts at the firmware's survey depth, so one the vehicle cannot dive to is an
// error of that key when the file loads, naming the file (it used to surface only when the
// first run was built, as "VehiclePose.depth_m must be in [0, max_depth_m]").
TEST(ScenarioJson, ASurveyDepthTheVehicleCannotReachIsTheFilesError) {
  const std::string message =
      "scenario.firmware.mission.depth_m: the vehicle starts at it, so it must be at most "
      "vehicle.max_depth_m";
  EXPECT_EQ(error_of(json::parse(R"({"firmware": {"mission": {"depth_m": 500}}})")), message);
  EXPECT_EQ(error_of(json::parse(R"({"vehicle": {"max_depth_m": 1}})")), message);  // at 2 m
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "cpt_scenario_json_test_deep_params.json";
  {
    std::ofstream out(file);
    out << R"({"mission": {"depth_m": 500}})";
  }
  try {
    (void)cpt::sim::load_scenario("", file.string());
    ADD_FAILURE() << "a params file with a depth the vehicle cannot reach loaded";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": " + message);
  }
  std::filesystem::remove(file);
}

// A told firmware needs no suspected source of the file's: the point it is checked with is
// one the placement can give. A params file that narrows the operation area is checked against
// the told sources too, and the error names it.
TEST(ScenarioJson, AToldFirmwareIsCheckedAgainstTheToldSourcesAlsoAfterAParamsFile) {
  const Scenario s = cpt::sim::scenario_from_json(json::parse(R"({
      "source_placement": {"mode": "uniform", "min_m": [5, -40], "max_m": [50, 40],
                           "tell_firmware": true},
      "firmware": {"mission": {"area_min_m": [2, -50]},
                   "find_plume": {"go_to_suspected_source": true}}})"));
  EXPECT_EQ(s.firmware.find_plume.suspected_source_m, (cpt::hal::Vec2{5, -40}));
  // A point the file names is not flown either, so it is not judged: it is replaced.
  EXPECT_EQ(cpt::sim::scenario_from_json(json::parse(R"({
      "source_placement": {"mode": "uniform", "min_m": [5, -40], "max_m": [50, 40],
                           "tell_firmware": true},
      "firmware": {"find_plume": {"go_to_suspected_source": true,
                                  "suspected_source_m": [500, 0]}}})"))
                .firmware.find_plume.suspected_source_m,
            (cpt::hal::Vec2{5, -40}));
  // Told sources outside the area are refused by the placement's rule, with the oracle on or
  // off, inline or from a params file, drawn or fixed.
  for (const char* go_to : {"false", "true"}) {
    EXPECT_EQ(error_of(json::parse(std::string(R"({
        "source_placement": {"mode": "uniform", "min_m": [5, -40], "max_m": [50, 40],
                             "tell_firmware": true},
        "firmware": {"mission": {"area_min_m": [20, -50]},
                     "find_plume": {"go_to_suspected_source": )") + go_to + "}}}")),
              "source_placement.tell_firmware: min_m and max_m must lie in firmware.mission's "
              "operation area")
        << go_to;
  }
  EXPECT_EQ(error_of(json::parse(R"({"source_placement": {"tell_firmware": true},
      "firmware": {"mission": {"area_min_m": [20, -50]},
                   "find_plume": {"go_to_suspected_source": true}}})")),
            "source_placement.tell_firmware: plume.source_m must lie in firmware.mission's "
            "operation area");
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path scenario = dir / "cpt_scenario_json_test_told.json";
  const std::filesystem::path params = dir / "cpt_scenario_json_test_told_params.json";
  {
    std::ofstream(scenario) << R"({"source_placement": {"mode": "uniform", "min_m": [5, -40],
                                   "max_m": [50, 40], "tell_firmware": true},
                                   "firmware": {"find_plume": {"go_to_suspected_source": true}}})";
    std::ofstream(params) << R"({"mission": {"area_min_m": [20, -50]}})";
  }
  std::string error;
  try {
    (void)cpt::sim::load_scenario(scenario.string(), params.string());
  } catch (const ScenarioError& e) {
    error = e.what();
  }
  std::filesystem::remove(scenario);
  std::filesystem::remove(params);
  EXPECT_EQ(error, params.string() +
                       ": source_placement.tell_firmware: min_m and max_m must lie in "
                       "firmware.mission's operation area");
}

// The files under examples/ are what the README tells users to fly: each must load, so that a
// change of a default or a rule (the trace threshold below the detector's, say) that would
// refuse one is caught here instead of by a user.
TEST(ExampleFiles, EveryShippedParamsAndScenarioFileLoads) {
  const std::filesystem::path root = CPT_EXAMPLES_DIR;
  std::size_t loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root / "params")) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW((void)cpt::sim::load_scenario("", entry.path().string())) << entry.path();
    ++loaded;
  }
  for (const auto& entry : std::filesystem::directory_iterator(root / "scenarios")) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW((void)cpt::sim::load_scenario(entry.path().string(), "")) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 15u);  // the six params files and the nine scenarios
}

TEST(ExampleFiles, TheSmallMeanderScenarioChangesOnlyTheMeander) {
  const Scenario d;
  Scenario s = cpt::sim::load_scenario(
      std::string(CPT_EXAMPLES_DIR) + "/scenarios/small_meander.json", "");
  EXPECT_DOUBLE_EQ(s.plume.meander.gain, 3.0);
  EXPECT_DOUBLE_EQ(s.plume.meander.bandwidth_rad_s, 0.71);
  EXPECT_DOUBLE_EQ(s.plume.meander.damping, 0.071);
  s.plume.meander = d.plume.meander;
  EXPECT_EQ(cpt::sim::scenario_to_json(s).dump(), cpt::sim::scenario_to_json(d).dump());
}

// The README's "The source elsewhere in the area" draws each run's source in the up-flow half
// of the paper's area, 10 m inside its cross-flow edges, and changes nothing else.
TEST(ExampleFiles, TheRandomSourceScenarioDrawsTheSourceInTheUpFlowHalf) {
  const Scenario d;
  Scenario s = cpt::sim::load_scenario(
      std::string(CPT_EXAMPLES_DIR) + "/scenarios/random_source.json", "");
  EXPECT_EQ(s.source_placement.mode, cpt::sim::SourcePlacement::Mode::kUniform);
  EXPECT_EQ(s.source_placement.min_m, (cpt::hal::Vec2{5, -40}));
  EXPECT_EQ(s.source_placement.max_m, (cpt::hal::Vec2{50, 40}));
  s.source_placement = d.source_placement;
  EXPECT_EQ(cpt::sim::scenario_to_json(s).dump(), cpt::sim::scenario_to_json(d).dump());
}

// Its oracle (README, "What limits it") is the same draw with the firmware told each run's
// source and the paper oracle's Find-Plume keys, its legs 2.5 m down-flow of the point.
TEST(ExampleFiles, TheRandomSourceKnownScenarioTellsTheFirmwareTheDrawnSource) {
  const std::string dir = std::string(CPT_EXAMPLES_DIR) + "/scenarios/";
  const Scenario drawn = cpt::sim::load_scenario(dir + "random_source.json", "");
  const Scenario known = cpt::sim::load_scenario(dir + "source_known.json", "");
  Scenario s = cpt::sim::load_scenario(dir + "random_source_known.json", "");
  EXPECT_TRUE(s.source_placement.tell_firmware);
  EXPECT_DOUBLE_EQ(s.firmware.find_plume.suspected_source_downflow_m, 2.5);
  const Scenario run = s.for_run(21);
  EXPECT_EQ(run.firmware.find_plume.suspected_source_m, drawn.for_run(21).plume.source_m);
  s.source_placement.tell_firmware = false;
  s.firmware.find_plume.suspected_source_downflow_m = 0.0;
  Scenario expected = drawn;
  expected.firmware.find_plume = known.firmware.find_plume;
  expected.firmware.find_plume.suspected_source_m = s.firmware.find_plume.suspected_source_m;
  EXPECT_EQ(cpt::sim::scenario_to_json(s).dump(), cpt::sim::scenario_to_json(expected).dump());
}

// The README's "The paper's figures, in the small meander with a faster sensor" flies the
// small meander with the fluorometer read at 50 Hz: both changes, and nothing else.
TEST(ExampleFiles, TheSmallMeander50HzScenarioIsTheSmallMeanderReadAt50Hz) {
  const std::string dir = std::string(CPT_EXAMPLES_DIR) + "/scenarios/";
  const Scenario small = cpt::sim::load_scenario(dir + "small_meander.json", "");
  Scenario s = cpt::sim::load_scenario(dir + "small_meander_50hz.json", "");
  EXPECT_DOUBLE_EQ(s.world.fluorometer.sample_rate_hz, 50.0);
  s.world.fluorometer.sample_rate_hz = small.world.fluorometer.sample_rate_hz;
  EXPECT_EQ(cpt::sim::scenario_to_json(s).dump(), cpt::sim::scenario_to_json(small).dump());
}

// The set made for it keeps the 25 m lanes instead of the tuner's 27.3 m, which fitted the
// lanes to where the paper's source lies (README, same section), and is not told the source.
// (Its 0.5 s response time is checked with the other shipped files in
// board_reader_agreement_test.cpp.)
TEST(ExampleFiles, TheSmallMeander50HzSetKeepsTheLanesAt25m) {
  const Scenario s = cpt::sim::load_scenario(
      std::string(CPT_EXAMPLES_DIR) + "/scenarios/small_meander_50hz.json",
      std::string(CPT_EXAMPLES_DIR) + "/params/small_meander_50hz.json");
  EXPECT_DOUBLE_EQ(s.firmware.find_plume.lane_spacing_m, 25.0);
  EXPECT_FALSE(s.firmware.find_plume.go_to_suspected_source);
}

// The sensor variants under "Undoing the fluorometer's lag" and "What limits it" in the README
// change the fluorometer and nothing else (the told-source one also tells Find-Plume where
// the source is, as source_known.json does).
TEST(ExampleFiles, TheFluorometerScenariosChangeOnlyTheFluorometer) {
  const Scenario d;
  const std::string dir = std::string(CPT_EXAMPLES_DIR) + "/scenarios/";
  Scenario fast = cpt::sim::load_scenario(dir + "fluorometer_50hz.json", "");
  EXPECT_DOUBLE_EQ(fast.world.fluorometer.sample_rate_hz, 50.0);
  Scenario noisy = cpt::sim::load_scenario(dir + "fluorometer_noise.json", "");
  EXPECT_DOUBLE_EQ(noisy.world.fluorometer.noise_std, 3e8);
  fast.world.fluorometer.sample_rate_hz = d.world.fluorometer.sample_rate_hz;
  noisy.world.fluorometer.noise_std = d.world.fluorometer.noise_std;
  for (const Scenario* s : {&fast, &noisy}) {
    EXPECT_EQ(cpt::sim::scenario_to_json(*s).dump(), cpt::sim::scenario_to_json(d).dump());
  }
  Scenario told = cpt::sim::load_scenario(dir + "fluorometer_50hz_source_known.json", "");
  const Scenario source_known = cpt::sim::load_scenario(dir + "source_known.json", "");
  EXPECT_DOUBLE_EQ(told.world.fluorometer.sample_rate_hz, 50.0);
  told.world.fluorometer.sample_rate_hz = d.world.fluorometer.sample_rate_hz;
  EXPECT_EQ(cpt::sim::scenario_to_json(told).dump(),
            cpt::sim::scenario_to_json(source_known).dump());
}
