// An output that takes its place only once complete: committed, it replaces the file at its
// path (a link's target, with that file's permissions); not committed, whatever the reason,
// the file at the path is as it was and no temporary file is left beside it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/staged_output.hpp"

namespace {

namespace fs = std::filesystem;
using cpt::sim::CommandError;
using cpt::sim::StagedOutput;

// A fresh, empty directory for one test.
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("cpt_staged_output_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string content(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(StagedOutput, CommitReplacesTheFileAndLeavesNothingElse) {
  const fs::path dir = fresh_dir("commit");
  std::ofstream(dir / "out.json") << "old\n";
  StagedOutput out((dir / "out.json").string(), "--out");
  out.stream() << "new\n";
  EXPECT_EQ(content(dir / "out.json"), "old\n");  // not yet
  out.commit();
  EXPECT_EQ(content(dir / "out.json"), "new\n");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.json"});
}

TEST(StagedOutput, CommitCreatesAFileThatWasNotThere) {
  const fs::path dir = fresh_dir("create");
  StagedOutput out((dir / "out.json").string(), "--out");
  out.stream() << "new\n";
  out.commit();
  EXPECT_EQ(content(dir / "out.json"), "new\n");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.json"});
}

TEST(StagedOutput, WithoutACommitTheFileIsAsItWasAndNothingIsLeftBeside) {
  const fs::path dir = fresh_dir("abandoned");
  std::ofstream(dir / "out.json") << "old\n";
  {
    StagedOutput out((dir / "out.json").string(), "--out");
    out.stream() << "half a result";
  }
  EXPECT_EQ(content(dir / "out.json"), "old\n");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.json"});
  { StagedOutput never((dir / "never.json").string(), "--out"); }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.json"});
}

TEST(StagedOutput, ASymbolicLinkStaysALinkToTheReplacedFile) {
  const fs::path dir = fresh_dir("link");
  std::ofstream(dir / "real.json") << "old\n";
  fs::create_symlink("real.json", dir / "link.json");
  StagedOutput out((dir / "link.json").string(), "--out");
  out.stream() << "new\n";
  out.commit();
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(content(dir / "real.json"), "new\n");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"link.json", "real.json"}));
}

// A link whose target is not there yet: the target is created and the link stays a link.
TEST(StagedOutput, ADanglingSymbolicLinkStaysALinkToTheFileItCreates) {
  const fs::path dir = fresh_dir("dangling");
  fs::create_symlink("later.json", dir / "link.json");
  StagedOutput out((dir / "link.json").string(), "--out");
  out.stream() << "new\n";
  out.commit();
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(content(dir / "later.json"), "new\n");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"later.json", "link.json"}));
}

TEST(StagedOutput, AReplacedFileKeepsItsPermissions) {
  const fs::path dir = fresh_dir("permissions");
  std::ofstream(dir / "private.json") << "old\n";
  fs::permissions(dir / "private.json", fs::perms::owner_read | fs::perms::owner_write);
  StagedOutput out((dir / "private.json").string(), "--out");
  out.stream() << "new\n";
  out.commit();
  EXPECT_EQ(fs::status(dir / "private.json").permissions(),
            fs::perms::owner_read | fs::perms::owner_write);
}

TEST(StagedOutput, APathThatCannotBeWrittenFailsAtOnceNamingTheOption) {
  const fs::path dir = fresh_dir("unwritable");
  for (const std::string& path : {std::string("/nonexistent/dir/out.json"), dir.string()}) {
    try {
      StagedOutput out(path, "--out");
      ADD_FAILURE() << path << " was opened";
    } catch (const CommandError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--out: cannot open '" + path + "' for writing", 0), 0u)
          << e.what();
    }
  }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{});
}

}  // namespace
