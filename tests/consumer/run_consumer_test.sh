#!/usr/bin/env bash
# The build-step contract, end to end: install noisegen to a prefix, build a
# separate project against its CMake package, run the shaders it generated and
# compare with `noisegen eval`, then check incremental behaviour, that
# library-form GLSL compiles when #included, and that spirv-val accepts every
# emitted module.
# Usage: run_consumer_test.sh NOISEGEN_BUILD_DIR REPOSITORY_ROOT
set -euo pipefail
build=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME="$work/cache"
fail() { echo "consumer test: FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >/dev/null
noisegen="$work/prefix/bin/noisegen"
cmake -S "$root/tests/consumer" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
ninja -C "$work/build" >/dev/null
"$work/build/consumer" >"$work/out.txt"

# 1. The consumer's values equal noisegen eval's at the same points.
for variant in "modified3 d3-corner-mod61-quintic-compute 3" "pcg2 d2-corner-pcg-quintic-compute 2"; do
  set -- $variant
  grep "^$1 " "$work/out.txt" | cut -d' ' -f2-$(($3 + 1)) >"$work/points-$1.txt"
  grep "^$1 " "$work/out.txt" | cut -d' ' -f$(($3 + 2)) >"$work/consumer-$1.txt"
  [ "$(wc -l <"$work/points-$1.txt")" -ge 20 ] || fail "$1: too few values"
  "$noisegen" eval --spec "$2" -i "$work/points-$1.txt" >"$work/eval-$1.txt"
  paste -d' ' "$work/consumer-$1.txt" "$work/eval-$1.txt" |
    awk -v name="$1" '{d = $1 - $2; if (d < 0) d = -d; if (d > 1e-6) {print name ": " $0; bad = 1}}
                      END {exit bad}' || fail "$1: consumer and eval differ"
done

# 2. A second build does nothing.
ninja -C "$work/build" -n | grep -q "no work to do" || fail "second build is not a no-op"

# 3. Touching one template regenerates exactly the shader that reads it.
touch "$work/prefix/share/noisegen/templates/hash/pcg.glsl"
plan=$(ninja -C "$work/build" -n)
echo "$plan" | grep -q "pcg2" || fail "touching pcg.glsl did not regenerate pcg2: $plan"
echo "$plan" | grep -q "modified3" && fail "touching pcg.glsl regenerated modified3: $plan"
# The regenerated header has the same bytes, so it keeps its timestamp and
# (CMake's custom commands restat) nothing is recompiled.
ninja -C "$work/build" -d explain 2>&1 | grep -q "Building CXX" && fail "an unchanged header caused a recompile"
ninja -C "$work/build" -n | grep -q "no work to do" || fail "build after regeneration is not a no-op"

# 4. Library-form GLSL compiles when #included from a user's shader.
for spec in d3-corner-mod61-quintic-compute d3-edge-perm-quintic-compute d4-sphere-pcg-cubic-compute; do
  "$noisegen" emit --spec "$spec" --as library --prefix my_ -o "$work/noise_lib.glsl"
  dim=${spec:1:1}
  vec=vec$dim
  cat >"$work/user.comp" <<SHADER
#version 450
#extension GL_GOOGLE_include_directive : require
#include "noise_lib.glsl"
layout(local_size_x = 8) in;
layout(std430, set = 1, binding = 0) writeonly buffer Out { float values[]; };
void main() {
  values[gl_GlobalInvocationID.x] = my_noise$dim($vec(gl_GlobalInvocationID.x) * 0.1);
}
SHADER
  glslangValidator -V --target-env vulkan1.0 "$work/user.comp" -o "$work/user.spv" >"$work/glslang.log" ||
    { cat "$work/glslang.log"; fail "library $spec does not compile when included"; }
  spirv-val --target-env vulkan1.0 "$work/user.spv" || fail "spirv-val rejects the user shader ($spec)"
done

# 5. spirv-val accepts every emitted module, for every registry variant.
"$noisegen" list variants | awk '/^  d/ {print $1}' >"$work/variants.txt"
{
  echo '{"outputs": ['
  awk -v dir="$work/spv" '{printf "%s{\"spec\": \"%s\", \"output\": \"%s/%s.spv\"}", (NR > 1 ? ",\n" : ""), $1, dir, $1}' "$work/variants.txt"
  echo ']}'
} >"$work/manifest.json"
mkdir -p "$work/spv"
"$noisegen" emit --manifest "$work/manifest.json"
count=0
for module in "$work"/spv/*.spv; do
  spirv-val --target-env vulkan1.0 "$module" || fail "spirv-val rejects $module"
  count=$((count + 1))
done
[ "$count" -eq "$(wc -l <"$work/variants.txt")" ] || fail "expected one module per variant"
echo "consumer test: passed ($count modules validated)"
