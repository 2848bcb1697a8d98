#!/usr/bin/env bash
# The whole test suite, as the README's second command and CI run it: installs what is
# missing, then builds and tests the `host` preset and the `asan` preset (AddressSanitizer +
# UndefinedBehaviorSanitizer). Prints ctest's summary of each.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
jobs=$(nproc)
for preset in host asan; do
  echo "== preset $preset"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset"
done
