# Sizes derived from the parameters are checked before any work: pixel = 1e-4 asked for tens
# of GB and died of a bare bad_alloc. Exit 2 naming the key and the size.
source "$(dirname "$0")/lib/hostile.sh" "$@"
workflow() {
  printf 'name = "sizes"\n[packing]\ncells = 3\nconfigs = { C = 1 }\n[perturb]\ndelta_d = 1e-4\n[stress]\ndepths = [1.0]\n%s\n' "$1" >w.toml
}
workflow 'pixel = 1e-4'
expect 2 "$G" run w.toml --quiet --out out
says 'w.toml:9:9: stress.pixel: = 0.0001 gives face maps of'
absent out/results.h5 xdg-cache/greenpack
expect 0 "$G" packing --cells 3 --remove 1 --out p.h5
expect 2 "$G" respond p.h5 --depths 1.0 --pixel 1e-4
says '--pixel: = 0.0001 gives face maps of'
