#!/usr/bin/env bash
# The SPIR-V cache seen from the command line: a render stores one entry
# under $XDG_CACHE_HOME/noisegen and a second render gives the same bytes
# from it; --no-cache, NOISEGEN_NO_CACHE=1 and bench (which times the
# compile) leave the cache alone; a corrupt entry is rebuilt.
# Usage: cache_test.sh NOISEGEN_BINARY
set -euo pipefail
noisegen=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "cache test: FAIL: $*" >&2; exit 1; }
count() { find "$1" -name '*.spv' 2>/dev/null | wc -l; }

export XDG_CACHE_HOME="$work/off"
"$noisegen" render --size 64x64 --no-cache -o a.npy >out.txt
NOISEGEN_NO_CACHE=1 "$noisegen" render --size 64x64 -o b.npy >out.txt
"$noisegen" bench --spec d1-corner-mod61-quintic-compute --size 16x16 --repeat 1 >out.txt
[ "$(count off)" = 0 ] || fail "--no-cache, NOISEGEN_NO_CACHE=1 or bench wrote to the cache"

export XDG_CACHE_HOME="$work/on"
"$noisegen" render --size 64x64 -o c.npy >out.txt
[ "$(count on)" = 1 ] || fail "a render stored $(count on) entries, wanted 1"
[ "$(stat -c %a on/noisegen)" = 700 ] || fail "the cache folder is not private"
"$noisegen" render --size 64x64 -o d.npy >out.txt
cmp -s a.npy c.npy && cmp -s c.npy d.npy || fail "a cached render differs from a compiled one"
entry=$(find on -name '*.spv')
printf 'garbage' >"$entry"
"$noisegen" render --size 64x64 -o e.npy >out.txt
cmp -s a.npy e.npy || fail "a corrupt entry changed the render"
[ "$(head -c 5 "$entry")" = NGSPV ] || fail "the corrupt entry was not rebuilt"
"$noisegen" emit -o e.spv
"$noisegen" emit -o f.spv
cmp -s e.spv f.spv || fail "emit from the cache differs"
echo "cache test: passed"
