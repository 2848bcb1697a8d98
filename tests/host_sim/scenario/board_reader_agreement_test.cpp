// The board's params-file reader (firmware/config, no heap) and the simulator's (nlohmann) are
// two readers of one file format: on every file, good or bad, they must give the same
// verdict, the same parameters when they accept it and the same key when they refuse it, so
// that a file tuned and flown in the simulator is what the vehicle flies.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/app/payload_params.hpp"
#include "firmware/config/params_text_reader.hpp"
#include "host_sim/scenario/firmware_params_json.hpp"
#include "host_sim/scenario/json_reader.hpp"
#include "tests/host_sim/scenario/params_verdicts.hpp"

namespace {

using cpt::app::PayloadParams;
using nlohmann::ordered_json;

using Verdict = cpt::test::ParamsVerdict;
using cpt::test::board_verdict;
using cpt::test::host_verdict;

// A full params file: every key, as the tuner writes it.
ordered_json full_file() { return cpt::sim::firmware_params_to_json(PayloadParams{}); }

struct KeyRef {
  std::string section;
  std::string key;
};

std::vector<KeyRef> keys_of(const ordered_json& file) {
  std::vector<KeyRef> keys;
  for (const auto& [section, body] : file.items()) {
    for (const auto& [key, value] : body.items()) keys.push_back({section, key});
  }
  return keys;
}

// A value for a key: mostly numbers near and beyond its range, sometimes the wrong type.
ordered_json random_value(std::mt19937_64& rng, const KeyRef& k) {
  const auto range = cpt::sim::numeric_param_key(k.section + "." + k.key);
  const double span = range ? std::max(1.0, std::abs(range->hi - range->lo)) : 10.0;
  std::uniform_int_distribution<int> pick(0, 11);
  std::uniform_real_distribution<double> near(-0.2, 1.2);
  switch (pick(rng)) {
    case 0: return nullptr;
    case 1: return "5";
    case 2: return true;
    case 3: return ordered_json::array({1, 2});
    case 4: return ordered_json::object();
    case 5: return range ? range->lo : 0.0;
    case 6: return range ? range->hi : 1.0;
    case 7: return static_cast<long long>(std::llround(near(rng) * 10.0));
    case 8: return std::llround(near(rng) * 10.0) + 0.0;  // an integer written as 4.0
    default: return (range ? range->lo : 0.0) + near(rng) * span;
  }
}

// One change to the file's structure, of one key or one section.
void mutate_structure(std::mt19937_64& rng, ordered_json& file, const std::vector<KeyRef>& keys) {
  const KeyRef& k = keys[std::uniform_int_distribution<std::size_t>(0, keys.size() - 1)(rng)];
  if (!file[k.section].is_object()) {  // an earlier change made it something else
    file[k.section] = ordered_json::object();
    return;
  }
  switch (std::uniform_int_distribution<int>(0, 9)(rng)) {
    case 0: file[k.section].erase(k.key); break;
    case 1: file[k.section][k.key + "x"] = 1; break;                // an unknown key
    case 2: file[k.section + "x"] = ordered_json::object(); break;  // an unknown section
    case 3: file[k.section] = 7; break;                             // not a section
    default: file[k.section][k.key] = random_value(rng, k); break;
  }
}

// One change to the text: a byte deleted, inserted or replaced.
void mutate_text(std::mt19937_64& rng, std::string& text) {
  constexpr std::string_view kBytes = "{}[]\",:.-+eE0123456789 \ntrufalsn\\";
  const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
  const char c = kBytes[std::uniform_int_distribution<std::size_t>(0, kBytes.size() - 1)(rng)];
  switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
    case 0: text.erase(at, 1); break;
    case 1: text.insert(at, 1, c); break;
    default: text[at] = c; break;
  }
}

// Whether the file was accepted (by both; a disagreement fails the test).
bool expect_agreement(const std::string& text, bool compare_keys) {
  const Verdict host = host_verdict(text);
  const Verdict board = board_verdict(text);
  EXPECT_EQ(host.ok, board.ok) << text << "\nhost key: " << host.key
                               << "\nboard key: " << board.key;
  EXPECT_EQ(host.params, board.params) << text;
  if (compare_keys) {
    EXPECT_EQ(host.key, board.key) << text;
  }
  return host.ok;
}

// Both verdicts occur often enough for the agreement to mean something (at least 1 % of the
// files each: most damaged files are refused, but a digit or a space changed is still good).
void expect_both_verdicts(int accepted, int total) {
  EXPECT_GT(accepted, total / 100);
  EXPECT_LT(accepted, total - total / 100);
}

TEST(BoardReaderAgreement, AFullFileGivesTheSameParameters) {
  const std::string text = full_file().dump(2);
  const Verdict board = board_verdict(text);
  ASSERT_TRUE(board.ok);
  EXPECT_EQ(board.params, host_verdict(text).params);
}

TEST(BoardReaderAgreement, OnFilesWithOneBadKeyBothNameIt) {
  std::mt19937_64 rng(20261216);
  const ordered_json base = full_file();
  const std::vector<KeyRef> keys = keys_of(base);
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    ordered_json file = base;
    mutate_structure(rng, file, keys);
    accepted += expect_agreement(file.dump(i % 2 == 0 ? -1 : 2), true) ? 1 : 0;
  }
  expect_both_verdicts(accepted, 3000);
}

TEST(BoardReaderAgreement, OnFilesWithSeveralChangesBothGiveTheSameVerdict) {
  std::mt19937_64 rng(7);
  const ordered_json base = full_file();
  const std::vector<KeyRef> keys = keys_of(base);
  int accepted = 0;
  for (int i = 0; i < 2000; ++i) {
    ordered_json file = base;
    const int changes = std::uniform_int_distribution<int>(2, 5)(rng);
    for (int c = 0; c < changes; ++c) mutate_structure(rng, file, keys);
    accepted += expect_agreement(file.dump(), false) ? 1 : 0;
  }
  expect_both_verdicts(accepted, 2000);
}

TEST(BoardReaderAgreement, OnDamagedTextBothGiveTheSameVerdict) {
  std::mt19937_64 rng(11);
  const std::string base = full_file().dump(1);
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = base;
    const int changes = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int c = 0; c < changes; ++c) mutate_text(rng, text);
    accepted += expect_agreement(text, false) ? 1 : 0;
  }
  expect_both_verdicts(accepted, 3000);
}

// A NUL byte is not JSON anywhere. nlohmann ends its input at one, so the simulator read
// "{}", a NUL and whatever followed as "{}" (found by tests/fuzz/params_readers_agree_fuzz).
TEST(BoardReaderAgreement, ANulByteAnywhereIsRefusedByBoth) {
  using namespace std::string_literals;
  for (const std::string& text : {"{}\0"s, "{}\0garbage"s, "{\"siz\": {}}\0\0\0"s,
                                  "{\"siz\": {\"eps_f_m\": 25\0}}"s, "\0{}"s}) {
    EXPECT_FALSE(expect_agreement(text, true)) << text.size() << " bytes";
  }
}

TEST(BoardReaderAgreement, OnHandWrittenEdgeCases) {
  for (const char* text : {
           "{}", "[]", "5", "", " ", "{\"siz\": {}}", "\xEF\xBB\xBF{}",
           R"({"siz": {"eps_f_m": 25, "eps_f_m": 25}})",
           R"({"siz": {"eps_f_m": -0}})", R"({"siz": {"endpoint_gap_fraction": -0.0}})",
           R"({"siz": {"eps_f_m": 1E1}})", R"({"siz": {"eps_f_m": 2.5e+1}})",
           R"({"siz": {"n_min": 18446744073709551616}})", R"({"siz": {"n_min": -3}})",
           R"({"mission": {"home_m": [1e2, -4E1]}})", R"({"mission": {"home_m": []}})",
           R"({"mission": {"home_m": [1e6, -1e6]}})", R"({"mission": {"home_m": [0, 1000000.5]}})",
           R"({"mission": {"area_min_m": [-1.5e308, -1.5e308], "area_max_m": [1.5e308, 1]}})",
           R"({"behaviour": {"beta_deg": 89.9}})", R"({"behaviour": {"beta_deg": 89.90001}})",
           R"({"detector": {"max_age_s": 0.0000004}})", "{\"siz\": {\"eps_f_m\": 25}}\n\n",
           R"({"mission": {"depth_m": -0}})", R"({"mission": {"depth_m": -0.0}})",
           R"({"mission": {"depth_m": 1e-400, "home_m": [-1e-400, 1e-310]}})",
           R"({"mission": {"depth_m": 1e400}})", R"({"siz": {"eps_f_m": -1e400}})",
           R"({"siz": {"eps\u005ff_m": 24}})", R"({"siz": {"eps\u005ff_m": 2, "eps_f_m": 3}})",
           R"({"siz": {"zz": 1, "aa": 1}})", R"({"zz": {}, "aa": {}})",
           R"({"siz": {"n_min": 4, "n_min": 1.}})", R"({"siz": {"": 1}})",
       }) {
    expect_agreement(text, true);
  }
}

// Both refuse ill-formed UTF-8 and unpaired surrogates as not JSON, and both name the key of a
// number beyond a double.
TEST(BoardReaderAgreement, OnStringsAndNumbersBeyondADouble) {
  for (const char* text : {
           "{\"siz\": {\"k\xC3\xA9\": 1}}", "{\"siz\": {\"k\xF0\x9D\x84\x9E\": 1}}",
           "{\"siz\": {\"k\xFF\": 1}}", "{\"siz\": {\"k\xC0\x80\": 1}}",
           "{\"siz\": {\"k\xED\xA0\x80\": 1}}", "{\"siz\": {\"k\xF4\x90\x80\x80\": 1}}",
           "{\"siz\": {\"k\xE2\x82\": 1}}", "{\"siz\": {\"x\": [\"\xC3\"]}}", "{\"k\xC3",
           R"({"siz": {"k\ud800": 1}})", R"({"siz": {"k\udc00": 1}})",
           R"({"siz": {"k\ud800\u0041": 1}})", R"({"siz": {"x": ["\ud800"]}})",
           R"({"siz": 1e400})", R"({"a": {"x": 1}, "b": -1e400})", R"([{"a": 1e400}])", "1e400",
           R"({"siz": {"extra": {"deep": [1, {"x": 1e400}]}}})",
           R"({"siz": {"extra": {"a": {"b": 1}, "c": [1e400]}}})",
           R"({"mission": {"home_m": [0, 1e309]}})",
       }) {
    expect_agreement(text, true);
  }
  // An escaped pair is one character to both; the key names differ only in how they are
  // written (the board names the key as written, escapes and all).
  EXPECT_FALSE(expect_agreement(R"({"siz": {"k\ud83d\ude00": 1}})", false));
}

// The params files the README points users at are what the board would fly: both readers
// accept each one and read the same parameters from it. compensated.json, drawn_source.json,
// robust.json and small_meander_50hz.json undo the simulated fluorometer's 0.5 s lag, and
// robust.json reads its traces on the sensor's own reading; the others do neither. Every file
// in examples/params/ is one of them, so a file added there is checked too.
struct ShippedFile {
  const char* name;
  double response_time_s;
  bool trace_on_sensor_reading;
};

constexpr std::array kShippedFiles{
    ShippedFile{"tuned.json", 0.0, false},       ShippedFile{"compensated.json", 0.5, false},
    ShippedFile{"robust.json", 0.5, true},       ShippedFile{"searched.json", 0.0, false},
    ShippedFile{"small_meander_50hz.json", 0.5, false},
    ShippedFile{"drawn_source.json", 0.5, false}};

TEST(BoardReaderAgreement, EveryExampleParamsFileIsOneOfTheShippedFiles) {
  std::vector<std::string> found;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(CPT_SOURCE_DIR) + "/examples/params")) {
    found.push_back(entry.path().filename().string());
  }
  std::vector<std::string> listed;
  for (const ShippedFile& file : kShippedFiles) listed.emplace_back(file.name);
  std::sort(found.begin(), found.end());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(found, listed);
}

TEST(BoardReaderAgreement, OnTheShippedExampleFilesBothReadTheSameParameters) {
  for (const ShippedFile& file : kShippedFiles) {
    const std::string text = cpt::sim::read_whole_file(std::string(CPT_SOURCE_DIR) +
                                                       "/examples/params/" + file.name);
    const Verdict host = host_verdict(text);
    const Verdict board = board_verdict(text);
    ASSERT_TRUE(host.ok) << file.name << ": " << host.key;
    EXPECT_TRUE(board.ok) << file.name << ": " << board.key;
    EXPECT_EQ(host.params, board.params) << file.name;
    const ordered_json read = ordered_json::parse(host.params);
    EXPECT_EQ(read["detector"]["response_time_s"], file.response_time_s) << file.name;
    EXPECT_EQ(read["find_plume"]["trace_on_sensor_reading"], file.trace_on_sensor_reading)
        << file.name;
  }
}

}  // namespace
