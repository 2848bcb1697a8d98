#include "firmware/config/params_blob.hpp"

#include "firmware/sensing/counter.hpp"

namespace cpt::config {
namespace {

constexpr std::byte kMagic[4] = {std::byte{'C'}, std::byte{'P'}, std::byte{'T'}, std::byte{'P'}};

void put_u16(std::span<std::byte> out, std::size_t at, std::uint16_t v) {
  out[at] = static_cast<std::byte>(v & 0xFFu);
  out[at + 1] = static_cast<std::byte>(v >> 8);
}
void put_u32(std::span<std::byte> out, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) out[at + i] = static_cast<std::byte>((v >> (8 * i)) & 0xFFu);
}
std::uint16_t get_u16(std::span<const std::byte> in, std::size_t at) {
  return static_cast<std::uint16_t>(std::to_integer<unsigned>(in[at]) |
                                    (std::to_integer<unsigned>(in[at + 1]) << 8));
}
std::uint32_t get_u32(std::span<const std::byte> in, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v |= std::to_integer<std::uint32_t>(in[at + i]) << (8 * i);
  return v;
}

}  // namespace

std::uint32_t crc32(std::span<const std::byte> data) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const std::byte b : data) {
    crc ^= std::to_integer<std::uint32_t>(b);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

hal::Status encode_params_blob(std::string_view text, std::span<std::byte> out,
                               std::size_t& length) {
  length = 0;
  if (text.size() > out.size() || out.size() - text.size() < kParamsBlobHeaderSize) {
    return hal::Status::kCapacity;
  }
  const auto body = std::as_bytes(std::span<const char>(text.data(), text.size()));
  for (std::size_t i = 0; i < 4; ++i) out[i] = kMagic[i];
  put_u16(out, 4, kParamsBlobVersion);
  put_u16(out, 6, static_cast<std::uint16_t>(kParamsBlobHeaderSize));
  put_u32(out, 8, static_cast<std::uint32_t>(text.size()));
  put_u32(out, 12, crc32(body));
  for (std::size_t i = 0; i < body.size(); ++i) out[kParamsBlobHeaderSize + i] = body[i];
  length = kParamsBlobHeaderSize + text.size();
  return hal::Status::kOk;
}

BlobError decode_params_blob(std::span<const std::byte> blob, std::string_view& text) {
  if (blob.size() < kParamsBlobHeaderSize) return BlobError::kTooShort;
  for (std::size_t i = 0; i < 4; ++i) {
    if (blob[i] != kMagic[i]) return BlobError::kBadMagic;
  }
  if (get_u16(blob, 4) != kParamsBlobVersion || get_u16(blob, 6) != kParamsBlobHeaderSize) {
    return BlobError::kUnsupportedVersion;
  }
  const std::span<const std::byte> body = blob.subspan(kParamsBlobHeaderSize);
  if (get_u32(blob, 8) != body.size()) return BlobError::kLengthMismatch;
  if (get_u32(blob, 12) != crc32(body)) return BlobError::kBadCrc;
  text = std::string_view(reinterpret_cast<const char*>(body.data()), body.size());
  return BlobError::kNone;
}

const char* to_string(BlobError e) {
  switch (e) {
    case BlobError::kNone: return "ok";
    case BlobError::kNoBlob: return "no parameter blob stored";
    case BlobError::kTooLarge: return "larger than the board loads";
    case BlobError::kStoreFailed: return "the parameter store failed";
    case BlobError::kTooShort: return "shorter than its header";
    case BlobError::kBadMagic: return "not a parameter blob (bad magic)";
    case BlobError::kUnsupportedVersion: return "unsupported blob version";
    case BlobError::kLengthMismatch: return "length does not match the header";
    case BlobError::kBadCrc: return "CRC mismatch";
    case BlobError::kBadText: return "not a valid params file";
  }
  return "unknown error";
}

StoredParamsResult StoredParamsLoader::load(hal::ParameterStore& store,
                                            app::PayloadParams& params) {
  const StoredParamsResult result = read_blob(store, params);
  switch (result.error) {
    case BlobError::kNone: sensing::saturating_increment(loaded_); break;
    case BlobError::kNoBlob: sensing::saturating_increment(absent_); break;
    case BlobError::kStoreFailed: sensing::saturating_increment(store_failures_); break;
    default: sensing::saturating_increment(refused_); break;
  }
  return result;
}

StoredParamsResult StoredParamsLoader::read_blob(hal::ParameterStore& store,
                                                 app::PayloadParams& params) {
  StoredParamsResult result;
  std::size_t length = 0;
  const hal::Status loaded = store.load(scratch_, length);
  if (loaded == hal::Status::kNoData) {
    result.error = BlobError::kNoBlob;
  } else if (loaded == hal::Status::kCapacity || (hal::ok(loaded) && length > scratch_.size())) {
    result.error = BlobError::kTooLarge;
  } else if (!hal::ok(loaded)) {
    result.error = BlobError::kStoreFailed;
  } else {
    std::string_view text;
    result.error = decode_params_blob(std::span(scratch_).first(length), text);
    if (result.error == BlobError::kNone) {
      result.text = reader_.read(text, params);
      if (!result.text.ok()) result.error = BlobError::kBadText;
    }
  }
  return result;
}

}  // namespace cpt::config
