#include "firmware/config/params_error.hpp"

namespace cpt::config {

const char* to_string(ParamsError e) {
  switch (e) {
    case ParamsError::kNone: return "ok";
    case ParamsError::kSyntax: return "not valid JSON";
    case ParamsError::kTooManyKeys: return "too many keys";
    case ParamsError::kTooDeep: return "nested too deeply";
    case ParamsError::kDuplicateKey: return "given twice";
    case ParamsError::kNotAnObject: return "must be a JSON object";
    case ParamsError::kUnknownKey: return "unknown key";
    case ParamsError::kNotANumber: return "must be a number";
    case ParamsError::kNotAnInteger: return "must be an integer";
    case ParamsError::kNotABoolean: return "must be true or false";
    case ParamsError::kNotAPoint: return "must be [x, y]";
    case ParamsError::kOutOfRange: return "out of range";
    case ParamsError::kInconsistent: return "breaks a rule between keys";
  }
  return "unknown error";
}

void KeyPath::set(std::string_view section, std::string_view key) {
  length_ = 0;
  append(section);
  if (!key.empty()) {
    append(".");
    append(key);
  }
  text_[length_] = '\0';
}

void KeyPath::append_key(std::string_view key) {
  if (length_ > 0) append(".");
  append(key);
  text_[length_] = '\0';
}

void KeyPath::append(std::string_view part) {
  for (const char c : part) {
    if (length_ + 1 >= kCapacity) return;  // the last byte stays for the NUL
    text_[length_++] = c;
  }
}

}  // namespace cpt::config
