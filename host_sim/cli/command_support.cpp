#include "host_sim/cli/command_support.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string_view>
#include <system_error>

#include <CLI/CLI.hpp>

#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/staged_output.hpp"

namespace cpt::sim {
namespace {

// "" when `text` is an optional '-' and then digits without a leading zero (but "0").
std::string plain_decimal_error(const std::string& text) {
  const std::size_t start = !text.empty() && text[0] == '-' ? 1 : 0;
  const std::string_view digits = std::string_view(text).substr(start);
  const bool all_digits =
      !digits.empty() &&
      std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (all_digits && (digits.size() == 1 || digits[0] != '0')) return "";
  return "'" + text + "' is not a plain decimal integer";
}

// A CommandError "OPTION: `why`" for the first value of `options` given as `refused`.
void refuse_file_name(const CLI::App& cmd, std::initializer_list<const char*> options,
                      const std::string& refused, const std::string& why) {
  for (const char* name : options) {
    for (const std::string& value : cmd.get_option(name)->results()) {
      if (value == refused) throw CommandError(std::string(name) + ": " + why);
    }
  }
}

}  // namespace

const CLI::Validator& plain_decimal() {
  static const CLI::Validator check(
      [](std::string& text) { return plain_decimal_error(text); }, "", "plain decimal");
  return check;
}

void refuse_empty_file_names(const CLI::App& cmd, std::initializer_list<const char*> options) {
  refuse_file_name(cmd, options, "", "empty file name");
}

void refuse_dash_file_names(const CLI::App& cmd, std::initializer_list<const char*> options) {
  refuse_file_name(cmd, options, "-",
                   "'-' is not stdout here (only campaign --json prints there); write ./- for "
                   "a file named '-'");
}

std::optional<double> parse_finite_number(std::string_view text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, std::chars_format::general);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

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

std::string in_option_names(std::string message, std::span<const OptionKey> keys) {
  for (const auto& [option, key] : keys) {
    const std::string k = key;
    for (std::size_t at = message.find(k); at != std::string::npos; at = message.find(k, at)) {
      message.replace(at, k.size(), option);
      at += std::string(option).size();
    }
  }
  return message;
}

std::unique_ptr<std::ofstream> open_output(const std::string& path, const char* option) {
  auto f = std::make_unique<std::ofstream>(path);
  if (!*f) throw CommandError(std::string(option) + ": cannot open '" + path + "' for writing");
  return f;
}

namespace {

// `path` absolute, with its existing part resolved (symbolic links, "..") and the rest
// normalised; nullopt when that fails. absolute() first: weakly_canonical() leaves a relative
// path of which nothing exists relative ("x.csv") but makes "./x.csv" absolute.
std::optional<std::filesystem::path> resolved(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(link_target(path), ec);
  if (ec) return std::nullopt;
  std::filesystem::path canonical = std::filesystem::weakly_canonical(abs, ec);
  if (ec) return std::nullopt;
  return canonical;
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  if (a == b) return true;
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) {
    const bool same = std::filesystem::equivalent(a, b, ec);
    if (!ec) return same;  // hard links too
  }
  const auto ra = resolved(a), rb = resolved(b);
  return ra && rb && *ra == *rb;  // unresolvable: open_output() reports the path
}

void refuse_same_file(const FileOption& output, std::initializer_list<FileOption> others) {
  if (output.path.empty()) return;
  // Nothing written to /dev/null is kept, so two outputs there destroy nothing.
  // (equivalent() is no help: libstdc++ refuses it for a device.)
  std::error_code ec;
  if (std::filesystem::canonical(output.path, ec) == "/dev/null") return;
  for (const FileOption& other : others) {
    if (!other.path.empty() && same_file(output.path, other.path)) {
      throw CommandError(std::string(output.option) + " and " + other.option +
                         " name the same file");
    }
  }
}

void finish_output(std::ofstream& f, const std::string& path) {
  f.flush();
  if (!f) throw OutputError("writing '" + path + "' failed");
}

std::size_t threads_started(std::size_t jobs, std::size_t runs, const campaign::Cluster& cluster) {
  const auto ranks = static_cast<std::size_t>(cluster.size());
  const std::size_t rank0_share = (runs + ranks - 1) / ranks;  // rank 0 has the most
  return std::max<std::size_t>(1, std::min(jobs, rank0_share));
}

campaign::Cluster& process_cluster_or_error() {
  try {
    return campaign::process_cluster();
  } catch (const campaign::ClusterError& e) {
    throw CommandError(e.what());
  }
}

}  // namespace cpt::sim
