#include "run_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace cpt::test {
namespace {

std::filesystem::path temp_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("cpt_cli_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult run_cpt_sim(const std::vector<std::string>& args) { return run_cpt_sim_in("", args); }

namespace {

CommandResult run_shell(const std::string& dir, const std::vector<std::string>& args,
                        const std::string& stdout_path) {
  const auto err_path = temp_dir() / "stderr.txt";
  std::string cmd = dir.empty() ? "" : "cd " + quote(dir) + " && ";
  cmd += quote(CPT_SIM_PATH);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " >" + quote(stdout_path) + " 2>" + quote(err_path.string()) + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.err = read_text_file(err_path);
  return r;
}

}  // namespace

CommandResult run_cpt_sim_in(const std::string& dir, const std::vector<std::string>& args) {
  const std::string out_path = (temp_dir() / "stdout.txt").string();
  CommandResult r = run_shell(dir, args, out_path);
  r.out = read_text_file(out_path);
  return r;
}

CommandResult run_cpt_sim_with_stdout(const std::string& stdout_path,
                                      const std::vector<std::string>& args) {
  return run_shell("", args, stdout_path);
}

namespace {

// cpt-sim started with stdin from /dev/null and stdout, stderr to the given files.
pid_t spawn_cpt_sim(const std::vector<std::string>& args, const std::string& out,
                    const std::string& err) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> words = {CPT_SIM_PATH};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, CPT_SIM_PATH, &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) throw std::runtime_error("posix_spawn of cpt-sim failed");
  return pid;
}

}  // namespace

CommandResult run_cpt_sim_signalled(const std::vector<std::string>& args, int signal,
                                    const std::function<bool()>& ready,
                                    const std::string& stdout_path) {
  const std::string out = stdout_path.empty() ? (temp_dir() / "stdout.txt").string() : stdout_path;
  const std::string err = (temp_dir() / "stderr.txt").string();
  const pid_t pid = spawn_cpt_sim(args, out, err);
  int raw = 0;
  bool ended = false;
  while (!ended && !ready()) {
    ended = ::waitpid(pid, &raw, WNOHANG) == pid;
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!ended) {
    ::kill(pid, signal);
    ::waitpid(pid, &raw, 0);
  }
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.killed_by = WIFSIGNALED(raw) ? WTERMSIG(raw) : 0;
  r.out = stdout_path.empty() ? read_text_file(out) : "";
  r.err = read_text_file(err);
  return r;
}

CommandResult run_cpt_sim_interrupted(const std::vector<std::string>& args,
                                      const std::string& cue) {
  const std::string err = (temp_dir() / "stderr.txt").string();
  return run_cpt_sim_signalled(args, SIGINT,
                               [&] { return read_text_file(err).find(cue) != std::string::npos; });
}

std::string temp_dir_path() { return temp_dir().string(); }

std::string write_temp_file(const std::string& name, const std::string& text) {
  const auto p = temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace cpt::test
