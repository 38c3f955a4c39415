# The analysis settings are checked before any work, exit 2 naming the key: a baseline word not
# in the list, a coarse-graining width above L/4 or not positive, a strip too narrow to hold a
# particle per coarse-graining width; and respond refuses the same through its flags.
source "$(dirname "$0")/lib/hostile.sh" "$@"
workflow() {  # cells = 3, M = 1: L = 4.17, L/4 = 1.04
  printf 'name = "cg"\n[packing]\ncells = 3\nconfigs = { C = 1 }\n[perturb]\ndelta_d = 1e-4\n[stress]\ndepths = [1.0]\n%s\n' "$1" >w.toml
}
workflow 'baseline = "zero"'
expect 2 "$G" run w.toml --quiet --out out
says 'w.toml:9:12: stress.baseline'
says 'global'
workflow 'profile_width = 2.0'
expect 2 "$G" run w.toml --quiet --out out
says 'w.toml:9:17: stress.profile_width: = 2 must lie in (0, L/4 = '
workflow 'coarse_graining = [0.5, 0.0]'
expect 2 "$G" run w.toml --quiet --out out
says 'stress.coarse_graining[1]'
workflow 'strip = 0.01'
expect 2 "$G" run w.toml --quiet --out out
says 'w.toml:9:9: stress.strip: = 0.01 holds about'
says 'per coarse-graining width'
absent out/results.h5 xdg-cache/greenpack
expect 0 "$G" packing --cells 3 --remove 1 --out p.h5
expect 2 "$G" respond p.h5 --depths 1.0 --baseline zero
says '--baseline'
says 'global'
expect 2 "$G" respond p.h5 --depths 1.0 --method foo
says '--method'
expect 2 "$G" respond p.h5 --depths 1.0 --coarse-graining 0.5,2.0
says '--coarse-graining'
says 'L/4'
