#!/usr/bin/env bash
# SIGINT and SIGTERM stop a run within about a second even in the middle of a long relaxation
# (the solvers read a cancellation flag every step), exit 130, store nothing unfinished, and
# leave no temporary file; in the figure phase too.
source "$(dirname "$0")/lib/hostile.sh" "$@"

# stop_after SECONDS: waits for $pid, killing it (and failing) if it runs longer.
stop_after() {
  local deadline=$(($(date +%s) + $1))
  while kill -0 "$pid" 2> /dev/null && (($(date +%s) < deadline)); do sleep 0.05; done
  if kill -0 "$pid" 2> /dev/null; then
    kill -KILL "$pid"
    wait "$pid"
    fail "the run went on for $1 s after the signal"
  fi
  wait "$pid"
  status=$?
}
# One FIRE relaxation of a minute or more (N = 4912, no Newton finish, an f_tol it cannot meet).
printf 'name = "long"\n[packing]\ncells = 12\nconfigs = { C = 2000 }\n[relax]\nnewton_below = 0\nf_tol = 1e-20\n' > long.toml
for signal in INT TERM; do
  rm -rf cache out
  "$GP" --threads 2 run long.toml --out out --cache cache --quiet 2> "$signal.err" &
  pid=$!
  sleep 1.5
  sent=$(date +%s%N)
  kill "-$signal" "$pid"
  stop_after 10
  elapsed_ms=$((($(date +%s%N) - sent) / 1000000))
  expect_status "$signal" 130
  (( elapsed_ms < 5000 )) || fail "SIG$signal: the run took $elapsed_ms ms to stop"
  note "SIG$signal: stopped $elapsed_ms ms after the signal"
  expect_err "$signal" "interrupted"
  [[ -z $(find cache -name 'packing-*.h5') ]] || fail "SIG$signal: an interrupted relaxation was stored"
  [[ ! -e out/summary.json ]] || fail "SIG$signal: an interrupted run wrote its outputs"
  no_temporaries .
done

# The figure phase: SIGTERM once the first figure is written.
{
  printf 'name = "figs"\n[packing]\ncells = 4\nconfigs = { C2 = 12 }\n[ensemble]\nrealisations = 2\n'
  printf '[perturb]\ndelta_d = [1e-4, 1e-3]\nmethod = "both"\n[stress]\ndepths = [1.5, 2.0]\n'
  printf '[output]\nfigures = ["maps", "side", "profiles", "schematic", "peaks", "cw", "boussinesq", "table"]\n'
} > figs.toml
gp figs run figs.toml --out figs --cache cache --quiet
expect_status figs 0
"$GP" --threads 2 run figs.toml --out figs --cache cache 2> figure-phase.err &
pid=$!
for _ in $(seq 1 3000); do
  grep -q "\[figures\] [1-9]" figure-phase.err && break
  sleep 0.01
done
kill -TERM "$pid"
stop_after 30
expect_status figure-phase 130
expect_err figure-phase "interrupted while drawing figures"
no_temporaries figs
