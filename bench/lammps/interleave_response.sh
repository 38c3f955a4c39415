#!/usr/bin/env bash
# The response ratio at one matched setting, with the two tools interleaved: ROUNDS times, LAMMPS
# re-relaxes C2 (perturb.in, LMP_RANKS ranks, ftol LMP_FTOL; its "Loop time") and then
# bench_response solves the linear response (CG rel_tol CG_TOL, block Jacobi; the median of its
# REPS warm calls). The machine's speed drifts by up to 1.5x over minutes, which a run of all
# LAMMPS cases followed by all greenpack cases (compare_response.sh) turns into a bias of the
# ratio; alternating shares the drift. Pick the settings from compare_response.sh's tables
# (the loosest LAMMPS tolerance that reaches the linear solve's error).
#
#   WORK=/tmp/run bench/lammps/interleave_response.sh [BUILD_DIR]
#
# WORK must hold compare_response.sh's c2.h5, c2-perturbed.data and hooke.table (its WORK).
# Environment (defaults): ROUNDS [5]  REPS [3]  LMP_RANKS [2]  LMP_FTOL [4e-10]  CG_TOL [1e-6]
#   GP_THREADS [2]  TABLE ["spline 20000"]
set -euo pipefail

BUILD=${1:-./build}
ROUNDS=${ROUNDS:-5}
REPS=${REPS:-3}
LMP_RANKS=${LMP_RANKS:-2}
LMP_FTOL=${LMP_FTOL:-4e-10}
CG_TOL=${CG_TOL:-1e-6}
GP_THREADS=${GP_THREADS:-2}
TABLE=${TABLE:-"spline 20000"}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=common.sh
source "$HERE/common.sh"
BENCH=$BUILD/bench/bench_response
[[ -x $BENCH ]] || { echo "interleave_response.sh: $BENCH not found; build first" >&2; exit 2; }
: "${WORK:?set WORK to a compare_response.sh work directory}"
for f in c2.h5 c2-perturbed.data hooke.table; do
  [[ -s $WORK/$f ]] || { echo "interleave_response.sh: $WORK/$f missing (run compare_response.sh with WORK=$WORK)" >&2; exit 2; }
done
lammps_setup || exit 2
read -r TABSTYLE TABN <<<"$TABLE"
lammps_cmd "$LMP_RANKS"

echo "| round | LAMMPS $LMP_RANKS rank(s), ftol $LMP_FTOL, loop time (s) | greenpack linear, rel_tol $CG_TOL, $GP_THREADS threads, median of $REPS (s) | ratio |"
echo "|---|---|---|---|"
ratios=()
for round in $(seq 1 "$ROUNDS"); do
  log=$WORK/interleave.$round.log
  OMP_NUM_THREADS=1 "${LMP_CMD[@]}" -in "$HERE/perturb.in" -var data "$WORK/c2-perturbed.data" \
      -var table "$WORK/hooke.table" -var tabstyle "$TABSTYLE" -var tabn "$TABN" -var ftol "$LMP_FTOL" \
      -var fire "$HERE/fire_params.in" -var dump "$WORK/interleave.dump" -log "$log" -screen none \
    || { echo "interleave_response.sh: LAMMPS failed, see $log" >&2; exit 1; }
  t_lmp=$(lammps_log_loop "$log")
  "$BENCH" --packing "$WORK/c2.h5" --threads "$GP_THREADS" --reps "$REPS" --cg-tols "$CG_TOL" --fire-tols 1e-10 \
    --ref-fire-tols 2e-14 --tsv "$WORK/interleave.$round.tsv" >/dev/null
  t_gp=$(awk -F'\t' 'NR == 1 {for (i = 1; i <= NF; ++i) col[$i] = i; next}
                     $1 == "linear (CG, block Jacobi)" {print $col["median_s"]; exit}' "$WORK/interleave.$round.tsv")
  ratio=$(echo "$t_lmp / $t_gp" | bc -l)
  ratios+=("$ratio")
  printf '| %d | %.4f | %.4f | %.2f |\n' "$round" "$t_lmp" "$t_gp" "$ratio"
done
printf '\nmedian ratio over %d rounds: %.2f (load average at the end: %s)\n' "$ROUNDS" \
  "$(printf '%s\n' "${ratios[@]}" | median)" "$(cut -d' ' -f1-3 /proc/loadavg)"
