// The parameter blob in the board's ParameterStore: a params file behind a versioned header
// with a CRC. What was stored is what is loaded; a blob damaged anywhere, even by one bit, is
// refused before its text is read, and the built-in parameters stand.
#include "firmware/config/params_blob.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace {

using cpt::app::PayloadParams;
using cpt::config::BlobError;
using cpt::config::ParamsError;
using cpt::hal::Status;

constexpr std::string_view kFile =
    R"({"siz": {"eps_f_m": 20.05, "n_min": 4}, "cloverleaf": {"leaf_length_m": 15.25}})";
// python3 -c 'import zlib; print(hex(zlib.crc32(KFILE.encode())))'
constexpr std::uint32_t kFileZlibCrc32 = 0x5f560a55u;

// A store that keeps one blob in memory, as the Linux board's file would.
class BlobStore final : public cpt::hal::ParameterStore {
 public:
  Status load(std::span<std::byte> out, std::size_t& length) override {
    if (blob_.empty()) return Status::kNoData;
    if (blob_.size() > out.size()) return Status::kCapacity;
    for (std::size_t i = 0; i < blob_.size(); ++i) out[i] = blob_[i];
    length = blob_.size();
    return Status::kOk;
  }
  Status store(std::span<const std::byte> blob) override {
    blob_.assign(blob.begin(), blob.end());
    return Status::kOk;
  }
  std::vector<std::byte>& bytes() { return blob_; }

 private:
  std::vector<std::byte> blob_;
};

std::vector<std::byte> blob_of(std::string_view text) {
  std::vector<std::byte> out(text.size() + cpt::config::kParamsBlobHeaderSize);
  std::size_t length = 0;
  EXPECT_EQ(cpt::config::encode_params_blob(text, out, length), Status::kOk);
  EXPECT_EQ(length, out.size());
  return out;
}

struct Loaded {
  cpt::config::StoredParamsResult result;
  PayloadParams params;
};

// The loader holds an 8 KB buffer: one per test binary, as on the board.
cpt::config::StoredParamsLoader& loader() {
  static cpt::config::StoredParamsLoader l;
  return l;
}

Loaded load(cpt::hal::ParameterStore& store) {
  Loaded out;
  out.result = loader().load(store, out.params);
  return out;
}

TEST(Crc32, IsTheIeeeCrcOfZlibAndEthernet) {
  const std::string_view check = "123456789";
  EXPECT_EQ(cpt::config::crc32(std::as_bytes(std::span(check.data(), check.size()))),
            0xCBF43926u);
  EXPECT_EQ(cpt::config::crc32({}), 0u);
}

TEST(ParamsBlob, WhatIsStoredIsWhatIsLoaded) {
  BlobStore store;
  ASSERT_EQ(store.store(blob_of(kFile)), Status::kOk);
  const Loaded l = load(store);
  ASSERT_TRUE(l.result.ok()) << to_string(l.result.error);
  EXPECT_EQ(l.params.siz.eps_f_m, 20.05);
  EXPECT_EQ(l.params.siz.n_min, 4);
  EXPECT_EQ(l.params.cloverleaf.leaf_length_m, 15.25);
}

TEST(ParamsBlob, TheHeaderIsMagicVersionSizeLengthAndCrc) {
  const std::vector<std::byte> b = blob_of(kFile);
  EXPECT_EQ(b[0], std::byte{'C'});
  EXPECT_EQ(b[3], std::byte{'P'});
  EXPECT_EQ(std::to_integer<int>(b[4]), cpt::config::kParamsBlobVersion);
  EXPECT_EQ(std::to_integer<int>(b[6]), 16);
  EXPECT_EQ(std::to_integer<std::size_t>(b[8]), kFile.size());  // under 256 bytes
  EXPECT_EQ(static_cast<char>(b[16]), '{');  // the text follows, readable as it is
}

TEST(ParamsBlob, NothingStoredLeavesTheBuiltInParameters) {
  BlobStore store;
  const Loaded l = load(store);
  EXPECT_EQ(l.result.error, BlobError::kNoBlob);
  EXPECT_EQ(l.params.siz.eps_f_m, PayloadParams{}.siz.eps_f_m);
}

TEST(ParamsBlob, EverySingleBitFlipIsRefused) {
  const std::vector<std::byte> good = blob_of(kFile);
  BlobStore store;
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (unsigned bit = 0; bit < 8; ++bit) {
      store.bytes() = good;
      store.bytes()[i] ^= static_cast<std::byte>(1u << bit);
      const Loaded l = load(store);
      ASSERT_FALSE(l.result.ok()) << "byte " << i << " bit " << bit;
      EXPECT_EQ(l.params.siz.eps_f_m, PayloadParams{}.siz.eps_f_m);
    }
  }
}

TEST(ParamsBlob, ACutOrPaddedBlobIsRefused) {
  BlobStore store;
  const std::vector<std::byte> good = blob_of(kFile);
  store.bytes().assign(good.begin(), good.begin() + 10);
  EXPECT_EQ(load(store).result.error, BlobError::kTooShort);
  store.bytes().assign(good.begin(), good.end() - 1);
  EXPECT_EQ(load(store).result.error, BlobError::kLengthMismatch);
  store.bytes() = good;
  store.bytes().push_back(std::byte{' '});
  EXPECT_EQ(load(store).result.error, BlobError::kLengthMismatch);
}

TEST(ParamsBlob, AnotherFormatOrVersionIsRefused) {
  BlobStore store;
  store.bytes() = blob_of(kFile);
  store.bytes()[0] = std::byte{'X'};
  EXPECT_EQ(load(store).result.error, BlobError::kBadMagic);
  store.bytes() = blob_of(kFile);
  store.bytes()[4] = std::byte{2};
  EXPECT_EQ(load(store).result.error, BlobError::kUnsupportedVersion);
}

TEST(ParamsBlob, ASoundBlobWithABadFileSaysWhichKey) {
  BlobStore store;
  ASSERT_EQ(store.store(blob_of(R"({"siz": {"eps_f_m": -1}})")), Status::kOk);
  const Loaded l = load(store);
  EXPECT_EQ(l.result.error, BlobError::kBadText);
  EXPECT_EQ(l.result.text.error, ParamsError::kOutOfRange);
  EXPECT_EQ(l.result.text.key.view(), "siz.eps_f_m");
}

TEST(ParamsBlob, ABlobLargerThanTheBufferIsRefused) {
  BlobStore store;
  store.bytes().resize(cpt::config::kMaxParamsBlobSize + 1);
  EXPECT_EQ(load(store).result.error, BlobError::kTooLarge);
}

// A store that misbehaves: says it holds more than the buffer, or fails outright.
class BrokenStore final : public cpt::hal::ParameterStore {
 public:
  Status load(std::span<std::byte> out, std::size_t& length) override {
    length = out.size() + extra;
    return status;
  }
  Status store(std::span<const std::byte>) override { return Status::kIoError; }
  Status status = Status::kOk;
  std::size_t extra = 1;
};

TEST(ParamsBlob, AStoreThatOverstatesOrFailsIsNotTrusted) {
  BrokenStore overstates;
  EXPECT_EQ(load(overstates).result.error, BlobError::kTooLarge);
  BrokenStore fails;
  fails.status = Status::kIoError;
  EXPECT_EQ(load(fails).result.error, BlobError::kStoreFailed);
  BlobStore empty_blob;
  empty_blob.bytes().clear();
  empty_blob.bytes().push_back(std::byte{'{'});
  EXPECT_EQ(load(empty_blob).result.error, BlobError::kTooShort);
}

TEST(ParamsBlob, EveryOutcomeIsCounted) {
  const auto loaded = loader().loaded();
  const auto absent = loader().absent();
  const auto refused = loader().refused();
  const auto failures = loader().store_failures();
  BlobStore store;
  (void)load(store);  // nothing stored
  ASSERT_EQ(store.store(blob_of(kFile)), Status::kOk);
  (void)load(store);
  store.bytes()[20] ^= std::byte{0x04};  // a CRC mismatch
  (void)load(store);
  ASSERT_EQ(store.store(blob_of(R"({"siz": {"n_min": 0}})")), Status::kOk);
  (void)load(store);  // sound blob, bad text
  BrokenStore fails;
  fails.status = Status::kIoError;
  (void)load(fails);
  EXPECT_EQ(loader().loaded(), loaded + 1);
  EXPECT_EQ(loader().absent(), absent + 1);
  EXPECT_EQ(loader().refused(), refused + 2);
  EXPECT_EQ(loader().store_failures(), failures + 1);
}

// The CRC field, against zlib's crc32 of the same text (computed outside this code).
TEST(ParamsBlob, TheCrcFieldIsZlibsCrc32OfTheText) {
  const std::vector<std::byte> b = blob_of(kFile);
  const std::uint32_t field = std::to_integer<std::uint32_t>(b[12]) |
                              std::to_integer<std::uint32_t>(b[13]) << 8 |
                              std::to_integer<std::uint32_t>(b[14]) << 16 |
                              std::to_integer<std::uint32_t>(b[15]) << 24;
  EXPECT_EQ(field, kFileZlibCrc32);
}

TEST(ParamsBlob, EncodingIntoTooSmallABufferWritesNothing) {
  std::array<std::byte, 20> small{};
  std::size_t length = 99;
  EXPECT_EQ(cpt::config::encode_params_blob(kFile, small, length), Status::kCapacity);
  EXPECT_EQ(length, 0u);
  EXPECT_EQ(small[0], std::byte{0});
}

}  // namespace
