// Fuzz target: the board's params-file reader (firmware/config/params_text_reader) on any
// bytes. Beyond not crashing or reading out of bounds (ASan, UBSan in the fuzz build), it
// must keep its promises on every input:
//  - a file it accepts gives parameters that PayloadParams::validate() accepts (the app
//    would otherwise refuse to configure with a file the reader let through);
//  - a file it refuses leaves the parameters exactly as they were, and says where: an
//    offset inside the text and a key that fits its buffer;
//  - the same file read again gives the same verdict and the same parameters.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "firmware/app/payload_params.hpp"
#include "firmware/config/params_text_reader.hpp"
#include "hal/status.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/params_fingerprint.hpp"

namespace {

using cpt::app::PayloadParams;
using cpt::config::ParamsReadResult;

bool same_verdict(const ParamsReadResult& a, const ParamsReadResult& b) {
  return a.error == b.error && a.offset == b.offset && a.key.view() == b.key.view() &&
         std::strcmp(a.detail, b.detail) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static cpt::config::ParamsTextReader reader;  // a few kilobytes: static, as on the board

  PayloadParams params;
  unsigned char before[sizeof params];
  std::memcpy(before, &params, sizeof params);
  const ParamsReadResult first = reader.read(text, params);
  if (first.ok()) {
    CPT_FUZZ_CHECK(cpt::hal::ok(params.validate()),
                   "an accepted file gave parameters that validate() refuses");
  } else {
    CPT_FUZZ_CHECK(std::memcmp(before, &params, sizeof params) == 0,
                   "a refused file changed the parameters");
    CPT_FUZZ_CHECK(first.offset <= size, "an error offset beyond the text");
    CPT_FUZZ_CHECK(first.key.view().size() < cpt::config::KeyPath::kCapacity &&
                       first.key.c_str()[first.key.view().size()] == '\0',
                   "an error key that overflows its buffer");
    CPT_FUZZ_CHECK(first.detail != nullptr, "an error without a detail string");
  }

  PayloadParams again;
  const ParamsReadResult second = reader.read(text, again);
  CPT_FUZZ_CHECK(same_verdict(first, second), "the same file read twice, two verdicts");
  if (first.ok()) {
    const cpt::fuzz::ParamsFingerprint a = cpt::fuzz::fingerprint(params);
    CPT_FUZZ_CHECK(a.count < cpt::fuzz::ParamsFingerprint::kCapacity, "fingerprint too small");
    CPT_FUZZ_CHECK(a == cpt::fuzz::fingerprint(again),
                   "the same file read twice, two parameter sets");
  }
  return 0;
}
