#!/usr/bin/env bash
# An f_tol below the round-off floor cannot be met: FIRE notices that max|F| stopped
# decreasing and fails (exit 1) within a few stagnation windows, naming the floor reached and
# the f_tol, instead of running all of its 1000000 max_steps.
source "$(dirname "$0")/lib/hostile.sh" "$@"

export GP_TIMEOUT=150
gp floor packing --cells 4 --remove 20 --f-tol 1e-20
expect_status floor 1
expect_err floor "stagnated"
expect_err floor "the floor reached"
expect_err floor "f_tol = 1e-20"
[[ $(cat floor.err) =~ at\ step\ ([0-9]+) ]] || fail "no step count: $(cat floor.err)"
(( BASH_REMATCH[1] < 100000 )) || fail "stopped only at step ${BASH_REMATCH[1]}"
