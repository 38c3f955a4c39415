#!/usr/bin/env bash
# A rank killed (SIGKILL) mid-run: the job ends, with mpirun naming the rank, instead of the
# other rank waiting for it; no outputs are written. The same command again resumes from what
# the ranks had stored in the cache and gives the one-process run's results to the bit.
source "$(dirname "$0")/lib/mpi.sh" "$@"
OUTCOMES=any  # a resumed or cache-sharing run reads what the reference computed
reference_run 's/cells = 3/cells = 5/; s/realisations = 2/realisations = 6/'

mpirun -np 2 --allow-run-as-root --oversubscribe "$GP" --threads 1 run w.toml --out out --cache cache \
  > killed.out 2> killed.err &
job=$!
rank_pid() {  # RANK: the pid of that rank of the job
  local p
  for p in $(pgrep -P "$job"); do
    tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$1" && echo "$p"
  done
}
for ((i = 0; i < 600; ++i)); do  # until two packings are stored
  (( $(ls cache/packing-*.h5 2>/dev/null | wc -l) >= 2 )) && break
  sleep 0.05
done
victim=$(rank_pid 1)
[[ -n $victim ]] || { kill "$job"; fail "rank 1 of the job not found (finished too soon?)"; }
kill -9 "$victim"
for ((i = 0; i < 600; ++i)); do kill -0 "$job" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$job" 2>/dev/null; then
  kill "$job"
  fail "the job still runs 60 s after rank 1 was killed"
fi
wait "$job"
status=$?
[[ $status != 0 ]] || fail "the job with a killed rank exited 0"
grep -qi "rank 1" killed.err || fail "the job's messages do not name the killed rank: $(head -c 1500 killed.err)"
[[ ! -e out/results.h5 && ! -e out/summary.json ]] || fail "a job with a killed rank wrote outputs"
stored=$(ls cache/packing-*.h5 | wc -l)

mpi_run resumed 2 --threads 1 run w.toml --out out --cache cache
expect_status resumed 0
same_results one/out out
cached=$(grep -o "^  relax:.*" resumed.err)
[[ $cached =~ cached\ ([0-9]+) ]] && (( BASH_REMATCH[1] >= stored )) ||
  fail "the rerun did not resume from the $stored stored packings: '$cached'"
[[ $cached =~ computed ]] || fail "rank 1 was killed after every packing was stored: '$cached'"
# A rank killed while writing leaves its temporary, which a multi-rank job does not sweep (a pid
# of another node cannot be checked, docs/scaling.md): only the victim's may be left, and the
# next single-process run on the cache removes it.
left=$(find cache -name '*.tmp*' ! -name "*.tmp.$victim.*" | head -5)
[[ -z $left ]] || fail "temporaries of live or finished ranks left in the cache: $left"
gp swept run w.toml --out out --cache cache
expect_status swept 0
no_temporaries cache
