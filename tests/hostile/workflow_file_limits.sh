#!/usr/bin/env bash
# A workflow path that is not a small regular file is refused at once (exit 2 naming it):
# /dev/zero and a FIFO are never read (no hang, no memory exhausted), a directory is not a
# file, and a file over the 1 MiB limit is refused without being parsed.
source "$(dirname "$0")/lib/hostile.sh" "$@"

export GP_TIMEOUT=10
ulimit -v 4000000  # a reader that does not stop is cut off here rather than by the machine
mkfifo fifo.toml
mkdir dir.toml
tiny_workflow big.toml
head -c 1100000 /dev/zero | tr '\0' '#' >> big.toml
for input in /dev/zero fifo.toml dir.toml big.toml; do
  gp run run "$input" --out out --cache cache --quiet
  expect_status run 2
  expect_err run "$input"
done
gp big run big.toml --out out --cache cache --quiet
expect_err big "larger than 1048576 bytes"
[[ ! -e out ]] || fail "a refused workflow created its output folder"
