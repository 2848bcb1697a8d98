#include "host_sim/campaign/sigint.hpp"

#include <unistd.h>

#include <stdexcept>

namespace cpt::sim::campaign {
namespace {

static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");
std::atomic<bool> g_cancel{false};
std::atomic<bool> g_installed{false};

constexpr char kNote[] =
    "\ncpt-sim: interrupted: finishing the runs in flight, then summarising the completed "
    "runs (Ctrl-C again to quit at once)\n";

extern "C" void on_sigint(int) {
  g_cancel.store(true);
  // write(2) is async-signal-safe; nothing to do if it fails.
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kNote, sizeof kNote - 1);
}

}  // namespace

SigintCancellation::SigintCancellation() {
  if (g_installed.exchange(true)) {
    throw std::logic_error("SigintCancellation: only one may exist at a time");
  }
  g_cancel.store(false);
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // no SA_RESTART needed: nothing here blocks in a syscall
  if (::sigaction(SIGINT, &action, &previous_) != 0) {
    g_installed.store(false);
    throw std::runtime_error("SigintCancellation: sigaction failed");
  }
}

SigintCancellation::~SigintCancellation() {
  ::sigaction(SIGINT, &previous_, nullptr);
  g_installed.store(false);
}

const std::atomic<bool>& SigintCancellation::flag() const { return g_cancel; }

}  // namespace cpt::sim::campaign
