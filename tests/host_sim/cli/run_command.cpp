#include "run_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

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

CommandResult run_cpt_sim_in(const std::string& dir, const std::vector<std::string>& args) {
  const auto out_path = temp_dir() / "stdout.txt";
  const auto err_path = temp_dir() / "stderr.txt";
  std::string cmd = dir.empty() ? "" : "cd " + quote(dir) + " && ";
  cmd += quote(CPT_SIM_PATH);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " >" + quote(out_path.string()) + " 2>" + quote(err_path.string()) + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_text_file(out_path);
  r.err = read_text_file(err_path);
  return r;
}

std::string temp_dir_path() { return temp_dir().string(); }

std::string write_temp_file(const std::string& name, const std::string& text) {
  const auto p = temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace cpt::test
