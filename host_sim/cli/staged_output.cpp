#include "host_sim/cli/staged_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string_view>
#include <system_error>

#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/staged_file_registry.hpp"

namespace cpt::sim {
namespace {

namespace fs = std::filesystem;

// What commit() replaces: the file a symbolic link names (so the link stays), else `path`.
std::string target_of(const std::string& path) { return link_target(path).string(); }

bool is_special_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  return fs::exists(s) && !fs::is_regular_file(s);
}

// Whether `dir` is this process's table of open descriptors, /proc/PID/fd (/proc/self/fd
// and /dev/fd resolve there).
bool is_own_descriptor_table(const fs::path& dir) {
  std::error_code ec;
  const fs::path real = fs::canonical(dir, ec);
  return !ec && real == fs::path("/proc") / std::to_string(::getpid()) / "fd";
}

// The most symbolic links followed in a row, as the kernel's own limit (ELOOP).
constexpr int kMaxLinks = 40;

// Where the symbolic link at `p` points (a relative target from p's directory); nullopt when
// `p` is not a link, or it cannot be read.
std::optional<fs::path> link_step(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_symlink(p, ec)) return std::nullopt;
  const fs::path next = fs::read_symlink(p, ec);
  if (ec) return std::nullopt;
  return next.is_absolute() ? next : p.parent_path() / next;
}

// Whether descriptor `fd` is open for writing.
bool writable(int fd) {
  const int flags = ::fcntl(fd, F_GETFL);
  return flags != -1 && (flags & O_ACCMODE) != O_RDONLY;
}

// Writes all of `bytes` to `fd`; false on an error.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// The temporary file beside `target`: the process id keeps two commands writing one path
// from sharing it.
std::string staged_name(const std::string& target) {
  return target + ".tmp." + std::to_string(::getpid());
}

}  // namespace

std::filesystem::path link_target(const std::string& path) {
  // Each link read by hand: weakly_canonical() follows only links whose target exists, and
  // would leave a dangling one, whose target is the file that writing through it creates.
  fs::path p = path;
  for (int i = 0; i < kMaxLinks; ++i) {
    const std::optional<fs::path> next = link_step(p);
    if (!next) break;
    p = *next;
  }
  std::error_code ec;
  if (p == fs::path(path) || fs::is_symlink(p, ec)) return p;  // nothing followed, or a loop
  const fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? p : canonical;
}

std::optional<int> own_descriptor(const std::string& path) {
  fs::path p = path;
  for (int i = 0; i < kMaxLinks; ++i) {
    if (is_own_descriptor_table(p.parent_path().empty() ? "." : p.parent_path())) {
      const std::string n = p.filename().string();
      if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos) {
        return std::nullopt;
      }
      return std::stoi(n);
    }
    const std::optional<fs::path> next = link_step(p);
    if (!next) return std::nullopt;
    p = *next;
  }
  return std::nullopt;
}

StagedOutput::StagedOutput(const std::string& path, const char* option) : path_(path) {
  if (const std::optional<int> fd = own_descriptor(path)) {
    // Kept in memory and written to the descriptor itself by finish(), after what the
    // command has printed there.
    if (!writable(*fd)) {
      throw CommandError(std::string(option) + ": cannot open '" + path +
                         "' for writing (descriptor " + std::to_string(*fd) +
                         " is not open for writing)");
    }
    descriptor_ = *fd;
    target_ = path;
    return;
  }
  target_ = target_of(path);
  std::error_code ec;
  if (fs::is_symlink(target_, ec)) {  // a loop of links: open() would fail with ELOOP
    throw CommandError(std::string(option) + ": cannot open '" + path +
                       "' for writing (too many levels of symbolic links)");
  }
  if (!is_special_file(target_)) {
    staged_ = staged_name(target_);
    signal_slot_ = register_staged_file(staged_);  // before it exists: no moment unguarded
  }
  file_.open(staged_.empty() ? target_ : staged_);
  if (!file_) {
    if (signal_slot_) forget_staged_file(*signal_slot_);
    throw CommandError(std::string(option) + ": cannot open '" + path + "' for writing" +
                       (staged_.empty() ? "" : " (cannot create '" + staged_ + "' beside it)"));
  }
}

StagedOutput::~StagedOutput() {
  if (committed_ || staged_.empty()) return;
  file_.close();
  std::error_code ec;
  fs::remove(staged_, ec);  // nothing more to do if it fails: the file at the path is intact
  if (signal_slot_) forget_staged_file(*signal_slot_);
}

std::ostream& StagedOutput::stream() {
  if (descriptor_ >= 0) return buffer_;
  return file_;
}

void StagedOutput::finish() {
  if (finished_) return;
  if (descriptor_ >= 0) {
    std::cout.flush();  // what the command printed comes first
    std::cerr.flush();
    (void)std::fflush(nullptr);
    if (!buffer_ || !write_all(descriptor_, buffer_.view())) {
      throw OutputError("writing '" + path_ + "' failed");
    }
  } else {
    file_.close();  // flushes; a failed write or close leaves the stream failed
    if (!file_) throw OutputError("writing '" + path_ + "' failed");
  }
  finished_ = true;
}

void StagedOutput::commit() {
  finish();
  if (!staged_.empty()) {
    std::error_code ec;
    // A file replaced keeps its permissions (a private file stays private), not its owner,
    // which only root could give back.
    const fs::file_status old = fs::status(target_, ec);
    if (!ec && fs::is_regular_file(old)) fs::permissions(staged_, old.permissions(), ec);
    fs::rename(staged_, target_, ec);
    if (ec) throw OutputError("writing '" + path_ + "' failed: " + ec.message());
    if (signal_slot_) forget_staged_file(*signal_slot_);
  }
  committed_ = true;
}

void commit_together(std::initializer_list<StagedOutput*> outputs, const std::string& result) {
  try {
    for (StagedOutput* out : outputs) {
      if (out) out->finish();
    }
  } catch (const OutputError& e) {
    throw OutputError(std::string(e.what()) + " (" + result + "; no file was replaced)");
  }
  // Renames within each file's own directory, which fail only if that directory changed.
  for (StagedOutput* out : outputs) {
    if (out) out->commit();
  }
}

}  // namespace cpt::sim
