#!/usr/bin/env bash
# Regenerates docs/gallery from workflows/paper.toml: runs the workflow (stages come from the
# cache when present) and copies the paper's Figs. 1-7 (PNG and PDF) beside the contact sheet,
# docs/gallery/README.md. Usage: scripts/make-gallery.sh [BUILD_DIR] [OUT_DIR]
# (defaults: build, /tmp/greenpack-paper). Run from the repository root.
set -euo pipefail
build=${1:-build}
out=${2:-/tmp/greenpack-paper}
"$build/greenpack" run workflows/paper.toml --threads 2 --out "$out"
for n in 1 2 3 4 5 6 7; do
  for ext in png pdf; do
    cp "$out/figures/fig$n.$ext" "docs/gallery/fig$n.$ext"
  done
done
for alt in fig2_pixels fig6_pixels; do
  for ext in png pdf; do
    if [[ -f "$out/figures/$alt.$ext" ]]; then cp "$out/figures/$alt.$ext" "docs/gallery/$alt.$ext"; fi
  done
done
echo "make-gallery: docs/gallery updated from $out/figures"
