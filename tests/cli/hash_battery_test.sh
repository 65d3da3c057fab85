#!/usr/bin/env bash
# The short, fixed subset of the hash batteries (the long ones:
# bench/hash_battery.sh, results in bench/): each hash's 3D lattice stream
# from `noisegen analyze --hash-stream` through two dieharder tests,
# diehard_birthdays (-d 0) and sts_monobit (-d 100), 30 p-samples each.
# pcg must pass both, and the full-word hashes of issue 13 (xxhash32, pcg4d)
# diehard_birthdays (their whole battery: bench/hash-battery-d3.md); the
# hashes with a short period (perm 256, mod61 61) must fail at least one (the first already does: each stops there). Usage: hash_battery_test.sh NOISEGEN_BINARY
set -euo pipefail
noisegen=$1
fail() { echo "hash battery test: FAIL: $*" >&2; exit 1; }
[ -n "$(command -v dieharder)" ] || fail "dieharder is not installed (scripts/lib.sh installs it)"

verdict() {  # HASH TEST -> PASSED, WEAK or FAILED
  local line
  line=$("$noisegen" analyze --hash-stream "$1" --dim 3 -o - |
    dieharder -g 200 -d "$2" -p 30 2>&1 | grep -E '\|.*(PASSED|WEAK|FAILED)' | head -1) ||
    fail "$1: dieharder -d $2 printed no result"
  echo "hash battery test: $1 $line" >&2
  echo "$line" | grep -oE 'PASSED|WEAK|FAILED'
}

for hash_test in pcg:0 pcg:100 xxhash32:0 pcg4d:0; do
  hash=${hash_test%:*} test=${hash_test#*:}
  [ "$(verdict "$hash" "$test")" != FAILED ] || fail "$hash failed dieharder -d $test"
done
# A short-period hash fails the subset: stop at its first failure.
for hash in perm mod61; do
  failed=no
  for test in 0 100; do
    if [ "$(verdict "$hash" "$test")" = FAILED ]; then failed=yes; break; fi
  done
  [ "$failed" = yes ] || fail "$hash passed every test of the subset"
done
echo "hash battery test: pass"
