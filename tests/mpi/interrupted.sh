#!/usr/bin/env bash
# SIGINT to mpirun mid-run (what Ctrl-C in the terminal does): it reaches every rank, each
# stops within a solver iteration (and says so if mpirun leaves it the time), the job ends within seconds
# with a non-zero status (mpirun's own: docs/scaling.md) and writes no outputs. The same
# command again resumes from the cache and gives the one-process run's results to the bit.
source "$(dirname "$0")/lib/mpi.sh" "$@"
OUTCOMES=any  # the resumed run reads what the interrupted one stored
# 16 realisations: SIGINT follows the second stored packing, so 14 are still to come and the
# signal reaches the ranks mid-run (with 8, a fast machine could finish the work first, and
# a job whose work is done rightly writes its outputs).
reference_run 's/cells = 3/cells = 8/; s/realisations = 2/realisations = 16/'

mpirun -np 2 --allow-run-as-root --oversubscribe "$GP" --threads 1 run w.toml --out out --cache cache \
  > interrupted.out 2> interrupted.err &
job=$!
for ((i = 0; i < 600; ++i)); do  # until two packings are stored: both ranks are at work
  (( $(ls cache/packing-*.h5 2>/dev/null | wc -l) >= 2 )) && break
  sleep 0.05
done
ranks=$(pgrep -P "$job" | tr '\n' ' ')
[[ -n $ranks ]] || { kill "$job"; fail "the job's ranks were not found (finished too soon?)"; }
kill -INT "$job"
for ((i = 0; i < 300; ++i)); do kill -0 "$job" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$job" 2>/dev/null; then
  kill -9 "$job" $ranks
  fail "the job still runs 30 s after SIGINT"
fi
wait "$job"
status=$?
[[ $status != 0 ]] || fail "the interrupted job exited 0"
for pid in $ranks; do  # mpirun may return while its ranks finish exiting: allow them 10 s
  for ((i = 0; i < 100; ++i)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  ! kill -0 "$pid" 2>/dev/null || { kill -9 "$pid"; fail "rank process $pid outlived the job by 10 s"; }
done
# A rank that has not finished stopping when mpirun's SIGKILL follows its SIGTERM dies without
# its message, so only "interrupted" from some rank is required, not rank 0's full line.
expect_err interrupted "interrupted"
[[ ! -e out/results.h5 && ! -e out/summary.json && ! -e out/profiles.csv ]] ||
  fail "an interrupted job wrote outputs"

mpi_run resumed 2 --threads 1 run w.toml --out out --cache cache
expect_status resumed 0
same_results one/out out
grep -q "^  relax:.*cached [1-9]" resumed.err || fail "the rerun did not resume from the cache: $(grep relax: resumed.err)"
no_temporaries cache
