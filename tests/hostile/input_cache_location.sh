# `run --out X` put the stage cache in X/../cache, outside the folder the user named. The
# cache is the user's ($XDG_CACHE_HOME/greenpack) unless --cache says otherwise, and nothing
# is written beside X.
source "$(dirname "$0")/lib/hostile.sh" "$@"
printf 'name = "c"\n[packing]\ncells = 3\nconfigs = { C = 1 }\n[perturb]\n[stress]\ndepths = [1.0]\n' >w.toml
mkdir -p parent
expect 0 "$G" run w.toml --quiet --out parent/X
[ "$(ls -A parent)" = "X" ] || fail "beside X: $(ls -A parent)"
ls xdg-cache/greenpack/packing-*.h5 >/dev/null 2>&1 || fail "no packing in \$XDG_CACHE_HOME/greenpack"
expect 0 "$G" run w.toml --quiet --out parent/Y --cache mine
ls mine/packing-*.h5 >/dev/null 2>&1 || fail "--cache was not used"
[ "$(ls -A parent)" = "$(printf 'X\nY')" ] || fail "beside X and Y: $(ls -A parent)"
