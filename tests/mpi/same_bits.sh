#!/usr/bin/env bash
# A workflow under mpirun on 2 and 3 ranks (1 and 2 threads each) gives the one-process run's
# results to the bit: every dataset and attribute of results.h5, profiles.csv, and summary.json
# apart from timings and ranks. summary.json records "ranks" and, per realisation, the rank
# that computed it: dealt round-robin over the realisations to compute in (config, index)
# order, a configuration with an earlier one's M taking that one's realisations (and ranks).
source "$(dirname "$0")/lib/mpi.sh" "$@"

tiny_workflow w.toml
sed -i 's/configs = .*/configs = { C2 = 5, C6 = 20, D2 = 5 }/; s/realisations = 2/realisations = 3/' w.toml

# [ranks, {config: [rank of each realisation]}]
recorded() { jq -cS '[.ranks, (.configs | map({(.name): [.realisations[].rank]}) | add)]' "$1"; }

gp one --threads 2 run w.toml --out one/out --cache one/cache
expect_status one 0
[[ $(recorded one/out/summary.json) == '[1,{"C2":[0,0,0],"C6":[0,0,0],"D2":[0,0,0]}]' ]] ||
  fail "one process: ranks recorded as $(recorded one/out/summary.json)"

# C2 0-2 and C6 0-2 are computed, dealt 0,1,0 | 1,0,1 on two ranks; D2 copies C2's.
declare -A want=([2]='[2,{"C2":[0,1,0],"C6":[1,0,1],"D2":[0,1,0]}]' [3]='[3,{"C2":[0,1,2],"C6":[0,1,2],"D2":[0,1,2]}]')
for run in "2 1" "3 2"; do
  read -r ranks threads <<< "$run"
  mpi_run r$ranks "$ranks" --threads "$threads" run w.toml --out r$ranks/out --cache r$ranks/cache
  expect_status r$ranks 0
  same_results one/out r$ranks/out
  got=$(recorded r$ranks/out/summary.json)
  [[ $got == "${want[$ranks]}" ]] || fail "$ranks ranks: ranks recorded as $got, expected ${want[$ranks]}"
  # Each packing was computed once, by its rank, into the cache.
  (( $(ls r$ranks/cache/packing-*.h5 | wc -l) == 6 )) || fail "$ranks ranks: $(ls r$ranks/cache) in the cache"
  no_temporaries r$ranks/cache
done
