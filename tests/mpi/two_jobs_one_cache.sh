#!/usr/bin/env bash
# Two MPI jobs at once on one cache, into two output folders: both finish with the one-process
# run's results to the bit, every packing and response is computed once (by whichever rank of
# either job takes its lock first), and neither lock nor temporary file is left.
source "$(dirname "$0")/lib/mpi.sh" "$@"
OUTCOMES=any  # a resumed or cache-sharing run reads what the reference computed
reference_run 's/realisations = 2/realisations = 3/'

for job in a b; do
  timeout 120 mpirun -np 2 --allow-run-as-root --oversubscribe "$GP" --threads 1 run w.toml --out out-$job \
    --cache cache > $job.out 2> $job.err &
  eval "pid_$job=$!"
done
wait "$pid_a" || fail "job a: exit status $?: $(tail -5 a.err)"
wait "$pid_b" || fail "job b: exit status $?: $(tail -5 b.err)"
same_results one/out out-a
same_results one/out out-b
computed() {  # JOB STAGE: how many STAGE stages the job computed
  local n
  n=$(jq -r ".stage_outcomes.$2.computed // 0" "out-$1/summary.json")
  echo "$n"
}
for stage in relax perturb; do
  total=$(($(computed a $stage) + $(computed b $stage)))
  (( total == 6 )) || fail "$stage computed $total times for 6 realisations by the two jobs"
done
[[ -z $(find cache -name '*.lock') ]] || fail "lock files were left in the cache"
no_temporaries .
