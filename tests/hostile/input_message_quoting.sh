# User text echoed in a message is quoted and cut: a NUL does not cut the message, and a
# 1 MB name (the largest a workflow file of at most 1 MiB holds) does not flood stderr.
source "$(dirname "$0")/lib/hostile.sh" "$@"
printf 'name = "a\\u0000b"\n[packing]\ncells = 3\nconfigs = { C = 1 }\n[perturb]\n[stress]\ndepths = [1.0]\n' >nul.toml
expect 2 "$G" run nul.toml --quiet
says 'name: "a\0b" contains "\0"'
says '(a name is 1 to 64 characters'
{ printf 'name = "'; head -c 1000000 /dev/zero | tr '\0' 'n'; printf '"\n[packing]\ncells = 3\nconfigs = { C = 1 }\n[perturb]\n[stress]\ndepths = [1.0]\n'; } >huge.toml
expect 2 "$G" run huge.toml
says '(1000000 bytes)'
[ "$(wc -c <"$LOG")" -lt 2000 ] || fail "the message has $(wc -c <"$LOG") bytes"
# The same for an unknown key.
{ printf 'name = "k"\n"'; head -c 500000 /dev/zero | tr '\0' 'k'; printf '" = 1\n[packing]\ncells = 3\nconfigs = { C = 1 }\n'; } >key.toml
expect 2 "$G" run key.toml --quiet
says 'unknown key'
[ "$(wc -c <"$LOG")" -lt 2000 ] || fail "the message has $(wc -c <"$LOG") bytes"
rm -f huge.toml key.toml
