#!/usr/bin/env bash
# Every dataset and attribute of a run's results.h5 and of its cache files (packings,
# responses) carries its unit, and every string is variable-length UTF-8 (h5py returns str):
# checked by walk_units.py with h5py. Needs /usr/bin/python3 with h5py (python3-h5py).
source "$(dirname "$0")/../hostile/lib/hostile.sh" "$@"
set -e
binary=$GP
/usr/bin/python3 -c 'import h5py' 2>/dev/null || skip "no h5py for /usr/bin/python3"
tiny_workflow w.toml
sed -i 's/delta_d = .*/delta_d = [1e-4, 1e-3]\nmethod = "both"/' w.toml
"$binary" --threads 2 run w.toml --out out --cache cache --quiet
/usr/bin/python3 "$GREENPACK_WALK_UNITS" out/results.h5 cache/packing-*.h5 cache/response-*.h5
