#pragma once
// Shows a campaign's progress: a redrawn bar when the stream is a terminal, plain lines when
// it is not (a log file, CI). It only ever reads the wall-clock times inside Progress.
//
// Bar:   "\r[=========>          ]  412/1000  41.2 %  success 90.3 %  ETA 1:23\x1b[K",
//        redrawn at most every 0.1 s of elapsed time and always at the last run; finish()
//        ends the line.
// Lines: "campaign: 412/1000 runs (41.2 %), success 90.3 %, elapsed 0:12, ETA 0:17",
//        one whenever another tenth of the runs is done or 5 s passed since the last line,
//        and always one at the last run.
// Under MPI rank 0 sees only its own runs (the others' progress would cost messages while
// the missions fly), so it shows them as its share, e.g. with share "rank 0 of 2":
//        "campaign, rank 0 of 2: 206/500 of its runs (41.2 %), success 90.3 %, ..." and
//        "\r[=====>   ]  rank 0 of 2: 206/500 of its runs  41.2 %  ...".
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

#include "host_sim/campaign/campaign_runner.hpp"

namespace cpt::sim::campaign {

enum class ProgressStyle { kAuto, kBar, kLines, kNone };

// kAuto -> kBar when file descriptor `fd` is a terminal, kLines otherwise; others unchanged.
ProgressStyle resolve_style(ProgressStyle style, int fd);

// "1:23", "12:03:07" (hours only when needed); seconds are rounded to the nearest.
std::string format_duration(double seconds);

class ProgressReporter {
 public:
  // `style` must not be kAuto (resolve it first). `label` prefixes the lines ("campaign").
  // `share` is empty when the runs counted are all the runs, else whose share they are.
  ProgressReporter(std::ostream& out, ProgressStyle style, std::string label = "campaign",
                   std::string share = "");

  // Thread-safe; meant as RunnerOptions::on_progress.
  void update(const Progress& p);
  // Ends a bar's line (if one was drawn). Safe to call more than once.
  void finish();

  ProgressFn callback() {
    return [this](const Progress& p) { update(p); };
  }

 private:
  std::string bar_text(const Progress& p) const;
  std::string line_text(const Progress& p) const;
  std::string count_text(const Progress& p) const;  // "206/500 of its runs"

  std::ostream& out_;
  ProgressStyle style_;
  std::string label_;
  std::string share_;
  std::mutex mutex_;
  bool drawn_ = false;
  double last_output_s_ = 0.0;
  std::size_t last_tenth_ = 0;
};

}  // namespace cpt::sim::campaign
