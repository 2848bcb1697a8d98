#pragma once
// The temporary files that StagedOutput has open, removed when a terminating signal (SIGTERM,
// SIGHUP: a kill, mpirun ending the ranks, a closed terminal) ends the command before they are
// renamed into place or removed, so that no FILE.tmp.PID is left beside the outputs. The
// handler only calls unlink(), which is async-signal-safe, then dies of the signal as it would
// have. A disposition the process already set (ignored, or handled) is kept.
#include <cstddef>
#include <optional>
#include <string>

namespace cpt::sim {

// The most temporary files kept track of at once; a command has at most three outputs.
inline constexpr std::size_t kMaxStagedFiles = 8;

// Keeps `path` for removal on a terminating signal; its slot, or nullopt when every slot is
// taken or the path is too long to keep (the file is then only removed the usual way).
std::optional<std::size_t> register_staged_file(const std::string& path);
// No longer removed on a signal: renamed into place, or removed already.
void forget_staged_file(std::size_t slot);

}  // namespace cpt::sim
