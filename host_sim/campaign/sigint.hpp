#pragma once
// Ctrl-C as cooperative cancellation. While a SigintCancellation exists, SIGINT sets its
// flag (hand it to RunnerOptions::cancel) and writes one note to stderr; the handler is
// installed with SA_RESETHAND, so a second Ctrl-C gets the default action and ends the
// process at once. The destructor restores the previous handler. One at a time per process.
#include <atomic>
#include <csignal>

namespace cpt::sim::campaign {

class SigintCancellation {
 public:
  SigintCancellation();
  ~SigintCancellation();
  SigintCancellation(const SigintCancellation&) = delete;
  SigintCancellation& operator=(const SigintCancellation&) = delete;

  const std::atomic<bool>& flag() const;
  bool requested() const { return flag().load(); }

 private:
  struct sigaction previous_{};
};

}  // namespace cpt::sim::campaign
