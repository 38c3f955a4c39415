# Helpers shared by every hostile case (../CMakeLists.txt says how they are run). Sourced as
#   source "$(dirname "$0")/lib/hostile.sh" "$@"
# with the case's arguments GREENPACK_BINARY SCRATCH_DIR. It enters an emptied SCRATCH_DIR,
# keeps the default stage cache inside it ($XDG_CACHE_HOME), and caps the address space so that
# a greenpack that tries to allocate an absurd size fails at once instead of swapping.
# Variables: GP (alias G) the binary, SCRATCH (alias S), SOURCE_DIR the repository, WORKFLOWS
# its workflows/, HOSTILE_H5 the hostile_h5 tool. Two styles of check, use either:
#   gp NAME ARGS... then expect_status NAME CODE, expect_err NAME TEXT, reject_err NAME TEXT;
#   expect CODE CMD... then says TEXT (on the last command's output), absent PATH...
set -uo pipefail
GP=$(realpath "$1")
SCRATCH=$2
G=$GP
S=$SCRATCH
SOURCE_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
WORKFLOWS=$SOURCE_DIR/workflows
HOSTILE_H5=${GREENPACK_HOSTILE_H5:-}
rm -rf "$SCRATCH" && mkdir -p "$SCRATCH" && cd "$SCRATCH" || exit 1
export XDG_CACHE_HOME=$SCRATCH/xdg-cache
ulimit -v 8000000

fail() { echo "hostile: FAIL: $*" >&2; exit 1; }
skip() { echo "hostile: skipped: $*" >&2; exit 77; }
note() { echo "hostile: $*" >&2; }

# gp NAME ARGS...: runs greenpack with ARGS, stdout to NAME.out, stderr to NAME.err, exit status
# in $status. A hang is cut after $GP_TIMEOUT seconds (default 60; status 124 then).
gp() {
  local name=$1
  shift
  timeout "${GP_TIMEOUT:-60}" "$GP" "$@" > "$name.out" 2> "$name.err"
  status=$?
}
# expect_status NAME CODE: the last gp NAME exited with CODE.
expect_status() {
  [[ $status == "$2" ]] || fail "$1: exit status $status, expected $2; stderr: $(head -c 1500 "$1.err")"
}
# expect CODE CMD...: runs CMD (stdout and stderr in $LOG), fails unless it exits with CODE.
LOG=$SCRATCH/.command-output
expect() {
  local want=$1
  shift
  "$@" > "$LOG" 2>&1
  local got=$?
  [[ $got == "$want" ]] || fail "exit $got, not $want: $* ($(head -c 600 "$LOG"))"
}
# says TEXT: the output of the last `expect` contains TEXT.
says() { grep -qF -- "$1" "$LOG" || fail "output lacks '$1': $(head -c 600 "$LOG")"; }
# absent PATH...: none of the paths exists.
absent() {
  local p
  for p in "$@"; do [[ ! -e $p ]] || fail "$p was written"; done
}
# expect_err NAME TEXT / reject_err NAME TEXT: stderr of NAME has / lacks TEXT (any case).
expect_err() { grep -qiF -- "$2" "$1.err" || fail "$1: stderr lacks '$2': $(head -c 1500 "$1.err")"; }
reject_err() { ! grep -qiF -- "$2" "$1.err" || fail "$1: stderr has '$2': $(head -c 1500 "$1.err")"; }

# tiny_packing FILE [FLAGS...]: a relaxed 3-cell packing (N = 103), in a fraction of a second.
tiny_packing() {
  local file=$1
  shift
  "$GP" packing --cells 3 --remove 5 --seed 1 "$@" --out "$file" > /dev/null 2>&1 || fail "cannot make $file"
}

# tiny_workflow FILE [EXTRA TOML...]: a workflow of two 3-cell configurations, two realisations
# each, linear response, coarse-grained at widths that fit L/4, no figures; EXTRA lines are appended (later keys of a table need
# their [section] header again).
tiny_workflow() {
  local file=$1
  shift
  {
    printf 'name = "tiny"\n[packing]\ncells = 3\nconfigs = { C2 = 5, C6 = 20 }\n'
    printf '[ensemble]\nrealisations = 2\n[perturb]\ndelta_d = [1e-4]\n[stress]\ndepths = [1.5]\ncoarse_graining = [0.5, 0.75]\n'
    printf '[output]\nfigures = []\n'
    printf '%s\n' "$@"
  } > "$file"
}

# fingerprint DIR: one line per regular file below DIR (path, size, checksum), sorted.
fingerprint() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 -r sha256sum); }

# no_temporaries DIR: fails if a temporary file (NAME.tmp, NAME.tmp.*) is left below DIR.
no_temporaries() {
  local left
  left=$(find "$1" -name '*.tmp' -o -name '*.tmp.*' | head -5)
  [[ -z $left ]] || fail "temporary files left in $1: $left"
}

# need_tool: the case needs hostile_h5.
need_tool() { [[ -x $HOSTILE_H5 ]] || skip "GREENPACK_HOSTILE_H5 does not name the hostile_h5 tool"; }

# dead_pid: the pid of a process that has ended.
dead_pid() {
  sleep 0 &
  local pid=$!
  wait "$pid"
  echo "$pid"
}

# flip_byte FILE OFFSET: XORs the byte at OFFSET with 0x10.
flip_byte() {
  local byte
  byte=$(od -An -tu1 -j "$2" -N1 "$1" | tr -d ' ')
  printf "$(printf '\\%03o' $((byte ^ 16)))" | dd of="$1" bs=1 seek="$2" conv=notrunc status=none
}
