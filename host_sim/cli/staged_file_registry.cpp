#include "host_sim/cli/staged_file_registry.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>

namespace cpt::sim {
namespace {

constexpr std::size_t kMaxPath = 4096;

// Each slot's path is written before its flag is set and read only after, so the handler sees
// a whole path or none.
struct Slot {
  std::array<char, kMaxPath> path{};
  std::atomic<bool> used{false};
};

std::array<Slot, kMaxStagedFiles> slots;

extern "C" void remove_staged_and_die(int signal) {
  for (Slot& s : slots) {
    if (s.used.load()) (void)::unlink(s.path.data());
  }
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  ::sigaction(signal, &default_action, nullptr);
  (void)::raise(signal);
}

// Installs the handler for `signal` unless the process already decided what it does.
void install_if_default(int signal) {
  struct sigaction previous {};
  if (::sigaction(signal, nullptr, &previous) != 0 || previous.sa_handler != SIG_DFL) return;
  struct sigaction action {};
  action.sa_handler = &remove_staged_and_die;
  sigemptyset(&action.sa_mask);
  (void)::sigaction(signal, &action, nullptr);
}

}  // namespace

std::optional<std::size_t> register_staged_file(const std::string& path) {
  static std::once_flag installed;
  std::call_once(installed, [] {
    install_if_default(SIGTERM);
    install_if_default(SIGHUP);
  });
  if (path.size() >= kMaxPath) return std::nullopt;
  static std::mutex claiming;  // slots are claimed by one thread at a time
  const std::lock_guard<std::mutex> lock(claiming);
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (slots[i].used.load()) continue;
    std::memcpy(slots[i].path.data(), path.c_str(), path.size() + 1);
    slots[i].used.store(true);
    return i;
  }
  return std::nullopt;
}

void forget_staged_file(std::size_t slot) {
  if (slot < slots.size()) slots[slot].used.store(false);
}

}  // namespace cpt::sim
