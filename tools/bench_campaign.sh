#!/usr/bin/env bash
# The campaign benchmark: wall time of an N-run campaign of the paper scenario (default 1000
# runs) with 1 worker thread and with every core, and the speed-up between them. Run it on an
# otherwise idle machine; the figures go to stdout and the summaries to build/bench/.
#   RUNS=1000 JOBS="1 2" PARAMS=examples/params/tuned.json bash tools/bench_campaign.sh
# PARAMS is a path from the directory the script is started in; SEED (default 1) is the
# campaign seed. A failing step, or summaries that differ between thread counts, stops the
# script with its own error messages on stderr and status 2.
set -euo pipefail
runs="${RUNS:-1000}"
read -r -a jobs_array <<<"${JOBS:-1 $(nproc)}"  # words, whatever the spacing
[[ ${#jobs_array[@]} -gt 0 ]] || { echo "bench_campaign.sh: JOBS names no thread count" >&2; exit 2; }
jobs_list="${jobs_array[*]}"
params=()
# Resolved before the cd below, so that a relative path means what it meant to the caller.
if [[ -n "${PARAMS:-}" ]]; then params=(--params "$(realpath -m -- "$PARAMS")"); fi
cd "$(dirname "$0")/.."

fail() {
  echo "bench_campaign.sh: $1" >&2
  exit 2
}

# step WHAT COMMAND...: runs COMMAND quietly; if it fails, shows its output and stops.
step() {
  local what=$1 log
  shift
  log=$(mktemp)
  if ! "$@" >"$log" 2>&1; then
    cat "$log" >&2
    rm -f "$log"
    fail "$what failed"
  fi
  rm -f "$log"
}

step "configuring build/host (cmake --preset host)" cmake --preset host
step "building cpt-sim" cmake --build --preset host -j "$(nproc)" --target cpt-sim
mkdir -p build/bench
declare -A wall
for j in $jobs_list; do
  start=$(date +%s.%N)
  ./build/host/host_sim/cli/cpt-sim campaign --runs "$runs" --jobs "$j" --seed "${SEED:-1}" \
    "${params[@]}" --progress none --json "build/bench/campaign_j$j.json" \
    > "build/bench/campaign_j$j.txt" || fail "the campaign with --jobs $j failed (cpt-sim's error above)"
  end=$(date +%s.%N)
  wall[$j]=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  awk -v r="$runs" -v j="$j" -v w="${wall[$j]}" \
    'BEGIN { printf "runs %d  jobs %d  wall %.1f s  (%.3f s per run)\n", r, j, w, w / r }'
done
first=${jobs_array[0]}
for j in "${jobs_array[@]:1}"; do
  awk -v a="$first" -v b="$j" -v wa="${wall[$first]}" -v wb="${wall[$j]}" \
    'BEGIN { printf "speed-up %d -> %d jobs: %.2fx\n", a, b, wa / wb }'
done
# Same seed, same summary whatever the thread count: the benchmark checks that as it goes.
for j in $jobs_list; do
  cmp -s "build/bench/campaign_j$first.json" "build/bench/campaign_j$j.json" ||
    fail "summaries differ between $first and $j jobs"
done
cat "build/bench/campaign_j$first.txt"
