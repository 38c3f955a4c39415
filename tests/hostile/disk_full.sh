#!/usr/bin/env bash
# A write that fails part-way (file size limit, full disk) is a clean error: exit 3 naming the
# file and the reason, the previous outputs byte for byte as they were, no temporary file left,
# and no crash (the HDF5 writer used to segfault while unwinding). The size limit (ulimit -f,
# EFBIG) needs no privileges; the full disk (ENOSPC, "No space left on device") needs a tmpfs,
# mounted when this runs as root and allowed to.
source "$(dirname "$0")/lib/hostile.sh" "$@"

tiny_workflow w.toml
gp first run w.toml --out out --cache cache --quiet
expect_status first 0
before=$(fingerprint out)

# Every stage is cached, so the rerun writes only the outputs; the limit stops the first.
for limit in 1 8 64; do
  (trap '' XFSZ; ulimit -f "$limit"; exec "$GP" run w.toml --out out --cache cache --quiet) > limited.out 2> limited.err
  status=$?
  [[ $(fingerprint out) == "$before" ]] || fail "a failed write at ulimit -f $limit changed the old outputs"
  expect_status limited 3
  expect_err limited "File too large"
  expect_err limited "out/"
  no_temporaries out
done
# packing --out and respond --out alike, over an existing file.
tiny_packing p.h5
cp p.h5 keep.h5
(trap '' XFSZ; ulimit -f 1; exec "$GP" packing --cells 4 --remove 9 --out p.h5) > packing.out 2> packing.err
status=$?
expect_status packing 3
cmp -s p.h5 keep.h5 || fail "packing --out: the failed write changed the old file"
no_temporaries .

if [[ $(id -u) != 0 ]] || ! mkdir full || ! mount -t tmpfs -o size=512k tmpfs full 2> /dev/null; then
  note "no tmpfs mount here: the ENOSPC part is skipped"
  exit 0
fi
trap 'umount "$SCRATCH/full"' EXIT
cp -r out full/out
dd if=/dev/zero of=full/filler bs=4k status=none 2> /dev/null  # fills it
before=$(fingerprint full/out)
gp nospace run w.toml --out full/out --cache cache --quiet
[[ $(fingerprint full/out) == "$before" ]] || fail "a write to a full disk changed the old outputs"
expect_status nospace 3
expect_err nospace "No space left on device"
no_temporaries full/out
