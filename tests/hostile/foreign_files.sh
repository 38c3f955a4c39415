#!/usr/bin/env bash
# Every foreign or odd input file is a clear error (exit 2 naming the file), never an abort, a
# crash, a hang or an HDF5 error stack: /packing a dataset or a dangling link, text, an empty
# file, a directory, a FIFO, a missing file.
source "$(dirname "$0")/lib/hostile.sh" "$@"
need_tool

"$HOSTILE_H5" packing-as-dataset dataset.h5 || fail "hostile_h5 packing-as-dataset"
"$HOSTILE_H5" dangling-packing dangling.h5 || fail "hostile_h5 dangling-packing"
echo "not hdf5" > text.h5
: > empty.h5
mkdir dir.h5
mkfifo fifo.h5
export GP_TIMEOUT=20
for input in dataset.h5 dangling.h5 text.h5 empty.h5 dir.h5 fifo.h5 missing.h5; do
  gp respond respond "$input" --depths 1.5
  expect_status respond 2
  expect_err respond "$input"
  reject_err respond "HDF5-DIAG"
  gp inspect inspect "$input"
  [[ $status == 0 || $status == 2 ]] || fail "inspect $input: exit status $status"
  reject_err inspect "HDF5-DIAG"
done
for input in dataset.h5 dangling.h5; do
  gp respond respond "$input"
  expect_err respond "no /packing group"
done
