#!/usr/bin/env bash
# The whole test suite, as the README's second command and CI run it: installs what is
# missing, then builds and tests the `host` preset, the `asan` preset (AddressSanitizer +
# UndefinedBehaviorSanitizer), the `aarch64` preset (the firmware and its tests
# cross-compiled for the payload board, run under qemu-user) and the `fuzz` preset (the board's
# parsers under libFuzzer, a fixed number of inputs each). Prints ctest's summary of each.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
jobs=$(nproc)
for preset in host asan aarch64 fuzz; do
  echo "== preset $preset"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset"
done
