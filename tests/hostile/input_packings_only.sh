# Packings-only workflows were validated against the default stress depths, so the documented
# quick lines of table1.toml and table1-matched-m.toml failed with exit 2. They run.
source "$(dirname "$0")/lib/hostile.sh" "$@"
expect 0 "$G" run "$WORKFLOWS/table1.toml" --quiet --out t1 --set packing.cells=6 --set 'packing.configs={ FCC = 0, C2 = 54, C12 = 324 }'
[ -s t1/results.h5 ] || fail "no results for table1"
expect 0 "$G" run "$WORKFLOWS/table1-matched-m.toml" --quiet --out t2 --set packing.cells=6 --set 'packing.configs={ FCC = 0, C2 = 11, C12 = 324 }'
[ -s t2/results.h5 ] || fail "no results for table1-matched-m"
