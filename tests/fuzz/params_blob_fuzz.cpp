// Fuzz target: the parameter blob the board keeps (firmware/config/params_blob) and its
// loader, on any bytes, taken two ways:
//  - as a blob: decoding never reads past it, and a blob it accepts holds its text right
//    after the header, to the blob's end; StoredParamsLoader, given it in a store, refuses it
//    as the decoder does (too large for its buffer first), or, when it decodes, gives the
//    verdict the reader gives its text, leaving the parameters alone whenever it refuses;
//  - as a params file's text, wrapped in a blob: decoding gives the same text back, a flipped
//    bit anywhere in the blob is refused (CRC-32 catches every single-bit error, the header
//    checks the rest), and StoredParamsLoader gives the verdict and the parameters that
//    ParamsTextReader gives the text, leaving the parameters alone when it refuses, and
//    counting each load once.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>

#include "firmware/app/payload_params.hpp"
#include "firmware/config/params_blob.hpp"
#include "firmware/config/params_text_reader.hpp"
#include "hal/parameter_store.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/params_fingerprint.hpp"

namespace {

using cpt::app::PayloadParams;
using cpt::config::BlobError;
namespace config = cpt::config;
namespace hal = cpt::hal;

// A store in memory holding one blob; one larger than the loader's limit is kept as its size
// only, and loads as kCapacity, as the board's file store reports it.
class MemoryStore final : public hal::ParameterStore {
 public:
  explicit MemoryStore(std::span<const std::byte> blob) : length_(blob.size()) {
    if (blob.size() <= bytes_.size()) std::memcpy(bytes_.data(), blob.data(), blob.size());
  }
  hal::Status load(std::span<std::byte> out, std::size_t& length) override {
    if (length_ > out.size() || length_ > bytes_.size()) return hal::Status::kCapacity;
    std::memcpy(out.data(), bytes_.data(), length_);
    length = length_;
    return hal::Status::kOk;
  }
  hal::Status store(std::span<const std::byte>) override { return hal::Status::kIoError; }

 private:
  std::array<std::byte, config::kMaxParamsBlobSize> bytes_{};
  std::size_t length_;
};

void check_as_blob(std::span<const std::byte> blob) {
  std::string_view text;
  if (config::decode_params_blob(blob, text) != BlobError::kNone) return;
  const auto* begin = reinterpret_cast<const char*>(blob.data());
  CPT_FUZZ_CHECK(text.data() == begin + config::kParamsBlobHeaderSize &&
                     text.data() + text.size() == begin + blob.size(),
                 "an accepted blob's text is not the bytes after its header");
}

config::StoredParamsLoader& the_loader() {
  static config::StoredParamsLoader loader;  // 8 KB and a reader: static, as on the board
  return loader;
}

// The parameters as the loader left them, compared with their bytes before the load.
struct LoadOutcome {
  config::StoredParamsResult result;
  PayloadParams params;
  bool params_unchanged = false;
};

LoadOutcome load_through_the_loader(std::span<const std::byte> blob) {
  config::StoredParamsLoader& loader = the_loader();
  MemoryStore store(blob);
  LoadOutcome out;
  unsigned char before[sizeof out.params];
  std::memcpy(before, &out.params, sizeof out.params);
  const std::uint32_t loads = loader.loaded() + loader.refused();
  out.result = loader.load(store, out.params);
  CPT_FUZZ_CHECK(loader.loaded() + loader.refused() == loads + 1, "a load not counted once");
  out.params_unchanged = std::memcmp(before, &out.params, sizeof out.params) == 0;
  return out;
}

// Any bytes as the stored blob: refused as the decoder refuses them (kTooLarge first, for
// more than the loader's buffer), the parameters untouched; decoded, the text's verdict.
void check_loader_on_raw_bytes(std::span<const std::byte> bytes) {
  const LoadOutcome o = load_through_the_loader(bytes);
  if (bytes.size() > config::kMaxParamsBlobSize) {
    CPT_FUZZ_CHECK(o.result.error == BlobError::kTooLarge && o.params_unchanged,
                   "a blob larger than the loader's buffer was not refused as too large");
    return;
  }
  std::string_view text;
  const BlobError decoded = config::decode_params_blob(bytes, text);
  if (decoded != BlobError::kNone) {
    CPT_FUZZ_CHECK(o.result.error == decoded && o.params_unchanged,
                   "the loader refused a bad blob for another reason than the decoder's, or "
                   "changed the parameters");
    return;
  }
  static config::ParamsTextReader reader;
  PayloadParams read;
  const config::ParamsReadResult direct = reader.read(text, read);
  CPT_FUZZ_CHECK(o.result.ok() == direct.ok(), "the loader and the reader disagree on a blob");
  CPT_FUZZ_CHECK(o.result.ok() || o.params_unchanged, "a refused blob changed the parameters");
}

void check_loader_agrees(std::span<const std::byte> blob, std::string_view text) {
  static config::ParamsTextReader reader;
  const LoadOutcome o = load_through_the_loader(blob);
  const config::StoredParamsResult& r = o.result;
  const PayloadParams& loaded = o.params;

  PayloadParams read;
  const config::ParamsReadResult direct = reader.read(text, read);
  CPT_FUZZ_CHECK(r.ok() == direct.ok(), "the loader and the reader disagree on a text");
  if (r.ok()) {
    CPT_FUZZ_CHECK(cpt::fuzz::fingerprint(loaded) == cpt::fuzz::fingerprint(read),
                   "the loader and the reader read different parameters");
  } else {
    CPT_FUZZ_CHECK(r.error == BlobError::kBadText && r.text.error == direct.error &&
                       r.text.offset == direct.offset,
                   "the loader refused a sound blob for another reason than its text's");
    CPT_FUZZ_CHECK(o.params_unchanged, "a refused blob changed the parameters");
  }
}

void check_as_text(std::string_view text, std::uint8_t flip) {
  std::array<std::byte, config::kMaxParamsBlobSize> blob{};
  std::size_t length = 0;
  const hal::Status encoded = config::encode_params_blob(text, blob, length);
  if (text.size() > blob.size() - config::kParamsBlobHeaderSize) {
    CPT_FUZZ_CHECK(encoded == hal::Status::kCapacity, "a text too large for a blob encoded");
    return;
  }
  CPT_FUZZ_CHECK(hal::ok(encoded) && length == config::kParamsBlobHeaderSize + text.size(),
                 "a text that fits was not encoded");
  const std::span<const std::byte> sound(blob.data(), length);
  std::string_view decoded;
  CPT_FUZZ_CHECK(config::decode_params_blob(sound, decoded) == BlobError::kNone &&
                     decoded == text,
                 "an encoded blob does not decode to its text");
  check_loader_agrees(sound, text);

  // One bit flipped, where the input's first byte says.
  const std::size_t bit = (static_cast<std::size_t>(flip) * 131U) % (length * 8U);
  blob[bit / 8U] ^= static_cast<std::byte>(1U << (bit % 8U));
  CPT_FUZZ_CHECK(config::decode_params_blob(sound, decoded) != BlobError::kNone,
                 "a blob with a flipped bit was accepted");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  check_as_blob(bytes);
  check_loader_on_raw_bytes(bytes);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  check_as_text(text, size > 0 ? data[0] : 0);
  return 0;
}
