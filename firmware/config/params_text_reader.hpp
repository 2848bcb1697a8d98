#pragma once
// The board's reader of a params file: the JSON text that `cpt-sim tune --out` writes and
// `cpt-sim run/campaign --params` reads, read over the firmware's PayloadParams with the same
// keys, units, ranges and cross-field rules as the simulator's reader (params_keys.hpp). Every
// key is optional; a key present must have the right type and lie in its range; a key nobody
// reads is an error; the first error ends the reading, leaves the parameters unchanged and is
// counted. No heap, no exceptions, no recursion.
#include <cstdint>
#include <string_view>

#include "firmware/app/payload_params.hpp"
#include "firmware/config/json_document.hpp"
#include "firmware/config/params_error.hpp"

namespace cpt::config {

class ParamsTextReader {
 public:
  // Reads `text` over `params` (absent keys keep their values); on an error `params` is
  // unchanged and the result says what and where.
  [[nodiscard]] ParamsReadResult read(std::string_view text, app::PayloadParams& params);

  std::uint32_t accepted() const { return accepted_; }
  std::uint32_t rejected() const { return rejected_; }

 private:
  JsonDocument document_{};  // a few kilobytes: the reader is meant to be a static object
  std::uint32_t accepted_ = 0;
  std::uint32_t rejected_ = 0;
};

}  // namespace cpt::config
