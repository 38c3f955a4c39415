#!/usr/bin/env bash
# Bit check of the relax stage against a reference build: relaxes C2 and C12 (n = 16) for a few
# seeds with both binaries on 1 and 2 threads and requires the relaxed positions to be equal to
# the bit (h5diff -d 0 on /packing/positions) and the FIRE steps, force evaluations, Newton
# steps, CG iterations and final residual to be equal. A change that only makes a step cheaper
# must pass it; any change of the arithmetic, the summation order or the trajectory fails it.
#
#   bench/relax_bits.sh REFERENCE_GREENPACK NEW_GREENPACK
#
# Environment (defaults in brackets): SEEDS ["1 2 3"], CONFIGS ["C2:1000 C12:6000"] (name:removed
# sites), THREADS ["1 2"], WORK [mktemp -d]. Exit 0 when every case matches, 1 otherwise.
set -euo pipefail

REF=${1:?usage: relax_bits.sh REFERENCE_GREENPACK NEW_GREENPACK}
NEW=${2:?usage: relax_bits.sh REFERENCE_GREENPACK NEW_GREENPACK}
SEEDS=${SEEDS:-"1 2 3"}
CONFIGS=${CONFIGS:-"C2:1000 C12:6000"}
THREADS=${THREADS:-"1 2"}
WORK=${WORK:-$(mktemp -d /tmp/greenpack-bits.XXXXXX)}
for exe in "$REF" "$NEW"; do
  [[ -x $exe ]] || { echo "relax_bits.sh: $exe is not an executable" >&2; exit 2; }
done
command -v h5diff >/dev/null || { echo "relax_bits.sh: h5diff not found (apt-get install hdf5-tools)" >&2; exit 2; }

# The deterministic fields of `greenpack packing --json` (not seconds, not the output path).
FIELDS='iterations force_evals newton_steps cg_iterations neighbour_builds max_force energy contacts z'
fields() {
  local f out=""
  for f in $FIELDS; do out+="$f=$(grep -o "\"$f\":[^,}]*" "$1" | head -1 | cut -d: -f2) "; done
  echo "$out"
}

failed=0
for cfgspec in $CONFIGS; do
  cfg=${cfgspec%%:*}
  removed=${cfgspec##*:}
  for seed in $SEEDS; do
    for t in $THREADS; do
      for tool in ref new; do
        exe=$REF
        [[ $tool == new ]] && exe=$NEW
        rm -f "$WORK/$cfg.$seed.t$t.$tool.h5"
        "$exe" --threads "$t" packing --cells 16 --remove "$removed" --seed "$seed" \
            --out "$WORK/$cfg.$seed.t$t.$tool.h5" --json >"$WORK/$cfg.$seed.t$t.$tool.json"
      done
      a=$(fields "$WORK/$cfg.$seed.t$t.ref.json")
      b=$(fields "$WORK/$cfg.$seed.t$t.new.json")
      verdict=same
      if ! h5diff -q -d 0 "$WORK/$cfg.$seed.t$t.ref.h5" "$WORK/$cfg.$seed.t$t.new.h5" \
             /packing/positions /packing/positions; then
        verdict="POSITIONS DIFFER"
      elif [[ $a != "$b" ]]; then
        verdict="COUNTS DIFFER: reference $a / new $b"
      fi
      [[ $verdict == same ]] || failed=1
      echo "$cfg seed $seed, $t thread(s): $verdict ($b)"
    done
  done
done
if ((failed)); then echo "relax_bits.sh: MISMATCH (files in $WORK)" >&2; exit 1; fi
echo "relax_bits.sh: every relaxed packing is bit-identical to the reference (files in $WORK)"
