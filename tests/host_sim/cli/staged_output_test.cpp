// An output that takes its place only once complete: committed, it replaces the file at its
// path (a link's target, with that file's permissions); not committed, whatever the reason,
// the file at the path is as it was and no temporary file is left beside it.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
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

// A loop of links names no file (open() fails with ELOOP): refused, and the links stay.
TEST(StagedOutput, ALoopOfSymbolicLinksIsRefusedAndLeftAsItIs) {
  const fs::path dir = fresh_dir("loop");
  fs::create_symlink(dir / "b", dir / "a");
  fs::create_symlink(dir / "a", dir / "b");
  try {
    StagedOutput out((dir / "a").string(), "--csv");
    ADD_FAILURE() << "a loop was opened";
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("too many levels of symbolic links"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_symlink(dir / "a"));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a", "b"}));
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

// One of the process's own descriptors (/dev/stdout, /dev/fd/N) is the file or pipe the
// shell opened, with the command's other output in it: the output is written to that
// descriptor, after what is there, and the file is neither staged beside nor replaced.
TEST(StagedOutput, AnOpenDescriptorIsWrittenThroughNotReplaced) {
  const fs::path dir = fresh_dir("descriptor");
  const fs::path file = dir / "redirected.txt";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, "summary\n", 8), 8);
  struct stat before {};
  ASSERT_EQ(::fstat(fd, &before), 0);
  for (const std::string& path : {"/dev/fd/" + std::to_string(fd),
                                  "/proc/self/fd/" + std::to_string(fd)}) {
    StagedOutput out(path, "--csv");
    out.stream() << "csv " << path << '\n';
    out.commit();
  }
  ::close(fd);
  EXPECT_EQ(content(file), "summary\ncsv /dev/fd/" + std::to_string(fd) + "\ncsv /proc/self/fd/" +
                               std::to_string(fd) + "\n");
  struct stat after {};
  ASSERT_EQ(::stat(file.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);  // the file the descriptor holds, not a new one
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"redirected.txt"});
}

TEST(StagedOutput, ADescriptorNotOpenForWritingIsRefusedAtOnce) {
  const int fd = ::open("/dev/null", O_RDONLY);
  ASSERT_GE(fd, 0);
  const std::string path = "/dev/fd/" + std::to_string(fd);
  try {
    StagedOutput out(path, "--csv");
    ADD_FAILURE() << path << " was opened";
  } catch (const CommandError& e) {
    EXPECT_EQ(std::string(e.what()), "--csv: cannot open '" + path + "' for writing (descriptor " +
                                         std::to_string(fd) + " is not open for writing)");
  }
  ::close(fd);
}

}  // namespace
