#!/bin/sh
# Instructions lavapipe's JIT'd shader code retires per render, a figure that
# does not move with the machine's speed (docs/performance.md, "Conversions
# through int, and instructions counted"):
#   bench/jit_instructions.sh NOISEGEN SPEC...
# One line per SPEC: the variant and millions of instructions per 512x512
# render (NOISEGEN_SIZE overrides the size). Each SPEC renders once under
# valgrind's callgrind on one lavapipe thread; the JIT code is what callgrind
# finds outside every object file. About a minute per variant, most of it
# glslang and LLVM under valgrind. Counts instructions, not time: a spill
# counts as an add does, so time on lavapipe what the count favours.
set -eu
if [ $# -lt 2 ]; then
  echo "usage: bench/jit_instructions.sh NOISEGEN SPEC..." >&2
  exit 2
fi
for tool in valgrind callgrind_annotate; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "bench/jit_instructions.sh: $tool not found (Debian package valgrind)" >&2
    exit 2
  fi
done
noisegen=$1
shift
size=${NOISEGEN_SIZE:-512x512}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# Mesa's and noisegen's caches off: a cached pipeline would make a second
# run differ from the first (the count is the same run after run without).
export MESA_SHADER_CACHE_DISABLE=true NOISEGEN_NO_CACHE=1 LP_NUM_THREADS=1
for spec in "$@"; do
  out="$scratch/callgrind.out"
  if ! valgrind --tool=callgrind --smc-check=all --callgrind-out-file="$out" \
    "$noisegen" bench --size "$size" --warmup 0 --repeat 1 --spec "$spec" \
    >"$scratch/log" 2>&1; then
    echo "bench/jit_instructions.sh: $spec: noisegen bench failed under valgrind:" >&2
    tail -n 3 "$scratch/log" >&2
    exit 1
  fi
  # JIT code has no object file: callgrind_annotate names it [???].
  callgrind_annotate --threshold=100 "$out" 2>/dev/null |
    awk -v spec="$spec" '/\?\?\?\]$/ { gsub(",", "", $1); total += $1 }
      END { printf "%-60s %8.2f\n", spec, total / 1e6 }'
done
