#!/usr/bin/env bash
# ctest script: `kill -USR1 <mpirun>` during `mpirun -n 2 cpt-sim tune` ends the tuning on
# both ranks together: rank 0 writes the best parameters so far (a params file the board's
# reader accepts) and the trace of the evaluations flown, and the exit status is 130.
# Usage: mpi_tune_interrupt.sh CPT_SIM WORK 'MPIEXEC|WORDS|...'
set -euo pipefail
cpt_sim=$1
work=$2
IFS='|' read -r -a launcher <<<"$3"
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; echo "--- stdout"; cat "$work/out"; echo "--- stderr"; cat "$work/err"; exit 1; }

# CRS2 runs to --max-evals, far more than are flown before the signal.
"${launcher[@]}" "$cpt_sim" tune --algorithm crs2 --param siz.eps_f_m --param behaviour.lambda_s \
  --runs 2 --seed 4 --max-evals 400 --jobs 1 --out "$work/best.json" --trace "$work/trace.csv" \
  >"$work/out" 2>"$work/err" &
mpirun_pid=$!

# Once rank 0 reports its second evaluation, both ranks are tuning. (No time is measured: the
# loop only bounds how long a broken build can keep the test waiting.)
for _ in $(seq 3000); do
  grep -q '^eval 2/' "$work/err" && break
  kill -0 "$mpirun_pid" 2>/dev/null || break
  sleep 0.1
done
grep -q '^eval 2/' "$work/err" || fail "the tune never reached its second evaluation"
kill -USR1 "$mpirun_pid"
status=0
wait "$mpirun_pid" || status=$?

[ "$status" -eq 130 ] || fail "exit status $status, not 130"
grep -q 'stopped: interrupted' "$work/out" || fail "stdout does not say the tuning was interrupted"
grep -q 'the best parameters so far are written' "$work/out" || fail "no best-so-far message"
evals=$(($(wc -l <"$work/trace.csv") - 1))
[ "$evals" -ge 2 ] && [ "$evals" -lt 400 ] || fail "$evals evaluations in the trace"
"$cpt_sim" params-blob "$work/best.json" --out "$work/best.blob" >/dev/null ||
  fail "the best-so-far params file is not one the board accepts"
echo "SIGUSR1 through mpirun: tune stopped after $evals evaluations, best so far written, exit 130"
