#!/usr/bin/env bash
# A damaged, foreign or mismatched stage file is never used: a rerun warns once, naming the
# file, computes the stage again and replaces the file, and its results equal the clean run's.
# Covered: flipped bits across each cached packing and response (HDF5 checksums), a packing
# of another seed under this seed's name, truncated, empty and foreign files. Two threads,
# so workers read the files: no HDF5 error stack may reach stderr.
source "$(dirname "$0")/lib/hostile.sh" "$@"

tiny_workflow w.toml
run() {  # NAME: rerun over cache/, expecting success
  gp "$1" --threads 2 run w.toml --out "out-$1" --cache cache
  expect_status "$1" 0
  reject_err "$1" "HDF5-DIAG"
  cmp -s "out-$1/profiles.csv" clean/profiles.csv || fail "$1: the results differ from the clean run's"
}
gp clean --threads 2 run w.toml --out clean --cache cache --quiet
expect_status clean 0
mkdir pristine && cp cache/*.h5 pristine/
packings=(cache/packing-*.h5)
responses=(cache/response-*.h5)
(( ${#packings[@]} == 4 && ${#responses[@]} == 4 )) || fail "expected 4 packings and 4 responses in the cache"

restore() { rm -f cache/*; cp pristine/*.h5 cache/; }
damaged_and_replaced() {  # NAME FILE: the run warned about FILE, and stored a good one again
  expect_err "$1" "ignoring the cached stage $2"
  run "$1-again"
  reject_err "$1-again" "ignoring the cached stage"
}

# Flipped bits, at twelve places through each kind of file.
for file in "${packings[0]}" "${responses[0]}"; do
  size=$(stat -c %s "$file")
  for k in $(seq 1 12); do
    restore
    offset=$((size * k / 13))
    flip_byte "$file" "$offset"
    run "flip-$(basename "$file" .h5)-$offset"
    if grep -qF "ignoring the cached stage" "flip-$(basename "$file" .h5)-$offset.err"; then
      damaged_and_replaced "flip-$(basename "$file" .h5)-$offset" "$file"
    fi
  done
done

# Another seed's packing under this one's name: intact, but stored for other parameters. The
# two files are of the same configuration (same M), whichever order their keys sort in.
removed_of() { h5dump -a /packing/removed "$1" | sed -n 's/.*(0): *//p'; }
for other in "${packings[@]:1}"; do
  [[ "$(removed_of "$other")" == "$(removed_of "${packings[0]}")" ]] && break
done
[[ "$(removed_of "$other")" == "$(removed_of "${packings[0]}")" ]] || fail "no two cached packings of one configuration"
restore
cp "$other" "${packings[0]}"
run swapped
expect_err swapped "stored for other parameters"
expect_err swapped "seed="
damaged_and_replaced swapped "${packings[0]}"

# Truncated, empty and foreign files, each recomputed and replaced.
for kind in truncated empty foreign; do
  restore
  case $kind in
    truncated) truncate -s $(($(stat -c %s "${responses[0]}") / 2)) "${responses[0]}" ;;
    empty) : > "${responses[0]}" ;;
    foreign) cp "${packings[0]}" "${responses[0]}" ;;
  esac
  run "$kind"
  damaged_and_replaced "$kind" "${responses[0]}"
done
