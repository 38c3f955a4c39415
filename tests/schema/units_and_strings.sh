#!/usr/bin/env bash
# Every dataset and attribute of a run's results.h5 and of its cache files (packings,
# responses) carries its unit, and every string is variable-length UTF-8 (h5py returns str):
# checked by walk_units.py with h5py. Needs /usr/bin/python3 with h5py (python3-h5py).
set -euo pipefail
binary=$1 scratch=$2
/usr/bin/python3 -c 'import h5py' 2>/dev/null || { echo "skipped: no h5py for /usr/bin/python3"; exit 77; }
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch"
cat > w.toml <<'TOML'
name = "tiny"
[packing]
cells = 3
configs = { C2 = 5, C6 = 20 }
[ensemble]
realisations = 2
[perturb]
delta_d = [1e-4, 1e-3]
method = "both"
[stress]
depths = [1.5]
coarse_graining = [0.5, 0.75]
[output]
figures = []
TOML
"$binary" --threads 2 run w.toml --out out --cache cache --quiet
/usr/bin/python3 "$GREENPACK_WALK_UNITS" out/results.h5 cache/packing-*.h5 cache/response-*.h5
