#pragma once
// Interruption as cooperative cancellation. While an InterruptCancellation exists, SIGINT
// (Ctrl-C) and SIGUSR1 set its flag (hand it to RunnerOptions::cancel) and write one note to
// stderr, which says what the command does next. SIGUSR1 is how a campaign under mpirun is
// interrupted: mpirun forwards it to every rank, which stop together and gather what they
// completed, while Ctrl-C makes mpirun end the ranks. The first signal resets both to their
// default action, so a second one (either) ends the process at once. The destructor restores
// the previous handlers. One at a time per process.
#include <atomic>
#include <csignal>

namespace cpt::sim::campaign {

// A campaign's note: it summarises the runs completed.
inline constexpr char kCampaignInterruptNote[] =
    "\ncpt-sim: interrupted: finishing the runs in flight, then summarising the completed "
    "runs (interrupt again to quit at once)\n";

class InterruptCancellation {
 public:
  // `note` is written as it is by the signal handler, so it must outlive this object (a
  // string literal).
  explicit InterruptCancellation(const char* note = kCampaignInterruptNote);
  ~InterruptCancellation();
  InterruptCancellation(const InterruptCancellation&) = delete;
  InterruptCancellation& operator=(const InterruptCancellation&) = delete;

  const std::atomic<bool>& flag() const;
  bool requested() const { return flag().load(); }

 private:
  struct sigaction previous_sigint_{};
  struct sigaction previous_sigusr1_{};
};

}  // namespace cpt::sim::campaign
