# Values that do not fit the box (pixel, strip, slab, Gaussian width beyond their bounds in L,
# a box too small for the minimum image) were rejected only after relaxing, with exit 1 and
# no file:line:column. Exit 2 at parse time; nothing is computed or cached.
source "$(dirname "$0")/lib/hostile.sh" "$@"
workflow() {  # cells = 3, M = 1: L = 4.17
  printf 'name = "box"\n[packing]\ncells = %s\nconfigs = { C = %s }\n[perturb]\ndelta_d = 1e-4\n[stress]\ndepths = [%s]\n%s\n' "$1" "$2" "$3" "$4" >w.toml
}
for line in 'pixel = 2.5' 'strip = 4.5' 'slab = 4.5' 'gaussian_width = 0.5'; do
  workflow 3 1 1.0 "$line"
  expect 2 "$G" run w.toml --quiet --out out
  says "w.toml:9:"
  says "stress.${line%% *}: = "
  says "(configuration C, the smallest box)"
done
# Coarse-graining widths that fit L/4 = 0.35 of this box, so that the minimum image decides.
workflow 1 0 0.5 'profile_width = 0.3
coarse_graining = [0.3]'
expect 2 "$G" run w.toml --quiet --out out
says 'w.toml:3:9: packing.cells: = 1 gives configuration C a box of L = 1.41325 d, too small for the minimum image'
absent out/results.h5 xdg-cache/greenpack
