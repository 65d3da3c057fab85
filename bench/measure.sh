#!/bin/sh
# The measurements of docs/performance.md, in one go:
#   bench/measure.sh [BUILD_DIR] [OUT_DIR] [LABEL] [DEVICE]
# BUILD_DIR defaults to build, OUT_DIR to bench, LABEL to lavapipe; DEVICE
# (an index or name part from `noisegen list`) defaults to noisegen's choice,
# lavapipe. Writes OUT_DIR/results-LABEL.json and .csv, then times the
# default variant alone, a 512x512 render end to end (10 runs) and the peak
# RSS of an 8192x8192 render. Extra bench options go in NOISEGEN_BENCH_ARGS
# (e.g. "--size 8192x8192 --repeat 10" on a GPU). Measure on an otherwise
# idle machine: the results record the load average they started under.
set -eu
build=${1:-build}
out=${2:-bench}
label=${3:-lavapipe}
device=${4:-}
noisegen=$build/cli/noisegen
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# Mesa's shader cache would otherwise land in ~/.cache and persist between
# runs; a fresh one per run keeps runs comparable.
export XDG_CACHE_HOME="$scratch/cache"
set --
if [ -n "$device" ]; then set -- --device "$device"; fi
args=${NOISEGEN_BENCH_ARGS:---size 2048x2048 --repeat 5}

echo "== load before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== full matrix with CPU peers"
# shellcheck disable=SC2086
"$noisegen" bench "$@" $args --cpu-peers \
  --json "$out/results-$label.json" --csv "$out/results-$label.csv"

echo "== the default variant alone"
# shellcheck disable=SC2086
"$noisegen" bench "$@" $args --spec d3-corner-mod61-quintic-compute

echo "== render 512x512 to .npy, end to end, 10 runs (seconds of wall time)"
for i in 1 2 3 4 5 6 7 8 9 10; do
  /usr/bin/time -f "%e" "$noisegen" render "$@" --size 512x512 -o "$scratch/r.npy" 2>&1 >/dev/null
done

echo "== render 8192x8192 to .npy: peak RSS"
/usr/bin/time -v "$noisegen" render "$@" --size 8192x8192 -o "$scratch/big.npy" 2>&1 >/dev/null |
  grep -E "Maximum resident set size|Elapsed \(wall clock\)"
