#include "host_sim/cli/staged_output.hpp"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "host_sim/cli/command_error.hpp"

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

// The temporary file beside `target`: the process id keeps two commands writing one path
// from sharing it.
std::string staged_name(const std::string& target) {
  return target + ".tmp." + std::to_string(::getpid());
}

}  // namespace

std::filesystem::path link_target(const std::string& path) {
  // Each link read by hand: weakly_canonical() follows only links whose target exists, and
  // would leave a dangling one, whose target is the file that writing through it creates.
  constexpr int kMaxLinks = 40;  // as the kernel's own limit (ELOOP)
  std::error_code ec;
  fs::path p = path;
  for (int i = 0; i < kMaxLinks && fs::is_symlink(p, ec); ++i) {
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) break;
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  if (p == fs::path(path)) return p;
  const fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? p : canonical;
}

StagedOutput::StagedOutput(const std::string& path, const char* option)
    : path_(path), target_(target_of(path)) {
  if (!is_special_file(target_)) staged_ = staged_name(target_);
  file_.open(staged_.empty() ? target_ : staged_);
  if (!file_) {
    throw CommandError(std::string(option) + ": cannot open '" + path + "' for writing" +
                       (staged_.empty() ? "" : " (cannot create '" + staged_ + "' beside it)"));
  }
}

StagedOutput::~StagedOutput() {
  if (committed_ || staged_.empty()) return;
  file_.close();
  std::error_code ec;
  fs::remove(staged_, ec);  // nothing more to do if it fails: the file at the path is intact
}

void StagedOutput::finish() {
  if (finished_) return;
  file_.close();  // flushes; a failed write or close leaves the stream failed
  if (!file_) throw OutputError("writing '" + path_ + "' failed");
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
