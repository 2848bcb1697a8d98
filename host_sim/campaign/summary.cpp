#include "host_sim/campaign/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace cpt::sim::campaign {

std::optional<Interval> wilson_interval(std::size_t successes, std::size_t trials, double z) {
  if (successes > trials) throw std::invalid_argument("wilson_interval: successes > trials");
  if (!(z > 0.0) || !std::isfinite(z)) throw std::invalid_argument("wilson_interval: z must be > 0");
  if (trials == 0) return std::nullopt;
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2n = z * z / n;
  const double denominator = 1.0 + z2n;
  const double centre = (p + 0.5 * z2n) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + 0.25 * z2n / n) / denominator;
  Interval ci{std::max(0.0, centre - half), std::min(1.0, centre + half)};
  // The bounds are exactly 0 and 1 at the ends; rounding must not move them.
  if (successes == 0) ci.lo = 0.0;
  if (successes == trials) ci.hi = 1.0;
  return ci;
}

std::optional<double> percentile(std::vector<double> values, double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("percentile: p must be in [0, 1]");
  if (values.empty()) return std::nullopt;
  // A NaN has no rank (and would break the sort's ordering): the percentile is NaN.
  if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); })) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * p;
  const double below = std::floor(h);
  const auto i = static_cast<std::size_t>(below);
  if (i + 1 >= values.size()) return values.back();
  const double fraction = h - below;
  if (fraction == 0.0) return values[i];
  return values[i] + fraction * (values[i + 1] - values[i]);
}

std::optional<double> mean(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  double sum = 0.0;
  for (double v : values) sum += v;  // in the given (index) order: reproducible to the bit
  return sum / static_cast<double>(values.size());
}

Stats describe(const std::vector<double>& values) {
  Stats s;
  s.count = values.size();
  if (values.empty()) return s;
  s.mean = mean(values);
  s.median = percentile(values, 0.5);
  s.p90 = percentile(values, 0.9);
  s.max = std::isnan(*s.p90) ? *s.p90 : *std::max_element(values.begin(), values.end());
  return s;
}

CampaignSummary summarize(const std::vector<MissionResult>& results) {
  return summarize(results, results.size());
}

CampaignSummary summarize(const std::vector<MissionResult>& results, std::size_t requested) {
  if (requested < results.size()) {
    throw std::invalid_argument("summarize: more results than runs requested");
  }
  CampaignSummary s;
  s.requested = requested;
  s.runs = results.size();
  s.interrupted = s.runs < requested;
  std::vector<double> times, errors, success_errors, distances, mission_times;
  for (const MissionResult& r : results) {
    switch (r.outcome) {
      case Outcome::kSuccess:
        ++s.successes;
        times.push_back(r.identification_time_s);
        success_errors.push_back(r.error_m);
        break;
      case Outcome::kDeclaredWrong: ++s.declared_wrong; break;
      case Outcome::kOverTime: ++s.over_time; break;
      case Outcome::kAborted: ++s.aborted; break;
    }
    if (r.declared) {
      ++s.declared;
      if (r.declared_by == app::DeclaredBy::kNearSource) ++s.declared_near_source;
      if (r.declared_by == app::DeclaredBy::kDeadline) {
        ++s.declared_deadline;
        if (r.outcome == Outcome::kSuccess) ++s.deadline_successes;
      }
      errors.push_back(r.error_m);
    }
    if (r.home_reached) ++s.home_reached;
    distances.push_back(r.distance_m);
    mission_times.push_back(r.mission_time_s);
  }
  if (s.runs > 0) s.success_rate = static_cast<double>(s.successes) / static_cast<double>(s.runs);
  s.success_ci95 = wilson_interval(s.successes, s.runs);
  s.time_s = describe(times);
  s.error_m = describe(errors);
  s.error_success_m = describe(success_errors);
  s.mean_distance_m = mean(distances);
  s.mean_mission_time_s = mean(mission_times);
  return s;
}

namespace {

nlohmann::ordered_json or_null(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string fixed(const std::optional<double>& v, int decimals, const char* unit) {
  return v ? fixed(*v, decimals) + unit : std::string("n/a");
}

}  // namespace

nlohmann::ordered_json to_json(const CampaignSummary& s) {
  nlohmann::ordered_json j;
  j["requested"] = s.requested;
  j["runs"] = s.runs;
  j["interrupted"] = s.interrupted;
  j["successes"] = s.successes;
  j["success_rate"] = or_null(s.success_rate);
  j["success_ci95"] = s.success_ci95
                          ? nlohmann::ordered_json::array({s.success_ci95->lo, s.success_ci95->hi})
                          : nlohmann::ordered_json(nullptr);
  j["declared_wrong"] = s.declared_wrong;
  j["over_time"] = s.over_time;
  j["aborted"] = s.aborted;
  j["declared"] = s.declared;
  j["declared_near_source"] = s.declared_near_source;
  j["declared_deadline"] = s.declared_deadline;
  j["deadline_successes"] = s.deadline_successes;
  j["home_reached"] = s.home_reached;
  j["mean_time_s"] = or_null(s.time_s.mean);
  j["median_time_s"] = or_null(s.time_s.median);
  j["p90_time_s"] = or_null(s.time_s.p90);
  j["max_time_s"] = or_null(s.time_s.max);
  j["mean_error_m"] = or_null(s.error_m.mean);
  j["median_error_m"] = or_null(s.error_m.median);
  j["p90_error_m"] = or_null(s.error_m.p90);
  j["max_error_m"] = or_null(s.error_m.max);
  j["mean_error_success_m"] = or_null(s.error_success_m.mean);
  j["median_error_success_m"] = or_null(s.error_success_m.median);
  j["max_error_success_m"] = or_null(s.error_success_m.max);
  j["mean_distance_m"] = or_null(s.mean_distance_m);
  j["mean_mission_time_s"] = or_null(s.mean_mission_time_s);
  return j;
}

std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string to_text(const CampaignSummary& s) {
  std::string t;
  if (s.interrupted) {
    t += "INTERRUPTED: " + std::to_string(s.runs) + " of " + std::to_string(s.requested) +
         " runs completed; the summary covers the completed runs only\n";
  }
  t += "runs              " + std::to_string(s.runs) + "\n";
  t += "success           " + std::to_string(s.successes) + " / " + std::to_string(s.runs);
  if (s.success_rate) {
    t += " = " + fixed(100.0 * *s.success_rate, 1) + " %  (95 % Wilson CI " +
         fixed(100.0 * s.success_ci95->lo, 1) + " .. " + fixed(100.0 * s.success_ci95->hi, 1) +
         " %)";
  }
  t += "\n";
  t += "declared wrong    " + std::to_string(s.declared_wrong) + "\n";
  t += "over time         " + std::to_string(s.over_time) + "\n";
  t += "aborted           " + std::to_string(s.aborted) + "\n";
  t += "home reached      " + std::to_string(s.home_reached) + "\n";
  t += "declared by       SIZ_F " +
       std::to_string(s.declared - s.declared_near_source - s.declared_deadline) +
       ", near-source rule " + std::to_string(s.declared_near_source) + ", deadline rule " +
       std::to_string(s.declared_deadline) + " (" +
       counted(s.deadline_successes, "of them a success", "of them successes") + ")\n";
  t += "identification time of the " + counted(s.time_s.count, "success", "successes") +
       ": mean " + fixed(s.time_s.mean, 1, " s") + ", median " +
       fixed(s.time_s.median, 1, " s") + ", p90 " + fixed(s.time_s.p90, 1, " s") + "\n";
  t += "localisation error of the " +
       counted(s.error_m.count, "declared source", "declared sources") + ": mean " +
       fixed(s.error_m.mean, 2, " m") + ", median " +
       fixed(s.error_m.median, 2, " m") + ", max " + fixed(s.error_m.max, 2, " m") + "\n";
  t += "  of the successes only: mean " + fixed(s.error_success_m.mean, 2, " m") + ", median " +
       fixed(s.error_success_m.median, 2, " m") + ", max " + fixed(s.error_success_m.max, 2, " m") +
       "\n";
  t += "mean distance     " + fixed(s.mean_distance_m, 1, " m") + "\n";
  t += "mean mission time " + fixed(s.mean_mission_time_s, 1, " s") + "\n";
  return t;
}

}  // namespace cpt::sim::campaign
