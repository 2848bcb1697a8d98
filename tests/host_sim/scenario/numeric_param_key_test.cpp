// The numeric keys of a params file, as the tuner reads them: each key's range and kind is
// the one the file reader enforces, a value is read and written in the file's units (degrees,
// seconds) exactly as a params file holding it would, and anything that is not a numeric key
// is refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "host_sim/scenario/firmware_params_json.hpp"
#include "host_sim/scenario/json_reader.hpp"

namespace {

using cpt::app::PayloadParams;
using cpt::sim::numeric_param_key;
using cpt::sim::numeric_param_value;
using cpt::sim::ScenarioError;
using cpt::sim::set_numeric_param;

// `params` after reading the params file {"SECTION": {"KEY": value}}.
PayloadParams read_file(const std::string& section, const std::string& key, double value) {
  const nlohmann::json j = {{section, {{key, value}}}};
  cpt::sim::JsonReader r(j, "");
  PayloadParams p;
  cpt::sim::read_firmware_params(r, p);
  return p;
}

TEST(NumericParamKey, DescribesTheRangeTheFileReaderEnforces) {
  const auto eps = numeric_param_key("siz.eps_f_m");
  ASSERT_TRUE(eps.has_value());
  EXPECT_EQ(eps->lo, 0.0);
  EXPECT_TRUE(eps->lo_exclusive);  // eps_F = 0 is refused by the reader
  EXPECT_EQ(eps->hi, cpt::siz::SizParams::kMaxEpsF_m);
  EXPECT_FALSE(eps->integer);

  const auto n_min = numeric_param_key("siz.n_min");
  ASSERT_TRUE(n_min.has_value());
  EXPECT_TRUE(n_min->integer);
  EXPECT_EQ(n_min->lo, 1.0);
  EXPECT_FALSE(n_min->lo_exclusive);

  const auto beta = numeric_param_key("behaviour.beta_deg");  // in degrees, as in the file
  ASSERT_TRUE(beta.has_value());
  EXPECT_EQ(beta->hi, 89.9);

  const auto trace = numeric_param_key("find_plume.trace_threshold");  // 0: the focus is off
  ASSERT_TRUE(trace.has_value());
  EXPECT_EQ(trace->lo, 0.0);
  EXPECT_FALSE(trace->lo_exclusive);
}

TEST(NumericParamKey, OnlyNumericKeysAreKeys) {
  EXPECT_FALSE(numeric_param_key("siz.mean_flow_frame"));  // a boolean
  EXPECT_FALSE(numeric_param_key("mission.home_m"));       // a point
  EXPECT_FALSE(numeric_param_key("siz"));                   // a section
  EXPECT_FALSE(numeric_param_key("siz.eps"));               // a prefix of a key
  EXPECT_FALSE(numeric_param_key("eps_f_m"));               // a key without its section
  EXPECT_FALSE(numeric_param_key("cloverleaf.eps_f_m"));    // a key of another section
  PayloadParams p;
  EXPECT_THROW((void)numeric_param_value(p, "siz.eps"), ScenarioError);
  EXPECT_THROW(set_numeric_param(p, "mission.home_m", 1.0), ScenarioError);
}

TEST(NumericParamKey, ValuesAreReadAndWrittenAsAParamsFileWould) {
  PayloadParams p;
  set_numeric_param(p, "siz.eps_f_m", 17.5);
  EXPECT_EQ(p.siz.eps_f_m, read_file("siz", "eps_f_m", 17.5).siz.eps_f_m);
  EXPECT_EQ(numeric_param_value(p, "siz.eps_f_m"), 17.5);

  set_numeric_param(p, "behaviour.cast_deg", 30.0);  // degrees in, radians in the struct
  EXPECT_EQ(p.behaviour.cast_rad, read_file("behaviour", "cast_deg", 30.0).behaviour.cast_rad);
  EXPECT_NEAR(p.behaviour.cast_rad, std::numbers::pi / 6.0, 1e-15);
  EXPECT_NEAR(numeric_param_value(p, "behaviour.cast_deg"), 30.0, 1e-12);

  set_numeric_param(p, "detector.max_age_s", 0.25);  // seconds in, microseconds in the struct
  EXPECT_EQ(p.detector.max_age_us, 250'000u);
  EXPECT_EQ(numeric_param_value(p, "detector.max_age_s"), 0.25);
  set_numeric_param(p, "detector.max_age_s", 0.0035007);  // to the nearest microsecond
  EXPECT_EQ(p.detector.max_age_us, 3501u);
  EXPECT_EQ(p.detector.max_age_us,
            read_file("detector", "max_age_s", 0.0035007).detector.max_age_us);
}

TEST(NumericParamKey, SettingOneKeyChangesNoOther) {
  PayloadParams p;
  set_numeric_param(p, "cloverleaf.leaf_length_m", 31.0);
  PayloadParams expected;
  expected.cloverleaf.leaf_length_m = 31.0;
  EXPECT_EQ(cpt::sim::firmware_params_to_json(p), cpt::sim::firmware_params_to_json(expected));
}

TEST(NumericParamKey, IntegersAndMicrosecondsAreRoundedAndHeldInsideTheirRange) {
  PayloadParams p;
  set_numeric_param(p, "siz.n_min", 4.5);
  EXPECT_EQ(p.siz.n_min, 5);  // halves away from zero
  set_numeric_param(p, "cloverleaf.repetitions", 1e9);  // a std::uint8_t: held at 10, not wrapped
  EXPECT_EQ(p.cloverleaf.repetitions, 10);
  set_numeric_param(p, "cloverleaf.repetitions", -3.0);
  EXPECT_EQ(p.cloverleaf.repetitions, 1);
  set_numeric_param(p, "detector.max_age_s", -1.0);  // microseconds: held at 0.001 s, not wrapped
  EXPECT_EQ(p.detector.max_age_us, 1'000u);
}

TEST(NumericParamKey, ANonFiniteValueIsRefusedAndChangesNothing) {
  PayloadParams p;
  EXPECT_THROW(set_numeric_param(p, "siz.n_min", std::nan("")), ScenarioError);
  EXPECT_THROW(set_numeric_param(p, "siz.eps_f_m", std::numeric_limits<double>::infinity()),
               ScenarioError);
  EXPECT_EQ(cpt::sim::firmware_params_to_json(p),
            cpt::sim::firmware_params_to_json(PayloadParams{}));
}

}  // namespace
