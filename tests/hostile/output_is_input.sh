#!/usr/bin/env bash
# An output path that resolves to an input is refused (exit 2) before any work, and the input
# is left as it was: the same name, another spelling of it, a symlink to it, a hard link to it.
source "$(dirname "$0")/lib/hostile.sh" "$@"

tiny_packing in.h5
before=$(sha256sum < in.h5)
mkdir sub
ln -s in.h5 link.h5
ln in.h5 hard.h5
for out in in.h5 ./in.h5 sub/../in.h5 "$SCRATCH/in.h5" link.h5 hard.h5; do
  gp respond respond in.h5 --depths 1.5 --out "$out"
  expect_status respond 2
  expect_err respond "never writes over its input"
  [[ $(sha256sum < in.h5) == "$before" ]] || fail "--out $out changed the input"
  [[ -L link.h5 ]] || fail "--out $out replaced the symlink"
done
# A workflow file is an input of run: an output named like it is refused too.
tiny_workflow summary.json
gp run run summary.json --out . --cache cache --quiet
expect_status run 2
expect_err run "never writes over its input"
grep -q 'name = "tiny"' summary.json || fail "run overwrote its workflow file"
no_temporaries .
