// The board's params-file reader: the file `cpt-sim tune --out` writes, read over the
// firmware's parameters with the simulator's keys, units and ranges; every bad file is
// refused with the key and the place, counted, and leaves the parameters as they were.
#include "firmware/config/params_text_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>

namespace {

using cpt::app::PayloadParams;
using cpt::config::JsonDocument;
using cpt::config::ParamsError;
using cpt::config::ParamsReadResult;
using cpt::config::ParamsTextReader;

// A params file as the tuner writes one (abridged: every key is optional).
constexpr std::string_view kTunedFile = R"({
  "mission": { "area_min_m": [0.0, -50.0], "area_max_m": [100.0, 50.0], "home_m": [110, 40],
               "cruise_speed_mps": 2.5, "auto_start": true },
  "detector": { "threshold": 6000000000.0, "max_age_s": 1.0 },
  "flow": { "window_samples": 10, "window_max_age_s": 8.0 },
  "behaviour": { "track_in_s": 4.0, "lambda_s": 10.5, "cast_deg": 45.0, "t_max_s": 1000.0 },
  "siz": { "eps_f_m": 20.05, "n_ini": 6, "n_min": 5, "mean_flow_frame": true },
  "near_source": { "concentration": 3.5e10, "upflow_shift_m": 2.5 },
  "cloverleaf": { "leaf_length_m": 15.25, "repetitions": 2 },
  "find_plume": { "trace_threshold": 2094277149.304005 }
})";

// The reader is a few kilobytes: one per test binary, as on the board.
ParamsTextReader& reader() {
  static ParamsTextReader r;
  return r;
}

ParamsReadResult read(std::string_view text, PayloadParams& p) { return reader().read(text, p); }

// The verdict on `text` read over the defaults.
ParamsReadResult verdict(std::string_view text) {
  PayloadParams p;
  return read(text, p);
}

TEST(ParamsTextReader, ReadsATunedFileWithItsUnits) {
  PayloadParams p;
  ASSERT_TRUE(read(kTunedFile, p).ok());
  EXPECT_EQ(p.siz.eps_f_m, 20.05);
  EXPECT_EQ(p.siz.n_ini, 6);
  EXPECT_EQ(p.siz.n_min, 5);
  EXPECT_TRUE(p.siz.mean_flow_frame);
  EXPECT_EQ(p.behaviour.lambda_s, 10.5);
  EXPECT_EQ(p.behaviour.cast_rad, 45.0 * std::numbers::pi / 180.0);  // degrees in the file
  EXPECT_EQ(p.detector.max_age_us, 1'000'000u);                      // seconds in the file
  EXPECT_EQ(p.flow.window_max_age_us, 8'000'000u);
  EXPECT_EQ(p.mission.home_m.x, 110.0);  // integer literals are numbers too
  EXPECT_EQ(p.mission.home_m.y, 40.0);
  EXPECT_EQ(p.mission.operation_area.min_m.y, -50.0);
  EXPECT_EQ(p.near_source.concentration, 3.5e10);
  EXPECT_EQ(p.find_plume.trace_threshold, 2094277149.304005);
  EXPECT_EQ(p.cloverleaf.leaf_length_m, 15.25);
}

TEST(ParamsTextReader, KeysAbsentKeepTheirValues) {
  PayloadParams p;
  p.siz.eps_f_m = 31.0;
  p.waypoint.acceptance_radius_m = 3.0;
  ASSERT_TRUE(read(R"({"siz": {"n_min": 4}})", p).ok());
  EXPECT_EQ(p.siz.eps_f_m, 31.0);
  EXPECT_EQ(p.siz.n_min, 4);
  EXPECT_EQ(p.waypoint.acceptance_radius_m, 3.0);
}

TEST(ParamsTextReader, AnEmptyObjectIsAValidFileThatChangesNothing) {
  EXPECT_TRUE(verdict("{}").ok());
  EXPECT_TRUE(verdict(" \n\t{ \r\n}\n").ok());
  EXPECT_TRUE(verdict("\xEF\xBB\xBF{}").ok());  // a UTF-8 byte-order mark is allowed
  EXPECT_TRUE(verdict(R"({"siz": {}})").ok());
}

TEST(ParamsTextReader, ARejectedFileLeavesTheParametersAsTheyWereAndIsCounted) {
  PayloadParams p;
  p.siz.eps_f_m = 31.0;
  const PayloadParams before = p;
  const auto rejected = reader().rejected();
  const auto accepted = reader().accepted();
  // The first key is good, the second is not: nothing is applied.
  EXPECT_FALSE(read(R"({"siz": {"eps_f_m": 12, "n_min": 0}})", p).ok());
  EXPECT_EQ(p.siz.eps_f_m, before.siz.eps_f_m);
  EXPECT_EQ(p.siz.n_min, before.siz.n_min);
  EXPECT_EQ(reader().rejected(), rejected + 1);
  EXPECT_EQ(reader().accepted(), accepted);
  EXPECT_TRUE(read("{}", p).ok());
  EXPECT_EQ(reader().accepted(), accepted + 1);
}

struct Refusal {
  const char* text;
  ParamsError error;
  const char* key;
};

// Each bad file, the error and the key it names (the simulator's reader names the same key).
class ParamsTextReaderRefuses : public ::testing::TestWithParam<Refusal> {};

TEST_P(ParamsTextReaderRefuses, NamingTheKey) {
  const Refusal& r = GetParam();
  const ParamsReadResult result = verdict(r.text);
  EXPECT_EQ(result.error, r.error) << r.text << ": " << to_string(result.error);
  EXPECT_EQ(result.key.view(), r.key) << r.text;
}

INSTANTIATE_TEST_SUITE_P(
    BadFiles, ParamsTextReaderRefuses,
    ::testing::Values(
        Refusal{R"({"siz": {"eps_f_m": -1}})", ParamsError::kOutOfRange, "siz.eps_f_m"},
        Refusal{R"({"siz": {"eps_f_m": 0}})", ParamsError::kOutOfRange, "siz.eps_f_m"},
        Refusal{R"({"siz": {"eps_f_m": "25"}})", ParamsError::kNotANumber, "siz.eps_f_m"},
        Refusal{R"({"siz": {"eps_f_m": null}})", ParamsError::kNotANumber, "siz.eps_f_m"},
        Refusal{R"({"siz": {"eps_f_m": true}})", ParamsError::kNotANumber, "siz.eps_f_m"},
        Refusal{R"({"siz": {"n_min": 4.0}})", ParamsError::kNotAnInteger, "siz.n_min"},
        Refusal{R"({"siz": {"n_min": 4e0}})", ParamsError::kNotAnInteger, "siz.n_min"},
        Refusal{R"({"siz": {"n_ini": 99999999999999999999}})", ParamsError::kOutOfRange,
                "siz.n_ini"},
        Refusal{R"({"cloverleaf": {"leaves": 9}})", ParamsError::kOutOfRange,
                "cloverleaf.leaves"},
        Refusal{R"({"siz": {"mean_flow_frame": 1}})", ParamsError::kNotABoolean,
                "siz.mean_flow_frame"},
        Refusal{R"({"mission": {"home_m": [1, 2, 3]}})", ParamsError::kNotAPoint,
                "mission.home_m"},
        Refusal{R"({"mission": {"home_m": [1, "2"]}})", ParamsError::kNotAPoint,
                "mission.home_m"},
        Refusal{R"({"mission": {"home_m": 5}})", ParamsError::kNotAPoint, "mission.home_m"},
        Refusal{R"({"mission": {"home_m": [1000000.0001, 0]}})", ParamsError::kOutOfRange,
                "mission.home_m"},
        Refusal{R"({"mission": {"area_min_m": [-1.5e308, -1.5e308],
                                "area_max_m": [1.5e308, 1.5e308]}})",
                ParamsError::kOutOfRange, "mission.area_min_m"},
        Refusal{R"({"mission": {"area_max_m": [100, 2e6]}})", ParamsError::kOutOfRange,
                "mission.area_max_m"},
        Refusal{R"({"find_plume": {"suspected_source_m": [0, -1e7]}})", ParamsError::kOutOfRange,
                "find_plume.suspected_source_m"},
        Refusal{R"({"behaviour": {"cast_deg": 91}})", ParamsError::kOutOfRange,
                "behaviour.cast_deg"},
        Refusal{R"({"detector": {"max_age_s": 0}})", ParamsError::kOutOfRange,
                "detector.max_age_s"},
        Refusal{R"({"detector": {"full_scale": 0}})", ParamsError::kOutOfRange,
                "detector.full_scale"},
        Refusal{R"({"detector": {"full_scale": 1.1e30}})", ParamsError::kOutOfRange,
                "detector.full_scale"},
        Refusal{R"({"detector": {"threshold": 1e12, "full_scale": 1e12}})",
                ParamsError::kInconsistent, "detector.full_scale"},
        Refusal{R"({"detector": {"threshold": 1e30}})", ParamsError::kInconsistent,
                "detector.full_scale"},
        Refusal{R"({"siz": {"eps_f": 25}})", ParamsError::kUnknownKey, "siz.eps_f"},
        Refusal{R"({"siz": {"eps_f_m": 25, "extra": {"deep": [1, {"x": 2}]}}})",
                ParamsError::kUnknownKey, "siz.extra"},
        Refusal{R"({"sizz": {"eps_f_m": 25}})", ParamsError::kUnknownKey, "sizz"},
        Refusal{R"({"version": 1})", ParamsError::kUnknownKey, "version"},
        Refusal{R"({"siz": 25})", ParamsError::kNotAnObject, "siz"},
        Refusal{R"({"siz": [25]})", ParamsError::kNotAnObject, "siz"},
        Refusal{R"({"siz": {"n_min": 4, "n_min": 5}})", ParamsError::kDuplicateKey,
                "siz.n_min"},
        Refusal{R"({"siz": {}, "siz": {}})", ParamsError::kDuplicateKey, "siz"},
        Refusal{R"({"siz": {"n_min": 6, "n_ini": 5}})", ParamsError::kInconsistent,
                "siz.n_min"},
        Refusal{R"({"behaviour": {"track_in_s": 5, "lambda_s": 4}})", ParamsError::kInconsistent,
                "behaviour.lambda_s"},
        Refusal{R"({"deadline": {"lead_s": 1000}})", ParamsError::kInconsistent,
                "deadline.lead_s"},
        Refusal{R"({"detector": {"full_scale": 1e11}, "near_source": {"concentration": 1e11}})",
                ParamsError::kInconsistent, "near_source.concentration"},
        Refusal{R"({"detector": {"full_scale": 1e11},
                    "deadline": {"lead_s": 10, "min_concentration": 1e11}})",
                ParamsError::kInconsistent, "deadline.min_concentration"},
        Refusal{R"({"cloverleaf": {"leaf_length_m": 5}})", ParamsError::kInconsistent,
                "cloverleaf"},
        Refusal{R"({"mission": {"area_min_m": [10, 0], "area_max_m": [5, 50]}})",
                ParamsError::kInconsistent, "mission.area_max_m"},
        Refusal{R"({"behaviour": {"beta_deg": 30, "cast_deg": 20}})", ParamsError::kInconsistent,
                "behaviour.cast_deg"},
        Refusal{R"({"flow": {"window_samples": 4, "min_samples": 5}})",
                ParamsError::kInconsistent, "flow.min_samples"},
        Refusal{R"({"waypoint": {"acceptance_radius_m": 10, "passing_radius_m": 5}})",
                ParamsError::kInconsistent, "waypoint.passing_radius_m"},
        Refusal{R"({"find_plume": {"edge_margin_m": 50}})", ParamsError::kInconsistent,
                "find_plume.edge_margin_m"},
        Refusal{R"({"find_plume": {"suspected_source_passes": 0}})", ParamsError::kOutOfRange,
                "find_plume.suspected_source_passes"},
        Refusal{R"({"find_plume": {"suspected_source_cast_m": 0}})", ParamsError::kOutOfRange,
                "find_plume.suspected_source_cast_m"},
        Refusal{R"({"find_plume": {"suspected_source_downflow_m": -1}})",
                ParamsError::kOutOfRange, "find_plume.suspected_source_downflow_m"},
        Refusal{R"({"find_plume": {"suspected_source_m": [10]}})", ParamsError::kNotAPoint,
                "find_plume.suspected_source_m"},
        Refusal{R"({"find_plume": {"go_to_suspected_source": true,
                                   "suspected_source_m": [10, 60]}})",
                ParamsError::kInconsistent, "find_plume.suspected_source_m"},
        Refusal{R"({"find_plume": {"go_to_suspected_source": true, "suspected_source_m": [10, 0],
                                   "suspected_source_cast_m": 11}})",
                ParamsError::kInconsistent, "find_plume.suspected_source_cast_m"},
        Refusal{"[1, 2]", ParamsError::kNotAnObject, ""},
        Refusal{"25", ParamsError::kNotAnObject, ""},
        Refusal{"", ParamsError::kSyntax, ""},
        Refusal{"{", ParamsError::kSyntax, ""},
        Refusal{"{} {}", ParamsError::kSyntax, ""},
        Refusal{R"({"siz": {"eps_f_m": 25,}})", ParamsError::kSyntax, ""},
        Refusal{R"({"siz": {"eps_f_m": 025}})", ParamsError::kSyntax, ""},
        Refusal{R"({"siz": {"eps_f_m": .5}})", ParamsError::kSyntax, ""},
        Refusal{R"({"siz": {"eps_f_m": 1.}})", ParamsError::kSyntax, ""},
        Refusal{R"({"siz": {"eps_f_m": NaN}})", ParamsError::kSyntax, ""},
        Refusal{R"({"siz": {"eps_f_m": 1e400}})", ParamsError::kOutOfRange, "siz.eps_f_m"},
        Refusal{R"({'siz': {}})", ParamsError::kSyntax, ""},
        Refusal{"{\"si\tz\": {}}", ParamsError::kSyntax, ""},  // a raw control character
        Refusal{R"({"s\q": {}})", ParamsError::kSyntax, ""},
        Refusal{R"({"siz": {"eps_f_m": tru}})", ParamsError::kSyntax, ""}));

TEST(ParamsTextReader, TheDetectorsFullScaleIsAKeyAboveTheThreshold) {
  PayloadParams p;
  EXPECT_EQ(p.detector.full_scale, 1e30);  // absent: nothing a key can name is refused
  ASSERT_TRUE(read(R"({"detector": {"threshold": 6e9, "full_scale": 1e12}})", p).ok());
  EXPECT_EQ(p.detector.full_scale, 1e12);
  const ParamsReadResult r = verdict(R"({"detector": {"threshold": 2e12, "full_scale": 1e12}})");
  EXPECT_EQ(r.error, ParamsError::kInconsistent);
  EXPECT_EQ(r.key.view(), "detector.full_scale");
  EXPECT_EQ(std::string_view(r.detail), "must be above detector.threshold");
}

TEST(ParamsTextReader, MissionPointsReachAsFarAs1000KmOnEachAxis) {
  PayloadParams p;
  ASSERT_TRUE(read(R"({"mission": {"area_min_m": [-1e6, -1e6], "area_max_m": [1e6, 1e6],
                                   "home_m": [1e6, -1e6]},
                      "find_plume": {"suspected_source_m": [-1e6, 1e6]}})",
                   p)
                  .ok());
  EXPECT_EQ(p.mission.operation_area.min_m.x, -1e6);
  EXPECT_EQ(p.mission.home_m.y, -1e6);
  EXPECT_EQ(p.find_plume.suspected_source_m.y, 1e6);
  EXPECT_EQ(p.validate(), cpt::hal::Status::kOk);
}

TEST(ParamsTextReader, ASyntaxErrorSaysWhere) {
  const std::string_view text = R"({"siz": {"eps_f_m": 25 "n_min": 4}})";
  const ParamsReadResult r = verdict(text);
  EXPECT_EQ(r.error, ParamsError::kSyntax);
  EXPECT_EQ(r.offset, text.find("\"n_min\""));
}

TEST(ParamsTextReader, AValueErrorPointsAtTheValue) {
  const std::string_view text = R"({"siz": {"eps_f_m": -1}})";
  EXPECT_EQ(verdict(text).offset, text.find("-1"));
}

TEST(ParamsTextReader, ARuleBetweenKeysSaysWhichRule) {
  const ParamsReadResult r = verdict(R"({"siz": {"n_min": 6, "n_ini": 5}})");
  EXPECT_EQ(std::string_view(r.detail), "must be <= siz.n_ini");
}

// A rule between keys at its boundary: the file just past it is refused with the rule's key
// and reason, the file at it (or just inside, for a strict rule) is read. Each pair differs
// only in the value the rule is about, so a rule checked the wrong way round, with the wrong
// comparison or not at all is caught: without the rule the refused file would still be
// refused, but only by the catch-all at the end of the table, which names no key.
struct RuleBoundary {
  const char* refused;
  const char* accepted;
  const char* key;
  const char* detail;
};

class ParamsTextReaderRule : public ::testing::TestWithParam<RuleBoundary> {};

TEST_P(ParamsTextReaderRule, RefusesPastItsBoundaryNamingTheKeyAndReadsTheBoundary) {
  const RuleBoundary& b = GetParam();
  const ParamsReadResult r = verdict(b.refused);
  EXPECT_EQ(r.error, ParamsError::kInconsistent) << b.refused << ": " << to_string(r.error);
  EXPECT_EQ(r.key.view(), b.key) << b.refused;
  EXPECT_EQ(std::string_view(r.detail), b.detail) << b.refused;
  PayloadParams p;
  const ParamsReadResult ok = read(b.accepted, p);
  EXPECT_TRUE(ok.ok()) << b.accepted << ": " << to_string(ok.error) << " " << ok.key.view();
  EXPECT_EQ(p.validate(), cpt::hal::Status::kOk) << b.accepted;  // what is read, flies
}

// The operation area's rule is strict on both axes. The lanes' edge margin is 0 here so that
// a sliver of an area is not refused by the edge-margin rule, which comes after it.
INSTANTIATE_TEST_SUITE_P(
    Boundaries, ParamsTextReaderRule,
    ::testing::Values(
        RuleBoundary{R"({"mission": {"area_min_m": [100, -50], "area_max_m": [100, 50]},
                         "find_plume": {"edge_margin_m": 0}})",
                     R"({"mission": {"area_min_m": [99.999, -50], "area_max_m": [100, 50]},
                         "find_plume": {"edge_margin_m": 0}})",
                     "mission.area_max_m", "must be above and right of mission.area_min_m"},
        RuleBoundary{R"({"mission": {"area_min_m": [0, 50], "area_max_m": [100, 50]},
                         "find_plume": {"edge_margin_m": 0}})",
                     R"({"mission": {"area_min_m": [0, 49.999], "area_max_m": [100, 50]},
                         "find_plume": {"edge_margin_m": 0}})",
                     "mission.area_max_m", "must be above and right of mission.area_min_m"},
        // Corners given the wrong way round: the same two x values, swapped.
        RuleBoundary{R"({"mission": {"area_min_m": [10, 0], "area_max_m": [5, 50]},
                         "find_plume": {"edge_margin_m": 0}})",
                     R"({"mission": {"area_min_m": [5, 0], "area_max_m": [10, 50]},
                         "find_plume": {"edge_margin_m": 0}})",
                     "mission.area_max_m", "must be above and right of mission.area_min_m"},
        // Track-Out's counter-turn must be wider than Track-In's offset (strict).
        RuleBoundary{R"({"behaviour": {"beta_deg": 30, "cast_deg": 30}})",
                     R"({"behaviour": {"beta_deg": 30, "cast_deg": 30.001}})",
                     "behaviour.cast_deg", "must exceed behaviour.beta_deg"},
        RuleBoundary{R"({"flow": {"window_samples": 4, "min_samples": 5}})",
                     R"({"flow": {"window_samples": 4, "min_samples": 4}})",
                     "flow.min_samples", "must be <= flow.window_samples"},
        RuleBoundary{R"({"waypoint": {"acceptance_radius_m": 10, "passing_radius_m": 9.999}})",
                     R"({"waypoint": {"acceptance_radius_m": 10, "passing_radius_m": 10}})",
                     "waypoint.passing_radius_m", "must be >= waypoint.acceptance_radius_m"}));

// The last rule of the table (key "") refuses whatever PayloadParams::validate() refuses that
// no rule above it names. No file read over parameters that validate() accepts can reach it:
// every key's range lies inside its field's range in validate() (cast_deg 90, the top of its
// range, converts to exactly pi/2, which validate() still accepts), and every check in
// validate() that ties fields together has a rule of its own above (the LCDP queue's capacity
// is n_ini's range). The reader checks the whole set, though, not only the keys the file
// names: parameters already broken before the file is read (set in code, not by a file) reach
// the catch-all, whatever the file, until a file mends them.
TEST(ParamsTextReader, ParametersBrokenWhereNoRuleNamesAreRefusedByTheCatchAll) {
  PayloadParams p;
  p.behaviour.navigation_timeout_s = 0.0;  // validate() refuses it; the file does not set it
  p.siz.eps_f_m = 31.0;
  ASSERT_NE(p.validate(), cpt::hal::Status::kOk);
  const ParamsReadResult r = read(R"({"siz": {"eps_f_m": 12}})", p);
  EXPECT_EQ(r.error, ParamsError::kInconsistent) << to_string(r.error);
  EXPECT_EQ(r.key.view(), "");
  EXPECT_EQ(std::string_view(r.detail), "the firmware parameters are inconsistent");
  EXPECT_EQ(p.siz.eps_f_m, 31.0);  // refused: nothing applied
  EXPECT_EQ(p.behaviour.navigation_timeout_s, 0.0);
  // A file that sets the broken field is read, and the other keys with it.
  ASSERT_TRUE(read(R"({"siz": {"eps_f_m": 12}, "behaviour": {"navigation_timeout_s": 5}})", p)
                  .ok());
  EXPECT_EQ(p.siz.eps_f_m, 12.0);
  EXPECT_EQ(p.behaviour.navigation_timeout_s, 5.0);
  EXPECT_EQ(p.validate(), cpt::hal::Status::kOk);
  // Cast at the top of its range: the one key whose unit conversion lands on validate()'s
  // bound. It is read, so the catch-all is not reached through it.
  PayloadParams widest;
  ASSERT_TRUE(read(R"({"behaviour": {"cast_deg": 90}})", widest).ok());
  EXPECT_EQ(widest.behaviour.cast_rad, std::numbers::pi / 2.0);
  EXPECT_EQ(widest.validate(), cpt::hal::Status::kOk);
}

// As the simulator's reader (nlohmann) decodes them, so does this one.
// Each rule names the key it is about: a first leaf beyond the last is not a leaf too short.
TEST(ParamsTextReader, AFirstLeafBeyondTheLeavesIsReportedAsSuch) {
  for (const char* text : {R"({"cloverleaf": {"first_leaf": 5, "leaves": 4}})",
                           R"({"cloverleaf": {"first_leaf": 4, "leaves": 4}})",
                           R"({"cloverleaf": {"leaves": 2, "first_leaf": 7}})"}) {
    const ParamsReadResult r = verdict(text);
    EXPECT_EQ(r.error, ParamsError::kInconsistent) << text;
    EXPECT_EQ(r.key.view(), "cloverleaf.first_leaf") << text;
    EXPECT_EQ(std::string_view(r.detail),
              "must be < cloverleaf.leaves (the leaves are counted from 0)")
        << text;
  }
  EXPECT_TRUE(verdict(R"({"cloverleaf": {"first_leaf": 3, "leaves": 4}})").ok());
  // Both wrong: the first leaf is named first.
  const ParamsReadResult both =
      verdict(R"({"cloverleaf": {"first_leaf": 4, "leaves": 4, "leaf_length_m": 5}})");
  EXPECT_EQ(both.key.view(), "cloverleaf.first_leaf");
  // A leaf too short is still reported as that.
  const ParamsReadResult short_leaf = verdict(R"({"cloverleaf": {"leaf_length_m": 5}})");
  EXPECT_EQ(short_leaf.key.view(), "cloverleaf");
  EXPECT_EQ(std::string_view(short_leaf.detail),
            "leaf_length_m must exceed turning_radius_m (the vehicle turns at the far end)");
}

TEST(ParamsTextReader, AnEscapedKeyIsTheKeyItDecodesTo) {
  PayloadParams p;
  ASSERT_TRUE(read(R"({"siz": {"eps\u005ff_m": 24}})", p).ok());
  EXPECT_EQ(p.siz.eps_f_m, 24.0);
  EXPECT_EQ(verdict(R"({"siz": {"a\"b\\c\/\n": 1}})").error, ParamsError::kUnknownKey);
  EXPECT_EQ(verdict(R"({"siz": {"eps_f_m": 25, "eps\u005Ff_m": 25}})").error,
            ParamsError::kDuplicateKey);
}

TEST(ParamsTextReader, OfSeveralUnknownKeysTheFirstInByteOrderIsNamed) {
  EXPECT_EQ(verdict(R"({"siz": {"zz": 1, "aa": 1}})").key.view(), "siz.aa");
  EXPECT_EQ(verdict(R"({"zz": {}, "aa": {}})").key.view(), "aa");
}

TEST(ParamsTextReader, AKeyGivenTwiceIsFoundBeforeItsValueIsRead) {
  EXPECT_EQ(verdict(R"({"siz": {"n_min": 4, "n_min": 1.}})").error,
            ParamsError::kDuplicateKey);
}

TEST(ParamsTextReader, AnEmptyKeyIsAnUnknownKeyOfItsSection) {
  const ParamsReadResult r = verdict(R"({"siz": {"": 1}})");
  EXPECT_EQ(r.error, ParamsError::kUnknownKey);
  EXPECT_EQ(r.key.view(), "siz");
}

// Numbers as strtod and nlohmann give them to the simulator's reader.
TEST(ParamsTextReader, NumbersAtTheEdgesOfADouble) {
  PayloadParams p;
  ASSERT_TRUE(read(R"({"mission": {"depth_m": -0}})", p).ok());
  EXPECT_FALSE(std::signbit(p.mission.depth_m));  // the integer 0, not -0.0
  ASSERT_TRUE(read(R"({"mission": {"depth_m": 1e-400, "home_m": [-1e-400, 1e-310]}})", p).ok());
  EXPECT_EQ(p.mission.depth_m, 0.0);                 // below the smallest subnormal: 0
  EXPECT_TRUE(std::signbit(p.mission.home_m.x));     // -0.0
  EXPECT_EQ(p.mission.home_m.y, 1e-310);             // a subnormal is kept
  EXPECT_EQ(verdict(R"({"mission": {"depth_m": 1e400}})").error, ParamsError::kOutOfRange);
  EXPECT_EQ(verdict(R"({"mission": {"home_m": [0, -1e400]}})").error,
            ParamsError::kOutOfRange);
  std::string big = R"({"mission": {"depth_m": 1)";
  big += std::string(400, '0') + "}}";
  EXPECT_EQ(verdict(big).error, ParamsError::kOutOfRange);
  std::string tiny = R"({"mission": {"depth_m": 0.)";
  tiny += std::string(400, '0') + "1}}";
  EXPECT_TRUE(verdict(tiny).ok());
}

// A number beyond a double is refused while the text is parsed, before any key is looked up;
// it still names the key it is the value of, as the simulator's reader does.
TEST(ParamsTextReader, ANumberBeyondADoubleNamesItsKey) {
  struct Case {
    const char* text;
    const char* key;
  };
  for (const Case& c : {
           Case{R"({"mission": {"depth_m": 1e400}})", "mission.depth_m"},
           Case{R"({"mission": {"depth_m": 2, "lookahead_m": -1e400}})", "mission.lookahead_m"},
           Case{R"({"mission": {"home_m": [0, -1e400]}})", "mission.home_m"},
           Case{R"({"mission": {"home_m": [1e400, 0, 0]}})", "mission.home_m"},
           Case{R"({"siz": 1e400})", "siz"},
           Case{R"({"siz": {"n_min": 4}, "deadline": [1, 1e309]})", "deadline"},
           Case{R"({"siz": {"extra": {"deep": [1, {"x": 1e400}]}}})", "siz.extra.deep.x"},
           Case{R"({"siz": {"extra": {"a": {"b": 1}, "c": [1e400]}}})", "siz.extra.c"},
           Case{R"({"siz": {"extra": [[], {}, 1e400]}})", "siz.extra"},
           Case{"1e400", ""},  // no key: the file itself
           Case{R"([{"a": 1e400}])", "a"},
       }) {
    const std::string_view text = c.text;
    const ParamsReadResult r = verdict(text);
    EXPECT_EQ(r.error, ParamsError::kOutOfRange) << text << ": " << to_string(r.error);
    EXPECT_EQ(r.key.view(), c.key) << text;
    EXPECT_EQ(text.substr(r.offset, 2), text.find("-1e") == text.npos ? "1e" : "-1") << text;
  }
}

// RFC 8259 8.1: a JSON text is UTF-8. Every well-formed sequence is read (no key has one, so
// the file is then refused for its unknown key) ...
TEST(ParamsTextReader, WellFormedUtf8InAStringIsRead) {
  for (const char* utf8 : {"\xC2\x80", "\xC3\xA9", "\xDF\xBF", "\xE0\xA0\x80",
                           "\xE2\x82\xAC", "\xED\x9F\xBF", "\xEE\x80\x80",
                           "\xEF\xBF\xBF", "\xF0\x90\x80\x80", "\xF0\x9D\x84\x9E",
                           "\xF3\xBF\xBF\xBF", "\xF4\x8F\xBF\xBF"}) {
    const std::string key = std::string("k") + utf8;
    const ParamsReadResult r = verdict(R"({"siz": {")" + key + R"(": 1}})");
    EXPECT_EQ(r.error, ParamsError::kUnknownKey) << key;
    EXPECT_EQ(r.key.view(), "siz." + key);
    PayloadParams p;  // and in a value nobody reads but the parser
    EXPECT_EQ(read(R"({"siz": {"x": [")" + key + R"("]}})", p).error, ParamsError::kUnknownKey);
  }
}

// ... and an ill-formed one is a syntax error, found at its first byte, wherever the string
// is (a key, a value, deep in a value): a byte no sequence starts with, an overlong form, a
// surrogate, a code point above U+10FFFF, a sequence cut short.
TEST(ParamsTextReader, IllFormedUtf8InAStringIsASyntaxError) {
  for (const char* bad : {
           "\x80", "\xBF",                              // a continuation byte alone
           "\xC0\x80", "\xC1\xBF",                    // overlong 2-byte forms
           "\xE0\x80\x80", "\xE0\x9F\xBF",          // overlong 3-byte forms
           "\xF0\x80\x80\x80", "\xF0\x8F\xBF\xBF",  // overlong 4-byte forms
           "\xED\xA0\x80", "\xED\xBF\xBF",          // U+D800, U+DFFF
           "\xF4\x90\x80\x80", "\xF5\x80\x80\x80",  // above U+10FFFF
           "\xF8\x88\x80\x80\x80", "\xFE", "\xFF",
           "\xC3", "\xE2\x82", "\xF0\x9D\x84",        // cut short by the closing quote
           "\xC3\x28", "\xE2\x28\xA1", "\xF0\x9D\x28\x9E",  // a non-continuation byte
       }) {
    for (const char* before : {R"({"siz": {"k)", R"({"siz": {"x": "v)", R"({"s)",
                               R"({"siz": {"x": [{"y": 1}, "v)"}) {
      const std::string open = before;
      const std::string text = open + bad + R"(": 1}})";
      const ParamsReadResult r = verdict(text);
      EXPECT_EQ(r.error, ParamsError::kSyntax) << text;
      EXPECT_EQ(r.offset, open.size()) << text;
    }
  }
  // Cut short by the end of the text.
  EXPECT_EQ(verdict("{\"k\xF0\x9D").error, ParamsError::kSyntax);
  EXPECT_EQ(verdict("{\"k\xC3").error, ParamsError::kSyntax);
}

// A \u escape of a surrogate is half a character: a high one must be followed at once by the
// escape of a low one, and a low one must not stand alone.
TEST(ParamsTextReader, AnEscapedSurrogateMustBeAPair) {
  for (const char* good : {R"(\ud83d\ude00)", R"(\uD800\uDC00)", R"(\udbff\udfff)",
                           R"(\ud7ff)", R"(\ue000)", R"(a\ud834\udd1eb)"}) {
    const std::string text = std::string(R"({"siz": {")") + good + R"(": 1}})";
    EXPECT_EQ(verdict(text).error, ParamsError::kUnknownKey) << text;
  }
  for (const char* bad : {R"(\ud800)", R"(\udbff)", R"(\udc00)", R"(\uDFFF)",
                          R"(\ud800\u0041)", R"(\ud800\ud800)", R"(\ud800x\udc00)",
                          R"(\ud800\n)", R"(\ude00\ud83d)", R"(\ud800\udc)"}) {
    const std::string open = R"({"siz": {"k)";
    const std::string text = open + bad + R"(": 1}})";
    const ParamsReadResult r = verdict(text);
    EXPECT_EQ(r.error, ParamsError::kSyntax) << text;
    EXPECT_EQ(r.offset, open.size()) << text;  // at the backslash of the bad escape
  }
  EXPECT_EQ(verdict(R"({"siz": {"x": "\ud800"}})").error, ParamsError::kSyntax);  // a value
  EXPECT_EQ(verdict(R"({"k\ud800)").error, ParamsError::kSyntax);  // at the end of the text
}

TEST(ParamsTextReader, MalformedJsonAnywhereIsASyntaxError) {
  for (const char* text : {R"({"siz": {"x": [1,]}})", R"({"x": {,}})", R"({"x": [{"a" 1}]})",
                           R"({"siz": {"eps_f_m": -}})", R"({"siz": {"eps_f_m": 1e}})",
                           "\xEF\xBB\xBF", R"({"s\u12)", "[1, 2] x", R"({"siz": {}} ,)"}) {
    EXPECT_EQ(verdict(text).error, ParamsError::kSyntax) << text;
  }
}

TEST(ParamsTextReader, NestingBeyondItsStackIsRefusedNotFollowed) {
  std::string deep = R"({"siz": {"x": )";
  for (std::size_t i = 0; i < JsonDocument::kMaxDepth + 1; ++i) deep += "[";
  for (std::size_t i = 0; i < JsonDocument::kMaxDepth + 1; ++i) deep += "]";
  deep += "}}";
  EXPECT_EQ(verdict(deep).error, ParamsError::kTooDeep);
  std::string fits = R"({"siz": {"x": )";
  for (std::size_t i = 0; i < JsonDocument::kMaxDepth; ++i) fits += "[";
  for (std::size_t i = 0; i < JsonDocument::kMaxDepth; ++i) fits += "]";
  fits += "}}";
  EXPECT_EQ(verdict(fits).error, ParamsError::kUnknownKey);  // valid JSON, but not a key
}

TEST(ParamsTextReader, MoreValuesThanItHoldsIsACountedRefusal) {
  std::string many = R"({"siz": {)";
  for (std::size_t i = 0; i <= JsonDocument::kMaxEntries; ++i) {
    many += (i == 0 ? "" : ", ") + std::string("\"k") + std::to_string(i) + "\": 1";
  }
  many += "}}";
  EXPECT_EQ(verdict(many).error, ParamsError::kTooManyKeys);
}

TEST(ParamsTextReader, AnUnknownKeyLongerThanTheKeyBufferIsCutShort) {
  const std::string key(200, 'k');
  const ParamsReadResult r = verdict(R"({"siz": {")" + key + R"(": 1}})");
  EXPECT_EQ(r.error, ParamsError::kUnknownKey);
  EXPECT_EQ(r.key.view().size(), cpt::config::KeyPath::kCapacity - 1);
  EXPECT_EQ(r.key.view().substr(0, 6), "siz.kk");
}

// A file cut short anywhere (a write interrupted, a transfer lost) is never taken.
TEST(ParamsTextReader, EveryTruncationOfAValidFileIsRefused) {
  ASSERT_TRUE(verdict(kTunedFile).ok());
  for (std::size_t n = 0; n < kTunedFile.size(); ++n) {
    EXPECT_FALSE(verdict(kTunedFile.substr(0, n)).ok()) << "accepted the first " << n << " bytes";
  }
}

// Any single corrupted byte gives a verdict, never a crash; a refusal changes nothing.
TEST(ParamsTextReader, EveryCorruptedByteGivesAVerdictAndARefusalChangesNothing) {
  std::string text(kTunedFile);
  const PayloadParams defaults;
  const auto rejected_before = reader().rejected();
  std::uint32_t refusals = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    for (const char bad : {'\0', '"', '}', '9', '\xff'}) {
      const char kept = text[i];
      text[i] = bad;
      PayloadParams p = defaults;
      if (!read(text, p).ok()) {
        ++refusals;
        EXPECT_EQ(p.siz.eps_f_m, defaults.siz.eps_f_m);
        EXPECT_EQ(p.siz.n_min, defaults.siz.n_min);
        EXPECT_EQ(p.find_plume.trace_threshold, defaults.find_plume.trace_threshold);
      }
      text[i] = kept;
    }
  }
  EXPECT_EQ(reader().rejected() - rejected_before, refusals);  // each one counted
  EXPECT_GT(refusals, text.size());  // most corruptions break the file
}

}  // namespace
