#!/usr/bin/env bash
# The short, fixed subset of the hash batteries (the long ones:
# bench/hash_battery.sh, results in bench/): each hash's 3D lattice stream
# from `noisegen analyze --hash-stream` through two dieharder tests,
# diehard_birthdays (-d 0) and sts_monobit (-d 100), 30 p-samples each.
# pcg must pass both; the hashes with a short period (perm 256, mod61 61)
# must fail at least one. Usage: hash_battery_test.sh NOISEGEN_BINARY
set -euo pipefail
noisegen=$1
fail() { echo "hash battery test: FAIL: $*" >&2; exit 1; }
[ -n "$(command -v dieharder)" ] || fail "dieharder is not installed (scripts/lib.sh installs it)"

verdicts() {  # HASH -> one verdict per test, space separated
  local hash=$1 test line
  for test in 0 100; do
    line=$("$noisegen" analyze --hash-stream "$hash" --dim 3 -o - |
      dieharder -g 200 -d "$test" -p 30 2>&1 | grep -E '\|.*(PASSED|WEAK|FAILED)' | head -1) ||
      fail "$hash: dieharder -d $test printed no result"
    echo "hash battery test: $hash $line" >&2
    echo "$line" | grep -oE 'PASSED|WEAK|FAILED'
  done | tr '\n' ' '
}

pcg=$(verdicts pcg)
case "$pcg" in *FAILED*) fail "pcg failed: $pcg" ;; esac
for hash in perm mod61; do
  result=$(verdicts "$hash")
  case "$result" in *FAILED*) ;; *) fail "$hash passed every test of the subset: $result" ;; esac
done
echo "hash battery test: pass"
