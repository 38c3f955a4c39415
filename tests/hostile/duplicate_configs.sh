#!/usr/bin/env bash
# Two configurations with the same M are the same work (the same seeds, packings and
# responses): it is done once, the second configuration takes the first's results, and no
# two writers share a temporary file. Several runs, since a collision used to be random.
source "$(dirname "$0")/lib/hostile.sh" "$@"

tiny_workflow w.toml
sed -i 's/configs = .*/configs = { A = 20, B = 20 }/; s/realisations = 2/realisations = 3/' w.toml
for attempt in 1 2 3; do
  rm -rf cache out
  gp "run$attempt" --threads 2 run w.toml --out out --cache cache
  expect_status "run$attempt" 0
  expect_err "run$attempt" "relax: cached 3 computed 3"
  expect_err "run$attempt" "perturb: cached 3 computed 3"
  (( $(ls cache/packing-*.h5 | wc -l) == 3 )) || fail "run$attempt: expected 3 packings in the cache"
  no_temporaries cache
done
# Both configurations report the same numbers.
a=$(grep '^A,' out/profiles.csv | cut -d, -f2-)
b=$(grep '^B,' out/profiles.csv | cut -d, -f2-)
[[ -n $a && $a == "$b" ]] || fail "A and B differ"
