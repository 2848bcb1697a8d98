// Reading a scenario or params file whole: the bytes as they are, or one error that names the
// file and the reason ("FILE: reason", which cpt-sim prints after "cpt-sim: error: ").
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "host_sim/scenario/json_reader.hpp"

namespace {

using cpt::sim::read_whole_file;
using cpt::sim::ScenarioError;

std::filesystem::path scratch_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("cpt_json_reader_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// The message read_whole_file(path) throws, or "" when it reads the file.
std::string refusal(const std::string& path) {
  try {
    (void)read_whole_file(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadWholeFile, GivesTheBytesAsTheyAre) {
  const std::string path = (scratch_dir() / "bytes.json").string();
  const std::string bytes = std::string("{\"a\": 1}\r\n\0tail", 15);
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(read_whole_file(path), bytes);
}

TEST(ReadWholeFile, AMissingFileCannotBeOpened) {
  const std::string path = (scratch_dir() / "missing.json").string();
  EXPECT_EQ(refusal(path), path + ": cannot open file");
}

// A directory opens like a file on Linux; its first read fails. The error still names it.
TEST(ReadWholeFile, ADirectoryIsNamedAsOne) {
  const std::string dir = (scratch_dir() / "dir.json").string();
  std::filesystem::create_directories(dir);
  EXPECT_EQ(refusal(dir), dir + ": is a directory");
  EXPECT_EQ(refusal(dir + "/"), dir + "/: is a directory");
}

// A file is read up to its limit and no further: exactly the limit is read (across the
// reader's 64 KiB chunks too), one byte more is refused, and an endless device is refused
// after one byte past the limit instead of filling the memory.
TEST(ReadWholeFile, AFileLargerThanItsLimitIsRefused) {
  const std::string path = (scratch_dir() / "limit.json").string();
  const std::string bytes(200'000, 'x');
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(read_whole_file(path, bytes.size()), bytes);
  try {
    (void)read_whole_file(path, bytes.size() - 1);
    FAIL() << "read past its limit";
  } catch (const cpt::sim::InputTooLarge& e) {
    EXPECT_EQ(std::string(e.what()), path + ": more than 199999 bytes");
  }
  try {
    (void)read_whole_file("/dev/zero", 100);
    FAIL() << "/dev/zero was read";
  } catch (const cpt::sim::InputTooLarge& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: more than 100 bytes");
  }
  EXPECT_EQ(refusal("/dev/zero"), "/dev/zero: more than 67108864 bytes");  // the default
}

TEST(ParseJsonFile, ReportsTheReadersErrors) {
  const std::string dir = (scratch_dir() / "parsed_dir.json").string();
  std::filesystem::create_directories(dir);
  try {
    (void)cpt::sim::parse_json_file(dir);
    FAIL() << "a directory was parsed";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory");
  }
}

}  // namespace
