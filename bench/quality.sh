#!/bin/sh
# The measured tables of docs/quality.md, in one go:
#   bench/quality.sh [BUILD_DIR] [OUT_DIR] [IMAGE_DIR]
# Runs `noisegen analyze --spec NAME --json OUT_DIR/quality/NAME.json` with
# the default sample (4 slices of 2048x2048, 1/16 lattice unit per pixel,
# lavapipe) for every variant listed below, writes the report pictures of
# the seed's four presets to IMAGE_DIR/quality-PRESET.png, and prints the
# markdown tables (bench/quality_table.py) that docs/quality.md holds.
# BUILD_DIR defaults to build, OUT_DIR to bench, IMAGE_DIR to docs/images.
# The analysis is deterministic: on the same device the files do not change.
set -eu
build=${1:-build}
out=${2:-bench}/quality
images=${3:-docs/images}
noisegen=$build/cli/noisegen
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export XDG_CACHE_HOME="$scratch/cache"
mkdir -p "$out"

analyze() {  # NAME [PNG]
  set -- "$1" "${2:-}"
  if [ -n "$2" ]; then
    "$noisegen" analyze --spec "$1" --json "$out/$1.json" --png "$2" >"$scratch/table.txt"
  else
    "$noisegen" analyze --spec "$1" --json "$out/$1.json" >"$scratch/table.txt"
  fi
  echo "analyzed $1" >&2
}

analyze d3-sphere-perm-cubic-compute "$images/quality-original.png"
analyze d3-edge-perm-quintic-compute "$images/quality-improved.png"
analyze d3-corner-perm-quintic-compute "$images/quality-corner.png"
analyze d3-corner-mod61-quintic-compute "$images/quality-modified.png"
seed="d3-sphere-perm-cubic-compute d3-edge-perm-quintic-compute d3-corner-perm-quintic-compute
  d3-corner-mod61-quintic-compute"
hashes="d3-corner-mod289-quintic-compute d3-corner-pcg-quintic-compute
  d3-sphere-pcg-quintic-compute d3-edge-pcg-quintic-compute d3-edge-mod289-quintic-compute
  d3-corner-mod61-cubic-compute"
dims="d1-corner-mod61-quintic-compute d2-corner-mod61-quintic-compute d4-corner-mod61-quintic-compute
  d1-edge-perm-quintic-compute d2-edge-perm-quintic-compute d4-edge-perm-quintic-compute"
splits="d2-corner-mod61-quintic-texture d3-corner-mod61-quintic-factorized d3-edge-perm-quintic-table"
shaped="d3-corner-mod61-quintic-compute-fbm-o4-l2-g0.5 d3-corner-pcg-quintic-compute-fbm-o4-l2-g0.5
  d3-corner-mod61-quintic-compute-turbulence-o4-l2-g0.5
  d3-corner-mod61-quintic-compute-ridged-o4-l2-g0.5"
for name in $hashes $dims $splits $shaped; do analyze "$name"; done
for group in seed hashes dims splits shaped; do
  eval "names=\$$group"
  set --
  for name in $names; do set -- "$@" "$out/$name.json"; done
  echo "### $group"
  echo
  python3 "$(dirname "$0")/quality_table.py" "$@"
  echo
done
