// `cpt-sim params-blob`: a params file made ready for the board. The file is read with the
// firmware's own reader (firmware/config, what the payload computer runs at boot), refused
// as the board would refuse it, and written as the parameter blob its ParameterStore keeps:
// the file's text behind a header with a version and a CRC. `--check` reads a blob back as
// the board does.
#include <cstddef>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/config/params_blob.hpp"
#include "firmware/config/params_text_reader.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/command_support.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/staged_output.hpp"
#include "host_sim/scenario/firmware_params_json.hpp"
#include "host_sim/scenario/json_reader.hpp"
#include "host_sim/sim_hal/sim_devices.hpp"

namespace cpt::sim {
namespace {

struct ParamsBlobOptions {
  std::string file;
  std::string out;
  bool check = false;
};

// "siz.eps_f_m: out of range (byte 23)", as the board would log it.
std::string describe(const config::ParamsReadResult& r) {
  std::string what = r.key.view().empty() ? "" : std::string(r.key.view()) + ": ";
  what += r.error == config::ParamsError::kInconsistent ? r.detail : to_string(r.error);
  return what + " (byte " + std::to_string(r.offset) + ")";
}

// The board's verdict on `text`; the simulator's reader must agree (they share every key).
void check_as_the_board_does(const std::string& name, std::string_view text) {
  static config::ParamsTextReader reader;
  app::PayloadParams params;
  const config::ParamsReadResult r = reader.read(text, params);
  if (!r.ok()) throw CommandError(name + ": " + describe(r));
  const app::PayloadParams host = load_params_text(text, name, app::PayloadParams{});
  if (firmware_params_to_json(host) != firmware_params_to_json(params)) {
    throw std::runtime_error(name + ": the board's and the simulator's readers disagree");
  }
}

// File `path`, read no further than the `max_bytes` a blob (or its text) may hold: more is
// refused as "PATH: more than N bytes, WHAT", so /dev/zero is not read until memory runs out.
std::string read_at_most(const std::string& path, std::size_t max_bytes, const char* what) {
  try {
    return read_whole_file(path, max_bytes);
  } catch (const InputTooLarge& e) {
    throw CommandError(std::string(e.what()) + ", " + what);
  }
}

void check_blob(const ParamsBlobOptions& o) {
  MemoryParameterStore store(config::kMaxParamsBlobSize);
  const std::string file =
      read_at_most(o.file, config::kMaxParamsBlobSize, "the most the board loads");
  const auto blob = std::as_bytes(std::span(file));
  if (!hal::ok(store.store(blob))) throw CommandError(o.file + ": cannot store the blob");
  static config::StoredParamsLoader loader;
  app::PayloadParams params;
  const config::StoredParamsResult r = loader.load(store, params);
  if (r.error == config::BlobError::kBadText) throw CommandError(o.file + ": " + describe(r.text));
  if (!r.ok()) throw CommandError(o.file + ": " + to_string(r.error));
  std::cout << o.file << ": a valid parameter blob (" << blob.size() << " bytes)\n";
}

void write_blob(const ParamsBlobOptions& o) {
  const std::string text =
      read_at_most(o.file, config::kMaxParamsBlobSize - config::kParamsBlobHeaderSize,
                   "the most a parameter blob's text holds");
  check_as_the_board_does(o.file, text);
  std::vector<std::byte> blob(config::kMaxParamsBlobSize);
  std::size_t length = 0;
  // The read above refused a text too large for a blob, the encoder's only refusal.
  if (!hal::ok(config::encode_params_blob(text, blob, length))) {
    throw std::logic_error(o.file + ": a text that fits a blob could not be encoded");
  }
  // Staged and renamed into place: a write that fails leaves a blob already there whole, and
  // a board reading it never sees half of a new one.
  StagedOutput out(o.out, "--out");
  out.stream().write(reinterpret_cast<const char*>(blob.data()),
                     static_cast<std::streamsize>(length));
  out.commit();
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x",
                config::crc32(std::span(blob).subspan(config::kParamsBlobHeaderSize, text.size())));
  // Not after a blob that went to stdout: the confirmation would become part of it.
  (out.is_descriptor() ? std::cerr : std::cout)
      << "wrote " << o.out << " (" << length << " bytes, CRC-32 " << crc << ")\n";
}

}  // namespace

void add_params_blob_command(CLI::App& app) {
  auto options = std::make_shared<ParamsBlobOptions>();
  CLI::App* cmd = app.add_subcommand(
      "params-blob",
      "Make a params file (as `tune --out` writes and `run --params` reads) into the parameter\n"
      "blob the payload board keeps in its ParameterStore. FILE is read with the firmware's own\n"
      "reader, the one the board runs at boot, and refused as the board would refuse it (the\n"
      "key, the reason and the byte); the blob is a 16-byte header (magic CPTP, version 1,\n"
      "text length, CRC-32 of the text) then the file's text. With --check, FILE is a blob,\n"
      "read back as the board reads it. Bad input exits with status 2.");
  cmd->add_option("FILE", options->file, "the params file (or, with --check, the blob)")
      ->required();
  cmd->add_option("--out", options->out, "the blob to write");
  cmd->add_flag("--check", options->check, "FILE is a blob: check it as the board would");
  cmd->callback([options, cmd] {
    refuse_empty_file_names(*cmd, {"FILE", "--out"});
    refuse_dash_file_names(*cmd, {"--out"});
    if (options->check == !options->out.empty()) {
      throw CommandError("params-blob: give --out BLOB, or --check for a blob");
    }
    if (options->check) {
      check_blob(*options);
    } else {
      // The blob would replace the params file it is made of.
      refuse_same_file({"--out", options->out}, {{"FILE", options->file}});
      write_blob(*options);
    }
  });
}

}  // namespace cpt::sim
