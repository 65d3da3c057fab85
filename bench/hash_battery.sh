#!/bin/sh
# The hash test batteries of docs/quality.md, in one go:
#   bench/hash_battery.sh [BUILD_DIR] [OUT_DIR] [DIM] [TESTS]
# For every hash of the registry (the first column of `noisegen analyze
# --hashes`), pipes its output stream over the DIM-dimensional lattice
# (`noisegen analyze --hash-stream`: cells in render order, each hash's
# leading digits packed into 32-bit words) into dieharder, one test at a
# time, reading raw words from stdin (-g 200). TESTS is a list of dieharder
# test numbers, or "all" for dieharder's whole battery (-a, every ntuple;
# hours). The default is every test dieharder rates "Good", once each at its
# default settings, except three: 17 (Marsaglia-Tsang GCD ran past 15
# minutes for one hash on this 2-core machine), 201 (rgb_minimum_distance,
# past 90 s) and 200 (rgb_bitdist, which needs an ntuple: -a runs it). Writes OUT_DIR/hash-battery-dDIM.txt (dieharder's result
# lines per hash) and OUT_DIR/hash-battery-dDIM.md (passed / weak / failed
# per hash), and OUT_DIR/hash-measures.txt (`noisegen analyze --hashes` for
# dims 1-4). BUILD_DIR defaults to build, OUT_DIR to bench, DIM to 3.
# HASHES="xxhash32 pcg4d" runs only those hashes: their sections of an
# existing OUT_DIR/hash-battery-dDIM.txt are replaced (the other hashes'
# kept, so a new registry hash costs its own battery, not every hash's) and
# the summary is rewritten from the whole file.
set -eu
build=${1:-build}
out=${2:-bench}
dim=${3:-3}
tests=${4:-0 1 2 3 4 8 9 10 11 12 13 15 16 100 101 102 202 203 204 205 206 207 208 209}
noisegen=$build/cli/noisegen
[ -n "$(command -v dieharder)" ] || { echo "hash_battery.sh: dieharder is not installed" >&2; exit 1; }
raw=$out/hash-battery-d$dim.txt
summary=$out/hash-battery-d$dim.md
hashes=${HASHES:-$("$noisegen" analyze --hashes --dim 1 | awk 'NR > 1 { print $1 }')}

: >"$out/hash-measures.txt"
for d in 1 2 3 4; do
  echo "== noisegen analyze --hashes --dim $d" >>"$out/hash-measures.txt"
  "$noisegen" analyze --hashes --dim "$d" >>"$out/hash-measures.txt"
done

if [ -n "${HASHES:-}" ] && [ -f "$raw" ]; then
  # Keep the header and every section but those about to be rerun.
  kept=$(awk -v drop=" $HASHES " '/^== / { skip = index(drop, " " $2 " ") > 0 } !skip' "$raw")
  printf '%s\n' "$kept" >"$raw"
else
  {
    echo "# dieharder $(dieharder -l 2>&1 | sed -n 's/.*dieharder version \([^ ]*\).*/\1/p' | head -1)," \
      "$dim-D lattice streams of noisegen $("$noisegen" --version | cut -d' ' -f2), tests: $tests"
  } >"$raw"
fi
for hash in $hashes; do
  echo "== $hash" >>"$raw"
  if [ "$tests" = all ]; then
    "$noisegen" analyze --hash-stream "$hash" --dim "$dim" -o - | dieharder -g 200 -a 2>&1 |
      grep -E '\|.*(PASSED|WEAK|FAILED)' >>"$raw" || true
    continue
  fi
  for t in $tests; do
    "$noisegen" analyze --hash-stream "$hash" --dim "$dim" -o - | dieharder -g 200 -d "$t" 2>&1 |
      grep -E '\|.*(PASSED|WEAK|FAILED)' >>"$raw" || true
  done
done

{
  echo "| hash | passed | weak | failed | results |"
  echo "|---|---|---|---|---|"
  awk '/^== / { hash = $2; order[++n] = hash; next }
       /PASSED/ { passed[hash]++ } /WEAK/ { weak[hash]++ } /FAILED/ { failed[hash]++ }
       END { for (i = 1; i <= n; i++) { h = order[i];
               printf "| %s | %d | %d | %d | %d |\n", h, passed[h], weak[h], failed[h],
                      passed[h] + weak[h] + failed[h] } }' "$raw"
} >"$summary"
cat "$summary"
