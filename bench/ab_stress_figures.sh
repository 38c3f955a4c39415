#!/usr/bin/env bash
# A/B measurement of the stress stage and the figure phase of two greenpack binaries on one
# workflow (docs/performance.md, "The stress stage and the figure phase"):
#
#   bench/ab_stress_figures.sh BIN_A BIN_B OUT REPS WORKFLOW.toml [--set KEY=VALUE ...]
#
# Relaxes the workflow's packings once (with A, cache OUT/packings), then runs the workflow
# REPS times with each binary, interleaved A, B, A, B, ..., each run from a fresh cache that
# holds only those packings, so every run computes its responses (perturb, stress) and draws
# its figures. Per run it prints the stress stage's time (summary.json "stage_seconds") and the
# figure phase's (the run's wall time after the summary: the process's time less summary.json
# "wall_seconds"), then the medians per binary.
#
# The first run of each binary is compared with the other's: every dataset of results.h5 and
# of each response file (h5diff, all but timings and the cache paths), summary.json's
# "analysis" (jq), and the decoded pixels of every PNG (zlib-inflated image data; metadata
# chunks skipped).
#
# Wall times on a shared machine are noisy: read the medians of the interleaved runs, and the
# load averages printed before and after.
set -euo pipefail
if [ $# -lt 5 ]; then
  sed -n 2,18p "$0"
  exit 2
fi
A=$(realpath "$1"); B=$(realpath "$2"); OUT=$3; REPS=$4; WORKFLOW=$5; shift 5
mkdir -p "$OUT"
OUT=$(realpath "$OUT")
echo "# load before: $(cut -d' ' -f1-3 /proc/loadavg)"
rm -rf "$OUT/packings"
"$A" run "$WORKFLOW" "$@" --set 'output.figures=["table"]' --out "$OUT/relax" --cache "$OUT/packings" --quiet >/dev/null
rm -f "$OUT"/packings/response-*.h5

: >"$OUT/times.txt"
for ((k = 1; k <= REPS; ++k)); do
  for side in a b; do
    bin=$A; [ $side = b ] && bin=$B
    run=$OUT/$side$k
    rm -rf "$run" "$run.cache"
    mkdir -p "$run.cache"
    cp "$OUT"/packings/packing-*.h5 "$run.cache/"
    t0=$(date +%s.%N)
    "$bin" run "$WORKFLOW" "$@" --out "$run" --cache "$run.cache" --quiet >/dev/null
    t1=$(date +%s.%N)
    stress=$(jq .stage_seconds.stress "$run/summary.json")
    figures=$(echo "$t1 - $t0 - $(jq .wall_seconds "$run/summary.json")" | bc)
    echo "$side $k stress $stress figures $figures" | tee -a "$OUT/times.txt"
  done
done
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2)}'; }
for side in a b; do
  echo "# $side: stress stage median $(awk -v s=$side '$1 == s {print $4}' "$OUT/times.txt" | median) s," \
       "figure phase median $(awk -v s=$side '$1 == s {print $6}' "$OUT/times.txt" | median) s over $REPS runs"
done
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"

# The objects of two HDF5 files that differ, but for timings and the runs' own cache paths.
h5same() {
  { h5diff -r "$1" "$2" || true; } | awk '/^(attribute|dataset):/ {name = $0} /differences found/ && $1 != "0" &&
    name !~ /seconds|cache_dir|packing_file|response_file/ {print "  " name; bad = 1} END {exit bad}'
}
same=yes
h5same "$OUT/a1/results.h5" "$OUT/b1/results.h5" || { echo "results.h5 differs"; same=no; }
for fa in "$OUT"/a1.cache/response-*.h5; do
  fb="$OUT/b1.cache/$(basename "$fa")"
  [ -e "$fb" ] || { echo "no $(basename "$fa") in B's cache"; same=no; continue; }
  h5same "$fa" "$fb" || { echo "$(basename "$fa") differs"; same=no; }
done
cmp -s <(jq -S .analysis "$OUT/a1/summary.json") <(jq -S .analysis "$OUT/b1/summary.json") ||
  { echo "summary.json analysis differs"; same=no; }
python3 - "$OUT/a1/figures" "$OUT/b1/figures" <<'EOF' || same=no
import pathlib, struct, sys, zlib
def pixels(path):
    data = path.read_bytes()
    pos, head, idat = 8, b"", b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if kind == b"IHDR": head = data[pos + 8:pos + 8 + n]
        if kind == b"IDAT": idat += data[pos + 8:pos + 8 + n]
        pos += 12 + n
    return head, zlib.decompress(idat)
a, b = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
names = sorted(p.name for p in a.glob("*.png"))
other = sorted(p.name for p in b.glob("*.png"))
bad = [n for n in names if n not in other or pixels(a / n) != pixels(b / n)]
bad += [n for n in other if n not in names]
print(f"# PNGs: {len(names)} compared, {len(bad)} differ" + ("".join("\n  " + n for n in bad)))
sys.exit(1 if bad else 0)
EOF
echo "# A and B agree: $same"

[ $same = yes ]
