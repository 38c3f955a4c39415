# Duplicate delta_d values were neither rejected nor merged (20000 copies ran past 90 s):
# a list value must be distinct, checked at parse time.
source "$(dirname "$0")/lib/hostile.sh" "$@"
list=$(printf '1e-4, %.0s' {1..20000})
printf 'name = "dup"\n[packing]\ncells = 3\nconfigs = { C = 1 }\n[perturb]\ndelta_d = [%s1e-3]\n[stress]\ndepths = [1.0]\n' "$list" >w.toml
expect 2 timeout -k 5 20 "$G" run w.toml --quiet --out out
says 'perturb.delta_d[1]: = 0.0001 repeats element [0] (values must be distinct)'
expect 0 "$G" packing --cells 3 --remove 1 --out p.h5
expect 2 timeout -k 5 20 "$G" respond p.h5 --depths 1.0 --delta-d 1e-4,1e-3,1e-4
says '--delta-d[2]: = 0.0001 repeats element [0]'
absent out/results.h5 xdg-cache/greenpack
