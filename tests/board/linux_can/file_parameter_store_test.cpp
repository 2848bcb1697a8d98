// The Linux board's parameter store: the blob is a file, replaced all or nothing. What was
// stored is what is loaded; nothing stored is "no data", not an error; a failed store leaves
// the old blob; and the params file the tuner writes, made into a blob, is what the board's
// loader reads back through this store.
#include "board/linux_can/file_parameter_store.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "firmware/config/params_blob.hpp"
#include "firmware/config/params_keys.hpp"

namespace {

namespace fs = std::filesystem;
using cpt::board::FileParameterStore;
using cpt::hal::Status;

// A fresh directory per test, removed after it.
class StoreDirectory {
 public:
  StoreDirectory() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") +
                          "/cpt_store_XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) ADD_FAILURE() << "mkdtemp: " << errno;
    path_ = pattern;
  }
  ~StoreDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::vector<std::byte> bytes_of(const std::string& text) {
  std::vector<std::byte> out;
  for (const char c : text) out.push_back(static_cast<std::byte>(c));
  return out;
}

std::vector<std::byte> load_all(FileParameterStore& store, Status& status,
                                std::size_t capacity = 8192) {
  std::vector<std::byte> out(capacity);
  std::size_t length = 0;
  status = store.load(out, length);
  out.resize(cpt::hal::ok(status) ? length : 0);
  return out;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(FileParameterStore, NothingStoredIsNoDataNotAnError) {
  StoreDirectory dir;
  FileParameterStore store(dir.file("params.blob"));
  ASSERT_TRUE(store.configured());
  Status status{};
  EXPECT_TRUE(load_all(store, status).empty());
  EXPECT_EQ(status, Status::kNoData);
  EXPECT_EQ(store.io_errors(), 0u);
}

TEST(FileParameterStore, WhatIsStoredIsWhatIsLoaded) {
  StoreDirectory dir;
  FileParameterStore store(dir.file("params.blob"));
  const auto blob = bytes_of(std::string("a blob\0with a NUL and \xff", 24));
  ASSERT_EQ(store.store(blob), Status::kOk);
  Status status{};
  EXPECT_EQ(load_all(store, status), blob);
  EXPECT_EQ(status, Status::kOk);
  EXPECT_FALSE(fs::exists(dir.file("params.blob.tmp")));
}

TEST(FileParameterStore, AStoreReplacesTheWholeBlob) {
  StoreDirectory dir;
  FileParameterStore store(dir.file("params.blob"));
  ASSERT_EQ(store.store(bytes_of(std::string(500, 'x'))), Status::kOk);
  ASSERT_EQ(store.store(bytes_of("short")), Status::kOk);
  Status status{};
  EXPECT_EQ(load_all(store, status), bytes_of("short"));
}

TEST(FileParameterStore, AnEmptyBlobIsStoredAndLoadedAsEmpty) {
  StoreDirectory dir;
  FileParameterStore store(dir.file("params.blob"));
  ASSERT_EQ(store.store({}), Status::kOk);
  std::array<std::byte, 4> out{};
  std::size_t length = 99;
  EXPECT_EQ(store.load(out, length), Status::kOk);
  EXPECT_EQ(length, 0u);
}

TEST(FileParameterStore, ABlobLargerThanTheBufferIsRefusedAndNothingIsCopied) {
  StoreDirectory dir;
  FileParameterStore store(dir.file("params.blob"));
  ASSERT_EQ(store.store(bytes_of("0123456789")), Status::kOk);
  std::array<std::byte, 9> out{};
  std::size_t length = 7;
  EXPECT_EQ(store.load(out, length), Status::kCapacity);
  EXPECT_EQ(length, 7u);
  for (const std::byte b : out) EXPECT_EQ(b, std::byte{0});
  std::array<std::byte, 10> exact{};
  EXPECT_EQ(store.load(exact, length), Status::kOk);
  EXPECT_EQ(length, 10u);
}

TEST(FileParameterStore, ATemporaryFileLeftByAPowerCutIsNeverRead) {
  StoreDirectory dir;
  FileParameterStore store(dir.file("params.blob"));
  ASSERT_EQ(store.store(bytes_of("old")), Status::kOk);
  write_file(dir.file("params.blob.tmp"), "half a new bl");
  Status status{};
  EXPECT_EQ(load_all(store, status), bytes_of("old"));
  ASSERT_EQ(store.store(bytes_of("new")), Status::kOk);
  EXPECT_EQ(load_all(store, status), bytes_of("new"));
  EXPECT_FALSE(fs::exists(dir.file("params.blob.tmp")));
}

TEST(FileParameterStore, AFailedStoreLeavesTheOldBlobAndSaysWhy) {
  StoreDirectory dir;
  FileParameterStore store(dir.file("params.blob"));
  ASSERT_EQ(store.store(bytes_of("old")), Status::kOk);
  // The temporary file cannot be created where a directory has its name.
  fs::create_directory(dir.file("params.blob.tmp"));
  EXPECT_EQ(store.store(bytes_of("new")), Status::kIoError);
  EXPECT_EQ(store.last_errno(), EISDIR);
  EXPECT_EQ(store.io_errors(), 1u);        // one failed call, counted once
  EXPECT_EQ(store.temporaries_left(), 1u);  // and the directory is still there
  Status status{};
  EXPECT_EQ(load_all(store, status), bytes_of("old"));
}

TEST(FileParameterStore, ALinkAtTheTemporaryNameIsRemovedNotWrittenThrough) {
  StoreDirectory dir;
  write_file(dir.file("elsewhere"), "keep me");
  fs::create_symlink(dir.file("elsewhere"), dir.file("params.blob.tmp"));
  FileParameterStore store(dir.file("params.blob"));
  ASSERT_EQ(store.store(bytes_of("new")), Status::kOk);
  std::ifstream in(dir.file("elsewhere"), std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep me");
  EXPECT_FALSE(fs::is_symlink(dir.file("params.blob")));
  Status status{};
  EXPECT_EQ(load_all(store, status), bytes_of("new"));
}

TEST(FileParameterStore, AFifoWhereTheBlobShouldBeIsRefusedWithoutBlocking) {
  StoreDirectory dir;
  ASSERT_EQ(::mkfifo(dir.file("params.blob").c_str(), 0600), 0);
  FileParameterStore store(dir.file("params.blob"));
  Status status{};
  load_all(store, status);  // a blocking open would wait here for a writer forever
  EXPECT_EQ(status, Status::kIoError);
  EXPECT_EQ(store.last_errno(), EINVAL);
}

// The bytes read must be the size the file had when it was opened: a file written in place
// while it is read (it grew or shrank) is not one blob. A file of the kernel's, whose size
// (0) says nothing of its content, shows the check without a second writer.
TEST(FileParameterStore, BytesReadThatAreNotTheFilesSizeAreCorruptNotABlob) {
  struct stat info {};
  ASSERT_EQ(::stat("/proc/self/status", &info), 0);
  ASSERT_TRUE(S_ISREG(info.st_mode));
  ASSERT_EQ(info.st_size, 0);
  FileParameterStore store("/proc/self/status");
  std::array<std::byte, 8192> out{};
  std::size_t length = 7;
  EXPECT_EQ(store.load(out, length), Status::kCorrupt);
  EXPECT_EQ(length, 7u);  // left as it was
  EXPECT_EQ(store.io_errors(), 0u);
}

TEST(FileParameterStore, AMissingDirectoryIsAnIoError) {
  StoreDirectory dir;
  FileParameterStore store(dir.file("no/such/dir/params.blob"));
  EXPECT_EQ(store.store(bytes_of("x")), Status::kIoError);
  EXPECT_EQ(store.last_errno(), ENOENT);
  EXPECT_EQ(store.io_errors(), 1u);
  Status status{};
  load_all(store, status);
  EXPECT_EQ(status, Status::kNoData);  // nothing there: the built-in parameters stand
}

TEST(FileParameterStore, ADirectoryWhereTheBlobShouldBeIsAnIoError) {
  StoreDirectory dir;
  fs::create_directory(dir.file("params.blob"));
  FileParameterStore store(dir.file("params.blob"));
  Status status{};
  load_all(store, status);
  EXPECT_EQ(status, Status::kIoError);
  EXPECT_EQ(store.last_errno(), EISDIR);
  EXPECT_EQ(store.io_errors(), 1u);
}

TEST(FileParameterStore, UnusablePathsAreRefusedOnEveryCall) {
  const std::string too_long(FileParameterStore::kMaxPathLength + 1, 'p');
  for (const std::string& path :
       {std::string(), std::string("/var/lib/cpt/"), too_long, std::string("a\0b", 3)}) {
    FileParameterStore store(path);
    EXPECT_FALSE(store.configured()) << path.size();
    std::array<std::byte, 4> out{};
    std::size_t length = 0;
    EXPECT_EQ(store.load(out, length), Status::kInvalidArgument);
    EXPECT_EQ(store.store(out), Status::kInvalidArgument);
  }
  EXPECT_TRUE(FileParameterStore(std::string(FileParameterStore::kMaxPathLength, 'p')).configured());
}

TEST(FileParameterStore, ABareFileNameIsInTheWorkingDirectory) {
  StoreDirectory dir;
  const fs::path before = fs::current_path();
  fs::current_path(dir.file(""));
  FileParameterStore store("params.blob");
  const Status stored = store.store(bytes_of("here"));
  fs::current_path(before);
  ASSERT_EQ(stored, Status::kOk);
  std::ifstream in(dir.file("params.blob"), std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "here");
}

// --- the blob of a params file, through this store and the firmware's loader ---

// Every parameter as a number, in key order, to compare two sets.
class Flattened {
 public:
  explicit Flattened(std::vector<double>& out) : out_(out) {}
  void number(const char*, double& v, double, double,
              cpt::config::Bound = cpt::config::Bound::kInclusive) { out_.push_back(v); }
  void degrees(const char*, double& v, double, double) { out_.push_back(v); }
  void seconds_as_us(const char*, std::uint64_t& v, double, double) {
    out_.push_back(static_cast<double>(v));
  }
  template <typename Int>
  void integer(const char*, Int& v, long long, long long) { out_.push_back(static_cast<double>(v)); }
  void boolean(const char*, bool& v) { out_.push_back(v ? 1 : 0); }
  void point(const char*, double& x, double& y, double) {
    out_.push_back(x);
    out_.push_back(y);
  }
  Flattened child(const char*) { return Flattened(out_); }
  void finish() const {}

 private:
  std::vector<double>& out_;
};

std::vector<double> flatten(cpt::app::PayloadParams p) {
  std::vector<double> out;
  Flattened v(out);
  cpt::config::visit_all(v, p);
  return out;
}

std::string tuned_example() {
  std::ifstream in(std::string(CPT_SOURCE_DIR) + "/examples/params/tuned.json", std::ios::binary);
  EXPECT_TRUE(in.good()) << "examples/params/tuned.json not found";
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::byte> blob_of(const std::string& text) {
  std::vector<std::byte> blob(text.size() + cpt::config::kParamsBlobHeaderSize);
  std::size_t length = 0;
  EXPECT_EQ(cpt::config::encode_params_blob(text, blob, length), Status::kOk);
  return blob;
}

cpt::config::StoredParamsLoader& loader() {
  static cpt::config::StoredParamsLoader l;  // 8 KB: a static object, as on the board
  return l;
}

TEST(BoardParamsLoading, TheBoardLoadsTheTunedExampleThroughItsFile) {
  const std::string text = tuned_example();
  StoreDirectory dir;
  FileParameterStore store(dir.file("params.blob"));
  ASSERT_EQ(store.store(blob_of(text)), Status::kOk);

  cpt::app::PayloadParams loaded{};
  const auto result = loader().load(store, loaded);
  ASSERT_TRUE(result.ok()) << cpt::config::to_string(result.error);

  cpt::app::PayloadParams direct{};
  cpt::config::ParamsTextReader reader;
  ASSERT_TRUE(reader.read(text, direct).ok());
  EXPECT_EQ(flatten(loaded), flatten(direct));
  EXPECT_NE(flatten(loaded), flatten(cpt::app::PayloadParams{}));  // the file changed something
}

TEST(BoardParamsLoading, ADamagedFileOnTheDiskIsRefusedAndTheBuiltInParametersStand) {
  StoreDirectory dir;
  const std::string path = dir.file("params.blob");
  FileParameterStore store(path);
  ASSERT_EQ(store.store(blob_of(tuned_example())), Status::kOk);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(40);
    const int was = f.get();
    f.seekp(40);
    f.put(was == '7' ? '8' : '7');  // one byte of the text changed, as a bad flash cell would
  }
  cpt::app::PayloadParams params{};
  const std::uint32_t refused_before = loader().refused();
  EXPECT_EQ(loader().load(store, params).error, cpt::config::BlobError::kBadCrc);
  EXPECT_EQ(loader().refused(), refused_before + 1);
  EXPECT_EQ(flatten(params), flatten(cpt::app::PayloadParams{}));

  write_file(path, "");  // a file truncated to nothing
  EXPECT_EQ(loader().load(store, params).error, cpt::config::BlobError::kTooShort);
}

}  // namespace
