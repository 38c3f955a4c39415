#!/usr/bin/env bash
# A packing file is checked, not trusted: its forces are recomputed from the stored state. A
# file whose stored `residual` claims equilibrium while its positions, box or diameters say
# otherwise is refused (exit 2, the measured residual and the tolerance), as are coincident
# centres, float32 positions and a negative or NaN k; --relax relaxes it first instead.
source "$(dirname "$0")/lib/hostile.sh" "$@"
need_tool

tiny_packing good.h5
gp good respond good.h5 --depths 1.5
expect_status good 0
tamper() {  # NAME WHAT VALUE
  "$HOSTILE_H5" tamper good.h5 "$1.h5" "$2" "$3" || fail "hostile_h5 tamper $2 $3"
}
tamper noise noise 1e-3
tamper flipped flip-bit 51
tamper moved move 0.3
tamper box scale-L 1.001
tamper diameter diameter 1.02
for name in noise flipped moved box diameter; do
  gp "$name" respond "$name.h5" --depths 1.5
  expect_status "$name" 2
  expect_err "$name" "not in equilibrium"
  expect_err "$name" "measured"
  expect_err "$name" "f_tol = 1e-13"
done
tamper coincident coincident 1e-9
gp coincident respond coincident.h5 --depths 1.5
expect_status coincident 2
expect_err coincident "coincident"

cp good.h5 single.h5
"$HOSTILE_H5" float32 single.h5 || fail "hostile_h5 float32"
gp single respond single.h5 --depths 1.5
expect_status single 2
expect_err single "float64"
for k in -1 nan; do
  cp good.h5 "k$k.h5"
  "$HOSTILE_H5" set-attr "k$k.h5" k "$k" || fail "hostile_h5 set-attr k $k"
  gp "k$k" respond "k$k.h5" --depths 1.5
  expect_status "k$k" 2
  expect_err "k$k" ": k: = "
  expect_err "k$k" "must lie in"
  reject_err "k$k" "not rigid"
done

# --relax: relaxed first, then the response.
gp relaxed respond noise.h5 --depths 1.5 --relax
expect_status relaxed 0
expect_err relaxed "relaxed noise.h5 first"
