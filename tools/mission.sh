#!/usr/bin/env bash
# The main job, as the README's first command runs it: installs what is missing, builds the
# `host` preset and runs cpt-sim on the built-in example.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake --preset host >/dev/null
cmake --build --preset host -j "$(nproc)" --target cpt-sim >/dev/null
./build/host/host_sim/cli/cpt-sim siz --eps-f 5 --n-min 3 --n-ini 5 --flow-dir-deg 0 \
  examples/lcdps_paper.csv
