#!/usr/bin/env bash
# Failure messages say what happened: a requested f_tol below the packing's f_tol names the
# flag and the numbers (not "the packing is not relaxed"), and --relax relaxes the packing to
# it first; max_steps is reported as given (not
# one less per Newton hand-over); a CG tolerance below round-off is reported as such (not "the
# contact network is not rigid").
source "$(dirname "$0")/lib/hostile.sh" "$@"

tiny_packing p.h5
gp tight respond p.h5 --depths 1.5 --method nonlinear --f-tol 1e-16
expect_status tight 2
expect_err tight "--f-tol: = 1e-16"
expect_err tight "the packing's f_tol = 1e-13"
reject_err tight "is not relaxed"
gp tighter respond p.h5 --depths 1.5 --method nonlinear --f-tol 1e-14 --relax
expect_status tighter 0
expect_err tighter "relaxed p.h5 first (--relax)"

gp steps packing --cells 3 --remove 5 --f-tol 1e-20 --max-steps 2000
expect_status steps 1
expect_err steps "max_steps = 2000"
reject_err steps "1999 steps"

gp cg respond p.h5 --depths 1.5 --cg-tol 1e-300
expect_status cg 1
expect_err cg "double precision"
reject_err cg "not rigid"
