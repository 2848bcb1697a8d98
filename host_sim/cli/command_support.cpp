#include "host_sim/cli/command_support.hpp"

#include <charconv>

#include "host_sim/cli/command_error.hpp"

namespace cpt::sim {

std::uint64_t parse_u64(const std::string& text, const char* option) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw CommandError(std::string(option) + " must be an unsigned 64-bit integer, not '" + text +
                       "'");
  }
  return v;
}

std::unique_ptr<std::ofstream> open_output(const std::string& path, const char* option) {
  auto f = std::make_unique<std::ofstream>(path);
  if (!*f) throw CommandError(std::string(option) + ": cannot open '" + path + "' for writing");
  return f;
}

void finish_output(std::ofstream& f, const std::string& path) {
  f.flush();
  if (!f) throw CommandError("writing '" + path + "' failed");
}

campaign::Cluster& process_cluster_or_error() {
  try {
    return campaign::process_cluster();
  } catch (const campaign::ClusterError& e) {
    throw CommandError(e.what());
  }
}

}  // namespace cpt::sim
