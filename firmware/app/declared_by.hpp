#pragma once
// Which rule declared the source: SIZ_F on the LCDPs (the paper's), or the near-source rule
// on one sample (siz::NearSourceRule).
#include <cstdint>

namespace cpt::app {

enum class DeclaredBy : std::uint8_t {
  kNone,        // no source declared (yet)
  kSizF,        // SIZ_F, on the LCDPs
  kNearSource,  // the near-source rule, on one sample
};

constexpr const char* to_string(DeclaredBy d) {
  switch (d) {
    case DeclaredBy::kNone: return "none";
    case DeclaredBy::kSizF: return "siz_f";
    case DeclaredBy::kNearSource: return "near_source";
  }
  return "unknown";
}

}  // namespace cpt::app
