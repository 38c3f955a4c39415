# A workflow name or configuration label that is not a safe name (".", "..", a tab, a
# newline, a slash, empty, too long) is refused before any work with exit 2 and
# file:line:column; nothing is written, in particular nothing outside results/.
source "$(dirname "$0")/lib/hostile.sh" "$@"
mkdir -p results
workflow() {  # workflow NAME_TOML CONFIGS_TOML
  printf 'name = %s\n[packing]\ncells = 3\nconfigs = %s\n[perturb]\ndelta_d = 1e-4\n[stress]\ndepths = [1.0]\n' "$1" "$2" >w.toml
}
for name in '".."' '"."' '"a\tb"' '"a\nb"' '"a/b"' '""' "\"$(printf 'n%.0s' {1..65})\""; do
  workflow "$name" '{ C = 1 }'
  expect 2 "$G" run w.toml --quiet
  says "w.toml:1:8: name: "
done
for label in '""' '"."' '"a/b"' '".."'; do
  workflow '"ok"' "{ $label = 1 }"
  expect 2 "$G" run w.toml --quiet
  says "w.toml:4:"
  says "configuration name"
done
absent results/ok summary.json profiles.csv results.h5 figures xdg-cache
[ -z "$(ls -A results)" ] || fail "results/ is not empty: $(ls -A results)"
