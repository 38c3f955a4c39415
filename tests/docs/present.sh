#!/usr/bin/env bash
# present.sh REPO: fails when a tracked document or source file speaks of the project's work
# history instead of its present ("issue 3", "the lead's decision"); history belongs in git
# and CHANGELOG.md. Prints every offence.
set -u
cd "$1" || exit 1
hits=$(git grep -nI -i -E '\bissues? #?[0-9]+\b|\bthe lead\b|\blead'"'"'s\b' -- . ':!CHANGELOG.md' ':!tests/docs')
if [ -n "$hits" ]; then
  echo "$hits" | sed 's/$/: speaks of history, not of the present/'
  exit 1
fi
echo "present: ok"
