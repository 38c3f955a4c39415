#!/usr/bin/env bash
# A cache that cannot be written is used as it is: stages found there are read, the others are
# computed, and nothing is thrown away: the run succeeds with one warning. As root the cache is
# a read-only bind mount (root ignores file modes); otherwise its modes are read-only.
source "$(dirname "$0")/lib/hostile.sh" "$@"

tiny_workflow w.toml
gp first run w.toml --out first --cache cache --quiet
expect_status first 0
# More realisations: two new packings per configuration are needed.
sed -i 's/realisations = 2/realisations = 4/' w.toml
if [[ $(id -u) == 0 ]]; then
  mkdir ro
  mount --bind cache ro 2> /dev/null && mount -o remount,ro,bind ro 2> /dev/null || skip "cannot mount read-only"
  trap 'umount "$SCRATCH/ro"' EXIT
else
  chmod -R a-w cache
  trap 'chmod -R u+w "$SCRATCH/cache"' EXIT
  ln -s cache ro
fi
gp second run w.toml --out second --cache ro
expect_status second 0
(( $(grep -c "warning" second.err) == 1 )) || fail "expected one warning: $(cat second.err)"
expect_err second "going on without storing stages"
expect_err second "relax: cached 4 computed 4"
[[ -s second/results.h5 ]] || fail "no results"
