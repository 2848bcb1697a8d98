// Fuzz target: the board's params-file reader (firmware/config, no heap) and the simulator's
// (host_sim/scenario, nlohmann) on any bytes: both accept the file and read the same
// parameters, or both refuse it. A file the simulator flies and the board refuses (or reads
// otherwise) would make a tuned set fly differently at sea. Which key each names when both
// refuse may differ when a file breaks several rules, so only the verdict is compared, as in
// board_reader_agreement_test's damaged files.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "tests/fuzz/fuzz_check.hpp"
#include "tests/host_sim/scenario/params_verdicts.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const cpt::test::ParamsVerdict host = cpt::test::host_verdict(text);
  const cpt::test::ParamsVerdict board = cpt::test::board_verdict(text);
  if (host.ok != board.ok || host.params != board.params) {
    std::fprintf(stderr, "host %s (key '%s'), board %s (key '%s')\n",
                 host.ok ? "accepts" : "refuses", host.key.c_str(),
                 board.ok ? "accepts" : "refuses", board.key.c_str());
  }
  CPT_FUZZ_CHECK(host.ok == board.ok, "the two readers disagree on a file");
  CPT_FUZZ_CHECK(host.params == board.params, "the two readers read different parameters");
  return 0;
}
