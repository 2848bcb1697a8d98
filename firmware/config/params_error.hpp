#pragma once
// What reading a params file on the board can go wrong with, and where: the verdict of
// ParamsTextReader (and of JsonDocument, its first stage). No heap: the key is copied into a
// fixed buffer, the detail is a string literal.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace cpt::config {

enum class ParamsError : std::uint8_t {
  kNone,
  kSyntax,        // not valid JSON
  kTooManyKeys,   // more values than JsonDocument::kMaxEntries
  kTooDeep,       // nested deeper than JsonDocument::kMaxDepth
  kDuplicateKey,  // a key given twice in one object
  kNotAnObject,   // the file, or a section, is not a JSON object
  kUnknownKey,
  kNotANumber,
  kNotAnInteger,  // an integer key needs an integer literal: 4, not 4.0
  kNotABoolean,
  kNotAPoint,     // not [x, y] of two finite numbers
  kOutOfRange,
  kInconsistent,  // every key is valid, but a rule that ties keys together is broken
};

// "not valid JSON", "unknown key", ...: the words the simulator's reader uses.
const char* to_string(ParamsError e);

// A key path such as "siz.eps_f_m", cut short if it does not fit (only an unknown key can be
// that long); always NUL-terminated.
class KeyPath {
 public:
  static constexpr std::size_t kCapacity = 64;

  void set(std::string_view section, std::string_view key);
  // Adds ".key" (a key below the section's key: an out-of-range number deep in a value), or
  // "key" to an empty path.
  void append_key(std::string_view key);
  std::string_view view() const { return {text_.data(), length_}; }
  const char* c_str() const { return text_.data(); }

 private:
  void append(std::string_view part);

  std::array<char, kCapacity> text_{};
  std::size_t length_ = 0;
};

struct ParamsReadResult {
  ParamsError error = ParamsError::kNone;
  std::size_t offset = 0;  // the byte of the text where the error lies (a value, a key)
  KeyPath key;             // the key concerned; empty for the file as a whole
  const char* detail = "";  // for kInconsistent, the rule broken ("must be <= siz.n_ini")

  bool ok() const { return error == ParamsError::kNone; }
};

}  // namespace cpt::config
