#!/usr/bin/env bash
# greenpack never replaces anything that is not a regular file: --out onto a symlink (even to a
# regular file), a FIFO, a directory or a device node is refused with exit 2 and left as it was.
source "$(dirname "$0")/lib/hostile.sh" "$@"

tiny_packing in.h5
echo "precious" > target.txt
ln -s target.txt link.h5
mkfifo fifo.h5
mkdir dir.h5
outs=(link.h5 fifo.h5 dir.h5)
if [[ $(id -u) == 0 ]] && mknod null.h5 c 1 3 2> /dev/null; then outs+=(null.h5); fi
for out in "${outs[@]}"; do
  gp packing packing --cells 3 --remove 5 --out "$out"
  expect_status packing 2
  expect_err packing "$out"
  gp respond respond in.h5 --depths 1.5 --out "$out"
  expect_status respond 2
  expect_err respond "only regular files"
done
[[ -L link.h5 && $(cat target.txt) == precious ]] || fail "the symlink or its target changed"
[[ -p fifo.h5 && -d dir.h5 ]] || fail "the FIFO or the directory was replaced"
[[ ! -e null.h5 || -c null.h5 ]] || fail "the device node was replaced"
# run: an output file of the run folder that is a symlink.
tiny_workflow w.toml
mkdir out
ln -s ../target.txt out/summary.json
gp run run w.toml --out out --cache cache --quiet
expect_status run 2
expect_err run "summary.json"
[[ -L out/summary.json && $(cat target.txt) == precious ]] || fail "run replaced out/summary.json, a symlink"
no_temporaries .
