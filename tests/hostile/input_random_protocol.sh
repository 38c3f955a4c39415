# The random packing protocol's keys (docs/jamming.md) are checked before any work: phi above
# what the protocol offers, a box too small for the particle count, a dispersity not in the
# list, an odd bidisperse count, the FCC-only keys (and sites removed) with "random", and the
# random-only keys with the FCC protocol. Exit 2 naming the key or flag, nothing written.
source "$(dirname "$0")/lib/hostile.sh" "$@"
# A valid random workflow: 64 particles, packings only. EXTRA lines go into [packing].
workflow() {
  printf 'name = "jam"\n[packing]\nprotocol = "random"\nparticles = 64\nphi = 0.72\nconfigs = { J = 0 }\n%s\n[ensemble]\nrealisations = 1\n' "$1" >w.toml
}
bad() {  # EXTRA_TOML EXPECTED_MESSAGE
  workflow "$1"
  expect 2 "$G" run w.toml --quiet --out out
  says "$2"
  absent out xdg-cache/greenpack
}
bad 'dispersity = "tridisperse"' 'packing.dispersity'
says '"mono", "bidisperse"'
bad 'cells = 4' 'w.toml:7:9: packing.cells: applies to the fcc-vacancies protocol only'
workflow 'dispersity = "bidisperse"'
expect 0 "$G" run w.toml --quiet --out bi
rm -rf bi xdg-cache
workflow ''
sed -i 's/particles = 64/particles = 65/; s/\[packing\]/[packing]\ndispersity = "bidisperse"/' w.toml
expect 2 "$G" run w.toml --quiet --out out
says 'packing.particles: = 65 is odd'
absent out xdg-cache/greenpack
workflow ''
expect 2 "$G" run w.toml --quiet --out out --set packing.phi=0.85
says 'packing.phi: = 0.85 is above 0.8, the densest the random protocol offers'
expect 2 "$G" run w.toml --quiet --out out --set packing.particles=8
says 'packing.particles: = 8 gives a box of L ='
says 'too small for the minimum image'
expect 2 "$G" run w.toml --quiet --out out --set 'packing.configs={ J = 0, K = 0 }'
says 'packing.configs: the random protocol makes one configuration per workflow'
expect 2 "$G" run w.toml --quiet --out out --set 'packing.configs={ J = 5 }'
says 'packing.configs: the random protocol makes one configuration per workflow'
absent out xdg-cache/greenpack
# The FCC protocol refuses the random-only keys.
printf 'name = "fcc"\n[packing]\ncells = 3\nparticles = 100\nconfigs = { C = 1 }\n' >f.toml
expect 2 "$G" run f.toml --quiet --out out
says 'f.toml:4:13: packing.particles: applies to the random protocol only'
# The packing command: the same checks, naming the flags.
expect 2 "$G" packing --protocol random --particles 64 --phi 0.9 --out p.h5
says '--phi: = 0.9 is above 0.8'
expect 2 "$G" packing --protocol random --particles 63 --dispersity bidisperse --out p.h5
says '--particles: = 63 is odd'
expect 2 "$G" packing --protocol random --cells 4 --out p.h5
says '--cells: applies to the fcc-vacancies protocol only'
expect 2 "$G" packing --protocol random --remove 3 --out p.h5
says '--remove: applies to the fcc-vacancies protocol only'
expect 2 "$G" packing --dispersity bidisperse --cells 3 --out p.h5
says '--dispersity: applies to the random protocol only'
expect 2 "$G" packing --protocol random --dispersity poly --out p.h5
says '--dispersity'
absent p.h5
# And the valid run writes the statistics the protocol adds.
workflow ''
expect 0 "$G" run w.toml --quiet --out ok
grep -q '"pressure"' ok/summary.json || fail "summary.json lacks the pressure"
grep -q '"delta_z"' ok/summary.json || fail "summary.json lacks delta_z"
