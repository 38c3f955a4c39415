# Helpers shared by the MPI cases (../CMakeLists.txt says how they are run). Sourced as
#   source "$(dirname "$0")/lib/mpi.sh" "$@"
# It sources the hostile cases' helpers (fail, skip, tiny_workflow, no_temporaries: an emptied
# SCRATCH_DIR as the working folder) and skips the case without mpirun or an MPI build.
# reference_run SED: see below.
# mpi_run NAME RANKS ARGS...: `greenpack ARGS...` on RANKS ranks, stdout/stderr in NAME.out/.err,
# exit status in $status; cut after $GP_TIMEOUT seconds (default 120).
# same_results A B: output folders A and B hold the same results.h5 (every dataset and
# attribute to the bit, timings aside), profiles.csv, and summary.json apart from timings and
# ranks (and, with OUTCOMES=any, apart from which stages were computed and which read from the
# cache). Runs to compare keep their caches at the same place relative to their output folders
# (e.g. X/out and X/cache), since results.h5 and summary.json name the files relatively.
source "$(dirname "${BASH_SOURCE[0]}")/../../hostile/lib/hostile.sh" "$@"

[[ ${GREENPACK_WITH_MPI:-1} == 1 ]] || skip "greenpack was built without MPI (GREENPACK_WITH_MPI off)"
command -v mpirun > /dev/null || skip "mpirun is not installed"
command -v h5dump > /dev/null || skip "h5dump is not installed"
command -v jq > /dev/null || skip "jq is not installed"

# reference_run SED: the tiny workflow (hostile.sh) as w.toml, edited by the sed script SED, run in
# one process into one/out with its cache in one/cache: the results a job must reproduce.
reference_run() {
  tiny_workflow w.toml
  sed -i "$1" w.toml
  gp one --threads 1 run w.toml --out one/out --cache one/cache
  expect_status one 0
}

mpi_run() {
  local name=$1 ranks=$2
  shift 2
  timeout "${GP_TIMEOUT:-120}" mpirun -np "$ranks" --allow-run-as-root --oversubscribe "$GP" "$@" \
    > "$name.out" 2> "$name.err"
  status=$?
}

# summary.json without what may differ between runs of the same workflow: timings and ranks.
comparable_summary() {
  local outcomes=
  [[ ${OUTCOMES:-} == any ]] && outcomes=', .stage_outcomes'
  jq -S "del(.wall_seconds, .stage_seconds, .ranks$outcomes)
         | .configs |= map(del(.relax_seconds, .realisations[]?.rank)
                           | .responses |= map(del(.solver_seconds)))" "$1"
}

# results.h5 as text, doubles to 17 digits (so equal text is equal bits), without the file's
# name, the timings (the stage_seconds group and the *_seconds(_error) attributes) and the
# cache folder's absolute path (cache_dir).
comparable_results() {
  h5dump -m '%.17g' "$1" | awk '
    NR == 1 { next }
    skip { depth += gsub(/\{/, "{"); depth -= gsub(/\}/, "}"); if (depth <= 0) skip = 0; next }
    /^ *(ATTRIBUTE "([a-z_]*seconds(_error)?|cache_dir)"|GROUP "stage_seconds") \{$/ { skip = 1; depth = 1; next }
    { print }'
}

same_results() {
  diff <(comparable_results "$1/results.h5") <(comparable_results "$2/results.h5") > results.diff ||
    fail "results.h5 of $1 and $2 differ: $(head -c 1500 results.diff)"
  cmp -s "$1/profiles.csv" "$2/profiles.csv" || fail "profiles.csv of $1 and $2 differ"
  diff <(comparable_summary "$1/summary.json") <(comparable_summary "$2/summary.json") > summary.diff ||
    fail "summary.json of $1 and $2 differ beyond timings and ranks: $(head -c 1500 summary.diff)"
}
