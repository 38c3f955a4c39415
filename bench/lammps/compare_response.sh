#!/usr/bin/env bash
# The response benchmark: the response of C2 (n = 16, 1000 removed, seed 1) to delta_d = 1e-4 by
# greenpack's linear solve and FIRE re-relaxation (bench_response) and by LAMMPS re-relaxing the
# same relaxed packing with the source as atom type 2 (perturb.in), every method scored against
# the same two references. See docs/response-benchmarks.md.
#
#   bench/lammps/compare_response.sh [BUILD_DIR]      (default ./build; builds nothing)
#
# Needs BUILD_DIR/greenpack, BUILD_DIR/bench/write_start, BUILD_DIR/bench/bench_response, and
# `lmp` (Debian lammps) with mpirun (openmpi-bin) on the PATH. Steps:
#   1. greenpack packing: the relaxed C2 packing (FIRE 2.0 to 1e-13), once, as an HDF5 file;
#   2. write_start --packing --delta-d: the same packing as a LAMMPS data file with the source as
#      type 2, and the pair tables HOOKE / HOOKE_12 / HOOKE_22;
#   3. LAMMPS (perturb.in) for every force tolerance in LMP_FTOLS and rank count in LMP_RANKS,
#      REPS times; each run writes its final positions;
#   4. bench_response --packing: greenpack's sweep (REPS runs per case on GP_THREADS threads) and
#      the scores of LAMMPS's final positions (rep 1 of each tolerance and rank count);
#   5. prints bench_response's table, the LAMMPS table, and the comparison at matched error.
# Environment (defaults in brackets): REPS [3]  DELTA_D [1e-4]  GP_THREADS [2]  LMP_RANKS ["2 1"]
#   LMP_FTOLS ["1e-8 1e-9 1e-10 1e-11 1e-12 1e-13"] (1e-14 is below the round-off floor, ~2e-14)  TABLE ["spline 20000"]
#   CG_TOLS [bench_response's: 1e-4,1e-6,1e-8,1e-10,1e-12] and FIRE_TOLS [1e-8,...,1e-13]: greenpack's sweeps
#   TARGET_SETTING ["rel_tol 1e-10"] (the linear row, block Jacobi, whose error vs the
#   nonlinear reference is the target)  WORK [mktemp -d]
#   SUMMARY_ONLY [0]: 1 re-prints the tables of the run in WORK without running anything
set -euo pipefail

BUILD=${1:-./build}
REPS=${REPS:-3}
DELTA_D=${DELTA_D:-1e-4}
GP_THREADS=${GP_THREADS:-2}
LMP_RANKS=${LMP_RANKS:-"2 1"}
LMP_FTOLS=${LMP_FTOLS:-"1e-8 1e-9 1e-10 1e-11 1e-12 1e-13"}
TABLE=${TABLE:-"spline 20000"}
TARGET_SETTING=${TARGET_SETTING:-"rel_tol 1e-10"}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=common.sh
source "$HERE/common.sh"

GREENPACK=$BUILD/greenpack
WRITE_START=$BUILD/bench/write_start
BENCH=$BUILD/bench/bench_response
for exe in "$GREENPACK" "$WRITE_START" "$BENCH"; do
  [[ -x $exe ]] || { echo "compare_response.sh: $exe not found; build first" >&2; exit 2; }
done
lammps_setup || exit 2
WORK=${WORK:-$(mktemp -d /tmp/greenpack-response.XXXXXX)}
mkdir -p "$WORK"
read -r TABSTYLE TABN <<<"$TABLE"

if [[ ${SUMMARY_ONLY:-0} == 1 ]]; then
  [[ -s $WORK/rows.tsv && -s $WORK/lammps.txt ]] || { echo "compare_response.sh: SUMMARY_ONLY needs WORK of a run" >&2; exit 2; }
  LOAD_START=$(cat "$WORK/load_start"); LOAD_MID=$(cat "$WORK/load_mid"); LOAD_END=$(cat "$WORK/load_end")
  LMP_RESULTS=$WORK/lammps.txt
  cat "$WORK/bench_response.md"
else
LOAD_START=$(cut -d' ' -f1-3 /proc/loadavg)
echo "$LOAD_START" >"$WORK/load_start"
echo "compare_response.sh: work dir $WORK; delta_d $DELTA_D; REPS $REPS; LAMMPS table $TABSTYLE $TABN;" \
     "load $LOAD_START" >&2
"$GREENPACK" --threads "$GP_THREADS" packing --cells 16 --remove 1000 --seed 1 --out "$WORK/c2.h5" --json \
  >"$WORK/packing.json"
"$WRITE_START" --packing "$WORK/c2.h5" --delta-d "$DELTA_D" --data "$WORK/c2-perturbed.data" \
  --table "$WORK/hooke.table" >"$WORK/write_start.txt"
echo "  packing: $(cat "$WORK/write_start.txt")" >&2

# One record per LAMMPS run: ranks ftol rep loop_s process_s iterations force_evals lammps_max_force stop
LMP_RESULTS=$WORK/lammps.txt
: >"$LMP_RESULTS"
for rep in $(seq 1 "$REPS"); do
  for ftol in $LMP_FTOLS; do
    for r in $LMP_RANKS; do
      tag=np$r-$ftol
      log=$WORK/$tag.$rep.log
      dump=$WORK/$tag.$rep.dump
      lammps_cmd "$r"
      echo "  rep $rep: LAMMPS $r rank(s), ftol $ftol" >&2
      t0=$(now)
      OMP_NUM_THREADS=1 "${LMP_CMD[@]}" -in "$HERE/perturb.in" -var data "$WORK/c2-perturbed.data" \
          -var table "$WORK/hooke.table" -var tabstyle "$TABSTYLE" -var tabn "$TABN" -var ftol "$ftol" \
          -var fire "$HERE/fire_params.in" -var dump "$dump" -log "$log" -screen none \
        || { echo "compare_response.sh: LAMMPS failed ($tag), see $log" >&2; exit 1; }
      t1=$(now)
      read -r iters evals < <(lammps_log_iters "$log")
      fmax=$(grep '^GREENPACK_CHECK' "$log" | tail -1 | awk '{print $3}')
      echo "$r $ftol $rep $(lammps_log_loop "$log") $(echo "$t1 - $t0" | bc -l) $iters $evals $fmax" \
           "$(lammps_log_stop "$log")" >>"$LMP_RESULTS"
      if ((rep > 1)); then rm -f "$dump"; fi
    done
  done
done

DUMPS=()
for ftol in $LMP_FTOLS; do
  for r in $LMP_RANKS; do DUMPS+=(--lammps-dump "np$r-$ftol=$WORK/np$r-$ftol.1.dump"); done
done
LOAD_MID=$(cut -d' ' -f1-3 /proc/loadavg)
echo "$LOAD_MID" >"$WORK/load_mid"
echo "  bench_response ($GP_THREADS threads, $REPS reps), load $LOAD_MID" >&2
SWEEPS=()
[[ -n ${CG_TOLS:-} ]] && SWEEPS+=(--cg-tols "$CG_TOLS")
[[ -n ${FIRE_TOLS:-} ]] && SWEEPS+=(--fire-tols "$FIRE_TOLS")
"$BENCH" --packing "$WORK/c2.h5" --threads "$GP_THREADS" --reps "$REPS" --delta-d "$DELTA_D" \
  "${SWEEPS[@]}" "${DUMPS[@]}" --tsv "$WORK/rows.tsv" >"$WORK/bench_response.md"
LOAD_END=$(cut -d' ' -f1-3 /proc/loadavg)
echo "$LOAD_END" >"$WORK/load_end"
cat "$WORK/bench_response.md"
fi

# LAMMPS table: medians over reps; errors from bench_response (rep 1's final state).
tsv_field() {  # method setting column
  awk -F'\t' -v m="$1" -v s="$2" -v c="$3" 'NR == 1 {for (i = 1; i <= NF; ++i) col[$i] = i; next}
    $1 == m && $2 == s {print $col[c]; exit}' "$WORK/rows.tsv"
}
lmp_med() { awk -v r="$1" -v f="$2" -v k="$3" '$1 == r && $2 == f {print $k}' "$LMP_RESULTS" | median; }
echo
echo "LAMMPS (pair_style table $TABSTYLE $TABN, min_style fire, norm max), medians of $REPS runs; loop = \"Loop time\""
echo "of minimize, process = the whole mpirun/lmp command (start-up, reading, the checks, the dump)."
echo
echo "| ranks | ftol | loop time, median (s) | process, median (s) | iterations | force evals | LAMMPS max\\|F\\| | greenpack max\\|F\\| | stop | error vs linear ref | error vs nonlinear ref | map error vs linear ref | map error vs nonlinear ref |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for r in $LMP_RANKS; do
  for ftol in $LMP_FTOLS; do
    tag=np$r-$ftol
    read -r it ev fm stop < <(awk -v r="$r" -v f="$ftol" '$1 == r && $2 == f && $3 == 1 {print $6, $7, $8, $9}' "$LMP_RESULTS")
    printf '| %s | %s | %.4f | %.3f | %s | %s | %.3g | %.3g | %s | %.3g | %.3g | %.3g | %.3g |\n' "$r" "$ftol" \
      "$(lmp_med "$r" "$ftol" 4)" "$(lmp_med "$r" "$ftol" 5)" "$it" "$ev" "$fm" \
      "$(tsv_field lammps "$tag" residual)" "${stop//_/ }" "$(tsv_field lammps "$tag" err_lin)" \
      "$(tsv_field lammps "$tag" err_nl)" "$(tsv_field lammps "$tag" map_lin)" "$(tsv_field lammps "$tag" map_nl)"
  done
done

# Matched error: the target is the linear solve's error against the nonlinear reference at
# TARGET_SETTING (block Jacobi); for each nonlinear method, the loosest tolerance whose error
# against the nonlinear reference is at most the target (not the cheapest row: the error falls
# monotonically with the tolerance, the time is noisy).
LIN="linear (CG, block Jacobi)"
TARGET=$(tsv_field "$LIN" "$TARGET_SETTING" err_nl)
T_LIN=$(tsv_field "$LIN" "$TARGET_SETTING" median_s)
echo
echo "Matched error: target = error of the linear solve ($TARGET_SETTING, block Jacobi) against the nonlinear"
echo "reference = $TARGET; each nonlinear method at its loosest tolerance that reaches it. Ratio = time / linear time."
echo
echo "| method | setting | time (s) | error vs nonlinear ref | error vs linear ref | time / linear |"
echo "|---|---|---|---|---|---|"
printf '| %s | %s | %.4f | %.3g | %.3g | 1 |\n' "$LIN" "$TARGET_SETTING" "$T_LIN" "$TARGET" \
  "$(tsv_field "$LIN" "$TARGET_SETTING" err_lin)"
best=$(awk -F'\t' -v t="$TARGET" 'NR > 1 && $1 == "nonlinear (FIRE 2.0)" && $7 == 1 && $9 <= t {
  split($2, w, " "); print w[2] "\t" $3 "\t" $2 "\t" $9 "\t" $8}' "$WORK/rows.tsv" | sort -gr | head -1 | cut -f2-)
if [[ -n $best ]]; then
  IFS=$'\t' read -r t s e el <<<"$best"
  printf '| greenpack FIRE 2.0, %s threads | %s | %.4f | %.3g | %.3g | %.1f |\n' "$GP_THREADS" "$s" "$t" "$e" "$el" \
    "$(echo "$t / $T_LIN" | bc -l)"
else
  echo "| greenpack FIRE 2.0 | none of the settings reaches the target | | | | |"
fi
for r in $LMP_RANKS; do
  best=$(for ftol in $LMP_FTOLS; do
           e=$(tsv_field lammps "np$r-$ftol" err_nl)
           awk -v e="$e" -v t="$TARGET" -v f="$ftol" -v tm="$(lmp_med "$r" "$ftol" 4)" -v el="$(tsv_field lammps "np$r-$ftol" err_lin)" \
             'BEGIN {if (e + 0 <= t + 0) print f "\t" tm "\t" f "\t" e "\t" el}'
         done | sort -gr | head -1 | cut -f2-)
  if [[ -n $best ]]; then
    IFS=$'\t' read -r t s e el <<<"$best"
    printf '| LAMMPS, %s rank(s), loop time | ftol %s | %.4f | %.3g | %.3g | %.1f |\n' "$r" "$s" "$t" "$e" "$el" \
      "$(echo "$t / $T_LIN" | bc -l)"
  else
    echo "| LAMMPS, $r rank(s) | none of LMP_FTOLS reaches the target | | | | |"
  fi
done
echo
echo "load average (1, 5, 15 min): start $LOAD_START, after LAMMPS $LOAD_MID, end $LOAD_END"
echo "raw records: $LMP_RESULTS, $WORK/rows.tsv" >&2
