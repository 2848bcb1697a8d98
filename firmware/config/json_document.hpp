#pragma once
// A params file parsed into a flat, fixed-size table: one entry per value of a section
// ("siz": {"eps_f_m": 25} gives section "siz", key "eps_f_m", a number) and one per top-level
// value (the section itself). A params file is two levels deep, so this is all a reader needs;
// deeper values are checked for syntax and kept as a bare "object" or "array" entry, which no
// key accepts. Strict JSON (RFC 8259) without recursion or heap: nesting is followed on a
// fixed stack, every loop advances through the text, and a key given twice is an error.
// Strings must be well-formed UTF-8 (no overlong form, no surrogate, nothing above U+10FFFF,
// no sequence cut short) and a \u escape of a surrogate must be a high one followed by a low
// one, as nlohmann (the simulator's reader) requires: anything else is a syntax error. A
// number beyond a double's range is out of range, reported with the key it is the value of.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "firmware/config/params_error.hpp"

namespace cpt::config {

enum class ValueKind : std::uint8_t {
  kObject, kArray, kPoint, kNumber, kInteger, kBoolean, kString, kNull
};

struct JsonEntry {
  std::string_view section;  // the top-level key
  std::string_view key;      // the key inside the section (empty for the section's value)
  ValueKind kind = ValueKind::kNull;
  double x = 0.0;            // kNumber, kInteger, and kPoint's first coordinate
  double y = 0.0;            // kPoint's second coordinate
  long long integer = 0;     // kInteger
  bool boolean = false;      // kBoolean
  bool integer_fits = true;  // kInteger: the literal fits a long long
  std::size_t offset = 0;    // where the value starts in the text
  bool top_level = false;    // the section's own value (else a key inside the section)
  bool read = false;         // a reader took it (what is left unread is an unknown key)
};

// Whether two keys as written (`section`, `key`: raw text between the quotes) are the same
// key once their escapes are decoded: "eps\u005ff_m" is "eps_f_m", as nlohmann reads it.
bool same_key(std::string_view a, std::string_view b);

class JsonDocument {
 public:
  static constexpr std::size_t kMaxEntries = 192;  // a full params file has under 80
  static constexpr std::size_t kMaxDepth = 16;

  // Parses `text`, which must outlive the entries (they point into it). On an error the
  // document holds no entries.
  [[nodiscard]] ParamsReadResult parse(std::string_view text);
  std::span<JsonEntry> entries() { return {entries_.data(), count_}; }

 private:
  bool parse_section(std::string_view section);
  bool parse_value(JsonEntry& entry);
  bool parse_scalar(JsonEntry& entry);
  bool parse_point(JsonEntry& entry);
  bool skip_composite();
  bool parse_string(std::string_view& out);
  bool parse_number(JsonEntry& entry);
  bool parse_literal(std::string_view word);
  bool is_new(const JsonEntry& entry);
  bool add(const JsonEntry& entry);
  void skip_space();
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  bool consume(char c);
  // Records the first error at pos_; an out-of-range number also gets its key (below).
  bool fail(ParamsError e);

  std::string_view text_;
  std::size_t pos_ = 0;
  // Where the parse is, for the key of an out-of-range number: the top-level key and the key
  // in its section whose value is being read, and below that the key of each object open in
  // skip_composite (empty for an array or an object before its first key).
  std::string_view section_;
  std::string_view key_;
  std::array<std::string_view, kMaxDepth> nested_keys_{};
  std::size_t nested_depth_ = 0;
  std::array<JsonEntry, kMaxEntries> entries_{};
  std::size_t count_ = 0;
  ParamsReadResult result_{};
};

}  // namespace cpt::config
