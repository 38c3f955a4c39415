#!/usr/bin/env bash
# quick_commands.sh REPO GREENPACK_BINARY BUILD_DIR SCRATCH: runs every command the documents
# mark as quick, as written, and fails when one exits non-zero.
# The commands run in SCRATCH, which holds links to the repository's folders (workflows/,
# scripts/, docs/, bench/) and `build` -> BUILD_DIR, with `greenpack` first on PATH and the
# stage cache inside SCRATCH: they read the repository and write only under SCRATCH.
set -u
repo=$(cd "$1" && pwd -P)
binary=$2
build=$3
scratch=$4
rm -rf "$scratch"
mkdir -p "$scratch/bin"
for d in workflows scripts docs bench; do ln -s "$repo/$d" "$scratch/$d"; done
ln -s "$build" "$scratch/build"
ln -s "$binary" "$scratch/bin/greenpack"
export PATH="$scratch/bin:$PATH"
export XDG_CACHE_HOME="$scratch/cache"

commands=$scratch/commands.txt
: > "$commands"
cd "$repo" || exit 1
# Markdown: the lines of ```sh quick blocks, continuation lines joined.
for md in $(git ls-files '*.md'); do
  awk -v file="$md" '
    /^[[:space:]]*```/ { if (inblock) { inblock = 0; next }
                         if ($0 ~ /^[[:space:]]*```sh quick[[:space:]]*$/) { inblock = 1; start = 0 }
                         next }
    inblock { line = $0; sub(/^[[:space:]]+/, "", line)
              if (line == "" || line ~ /^#/) next
              if (!start) { start = NR; cmd = "" }
              if (line ~ /\\$/) { sub(/\\$/, "", line); cmd = cmd line " "; next }
              print file ":" start "\t" cmd line; start = 0 }
  ' "$md" >> "$commands"
done
# Workflow files: `# Quick: COMMAND`.
for toml in $(git ls-files 'workflows/*.toml'); do
  grep -n '^# Quick: ' "$toml" | sed "s|^\([0-9]*\):# Quick: |$toml:\1\t|" >> "$commands"
done

cd "$scratch" || exit 1
n=0
failed=0
while IFS=$'\t' read -r where cmd; do
  n=$((n + 1))
  start=$(date +%s)
  if bash -c "$cmd" > "$scratch/last.log" 2>&1 < /dev/null; then
    echo "ok   $(( $(date +%s) - start )) s  $where: $cmd"
  else
    echo "FAIL $where: $cmd"
    tail -n 15 "$scratch/last.log" | sed 's/^/     /'
    failed=$((failed + 1))
  fi
done < "$commands"
echo "quick commands: $n run, $failed failed"
[ "$n" -gt 0 ] && [ "$failed" = 0 ]
