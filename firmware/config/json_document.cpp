#include "firmware/config/json_document.hpp"

#include <charconv>
#include <system_error>

namespace cpt::config {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex(char c) {
  return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool starts_number(char c) { return c == '-' || is_digit(c); }

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

}  // namespace

ParamsReadResult JsonDocument::parse(std::string_view text) {
  text_ = text;
  pos_ = text_.starts_with(kByteOrderMark) ? kByteOrderMark.size() : 0;
  count_ = 0;
  result_ = {};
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
      if (peek() == '{') {
        JsonEntry marker;
        marker.section = name;
        marker.kind = ValueKind::kObject;
        marker.offset = pos_;
        if (!add(marker) || !parse_section(name)) break;
      } else {
        JsonEntry entry;
        entry.section = name;
        if (!parse_value(entry) || !add(entry)) break;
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
    if (!parse_string(entry.key)) return false;
    skip_space();
    if (!consume(':')) return fail(ParamsError::kSyntax);
    skip_space();
    if (!parse_value(entry) || !add(entry)) return false;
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
  std::array<char, kMaxDepth> closers{};
  std::size_t depth = 0;
  bool need_value = true;
  const auto key_and_colon = [this]() {
    std::string_view ignored;
    if (!parse_string(ignored)) return false;
    skip_space();
    return consume(':') || fail(ParamsError::kSyntax);
  };
  for (std::size_t pass = 0; pass <= text_.size(); ++pass) {
    skip_space();
    if (need_value) {
      const char c = peek();
      if (c == '{' || c == '[') {
        if (depth == kMaxDepth) return fail(ParamsError::kTooDeep);
        closers[depth++] = c == '{' ? '}' : ']';
        ++pos_;
        skip_space();
        if (consume(closers[depth - 1])) {
          if (--depth == 0) return true;
          need_value = false;
        } else if (c == '{' && !key_and_colon()) {
          return false;
        }
        continue;
      }
      JsonEntry scalar;
      if (!parse_value(scalar)) return false;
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
    if (--depth == 0) return true;
  }
  return fail(ParamsError::kSyntax);
}

// A string; `out` is its raw text between the quotes (escapes are checked, not decoded: a key
// written with escapes matches no key name).
bool JsonDocument::parse_string(std::string_view& out) {
  if (!consume('"')) return fail(ParamsError::kSyntax);
  const std::size_t start = pos_;
  while (!at_end()) {
    const char c = text_[pos_];
    if (c == '"') {
      out = std::string_view(text_.data() + start, pos_ - start);
      ++pos_;
      return true;
    }
    if (static_cast<unsigned char>(c) < 0x20) return fail(ParamsError::kSyntax);
    ++pos_;
    if (c != '\\') continue;
    const char e = peek();
    if (e == 'u') {
      for (std::size_t i = 1; i <= 4; ++i) {
        if (pos_ + i >= text_.size() || !is_hex(text_[pos_ + i])) {
          return fail(ParamsError::kSyntax);
        }
      }
      pos_ += 5;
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
    pos_ = start;
    return fail(ParamsError::kOutOfRange);
  }
  if (parsed.ec != std::errc{} || parsed.ptr != last) return fail(ParamsError::kSyntax);
  entry.x = value;
  entry.kind = integral ? ValueKind::kInteger : ValueKind::kNumber;
  if (integral) {
    const auto whole = std::from_chars(first, last, entry.integer);
    entry.integer_fits = whole.ec == std::errc{} && whole.ptr == last;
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

bool JsonDocument::add(const JsonEntry& entry) {
  for (std::size_t i = 0; i < count_; ++i) {
    if (entries_[i].section == entry.section && entries_[i].key == entry.key) {
      pos_ = entry.offset;
      (void)fail(ParamsError::kDuplicateKey);
      result_.key.set(entry.section, entry.key);
      return false;
    }
  }
  if (count_ == kMaxEntries) {
    pos_ = entry.offset;
    return fail(ParamsError::kTooManyKeys);
  }
  entries_[count_++] = entry;
  return true;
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
  if (result_.ok()) {
    result_.error = e;
    result_.offset = pos_;
  }
  return false;
}

}  // namespace cpt::config
