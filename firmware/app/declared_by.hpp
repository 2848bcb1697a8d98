#pragma once
// Which rule declared the source: SIZ_F on the LCDPs (the paper's), the near-source rule on
// one sample (siz::NearSourceRule), or the deadline rule's last estimate before T_max
// (siz/deadline_rule.hpp).
#include <cstdint>

namespace cpt::app {

enum class DeclaredBy : std::uint8_t {
  kNone,        // no source declared (yet)
  kSizF,        // SIZ_F, on the LCDPs
  kNearSource,  // the near-source rule, on one sample
  kDeadline,    // the deadline rule, just before T_max: the least sure of the three
};

constexpr const char* to_string(DeclaredBy d) {
  switch (d) {
    case DeclaredBy::kNone: return "none";
    case DeclaredBy::kSizF: return "siz_f";
    case DeclaredBy::kNearSource: return "near_source";
    case DeclaredBy::kDeadline: return "deadline";
  }
  return "unknown";
}

}  // namespace cpt::app
