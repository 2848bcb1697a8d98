#include "host_sim/campaign/interrupt.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <stdexcept>

namespace cpt::sim::campaign {
namespace {

static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");
static_assert(std::atomic<const char*>::is_always_lock_free &&
                  std::atomic<std::size_t>::is_always_lock_free,
              "the note is read by the signal handler");
std::atomic<bool> g_cancel{false};
std::atomic<bool> g_installed{false};

// The note the handler writes, set before the handler is installed.
std::atomic<const char*> g_note{""};
std::atomic<std::size_t> g_note_size{0};

extern "C" void on_interrupt(int) {
  const int saved_errno = errno;  // the interrupted code may be about to read it
  g_cancel.store(true);
  // The next SIGINT or SIGUSR1, whichever it is, ends the process at once (SA_RESETHAND
  // resets only the signal that came). sigaction and write are async-signal-safe; nothing
  // to do if they fail.
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  ::sigaction(SIGINT, &default_action, nullptr);
  ::sigaction(SIGUSR1, &default_action, nullptr);
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, g_note.load(), g_note_size.load());
  errno = saved_errno;
}

bool install(int signal, struct sigaction& previous) {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // no SA_RESTART needed: nothing here blocks in a syscall
  return ::sigaction(signal, &action, &previous) == 0;
}

}  // namespace

InterruptCancellation::InterruptCancellation(const char* note) {
  if (g_installed.exchange(true)) {
    throw std::logic_error("InterruptCancellation: only one may exist at a time");
  }
  g_cancel.store(false);
  g_note.store(note);
  g_note_size.store(std::strlen(note));
  if (!install(SIGINT, previous_sigint_)) {
    g_installed.store(false);
    throw std::runtime_error("InterruptCancellation: sigaction(SIGINT) failed");
  }
  if (!install(SIGUSR1, previous_sigusr1_)) {
    ::sigaction(SIGINT, &previous_sigint_, nullptr);
    g_installed.store(false);
    throw std::runtime_error("InterruptCancellation: sigaction(SIGUSR1) failed");
  }
}

InterruptCancellation::~InterruptCancellation() {
  ::sigaction(SIGUSR1, &previous_sigusr1_, nullptr);
  ::sigaction(SIGINT, &previous_sigint_, nullptr);
  g_installed.store(false);
}

const std::atomic<bool>& InterruptCancellation::flag() const { return g_cancel; }

}  // namespace cpt::sim::campaign
