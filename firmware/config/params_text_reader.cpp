#include "firmware/config/params_text_reader.hpp"

#include <cmath>

#include "firmware/config/params_keys.hpp"
#include "firmware/sensing/counter.hpp"

namespace cpt::config {
namespace {

// The first error only: `key` is the entry's key, or empty to name its section.
void record_error(ParamsReadResult& result, ParamsError error, const JsonEntry& at,
                  std::string_view key) {
  if (!result.ok()) return;
  result.error = error;
  result.offset = at.offset;
  result.key.set(at.section, key);
}

// The visitor of one section ("siz"): each call looks its key up among the section's entries,
// checks it and stores it, as the simulator's JsonReader does; after the first error every
// call does nothing.
class SectionReader {
 public:
  SectionReader(std::span<JsonEntry> entries, std::string_view section, ParamsReadResult& result)
      : entries_(entries), section_(section), result_(result) {}

  void number(const char* key, double& out, double lo, double hi,
              Bound lo_bound = Bound::kInclusive) {
    const JsonEntry* e = find(key);
    if (e == nullptr) return;
    if (e->kind != ValueKind::kNumber && e->kind != ValueKind::kInteger) {
      return fail(ParamsError::kNotANumber, *e);
    }
    const double x = e->x;
    const bool low_ok = lo_bound == Bound::kInclusive ? x >= lo : x > lo;
    if (!std::isfinite(x) || !low_ok || x > hi) return fail(ParamsError::kOutOfRange, *e);
    out = x;
  }
  void degrees(const char* key, double& out_rad, double lo_deg, double hi_deg) {
    if (!has(key)) return;
    double deg = rad_to_degrees(out_rad);  // the field's own, should the file's be refused
    number(key, deg, lo_deg, hi_deg);
    out_rad = degrees_to_rad(deg);
  }
  void seconds_as_us(const char* key, std::uint64_t& out_us, double lo_s, double hi_s) {
    double s = us_to_seconds(out_us);
    if (!has(key)) return;
    number(key, s, lo_s, hi_s);
    out_us = seconds_to_us(s);
  }
  void boolean(const char* key, bool& out) {
    const JsonEntry* e = find(key);
    if (e == nullptr) return;
    if (e->kind != ValueKind::kBoolean) return fail(ParamsError::kNotABoolean, *e);
    out = e->boolean;
  }
  template <typename Int>
  void integer(const char* key, Int& out, long long lo, long long hi) {
    const JsonEntry* e = find(key);
    if (e == nullptr) return;
    if (e->kind != ValueKind::kInteger) return fail(ParamsError::kNotAnInteger, *e);
    if (!e->integer_fits || e->integer < lo || e->integer > hi) {
      return fail(ParamsError::kOutOfRange, *e);
    }
    out = static_cast<Int>(e->integer);
  }
  void point(const char* key, double& x, double& y, double max_abs) {
    const JsonEntry* e = find(key);
    if (e == nullptr) return;
    if (e->kind != ValueKind::kPoint || !std::isfinite(e->x) || !std::isfinite(e->y)) {
      return fail(ParamsError::kNotAPoint, *e);
    }
    if (!(std::abs(e->x) <= max_abs) || !(std::abs(e->y) <= max_abs)) {
      return fail(ParamsError::kOutOfRange, *e);
    }
    x = e->x;
    y = e->y;
  }

  // The section is done: a key in it that nobody read is unknown (the first in byte order,
  // as the simulator's reader, whose objects are sorted, names it).
  void finish() {
    const JsonEntry* unknown = nullptr;
    for (const JsonEntry& e : entries_) {
      if (mine(e) && !e.read && (unknown == nullptr || e.key < unknown->key)) unknown = &e;
    }
    if (unknown != nullptr) fail(ParamsError::kUnknownKey, *unknown);
  }

 private:
  bool mine(const JsonEntry& e) const { return !e.top_level && same_key(e.section, section_); }
  // The entry of `key` in this section, or nullptr.
  JsonEntry* entry_of(const char* key) {
    for (JsonEntry& e : entries_) {
      if (mine(e) && same_key(e.key, key)) return &e;
    }
    return nullptr;
  }
  bool has(const char* key) { return entry_of(key) != nullptr; }
  // The entry of `key`, marked read; nullptr when absent or after an error.
  JsonEntry* find(const char* key) {
    if (!result_.ok()) return nullptr;
    JsonEntry* e = entry_of(key);
    if (e != nullptr) e->read = true;
    return e;
  }
  void fail(ParamsError error, const JsonEntry& at) { record_error(result_, error, at, at.key); }

  std::span<JsonEntry> entries_;
  std::string_view section_;
  ParamsReadResult& result_;
};

// The visitor of the whole file: hands out the sections, then reports what nobody read.
class RootReader {
 public:
  RootReader(std::span<JsonEntry> entries, ParamsReadResult& result)
      : entries_(entries), result_(result) {}

  SectionReader child(const char* section) {
    for (JsonEntry& e : entries_) {
      if (!e.top_level || !same_key(e.section, section)) continue;
      e.read = true;
      if (e.kind != ValueKind::kObject) fail(ParamsError::kNotAnObject, e);
    }
    return {entries_, section, result_};
  }

  // An unread top-level value is an unknown section (its own keys are then not looked at);
  // the first in byte order is named, as in a section.
  void finish() {
    const JsonEntry* unknown = nullptr;
    for (const JsonEntry& e : entries_) {
      if (e.top_level && !e.read && (unknown == nullptr || e.section < unknown->section)) {
        unknown = &e;
      }
    }
    if (unknown != nullptr) fail(ParamsError::kUnknownKey, *unknown);
  }

 private:
  void fail(ParamsError error, const JsonEntry& at) { record_error(result_, error, at, {}); }

  std::span<JsonEntry> entries_;
  ParamsReadResult& result_;
};

ParamsReadResult check_rules(const app::PayloadParams& p) {
  ParamsReadResult result;
  if (const CrossFieldRule* broken = first_broken_rule(p)) {
    result.error = ParamsError::kInconsistent;
    result.key.set(broken->key, {});
    result.detail = broken->message;
  }
  return result;
}

}  // namespace

ParamsReadResult ParamsTextReader::read(std::string_view text, app::PayloadParams& params) {
  ParamsReadResult result = document_.parse(text);
  app::PayloadParams candidate = params;
  if (result.ok()) {
    RootReader root(document_.entries(), result);
    visit_all(root, candidate);
    root.finish();
  }
  if (result.ok()) result = check_rules(candidate);
  if (!result.ok()) {
    sensing::saturating_increment(rejected_);
    return result;
  }
  params = candidate;
  sensing::saturating_increment(accepted_);
  return result;
}

}  // namespace cpt::config
