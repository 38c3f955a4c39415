#!/usr/bin/env bash
# Regenerates docs/gallery from workflows/paper.toml: runs the workflow into OUT_DIR (stages come
# from the cache when present, so rerunning on an existing results folder only redoes what
# changed, and always draws the figures afresh) and copies the paper's Figs. 1-7 (PNG and PDF)
# and the other rendering of the maps (fig2_pixels / fig2_particles, fig6 likewise) beside the
# contact sheet, docs/gallery/README.md.
# Usage: scripts/make-gallery.sh [BUILD_DIR] [OUT_DIR] [RUN_OPTION]...
# (defaults: build, /tmp/greenpack-paper); RUN_OPTIONs go to `greenpack run`, e.g.
# `--cache DIR` for the cache the results folder was made with. Run from the repository root.
set -euo pipefail
build=${1:-build}
out=${2:-/tmp/greenpack-paper}
shift $(( $# < 2 ? $# : 2 ))
"$build/greenpack" --threads 2 run workflows/paper.toml --out "$out" "$@"
missing=()
for n in 1 2 3 4 5 6 7; do
  for ext in png pdf; do
    [[ -f "$out/figures/fig$n.$ext" ]] || missing+=("fig$n.$ext")
  done
done
if (( ${#missing[@]} )); then
  echo "make-gallery: $out/figures lacks ${missing[*]}; docs/gallery left as it was" >&2
  exit 1
fi
for n in 1 2 3 4 5 6 7; do
  for ext in png pdf; do
    cp "$out/figures/fig$n.$ext" "docs/gallery/fig$n.$ext"
  done
done
for alt in fig2_pixels fig2_particles fig6_pixels fig6_particles; do
  for ext in png pdf; do
    if [[ -f "$out/figures/$alt.$ext" ]]; then cp "$out/figures/$alt.$ext" "docs/gallery/$alt.$ext"; fi
  done
done
echo "make-gallery: docs/gallery updated from $out/figures"
