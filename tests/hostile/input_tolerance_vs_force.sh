# Tolerances at or above the source force F = k delta_d / 2 gave an identically zero
# nonlinear response with exit 0. Every tolerance that shapes the response must be at most
# 1e-3 F (workflows/README.md): exit 2 naming the key and the numbers, before any work.
source "$(dirname "$0")/lib/hostile.sh" "$@"
printf 'name = "soft"\n[packing]\ncells = 3\nk = 1e-6\nconfigs = { C = 1 }\n[perturb]\ndelta_d = 1e-4\nmethod = "nonlinear"\n[stress]\ndepths = [1.0]\n' >soft.toml
expect 2 "$G" run soft.toml --quiet --out out
says 'relax.f_tol: = 1e-13 must be at most 0.001 F = 5e-14'
absent out/results.h5 xdg-cache/greenpack
expect 2 "$G" run soft.toml --quiet --out out --set relax.f_tol=1e-19
says 'perturb.f_tol: = 1e-10 (the default of accuracy = "default") must be at most 0.001 F = 5e-14'
expect 0 "$G" packing --cells 3 --remove 1 --out p.h5
expect 2 "$G" respond p.h5 --depths 1.0 --method nonlinear --f-tol 1e-4
says '--f-tol: = 0.0001 must be at most 0.001 F = 5e-08'
expect 0 "$G" packing --cells 3 --remove 1 --f-tol 1e-2 --out loose.h5
expect 2 "$G" respond loose.h5 --depths 1.0
says 'loose.h5: f_tol: = 0.01 must be at most 0.001 F = 5e-08'
expect 0 "$G" respond p.h5 --depths 1.0 --method nonlinear
