#pragma once
// An output file that takes its place only when it is complete. It is written to a temporary
// file beside its path (the same directory, so that the final rename cannot cross file
// systems) and renamed over the path by commit(). Until then, and when commit() never comes
// (bad input found late, an error, nothing worth writing), a file already at the path is left
// as it was; the destructor removes the temporary file, and so does SIGTERM or SIGHUP
// (staged_file_registry.hpp). A path that exists and is not a
// regular file (/dev/null, a pipe) is written directly: it holds no result to keep, and
// renaming over it would replace the device itself. One of the process's own open
// descriptors (/dev/stdout, /dev/fd/N, /proc/self/fd/N), whatever file or pipe it is, is
// written to that descriptor by finish(), after what the command printed there until then:
// the shell opened that file, and the command's other output is in it.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>

namespace cpt::sim {

// The file that writing `path` writes: `path` itself, or the file its chain of symbolic links
// ends at (made absolute), whether or not that file exists yet; a link still, when the chain
// is a loop (or longer than the kernel follows).
std::filesystem::path link_target(const std::string& path);

// N when writing `path` writes this process's open descriptor N: /dev/stdout, /dev/fd/N,
// /proc/self/fd/N, or a link to one. Its link leads on to whatever the descriptor is (the
// file stdout was redirected to, a pipe): opened by that name, the file would get a second
// offset and the two writers would overwrite each other, and staging beside it and renaming
// over it would replace the file the shell opened or fail for a pipe.
std::optional<int> own_descriptor(const std::string& path);

class StagedOutput {
 public:
  // Creates the temporary file now, so that a path that cannot be written fails before the
  // command spends its time: CommandError "OPTION: cannot open 'PATH' for writing ...".
  StagedOutput(const std::string& path, const char* option);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  std::ostream& stream();
  // Whether the output is one of the process's own descriptors (written by finish()).
  bool is_descriptor() const { return descriptor_ >= 0; }
  // Flushes and closes what was written and checks that all of it got there; OutputError
  // "writing 'PATH' failed" otherwise. The path is not touched yet: finishing every output
  // of a command before committing any lets it replace all of its files or none.
  void finish();
  // finish(), then renames what was written over the path (a symbolic link's target, so the
  // link stays a link); OutputError "writing 'PATH' failed ..." otherwise.
  void commit();

 private:
  std::string path_;    // as given, for messages
  std::string target_;  // the file commit() replaces
  std::string staged_;  // the temporary file; empty when written directly
  std::ofstream file_;
  std::optional<std::size_t> signal_slot_;  // the staged file's in staged_file_registry
  int descriptor_ = -1;         // one of the process's own descriptors, written at finish()
  std::ostringstream buffer_;   // what is written to it until then
  bool finished_ = false;
  bool committed_ = false;
};

// Commits a command's outputs together, or none of them: every one (null: not asked for) is
// finish()ed before any is renamed. When one cannot be written, OutputError with its message
// and "(RESULT; no file was replaced)", RESULT saying what the command has printed instead
// ("the summary above is the campaign's").
void commit_together(std::initializer_list<StagedOutput*> outputs, const std::string& result);

}  // namespace cpt::sim
