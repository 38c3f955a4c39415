#!/usr/bin/env bash
# Two runs at once: into the same output folder (the second waits for the first's lock, then
# finds every stage cached), or into two folders sharing a cache (each cache entry is computed
# by whichever run takes its lock first). Either way each packing and response is computed
# once, both runs succeed with the same results, and no temporary file is left.
source "$(dirname "$0")/lib/hostile.sh" "$@"

tiny_workflow w.toml
sed -i 's/cells = 3/cells = 7/; s/configs = .*/configs = { C2 = 70, C6 = 280 }/; s/realisations = 2/realisations = 3/' w.toml
computed() {  # NAME STAGE: how many STAGE stages the run computed
  local line
  line=$(grep -o "^  $2:.*" "$1.err")
  [[ $line =~ computed\ ([0-9]+) ]] && echo "${BASH_REMATCH[1]}" || echo 0
}
both() {  # A B OUT_A OUT_B: two runs started together
  "$GP" --threads 1 run w.toml --out "$3" --cache cache > "$1.out" 2> "$1.err" &
  local pa=$!
  "$GP" --threads 1 run w.toml --out "$4" --cache cache > "$2.out" 2> "$2.err" &
  local pb=$!
  wait "$pa" || fail "$1: exit status $?: $(tail -5 "$1.err")"
  wait "$pb" || fail "$2: exit status $?: $(tail -5 "$2.err")"
}
both same-a same-b out out
for stage in relax perturb; do
  total=$(($(computed same-a $stage) + $(computed same-b $stage)))
  (( total == 6 )) || fail "same output folder: $stage computed $total times for 6 realisations"
done
grep -qF "waiting for another greenpack run that writes out" same-a.err same-b.err ||
  fail "neither run waited for the other's output folder"
[[ ! -e out/.greenpack.lock ]] || fail "the output lock file was left"
no_temporaries .

rm -rf cache
both shared-a shared-b out-a out-b
for stage in relax perturb; do
  total=$(($(computed shared-a $stage) + $(computed shared-b $stage)))
  (( total == 6 )) || fail "shared cache: $stage computed $total times for 6 realisations"
done
cmp -s out-a/profiles.csv out-b/profiles.csv || fail "the two runs' results differ"
[[ -z $(find cache -name '*.lock') ]] || fail "lock files were left in the cache"
no_temporaries .
