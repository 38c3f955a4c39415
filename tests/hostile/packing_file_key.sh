#!/usr/bin/env bash
# The workflow key packing.file: bad input is refused before any work with exit 2, naming the
# key and the file (a missing file, a file no packing reader takes, the keys it contradicts:
# packing.cells, packing.configs, more than one realisation of its one packing, and a contact
# law other than the one a packing file records), and a
# good file, named relative to the workflow file from another working folder, runs as the
# workflow's one configuration named by the file's stem.
source "$(dirname "$0")/lib/hostile.sh" "$@"

mkdir -p study/in elsewhere
tiny_packing study/in/mine.h5
# The tiny workflow of one realisation with packing.file in place of cells and configs.
file_workflow() {
  tiny_workflow "$1"
  sed -i "/^cells = /d; /^configs = /d; s/^realisations = 2/realisations = 1/; s|^\[packing\]|[packing]\nfile = \"$2\"|" "$1"
}

file_workflow study/missing.toml in/nothing.h5
gp missing run study/missing.toml --out out-missing --cache cache
expect_status missing 2
expect_err missing "packing.file"
expect_err missing "in/nothing.h5: no such file"
absent out-missing

printf 'not a packing\n' > study/in/notes.txt
file_workflow study/notes.toml in/notes.txt
gp notes run study/notes.toml --out out-notes --cache cache
expect_status notes 2
expect_err notes "packing.file"
expect_err notes "notes.txt: not a packing file greenpack reads"

for key in "cells = 3" "configs = { C2 = 5 }"; do
  name=${key%% *}
  file_workflow study/$name.toml in/mine.h5
  sed -i "s|^file = .*|&\n$key|" study/$name.toml
  gp $name run study/$name.toml --out out-$name --cache cache
  expect_status $name 2
  expect_err $name "packing.$name: cannot be given with packing.file = \"in/mine.h5\""
done

file_workflow study/two.toml in/mine.h5
sed -i 's/^realisations = 1/realisations = 2/' study/two.toml
gp two run study/two.toml --out out-two --cache cache
expect_status two 2
expect_err two "ensemble.realisations: must be 1 with packing.file"
absent cache

# A greenpack packing file records its contact law: the workflow must use it.
tiny_packing study/in/hertz.h5 --law hertz
file_workflow study/law.toml in/hertz.h5
gp law run study/law.toml --out out-law --cache cache
expect_status law 2
expect_err law "packing.file: the file records the contact law \"hertz\""
sed -i 's|^file = .*|&\nlaw = "hertz"|' study/law.toml
gp law_given run study/law.toml --out out-law --cache cache-law --quiet
expect_status law_given 0

# The good file, relative to study/ (not to the working folder elsewhere/).
file_workflow study/good.toml in/mine.h5
cd elsewhere
gp good run ../study/good.toml --out out --cache cache --quiet
expect_status good 0
configs=$(python3 -c 'import json, sys; print([(c["name"], c["realisations_ok"]) for c in json.load(open(sys.argv[1]))["configs"]])' out/summary.json)
[[ $configs == "[('mine', 1)]" ]] || fail "good: summary.json has the configurations $configs"
echo "packing.file: bad input refused, a good file run"
