#!/usr/bin/env bash
# Regenerates docs/gallery: the paper's Figs. 1-7 (PNG and PDF) and the other rendering of the
# maps (fig2_pixels / fig2_particles, fig6 likewise), copied beside the contact sheet,
# docs/gallery/README.md.
# Usage: scripts/make-gallery.sh [BUILD_DIR] [OUT_DIR] [RUN_OPTION]...
#   runs workflows/paper.toml into OUT_DIR (stages come from the cache when present, so
#   rerunning on an existing results folder only redoes what changed, and always draws the
#   figures afresh); defaults: build, /tmp/greenpack-paper; RUN_OPTIONs go to `greenpack run`,
#   e.g. `--cache DIR` for the cache the results folder was made with.
# Usage: scripts/make-gallery.sh --from RESULTS [BUILD_DIR] [FIG_DIR]
#   draws the figures of an existing run's results folder with `greenpack render` into FIG_DIR
#   (default /tmp/greenpack-gallery), leaving RESULTS untouched (it may be read-only).
# Run from the repository root.
set -euo pipefail
if [[ "${1:-}" == --from ]]; then
  results=${2:?make-gallery: --from needs a results folder}
  build=${3:-build}
  figures=${4:-/tmp/greenpack-gallery}
  "$build/greenpack" --threads 2 render "$results" --figure fig1,fig2,fig3,fig4,fig5,fig6,fig7 \
    --format png,pdf --out "$figures"
else
  build=${1:-build}
  out=${2:-/tmp/greenpack-paper}
  shift $(( $# < 2 ? $# : 2 ))
  "$build/greenpack" --threads 2 run workflows/paper.toml --out "$out" "$@"
  figures="$out/figures"
fi
missing=()
for n in 1 2 3 4 5 6 7; do
  for ext in png pdf; do
    [[ -f "$figures/fig$n.$ext" ]] || missing+=("fig$n.$ext")
  done
done
if (( ${#missing[@]} )); then
  echo "make-gallery: $figures lacks ${missing[*]}; docs/gallery left as it was" >&2
  exit 1
fi
for n in 1 2 3 4 5 6 7; do
  for ext in png pdf; do
    cp "$figures/fig$n.$ext" "docs/gallery/fig$n.$ext"
  done
done
for alt in fig2_pixels fig2_particles fig6_pixels fig6_particles; do
  for ext in png pdf; do
    if [[ -f "$figures/$alt.$ext" ]]; then cp "$figures/$alt.$ext" "docs/gallery/$alt.$ext"; fi
  done
done
echo "make-gallery: docs/gallery updated from $figures"
