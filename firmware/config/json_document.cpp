#include "firmware/config/json_document.hpp"

#include <charconv>
#include <system_error>

namespace cpt::config {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex(char c) {
  return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
// The value of a hex digit (checked with is_hex).
std::uint32_t hex_value(char h) {
  if (is_digit(h)) return static_cast<std::uint32_t>(h - '0');
  if (h >= 'a' && h <= 'f') return static_cast<std::uint32_t>(h - 'a' + 10);
  return static_cast<std::uint32_t>(h - 'A' + 10);
}

// The code unit of the four hex digits at text[at..at+3]; false when there are not four.
bool hex4(std::string_view text, std::size_t at, std::uint32_t& unit) {
  if (text.size() < at || text.size() - at < 4) return false;
  unit = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    if (!is_hex(text[at + i])) return false;
    unit = unit * 16 + hex_value(text[at + i]);
  }
  return true;
}

bool is_high_surrogate(std::uint32_t unit) { return unit >= 0xD800 && unit <= 0xDBFF; }
bool is_low_surrogate(std::uint32_t unit) { return unit >= 0xDC00 && unit <= 0xDFFF; }

// The length of the well-formed UTF-8 sequence that starts at text[at] (a byte >= 0x80), or 0
// when it is not one (Unicode, Table 3-7): a continuation byte without a lead, an overlong
// form (C0, C1, E0 80..9F, F0 80..8F), a surrogate (ED A0..BF), a code point above U+10FFFF
// (F4 90..BF, F5..FF), or a sequence cut short.
std::size_t utf8_sequence_length(std::string_view text, std::size_t at) {
  const auto byte = [text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  std::size_t length = 0;
  unsigned char second_lo = 0x80;  // the range of the second byte; later ones are 80..BF
  unsigned char second_hi = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) second_lo = 0xA0;  // below: overlong
    if (lead == 0xED) second_hi = 0x9F;  // above: U+D800..U+DFFF
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) second_lo = 0x90;  // below: overlong
    if (lead == 0xF4) second_hi = 0x8F;  // above: beyond U+10FFFF
  } else {
    return 0;
  }
  if (text.size() - at < length) return 0;
  if (byte(at + 1) < second_lo || byte(at + 1) > second_hi) return 0;
  for (std::size_t i = 2; i < length; ++i) {
    if (byte(at + i) < 0x80 || byte(at + i) > 0xBF) return 0;
  }
  return length;
}

bool starts_number(char c) { return c == '-' || is_digit(c); }

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

// string_view::starts_with goes through substr, whose out-of-range throw an unoptimised
// build keeps: the firmware references no exception machinery, even at -O0.
bool has_prefix(std::string_view text, std::string_view prefix) {
  if (text.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (text[i] != prefix[i]) return false;
  }
  return true;
}

// Whether a number literal (already checked against the grammar) that a double cannot hold
// is too large rather than too small: the power of ten of its first significant digit.
bool literal_overflows(std::string_view literal) {
  long long magnitude = 0;  // that power of ten, plus one
  bool significant = false;
  bool fraction = false;
  std::size_t i = literal.starts_with('-') ? 1 : 0;
  for (; i < literal.size() && literal[i] != 'e' && literal[i] != 'E'; ++i) {
    const char c = literal[i];
    if (c == '.') {
      fraction = true;
    } else if (significant) {
      if (!fraction) ++magnitude;
    } else if (c != '0') {
      significant = true;
      if (!fraction) ++magnitude;
    } else if (fraction) {
      --magnitude;
    }
  }
  long long exponent = 0;
  bool negative = false;
  for (++i; i < literal.size(); ++i) {
    if (literal[i] == '-') negative = true;
    if (is_digit(literal[i]) && exponent < 100'000) exponent = exponent * 10 + (literal[i] - '0');
  }
  return magnitude + (negative ? -exponent : exponent) > 0;
}

}  // namespace

ParamsReadResult JsonDocument::parse(std::string_view text) {
  text_ = text;
  pos_ = has_prefix(text_, kByteOrderMark) ? kByteOrderMark.size() : 0;
  count_ = 0;
  result_ = {};
  section_ = {};
  key_ = {};
  nested_depth_ = 0;
  skip_space();
  if (peek() != '{') {
    // Valid JSON that is not an object is told apart from text that is not JSON at all.
    JsonEntry root;
    if (parse_value(root)) {
      skip_space();
      if (at_end()) {
        result_.offset = 0;
        result_.error = ParamsError::kNotAnObject;
      } else {
        (void)fail(ParamsError::kSyntax);
      }
    }
    count_ = 0;
    return result_;
  }
  ++pos_;
  skip_space();
  bool closed = consume('}');
  if (!closed) {
    // Each pass consumes at least a key and a value, so the text bounds the passes.
    for (std::size_t pass = 0; pass <= text_.size(); ++pass) {
      std::string_view name;
      if (!parse_string(name)) break;
      skip_space();
      if (!consume(':')) { (void)fail(ParamsError::kSyntax); break; }
      skip_space();
      JsonEntry entry;
      entry.section = name;
      section_ = name;
      key_ = {};
      entry.top_level = true;
      entry.offset = pos_;
      if (!is_new(entry)) break;
      if (peek() == '{') {
        entry.kind = ValueKind::kObject;
        if (!add(entry) || !parse_section(name)) break;
      } else if (!parse_value(entry) || !add(entry)) {
        break;
      }
      skip_space();
      if (consume(',')) { skip_space(); continue; }
      closed = consume('}');
      break;
    }
  }
  if (result_.ok() && !closed) (void)fail(ParamsError::kSyntax);
  if (result_.ok()) {
    skip_space();
    if (!at_end()) (void)fail(ParamsError::kSyntax);  // nothing may follow the object
  }
  if (!result_.ok()) count_ = 0;
  return result_;
}

bool JsonDocument::parse_section(std::string_view section) {
  ++pos_;  // '{'
  skip_space();
  if (consume('}')) return true;
  for (std::size_t pass = 0; pass <= text_.size(); ++pass) {
    JsonEntry entry;
    entry.section = section;
    key_ = {};
    if (!parse_string(entry.key)) return false;
    key_ = entry.key;
    skip_space();
    if (!consume(':')) return fail(ParamsError::kSyntax);
    skip_space();
    entry.offset = pos_;
    if (!is_new(entry) || !parse_value(entry) || !add(entry)) return false;
    skip_space();
    if (consume(',')) { skip_space(); continue; }
    if (consume('}')) return true;
    return fail(ParamsError::kSyntax);
  }
  return fail(ParamsError::kSyntax);
}

bool JsonDocument::parse_value(JsonEntry& entry) {
  entry.offset = pos_;
  const char c = peek();
  if (c == '{') {
    entry.kind = ValueKind::kObject;
    return skip_composite();
  }
  if (c == '[') {
    if (parse_point(entry)) return true;
    if (!result_.ok()) return false;
    pos_ = entry.offset;  // not [x, y]: some other array
    entry.kind = ValueKind::kArray;
    return skip_composite();
  }
  return parse_scalar(entry);
}

// A string, true, false, null or a number: a value that holds no other.
bool JsonDocument::parse_scalar(JsonEntry& entry) {
  entry.offset = pos_;
  const char c = peek();
  if (c == '"') {
    entry.kind = ValueKind::kString;
    std::string_view ignored;
    return parse_string(ignored);
  }
  if (c == 't' || c == 'f') {
    entry.kind = ValueKind::kBoolean;
    entry.boolean = c == 't';
    return parse_literal(entry.boolean ? "true" : "false");
  }
  if (c == 'n') {
    entry.kind = ValueKind::kNull;
    return parse_literal("null");
  }
  if (starts_number(c)) return parse_number(entry);
  return fail(ParamsError::kSyntax);
}

// [x, y] of two numbers. False without an error when the array has another shape.
bool JsonDocument::parse_point(JsonEntry& entry) {
  ++pos_;  // '['
  JsonEntry first;
  JsonEntry second;
  skip_space();
  if (!starts_number(peek()) || !parse_number(first)) return false;
  skip_space();
  if (!consume(',')) return false;
  skip_space();
  if (!starts_number(peek()) || !parse_number(second)) return false;
  skip_space();
  if (!consume(']')) return false;
  entry.kind = ValueKind::kPoint;
  entry.x = first.x;
  entry.y = second.x;
  return true;
}

// An object or array below a section's values: only its syntax matters. The open containers
// are followed on a fixed stack; each pass consumes at least one character.
bool JsonDocument::skip_composite() {
  if (peek() != '{' && peek() != '[') return fail(ParamsError::kSyntax);  // callers make sure
  std::array<char, kMaxDepth> closers{};
  std::size_t depth = 0;
  bool need_value = true;
  // The key of the innermost open object, kept in nested_keys_ for an out-of-range number.
  const auto key_and_colon = [this, &depth]() {
    nested_keys_[depth - 1] = {};
    std::string_view key;
    if (!parse_string(key)) return false;
    nested_keys_[depth - 1] = key;
    skip_space();
    return consume(':') || fail(ParamsError::kSyntax);
  };
  for (std::size_t pass = 0; pass <= text_.size(); ++pass) {
    skip_space();
    if (need_value) {
      const char c = peek();
      if (c == '{' || c == '[') {
        if (depth == kMaxDepth) return fail(ParamsError::kTooDeep);
        nested_keys_[depth] = {};
        closers[depth++] = c == '{' ? '}' : ']';
        nested_depth_ = depth;
        ++pos_;
        skip_space();
        if (consume(closers[depth - 1])) {
          nested_depth_ = --depth;
          if (depth == 0) return true;
          need_value = false;
        } else if (c == '{' && !key_and_colon()) {
          return false;
        }
        continue;
      }
      JsonEntry scalar;
      if (!parse_scalar(scalar)) return false;
      need_value = false;
      continue;
    }
    if (consume(',')) {
      skip_space();
      if (closers[depth - 1] == '}' && !key_and_colon()) return false;
      need_value = true;
      continue;
    }
    if (!consume(closers[depth - 1])) return fail(ParamsError::kSyntax);
    nested_depth_ = --depth;
    if (depth == 0) return true;
  }
  return fail(ParamsError::kSyntax);
}

// A string; `out` is its raw text between the quotes (escapes are checked, not decoded here:
// same_key decodes them). The text must be well-formed UTF-8 and every \u surrogate paired;
// the error points at the first byte of the bad sequence or at the bad escape's backslash.
bool JsonDocument::parse_string(std::string_view& out) {
  if (!consume('"')) return fail(ParamsError::kSyntax);
  const std::size_t start = pos_;
  while (!at_end()) {  // each pass consumes at least one byte
    const char c = text_[pos_];
    if (c == '"') {
      out = std::string_view(text_.data() + start, pos_ - start);
      ++pos_;
      return true;
    }
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20) return fail(ParamsError::kSyntax);
    if (byte >= 0x80) {
      const std::size_t length = utf8_sequence_length(text_, pos_);
      if (length == 0) return fail(ParamsError::kSyntax);
      pos_ += length;
      continue;
    }
    const std::size_t escape = pos_;
    ++pos_;
    if (c != '\\') continue;
    const char e = peek();
    if (e == 'u') {
      std::uint32_t unit = 0;
      if (!hex4(text_, pos_ + 1, unit)) return fail(ParamsError::kSyntax);
      pos_ += 5;
      if (is_low_surrogate(unit)) {  // a low surrogate with no high one before it
        pos_ = escape;
        return fail(ParamsError::kSyntax);
      }
      if (is_high_surrogate(unit)) {  // must be followed by the escape of a low one
        std::uint32_t low = 0;
        const bool paired = text_.size() - pos_ >= 2 && text_[pos_] == '\\' &&
                            text_[pos_ + 1] == 'u' && hex4(text_, pos_ + 2, low) &&
                            is_low_surrogate(low);
        if (!paired) {
          pos_ = escape;
          return fail(ParamsError::kSyntax);
        }
        pos_ += 6;
      }
    } else if (std::string_view("\"\\/bfnrt").find(e) != std::string_view::npos && e != '\0') {
      ++pos_;
    } else {
      return fail(ParamsError::kSyntax);
    }
  }
  return fail(ParamsError::kSyntax);
}

// -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?, converted with from_chars (correctly
// rounded, as the simulator's reader). A literal beyond a double's range is refused.
bool JsonDocument::parse_number(JsonEntry& entry) {
  const std::size_t start = pos_;
  const auto digits = [this]() {
    const std::size_t from = pos_;
    while (is_digit(peek())) ++pos_;
    return pos_ > from;
  };
  (void)consume('-');
  if (!consume('0') && !digits()) return fail(ParamsError::kSyntax);
  bool integral = true;
  if (consume('.')) {
    integral = false;
    if (!digits()) return fail(ParamsError::kSyntax);
  }
  if (peek() == 'e' || peek() == 'E') {
    integral = false;
    ++pos_;
    if (peek() == '+' || peek() == '-') ++pos_;
    if (!digits()) return fail(ParamsError::kSyntax);
  }
  const char* first = text_.data() + start;
  const char* last = text_.data() + pos_;
  double value = 0.0;
  const auto parsed = std::from_chars(first, last, value);
  if (parsed.ec == std::errc::result_out_of_range) {
    // from_chars gives up where strtod (the simulator's reader) returns 0 or infinity: a
    // value below the smallest subnormal is 0, as there; one beyond the largest double is
    // refused, as there.
    if (literal_overflows(std::string_view(first, pos_ - start))) {
      pos_ = start;
      return fail(ParamsError::kOutOfRange);
    }
    value = *first == '-' ? -0.0 : 0.0;
  } else if (parsed.ec != std::errc{} || parsed.ptr != last) {
    return fail(ParamsError::kSyntax);
  }
  entry.x = value;
  entry.kind = integral ? ValueKind::kInteger : ValueKind::kNumber;
  if (integral) {
    const auto whole = std::from_chars(first, last, entry.integer);
    entry.integer_fits = whole.ec == std::errc{} && whole.ptr == last;
    // An integer literal is an integer first, as the simulator's reader takes it: "-0" is 0.
    if (entry.integer_fits) entry.x = static_cast<double>(entry.integer);
  }
  return true;
}

bool JsonDocument::parse_literal(std::string_view word) {
  // (substr would throw past the end; the firmware has no exceptions)
  const bool fits = text_.size() - pos_ >= word.size();
  if (!fits || std::string_view(text_.data() + pos_, word.size()) != word) {
    return fail(ParamsError::kSyntax);
  }
  pos_ += word.size();
  return true;
}

// Checked as soon as the key is read, before its value, as the simulator's reader does.
bool JsonDocument::is_new(const JsonEntry& entry) {
  for (std::size_t i = 0; i < count_; ++i) {
    const JsonEntry& e = entries_[i];
    if (e.top_level == entry.top_level && same_key(e.section, entry.section) &&
        same_key(e.key, entry.key)) {
      pos_ = entry.offset;
      (void)fail(ParamsError::kDuplicateKey);
      result_.key.set(entry.section, entry.key);
      return false;
    }
  }
  return true;
}

bool JsonDocument::add(const JsonEntry& entry) {
  if (count_ == kMaxEntries) {
    pos_ = entry.offset;
    return fail(ParamsError::kTooManyKeys);
  }
  entries_[count_++] = entry;
  return true;
}

namespace {

// The next character of a key's raw text, its escapes decoded (\u as the code unit it
// names); `at` moves past it. The text was checked by parse_string.
std::uint32_t next_key_char(std::string_view raw, std::size_t& at) {
  const char c = raw[at++];
  if (c != '\\' || at >= raw.size()) return static_cast<unsigned char>(c);
  const char e = raw[at++];
  switch (e) {
    case 'b': return '\b';
    case 'f': return '\f';
    case 'n': return '\n';
    case 'r': return '\r';
    case 't': return '\t';
    case 'u': break;
    default: return static_cast<unsigned char>(e);  // \" \\ \/
  }
  std::uint32_t unit = 0;
  for (std::size_t i = 0; i < 4 && at < raw.size(); ++i, ++at) {
    unit = unit * 16 + hex_value(raw[at]);
  }
  return unit;
}

}  // namespace

bool same_key(std::string_view a, std::string_view b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {  // each pass moves both on by at least one byte
    if (next_key_char(a, i) != next_key_char(b, j)) return false;
  }
  return i == a.size() && j == b.size();
}

void JsonDocument::skip_space() {
  while (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r') ++pos_;
}

bool JsonDocument::consume(char c) {
  if (at_end() || text_[pos_] != c) return false;
  ++pos_;
  return true;
}

bool JsonDocument::fail(ParamsError e) {
  if (!result_.ok()) return false;
  result_.error = e;
  result_.offset = pos_;
  // A number too large for a double is refused here, before any reader sees the key it is
  // the value of: name it, down to the innermost object's key ("siz.eps_f_m",
  // "siz.extra.deep"); a number at the root has no key.
  if (e == ParamsError::kOutOfRange) {
    result_.key.set(section_, key_);
    for (std::size_t i = 0; i < nested_depth_; ++i) {
      if (!nested_keys_[i].empty()) result_.key.append_key(nested_keys_[i]);
    }
  }
  return false;
}

}  // namespace cpt::config
