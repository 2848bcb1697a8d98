#!/usr/bin/env bash
# The main job, as the README's first command runs it: installs what is missing, builds the
# `host` preset and flies one simulated mission on the built-in paper scenario, writing its
# figure to build/mission.svg and its trace to build/mission.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake --preset host >/dev/null
cmake --build --preset host -j "$(nproc)" --target cpt-sim >/dev/null
./build/host/host_sim/cli/cpt-sim run --seed "${SEED:-1}" \
  --svg build/mission.svg --csv build/mission.csv
echo "figure: build/mission.svg   trace: build/mission.csv"
