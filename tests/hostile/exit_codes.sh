#!/usr/bin/env bash
# docs/exit-codes.md is the one table of exit statuses: it lists exactly the codes of
# pipeline/cli/exit_codes.hpp, and each code is what greenpack returns in a case of its row,
# for `packing` and for `run` alike.
source "$(dirname "$0")/lib/hostile.sh" "$@"

doc=$(grep -E '^\| [0-9]+ \|' "$SOURCE_DIR/docs/exit-codes.md" | cut -d'|' -f2 | tr -d ' ' | sort -n | xargs)
code=$(grep -oE '= [0-9]+,' "$SOURCE_DIR/pipeline/cli/exit_codes.hpp" | tr -dc '0-9\n' | sort -n | xargs)
[[ $doc == "0 1 2 3 130" ]] || fail "docs/exit-codes.md lists '$doc'"
[[ $code == "$doc" ]] || fail "exit_codes.hpp has '$code', the table '$doc'"

limited() {  # NAME ARGS...: greenpack with every file limited to 1 KiB
  local name=$1
  shift
  (trap '' XFSZ; ulimit -f 1; exec "$GP" "$@") > "$name.out" 2> "$name.err"
  status=$?
}
interrupted() {  # NAME SIGNAL ARGS...: greenpack, sent SIGNAL after a second
  local name=$1 signal=$2
  shift 2
  "$GP" "$@" > "$name.out" 2> "$name.err" &
  local pid=$!
  sleep 1
  kill "-$signal" "$pid"
  wait "$pid"
  status=$?
}
long=(--threads 2 packing --cells 12 --remove 2000 --newton-below 0 --f-tol 1e-20)

gp done packing --cells 3 --remove 5
expect_status done 0
gp failed packing --cells 3 --remove 5 --max-steps 3
expect_status failed 1
gp bad packing --phi 2
expect_status bad 2
limited write packing --cells 3 --remove 5 --out p.h5
expect_status write 3
interrupted int INT "${long[@]}"
expect_status int 130
interrupted term TERM "${long[@]}"
expect_status term 130

tiny_workflow w.toml
printf '[relax]\nmax_steps = 3\n' >> w.toml
gp run-failed run w.toml --out failed --cache cache --quiet
expect_status run-failed 1
tiny_workflow w.toml
gp run-done run w.toml --out done --cache cache --quiet
expect_status run-done 0
printf '[packing]\nphi = 2\n' > bad.toml
gp run-bad run bad.toml --out bad --cache cache --quiet
expect_status run-bad 2
limited run-write run w.toml --out done --cache cache --quiet
expect_status run-write 3
printf 'name = "long"\n[packing]\ncells = 12\nconfigs = { C = 2000 }\n[relax]\nnewton_below = 0\nf_tol = 1e-20\n' > long.toml
interrupted run-int INT --threads 2 run long.toml --out long --cache cache --quiet
expect_status run-int 130
