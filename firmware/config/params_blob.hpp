#pragma once
// The parameter blob kept in hal::ParameterStore: a 16-byte header, then a params file's text
// (the JSON that `cpt-sim tune --out` writes), so that what the board holds is what was tuned
// and can be read back by eye. The header (little-endian):
//   0  magic "CPTP"         4 bytes
//   4  format version       u16, kParamsBlobVersion
//   6  header size          u16, 16
//   8  text length          u32
//   12 CRC-32 of the text   u32 (IEEE 802.3, as zlib's crc32)
// A blob whose magic, version, length or CRC is wrong is refused before its text is read: a
// flipped bit in a digit is still valid JSON, only the CRC catches it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "firmware/app/payload_params.hpp"
#include "firmware/config/params_error.hpp"
#include "firmware/config/params_text_reader.hpp"
#include "hal/parameter_store.hpp"
#include "hal/status.hpp"

namespace cpt::config {

inline constexpr std::uint16_t kParamsBlobVersion = 1;
inline constexpr std::size_t kParamsBlobHeaderSize = 16;
// The largest blob the payload application loads (a full params file is about 2.5 KB).
inline constexpr std::size_t kMaxParamsBlobSize = 8192;

std::uint32_t crc32(std::span<const std::byte> data);

// Writes the blob of `text` into `out`; `length` receives its size. kCapacity when it does
// not fit (nothing is written then).
hal::Status encode_params_blob(std::string_view text, std::span<std::byte> out,
                               std::size_t& length);

enum class BlobError : std::uint8_t {
  kNone,
  kNoBlob,              // the store holds nothing
  kTooLarge,            // the blob exceeds kMaxParamsBlobSize
  kStoreFailed,         // the store reported an error
  kTooShort,            // shorter than its header
  kBadMagic,
  kUnsupportedVersion,
  kLengthMismatch,      // the header's text length is not what follows it
  kBadCrc,
  kBadText,             // the text is not a valid params file (see the text result)
};
const char* to_string(BlobError e);

// Checks the header and CRC of `blob`; on kNone `text` is the params file inside it.
BlobError decode_params_blob(std::span<const std::byte> blob, std::string_view& text);

struct StoredParamsResult {
  BlobError error = BlobError::kNone;
  ParamsReadResult text;  // the text's verdict, when the blob itself was sound
  bool ok() const { return error == BlobError::kNone; }
};

// Loads the stored blob, checks it and reads its text over the parameters, counting what
// it refuses. Holds the reader and an 8 KB buffer: meant to be a static object on the board.
class StoredParamsLoader {
 public:
  // `params` is unchanged unless the result is ok; kNoBlob means the built-in parameters
  // stand (not a refusal).
  [[nodiscard]] StoredParamsResult load(hal::ParameterStore& store, app::PayloadParams& params);

  std::uint32_t loaded() const { return loaded_; }
  std::uint32_t absent() const { return absent_; }
  std::uint32_t refused() const { return refused_; }  // a blob or its text refused
  std::uint32_t store_failures() const { return store_failures_; }

 private:
  StoredParamsResult read_blob(hal::ParameterStore& store, app::PayloadParams& params);

  ParamsTextReader reader_{};
  std::array<std::byte, kMaxParamsBlobSize> scratch_{};
  std::uint32_t loaded_ = 0;
  std::uint32_t absent_ = 0;
  std::uint32_t refused_ = 0;
  std::uint32_t store_failures_ = 0;
};

}  // namespace cpt::config
