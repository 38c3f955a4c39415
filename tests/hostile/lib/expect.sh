# Helpers of the input cases, sourced by them: `source lib/expect.sh "$@"` with the case's
# arguments (GREENPACK_BINARY SCRATCH_DIR). Sets G (the binary), S (an empty scratch folder,
# the working directory) and WORKFLOWS (the repository's workflows/), keeps the stage cache inside S, and caps the address space
# so that a greenpack that tries to allocate an absurd size fails at once instead of swapping.
set -u
G=$1
S=$2
WORKFLOWS=$(cd "$(dirname "$0")/../../workflows" && pwd)
rm -rf "$S"
mkdir -p "$S"
cd "$S" || exit 1
export XDG_CACHE_HOME="$S/xdg-cache"
ulimit -v 8000000

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

LOG="$S/.command-output"

# expect STATUS CMD...: runs CMD (output in $LOG), fails unless it exits with STATUS.
expect() {
  local want=$1
  shift
  "$@" >"$LOG" 2>&1
  local got=$?
  [ "$got" = "$want" ] || fail "exit $got, not $want: $* ($(head -c 600 "$LOG"))"
}

# says TEXT: the last command's output contains TEXT.
says() {
  grep -qF -- "$1" "$LOG" || fail "output lacks '$1': $(head -c 600 "$LOG")"
}

# absent PATH...: none of the paths exists.
absent() {
  for p in "$@"; do [ ! -e "$p" ] || fail "$p was written"; done
}
