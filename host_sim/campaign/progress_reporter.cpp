#include "host_sim/campaign/progress_reporter.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace cpt::sim::campaign {
namespace {

constexpr double kBarRedraw_s = 0.1;
constexpr double kLineInterval_s = 5.0;
constexpr std::size_t kBarWidth = 30;

std::string percent(std::size_t part, std::size_t whole) {
  if (whole == 0) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%",
                100.0 * static_cast<double>(part) / static_cast<double>(whole));
  return buf;
}

std::string fraction(const Progress& p) {
  return std::to_string(p.done) + "/" + std::to_string(p.total);
}

}  // namespace

ProgressStyle resolve_style(ProgressStyle style, int fd) {
  if (style != ProgressStyle::kAuto) return style;
  return ::isatty(fd) == 1 ? ProgressStyle::kBar : ProgressStyle::kLines;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto total = static_cast<unsigned long long>(std::llround(seconds));
  const unsigned long long h = total / 3600, m = (total / 60) % 60, s = total % 60;
  char buf[48];
  if (h > 0) {
    std::snprintf(buf, sizeof buf, "%llu:%02llu:%02llu", h, m, s);
  } else {
    std::snprintf(buf, sizeof buf, "%llu:%02llu", m, s);
  }
  return buf;
}

ProgressReporter::ProgressReporter(std::ostream& out, ProgressStyle style, std::string label,
                                   std::string share)
    : out_(out), style_(style), label_(std::move(label)), share_(std::move(share)) {
  if (style_ == ProgressStyle::kAuto) {
    throw std::invalid_argument("ProgressReporter: resolve ProgressStyle::kAuto first");
  }
}

std::string ProgressReporter::count_text(const Progress& p) const {
  return fraction(p) + (share_.empty() ? " runs" : " of its runs");
}

std::string ProgressReporter::bar_text(const Progress& p) const {
  const std::size_t filled = p.total == 0 ? kBarWidth : p.done * kBarWidth / p.total;
  std::string bar(kBarWidth, ' ');
  for (std::size_t i = 0; i < filled; ++i) bar[i] = '=';
  if (filled < kBarWidth) bar[filled] = '>';
  const std::string count = share_.empty() ? fraction(p) : share_ + ": " + count_text(p);
  std::string t = "\r[" + bar + "]  " + count + "  " + percent(p.done, p.total) + "  success " +
                  percent(p.successes, p.done);
  t += p.done < p.total ? "  ETA " + (p.eta_s ? format_duration(*p.eta_s) : "?")
                        : "  done in " + format_duration(p.elapsed_s);
  return t + "\x1b[K";
}

std::string ProgressReporter::line_text(const Progress& p) const {
  const std::string who = share_.empty() ? label_ : label_ + ", " + share_;
  std::string t = who + ": " + count_text(p) + " (" + percent(p.done, p.total) + "), success " +
                  percent(p.successes, p.done) + ", elapsed " + format_duration(p.elapsed_s);
  if (p.done < p.total) t += ", ETA " + (p.eta_s ? format_duration(*p.eta_s) : "?");
  return t + "\n";
}

void ProgressReporter::update(const Progress& p) {
  std::lock_guard lock(mutex_);
  const bool last = p.done >= p.total;
  switch (style_) {
    case ProgressStyle::kNone:
    case ProgressStyle::kAuto:
      return;
    case ProgressStyle::kBar:
      if (drawn_ && !last && p.elapsed_s - last_output_s_ < kBarRedraw_s) return;
      out_ << bar_text(p) << std::flush;
      drawn_ = true;
      last_output_s_ = p.elapsed_s;
      return;
    case ProgressStyle::kLines: {
      const std::size_t tenth = p.total == 0 ? 10 : p.done * 10 / p.total;
      if (!last && tenth <= last_tenth_ && p.elapsed_s - last_output_s_ < kLineInterval_s) return;
      out_ << line_text(p) << std::flush;
      last_tenth_ = tenth;
      last_output_s_ = p.elapsed_s;
      return;
    }
  }
}

void ProgressReporter::finish() {
  std::lock_guard lock(mutex_);
  if (style_ == ProgressStyle::kBar && drawn_) out_ << '\n' << std::flush;
  drawn_ = false;
}

}  // namespace cpt::sim::campaign
