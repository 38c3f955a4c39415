# Command-line values are checked like workflow keys: --seed -1 became 2^64 - 1, --f-tol -1
# or nan were ignored, --out '' wrote nothing and exited 0. Exit 2 naming the flag.
source "$(dirname "$0")/lib/hostile.sh" "$@"
expect 2 "$G" packing --cells 3 --seed -1
says '--seed: = -1 must be >= 0'
expect 0 "$G" packing --cells 3 --remove 1 --out p.h5
for v in -1 nan; do
  expect 2 "$G" respond p.h5 --depths 1.0 --f-tol "$v"
  says "--f-tol: = $v must lie in (0, 1]"
done
expect 2 "$G" packing --cells 3 --out ''
says '--out: must not be empty'
expect 2 "$G" respond p.h5 --depths 1.0 --out ''
says '--out: must not be empty'
printf 'name = "e"\n[packing]\ncells = 3\nconfigs = { C = 1 }\n' >w.toml
expect 2 "$G" run w.toml --out ''
says '--out: must not be empty'
absent results xdg-cache/greenpack
