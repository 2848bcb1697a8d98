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
using cpt::test::run_cpt_sim_in;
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

// The blob would replace the very file it is made of, however the path is spelt.
TEST(ParamsBlobCli, AnOutNamingTheParamsFileIsRefusedAndTheFileKept) {
  const std::string text = read_text_file(CPT_EXAMPLES_DIR "/params/tuned.json");
  const std::string file = write_temp_file("victim.json", text);
  const std::string link = temp_path("victim_link.json");
  std::filesystem::create_symlink(file, link);
  for (const std::string& out : {file, link}) {
    expect_refused(run_cpt_sim({"params-blob", file, "--out", out}),
                   "--out and FILE name the same file");
    EXPECT_EQ(read_text_file(file), text) << out;
  }
}

// "" is not "no file", and "-" is not stdout here: each is refused naming the option, and
// no file named "-" appears.
TEST(ParamsBlobCli, AnEmptyOrDashOutIsRefused) {
  const std::string tuned = CPT_EXAMPLES_DIR "/params/tuned.json";
  expect_refused(run_cpt_sim({"params-blob", tuned, "--out", ""}), "--out: empty file name");
  expect_refused(run_cpt_sim_in(cpt::test::temp_dir_path(), {"params-blob", tuned, "--out", "-"}),
                 "--out: '-' is not stdout here");
  EXPECT_FALSE(std::filesystem::exists(cpt::test::temp_dir_path() + "/-"));
}

// A new blob is written beside the old one and renamed over it, never written into it: a
// write that fails then leaves the old blob whole, and a board that reads the file sees the
// old blob or the new one. Shown with a second name (a hard link) for the old blob's file,
// which keeps the old bytes: written in place, it would hold the new ones (or half of them).
TEST(ParamsBlobCli, ABlobTakesTheOldOnesPlaceByRenameNotByRewriting) {
  const std::string old_blob = "an old blob";
  const std::string blob = write_temp_file("replaced.blob", old_blob);
  const std::string second_name = temp_path("replaced_hard_link.blob");
  std::filesystem::create_hard_link(blob, second_name);
  ASSERT_EQ(run_cpt_sim({"params-blob", CPT_EXAMPLES_DIR "/params/tuned.json", "--out", blob})
                .status,
            0);
  EXPECT_EQ(read_text_file(blob).substr(0, 4), "CPTP");
  EXPECT_EQ(read_text_file(second_name), old_blob);
  for (const auto& entry : std::filesystem::directory_iterator(cpt::test::temp_dir_path())) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

// /dev/zero, given by mistake, is read no further than the largest blob the board loads (or
// the largest text a blob holds), then refused: not read until the memory runs out.
TEST(ParamsBlobCli, AnEndlessInputIsRefusedAfterTheMostABlobHolds) {
  expect_refused(run_cpt_sim({"params-blob", "--check", "/dev/zero"}),
                 "/dev/zero: more than 8192 bytes, the most the board loads");
  expect_refused(run_cpt_sim({"params-blob", "/dev/zero", "--out", temp_path("zero.blob")}),
                 "/dev/zero: more than 8176 bytes, the most a parameter blob's text holds");
}

// A blob sent to stdout (`--out /dev/stdout > x.blob`, or into a pipe) is the blob alone:
// the confirmation goes to stderr, where it cannot become part of it.
TEST(ParamsBlobCli, ABlobOnStdoutIsTheBlobAlone) {
  const auto r = run_cpt_sim({"params-blob", CPT_EXAMPLES_DIR "/params/tuned.json", "--out",
                              "/dev/stdout"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read_text_file(CPT_EXAMPLES_DIR "/params/tuned.json");
  ASSERT_EQ(r.out.size(), text.size() + 16);
  EXPECT_EQ(r.out.substr(0, 4), "CPTP");
  EXPECT_EQ(r.out.substr(16), text);
  EXPECT_NE(r.err.find("wrote /dev/stdout (1921 bytes"), std::string::npos) << r.err;
  const std::string blob = write_temp_file("from_stdout.blob", r.out);
  EXPECT_EQ(run_cpt_sim({"params-blob", "--check", blob}).status, 0);
}

}  // namespace
