#!/usr/bin/env bash
# links.sh REPO: fails when a tracked Markdown file links to a missing file or to one outside
# the repository, or when any tracked file names a path outside it (../shared, /work/, an
# absolute home path). Prints every offence, not only the first.
set -u
repo=$(cd "$1" && pwd -P)
cd "$repo" || exit 1
bad=0
offence() { echo "$1"; bad=1; }

while IFS= read -r md; do
  dir=$(dirname "$md")
  # Inline links and images: ](target) with an optional title; anchors and URLs are skipped.
  while IFS= read -r hit; do
    line=${hit%%:*}
    target=${hit#*:}
    target=${target#](}
    target=${target%)}
    target=${target%% *}
    target=${target%%#*}
    case $target in ''|http://*|https://*|mailto:*) continue ;; esac
    resolved=$(realpath -m "$dir/$target")
    case $resolved in
      "$repo"|"$repo"/*) [ -e "$resolved" ] || offence "$md:$line: link to a missing file: $target" ;;
      *) offence "$md:$line: link outside the repository: $target" ;;
    esac
  done < <(grep -no '](\([^)]*\))' "$md")
done < <(git ls-files '*.md')

# Paths outside the repository, in any tracked text file (this script excepted).
while IFS= read -r hit; do
  offence "$hit: refers outside the repository"
done < <(git grep -nI -e '\.\./shared' -e 'PROTOCOL\.md' -e '/work/' -e '/home/[a-z]' -- . ':!tests/docs/links.sh')

[ $bad = 0 ] && echo "links: ok ($(git ls-files '*.md' | wc -l) Markdown files)"
exit $bad
