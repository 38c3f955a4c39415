#!/usr/bin/env bash
# Peer comparison of the relax stage: greenpack against LAMMPS (FIRE 2.0, same start, same
# pair law, same residual criterion max_i |F_i| < FTOL). See docs/benchmarks.md.
#
#   bench/lammps/compare.sh [BUILD_DIR]        (default ./build; builds nothing)
#
# Needs BUILD_DIR/greenpack and BUILD_DIR/bench/write_start, and `lmp` (Debian package lammps)
# with mpirun (openmpi-bin) on the PATH. For each configuration it writes the unrelaxed start
# and the pair table, then runs, REPS times and back to back (the tools interleaved, so that
# background load hits all of them alike):
#   LAMMPS, mpirun -np 2 (MPI ranks), LAMMPS 1 rank, and LAMMPS 1 rank x 2 OpenMP threads when
#   this LAMMPS has the OPENMP package (table/omp); greenpack --threads 2 and --threads 1.
# and prints a Markdown table of medians. Environment (defaults in brackets):
#   REPS [3]  FTOL [1e-13]  CONFIGS ["C2:1000 C12:6000"] (name:removed sites, n = 16, seed 1)
#   SEED [1]  TABLE ["spline 20000"] (LAMMPS pair_style table style and N)  WORK [mktemp -d]
#   TABLE_RLO [0.7] (table inner cutoff: the seed-1 C12 start has pairs at r = 0.86; seed 4's
#   has one at 0.699, so other seeds want TABLE_RLO=0.5, which keeps the table error at 2.6e-16)
#   GP_THREADS ["2 1"]  LMP_RANKS ["2 1"]
#   BASELINE [none] (another build directory: its greenpack runs in the same rounds, right after
#   this build's, as rows "baseline-t<threads>", so that a change is timed against the code before
#   it under the same load)
#   GP_FLAGS [""] (extra `greenpack packing` flags for every greenpack row, e.g. "--lbfgs-below inf")
#   GP_VARIANTS [""] (more greenpack rows in the same rounds, right after the plain one: space-
#   separated name=flags, the flags comma-separated, e.g. "lbfgs=--lbfgs-below,inf
#   lbfgs-1e-2=--lbfgs-below,1e-2"; rows "<name>-t<threads>")
#   CPU_TIME [1 if perf is on the PATH] (1: every run under `perf stat -e task-clock`, whose CPU
#   time, all processes and threads, does not depend on how busy the machine is as wall time does)
set -euo pipefail

BUILD=${1:-./build}
REPS=${REPS:-3}
FTOL=${FTOL:-1e-13}
CONFIGS=${CONFIGS:-"C2:1000 C12:6000"}
SEED=${SEED:-1}
TABLE=${TABLE:-"spline 20000"}
TABLE_RLO=${TABLE_RLO:-0.7}
GP_THREADS=${GP_THREADS:-"2 1"}
LMP_RANKS=${LMP_RANKS:-"2 1"}
BASELINE=${BASELINE:-}
read -r -a GP_EXTRA <<<"${GP_FLAGS:-}"
GP_VARIANTS=${GP_VARIANTS:-}
CPU_TIME=${CPU_TIME:-$(command -v perf >/dev/null && echo 1 || echo 0)}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
DECK=$HERE/relax.in

GREENPACK=$BUILD/greenpack
WRITE_START=$BUILD/bench/write_start
BASE_GREENPACK=${BASELINE:+$BASELINE/greenpack}
for exe in "$GREENPACK" "$WRITE_START" $BASE_GREENPACK; do
  [[ -x $exe ]] || { echo "compare.sh: $exe not found; build first (cmake --build $BUILD)" >&2; exit 2; }
done
command -v lmp >/dev/null || { echo "compare.sh: lmp not found (apt-get install lammps)" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "compare.sh: mpirun not found (apt-get install openmpi-bin)" >&2; exit 2; }
WORK=${WORK:-$(mktemp -d /tmp/greenpack-compare.XXXXXX)}
mkdir -p "$WORK"
read -r TABSTYLE TABN <<<"$TABLE"

HAVE_OMP=0
if lmp -h 2>/dev/null | grep -q 'table/omp'; then HAVE_OMP=1; fi
MPIRUN=(mpirun -np 2 --bind-to none)
if [[ $(id -u) == 0 ]]; then MPIRUN+=(--allow-run-as-root); fi

now() { date +%s.%N; }
median() { sort -g | awk '{a[NR]=$1} END {if (NR == 0) print "nan"; else if (NR % 2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }
json_get() { grep -o "\"$2\":[^,}]*" "$1" | head -1 | cut -d: -f2 | tr -d '"'; }
# cpu_run FILE CMD...: runs CMD, under perf stat when CPU_TIME=1 (its counts to FILE).
cpu_run() {
  local file=$1
  shift
  if [[ $CPU_TIME == 1 ]]; then perf stat -x, -e task-clock -o "$file" -- "$@"; else "$@"; fi
}
# cpu_seconds FILE: the task-clock of a cpu_run in seconds, or nan.
cpu_seconds() {
  if [[ $CPU_TIME == 1 ]]; then awk -F, '$3 ~ /task-clock/ {printf "%.3f", $1 / 1000}' "$1"; else echo nan; fi
}

# One record per run: config tool rep relax_s process_s steps force_evals max_force z stop cpu_s
RESULTS=$WORK/results.txt
: >"$RESULTS"

run_lammps() {  # config tool rep data ranks omp
  local cfg=$1 tool=$2 rep=$3 data=$4 ranks=$5 omp=$6
  local log=$WORK/$cfg.$tool.$rep.log
  local cmd=(lmp)
  if ((ranks > 1)); then cmd=("${MPIRUN[@]}" lmp); fi
  local extra=()
  if ((omp > 1)); then extra=(-sf omp -pk omp "$omp"); fi
  local t0 t1
  t0=$(now)
  OMP_NUM_THREADS=$omp cpu_run "$log.cpu" "${cmd[@]}" "${extra[@]}" -in "$DECK" -var data "$data" -var table "$WORK/hooke.table" \
      -var tabstyle "$TABSTYLE" -var tabn "$TABN" -var ftol "$FTOL" -log "$log" -screen none \
    || { echo "compare.sh: LAMMPS failed ($tool, $cfg), see $log" >&2; exit 1; }
  t1=$(now)
  local loop iters evals check fmax z stop
  loop=$(grep -m1 '^Loop time of' "$log" | awk '{print $4}')
  read -r iters evals < <(grep -m1 'Iterations, force evaluations' "$log" | awk -F= '{print $2}')
  stop=$(grep -m1 'Stopping criterion' "$log" | sed 's/.*= *//; s/ /_/g')
  check=$(grep '^GREENPACK_CHECK' "$log" | tail -1)
  fmax=$(awk '{print $3}' <<<"$check")
  z=$(awk '{print $5}' <<<"$check")
  echo "$cfg $tool $rep $loop $(echo "$t1 - $t0" | bc -l) $iters $evals $fmax $z $stop $(cpu_seconds "$log.cpu")" \
       >>"$RESULTS"
}

run_greenpack() {  # config tool rep removed threads executable [extra flags...]
  local cfg=$1 tool=$2 rep=$3 removed=$4 threads=$5 exe=$6
  shift 6
  local out=$WORK/$cfg.$tool.$rep.json
  local t0 t1
  t0=$(now)
  cpu_run "$out.cpu" "$exe" --threads "$threads" packing --cells 16 --remove "$removed" --seed "$SEED" \
      --f-tol "$FTOL" "${GP_EXTRA[@]}" "$@" --json >"$out" || { echo "compare.sh: greenpack failed ($tool, $cfg)" >&2; exit 1; }
  t1=$(now)
  # Steps: FIRE's and L-BFGS's (the Newton steps are in force_evals; a build without L-BFGS
  # prints no lbfgs_steps).
  local lbfgs_steps
  lbfgs_steps=$(json_get "$out" lbfgs_steps)
  local steps=$(($(json_get "$out" iterations) + ${lbfgs_steps:-0}))
  echo "$cfg $tool $rep $(json_get "$out" seconds) $(echo "$t1 - $t0" | bc -l) $steps" \
       "$(json_get "$out" force_evals) $(json_get "$out" max_force) $(json_get "$out" z) converged" \
       "$(cpu_seconds "$out.cpu")" >>"$RESULTS"
}

echo "compare.sh: work dir $WORK; FTOL $FTOL; REPS $REPS; LAMMPS table $TABSTYLE $TABN;" \
     "OPENMP package: $([[ $HAVE_OMP == 1 ]] && echo yes || echo 'no (1 rank x 2 OpenMP threads skipped)')" >&2
"$WRITE_START" --table "$WORK/hooke.table" --table-rlo "$TABLE_RLO" >/dev/null
# The table's interpolation error as LAMMPS evaluates it (pair_write uses the force loop's
# interpolation), against the exact f = k (1 - r), k = 1, on [TABLE_RLO, 1) and [0.85, 1).
lmp -in "$HERE/table_check.in" -var table "$WORK/hooke.table" -var tabstyle "$TABSTYLE" -var tabn "$TABN" \
    -var rlo "$TABLE_RLO" -var out "$WORK/table_check.txt" -log none -screen none \
  || { echo "compare.sh: LAMMPS table check failed" >&2; exit 1; }
TABLE_ERR=$(awk -v lo="$TABLE_RLO" 'NF == 4 && $1 + 0 > 0 {e = (1 - $2) - $4; if (e < 0) e = -e; if (e > m) m = e;
  if ($2 >= 0.85 && e > m85) m85 = e} END {printf "max |f_table - k (1 - r)| = %.2g on [%s, 1), %.2g on [0.85, 1)", m, lo, m85}' \
  "$WORK/table_check.txt")
TOOLS=()
for cfgspec in $CONFIGS; do
  cfg=${cfgspec%%:*}
  removed=${cfgspec##*:}
  data=$WORK/$cfg.data
  "$WRITE_START" --cells 16 --remove "$removed" --seed "$SEED" --data "$data" >/dev/null
  for rep in $(seq 1 "$REPS"); do
    for r in $LMP_RANKS; do
      echo "  $cfg rep $rep: LAMMPS $r rank(s)" >&2
      run_lammps "$cfg" "lammps-np$r" "$rep" "$data" "$r" 1
    done
    if [[ $HAVE_OMP == 1 ]]; then
      echo "  $cfg rep $rep: LAMMPS 1 rank x 2 OpenMP" >&2
      run_lammps "$cfg" "lammps-np1-omp2" "$rep" "$data" 1 2
    fi
    for t in $GP_THREADS; do
      echo "  $cfg rep $rep: greenpack $t thread(s)" >&2
      run_greenpack "$cfg" "greenpack-t$t" "$rep" "$removed" "$t" "$GREENPACK"
      for variant in $GP_VARIANTS; do
        IFS=, read -r -a vflags <<<"${variant#*=}"
        echo "  $cfg rep $rep: greenpack ${variant%%=*} $t thread(s)" >&2
        run_greenpack "$cfg" "${variant%%=*}-t$t" "$rep" "$removed" "$t" "$GREENPACK" "${vflags[@]}"
      done
      if [[ -n $BASELINE ]]; then
        echo "  $cfg rep $rep: baseline greenpack $t thread(s)" >&2
        run_greenpack "$cfg" "baseline-t$t" "$rep" "$removed" "$t" "$BASE_GREENPACK"
      fi
    done
  done
done

# Markdown table of medians. speed-up = median relax time of LAMMPS with 2 MPI ranks (the
# reference peer) / this row's; "vs best LAMMPS" divides the fastest LAMMPS variant's median.
echo
echo "FIRE 2.0 to max_i |F_i| < $FTOL k d, n = 16, seed $SEED; medians of $REPS runs; relax = LAMMPS"
echo "\"Loop time\" of minimize / greenpack \"seconds\"; process = whole command, start-up and I/O included;"
echo "CPU = task-clock of the whole command, every process and thread; steps = FIRE + L-BFGS steps."
echo "greenpack flags: ${GP_FLAGS:-none}; variants: ${GP_VARIANTS:-none}."
echo "LAMMPS pair_style table $TABSTYLE $TABN: $TABLE_ERR."
echo
echo "| config | tool | relax wall time (s) | process wall (s) | CPU (s) | steps | force evals | final max\\|F\\| | z | stop | speed-up vs LAMMPS -np 2 | vs best LAMMPS | CPU ratio LAMMPS -np 2 / row |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for cfgspec in $CONFIGS; do
  cfg=${cfgspec%%:*}
  tools=$(awk -v c="$cfg" '$1 == c {print $2}' "$RESULTS" | awk '!seen[$0]++')
  med() { awk -v c="$cfg" -v t="$1" -v k="$2" '$1 == c && $2 == t {print $k}' "$RESULTS" | median; }
  ref=$(med lammps-np2 4)
  ref_cpu=$(med lammps-np2 11)
  best=$(for t in $tools; do if [[ $t == lammps* ]]; then med "$t" 4; fi; done | sort -g | head -1)
  for t in $tools; do
    rt=$(med "$t" 4)
    pt=$(med "$t" 5)
    ct=$(med "$t" 11)
    # iterations, force evals, max|F|, z and the stop reason are deterministic per tool; take rep 1's.
    read -r it ev fm z stop < <(awk -v c="$cfg" -v t="$t" '$1 == c && $2 == t && $3 == 1 {print $6, $7, $8, $9, $10}' "$RESULTS")
    sp=nan; sb=nan; sc=nan
    if [[ -n $ref && $ref != nan ]]; then sp=$(echo "$ref / $rt" | bc -l); fi
    if [[ -n $best && $best != nan ]]; then sb=$(echo "$best / $rt" | bc -l); fi
    if [[ $ref_cpu != nan && $ct != nan ]]; then sc=$(echo "$ref_cpu / $ct" | bc -l); fi
    printf '| %s | %s | %.3f | %.3f | %.3f | %s | %s | %.4g | %.6f | %s | %.2f | %.2f | %.2f |\n' \
      "$cfg" "$t" "$rt" "$pt" "$ct" "$it" "$ev" "$fm" "$z" "${stop//_/ }" "$sp" "$sb" "$sc"
  done
done
echo
echo "raw records: $RESULTS" >&2
