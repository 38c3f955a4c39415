#!/usr/bin/env bash
# Temporary files of writers that died (kill -9) are removed by the next run, in the output
# folder, its figures/ and the cache; those of a live process and files that only look alike
# (a user's notes.tmp) are kept.
source "$(dirname "$0")/lib/hostile.sh" "$@"

tiny_workflow w.toml
gp first run w.toml --out out --cache cache --quiet
expect_status first 0
dead=$(dead_pid)
mkdir -p out/figures
stale=(cache/packing-0123456789abcdef.h5.tmp.$dead cache/response-0123456789abcdef.h5.tmp.$dead.7
       out/summary.json.tmp.$dead out/results.h5.tmp.$dead.0 out/figures/maps_C2.png.tmp
       out/figures/profiles.png.plplot.tmp)
kept=(cache/packing-fedcba9876543210.h5.tmp.$$.1 out/notes.tmp out/figures/sketch.tmp)
for f in "${stale[@]}" "${kept[@]}"; do echo partial > "$f"; done
gp second run w.toml --out out --cache cache
expect_status second 0
for f in "${stale[@]}"; do [[ ! -e $f ]] || fail "stale $f was not removed"; done
for f in "${kept[@]}"; do [[ -e $f ]] || fail "$f was removed"; done
expect_err second "temporary files of ended runs"
