// `cpt-sim params-blob` as a user meets it before flashing: a good params file becomes a blob
// that reads back as the board reads it; a file the board would refuse, or a damaged blob, is
// refused with the key or the reason, status 2, and no blob written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_command.hpp"

namespace {

using cpt::test::read_text_file;
using cpt::test::run_cpt_sim;
using cpt::test::write_temp_file;

// A path in the test's temporary directory where no file is yet.
std::string temp_path(const std::string& name) {
  const std::filesystem::path probe = write_temp_file(name + ".probe", "");
  std::filesystem::remove(probe.parent_path() / name);
  return (probe.parent_path() / name).string();
}

void expect_refused(const cpt::test::CommandResult& r, const std::string& must_mention) {
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(must_mention), std::string::npos) << r.err;
}

TEST(ParamsBlobCli, TheTunedExampleBecomesABlobThatReadsBack) {
  const std::string blob = temp_path("tuned.blob");
  const auto made = run_cpt_sim({"params-blob", CPT_EXAMPLES_DIR "/params/tuned.json",
                                 "--out", blob});
  ASSERT_EQ(made.status, 0) << made.err;
  EXPECT_NE(made.out.find("wrote"), std::string::npos);
  const std::string bytes = read_text_file(blob);
  const std::string text = read_text_file(CPT_EXAMPLES_DIR "/params/tuned.json");
  ASSERT_EQ(bytes.size(), text.size() + 16);
  EXPECT_EQ(bytes.substr(0, 4), "CPTP");
  EXPECT_EQ(bytes.substr(16), text);  // the file itself, readable in the blob
  const auto checked = run_cpt_sim({"params-blob", "--check", blob});
  EXPECT_EQ(checked.status, 0) << checked.err;
  EXPECT_NE(checked.out.find("a valid parameter blob"), std::string::npos);
}

TEST(ParamsBlobCli, AFileTheBoardWouldRefuseMakesNoBlob) {
  const std::string file = write_temp_file("bad.json", R"({"siz": {"eps_f_m": -1}})");
  const std::string blob = temp_path("bad.blob");
  expect_refused(run_cpt_sim({"params-blob", file, "--out", blob}),
                 "siz.eps_f_m: out of range (byte 20)");
  EXPECT_FALSE(std::filesystem::exists(blob));
  const std::string twice = write_temp_file("twice.json", R"({"siz": {"n_min": 4, "n_min": 5}})");
  expect_refused(run_cpt_sim({"params-blob", twice, "--out", blob}), "siz.n_min: given twice");
  const std::string rule = write_temp_file("rule.json", R"({"siz": {"n_min": 9, "n_ini": 6}})");
  expect_refused(run_cpt_sim({"params-blob", rule, "--out", blob}),
                 "siz.n_min: must be <= siz.n_ini");
}

TEST(ParamsBlobCli, ADamagedBlobIsRefusedWithTheReason) {
  const std::string blob = temp_path("damaged.blob");
  ASSERT_EQ(run_cpt_sim({"params-blob", CPT_EXAMPLES_DIR "/params/tuned.json", "--out", blob})
                .status,
            0);
  std::string bytes = read_text_file(blob);
  bytes[100] = static_cast<char>(bytes[100] ^ 0x01);
  const std::string damaged = write_temp_file("flipped.blob", bytes);
  expect_refused(run_cpt_sim({"params-blob", "--check", damaged}), "CRC mismatch");
  expect_refused(run_cpt_sim({"params-blob", "--check", CPT_EXAMPLES_DIR "/params/tuned.json"}),
                 "not a parameter blob");
}

TEST(ParamsBlobCli, NeedsExactlyOneOfOutAndCheck) {
  expect_refused(run_cpt_sim({"params-blob", CPT_EXAMPLES_DIR "/params/tuned.json"}),
                 "give --out BLOB, or --check");
  expect_refused(run_cpt_sim({"params-blob", "missing.json", "--out", temp_path("x.blob")}),
                 "missing.json: cannot open file");
}

}  // namespace
