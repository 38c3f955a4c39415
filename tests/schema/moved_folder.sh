#!/usr/bin/env bash
# A results folder still renders after it is moved: paths inside results.h5 are relative to
# the results folder, and a realisation file they no longer reach is found in the stage cache
# the run recorded. Both layouts: the cache beside the folder (the relative path breaks when
# the folder moves) and the cache inside it (the relative path moves along). The schematic
# needs a packing file, so it is drawn only if the file is found.
source "$(dirname "$0")/../hostile/lib/hostile.sh" "$@"
set -e
binary=$GP
tiny_workflow w.toml
sed -i 's/configs = .*/configs = { C2 = 5 }/; s/realisations = 2/realisations = 1/' w.toml
for layout in beside inside; do
  cache=$layout-cache
  [[ $layout == inside ]] && cache=$layout/cache
  "$binary" --threads 2 run w.toml --out "$layout" --cache "$cache" --quiet
  mkdir -p moved/deeper
  mv "$layout" "moved/deeper/$layout"
  "$binary" --threads 2 render "moved/deeper/$layout" --figure schematic --format png --schematic-pixels 64 --quiet \
    > "$layout.out" 2> "$layout.err" || fail "$layout: render of the moved folder failed: $(cat "$layout.err")"
  ls "moved/deeper/$layout"/figures/*schematic*.png > /dev/null 2>&1 ||
    fail "$layout: no schematic drawn from the moved folder: $(cat "$layout.err")"
done
echo "both moved folders render"
