#!/usr/bin/env bash
# Reliability checks that need a shell around the binary: a render killed
# with SIGKILL part-way, determinism across lavapipe thread counts, progress
# only on a terminal, bounded memory at 16384x16384, exact hashes far from
# the origin. Usage: reliability_test.sh NOISEGEN_BINARY
set -euo pipefail
noisegen=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME="$work/cache"
cd "$work"
fail() { echo "reliability test: FAIL: $*" >&2; exit 1; }
say() { echo "reliability test: $*"; }

# 1. SIGKILL part-way: the previous file stays untouched, or there is none;
#    never a partial one. (A killed run cannot remove its temporary
#    .NAME.tmp-XXXXXX; that name never collides with the output.)
printf 'previous content' >kept.npy
"$noisegen" render --size 8192x8192 -o kept.npy -o fresh.npy >/dev/null &
pid=$!
sleep 1.0
kill -KILL "$pid" 2>/dev/null || fail "the render finished before it could be killed; make it larger"
wait "$pid" 2>/dev/null || true
[ "$(cat kept.npy)" = "previous content" ] || fail "kept.npy changed after SIGKILL"
[ ! -e fresh.npy ] || fail "fresh.npy exists after SIGKILL"
for leftover in .*.tmp-*; do
  [ -e "$leftover" ] || continue
  case "$leftover" in .kept.npy.tmp-* | .fresh.npy.tmp-*) ;; *) fail "unexpected file $leftover" ;; esac
done
rm -f .*.tmp-* kept.npy
say "SIGKILL left the previous file untouched and no partial output"

# 2. Byte-identical outputs across runs and lavapipe thread counts.
for threads in 1 2; do
  LP_NUM_THREADS=$threads "$noisegen" render --preset improved --size 300x200 \
    -o "t$threads.exr" -o "t$threads.png" -o "t$threads.npy" >/dev/null
  LP_NUM_THREADS=$threads "$noisegen" emit --preset original -o "t$threads.glsl"
  LP_NUM_THREADS=$threads "$noisegen" emit --preset original -O -o "t$threads.spv"
done
for extension in exr png npy glsl spv; do
  cmp -s "t1.$extension" "t2.$extension" || fail "LP_NUM_THREADS=1 and 2 give different .$extension"
done
say "EXR, PNG, NPY, GLSL and SPIR-V identical with LP_NUM_THREADS=1 and 2"

# 3. Progress on a terminal only. 4096x4200 takes two bands.
"$noisegen" render --size 4096x4200 -o p.npy >out.txt 2>err.txt
[ ! -s err.txt ] || fail "progress printed to a non-terminal stderr: $(cat err.txt)"
if command -v script >/dev/null; then
  script -qec "'$noisegen' render --size 4096x4200 -o q.npy" typescript >tty.txt
  grep -q "rows (" tty.txt || fail "no progress on a terminal: $(cat tty.txt)"
  grep -q "s left" tty.txt || fail "progress has no time left: $(cat tty.txt)"
  printf '{"outputs": [{"spec": "d1-corner-mod61-quintic-compute", "output": "a.spv"},
                       {"spec": "d2-corner-mod61-quintic-compute", "output": "b.spv"}]}' >m.json
  "$noisegen" emit --manifest m.json 2>err.txt
  [ ! -s err.txt ] || fail "manifest progress printed to a non-terminal stderr: $(cat err.txt)"
  script -qec "'$noisegen' emit --manifest m.json" typescript >tty.txt
  grep -q "2/2 outputs" tty.txt || fail "no manifest progress on a terminal: $(cat tty.txt)"
  say "progress (renders, manifest emits) shown on a terminal, nothing on a pipe"
fi
rm -f p.npy q.npy

# 4. Bounded memory: a 16384x16384 render streams band by band.
# (Under AddressSanitizer, freed memory sits in a quarantine that would count
# as RSS; it is switched off for this one run.)
ASAN_OPTIONS="${ASAN_OPTIONS:-}:quarantine_size_mb=0" \
  /usr/bin/time -f "%M" -o rss.txt "$noisegen" render --size 16384x16384 -o big.npy >/dev/null
rss_kb=$(tail -1 rss.txt)
rm -f big.npy
[ "$rss_kb" -lt 1048576 ] || fail "peak RSS ${rss_kb} KB at 16384x16384 (limit 1 GiB)"
say "16384x16384 render: peak RSS ${rss_kb} KB"

# 5. Hashes are exact far from the origin: the lattice cell stays an integer,
#    so with period 61 (289) a shift by 1e6 = 27 (mod 61) = 60 (mod 289) gives
#    the same image bit for bit.
"$noisegen" render --hash mod61 --size 256x64 --origin 1000000.25,0.5,0.5 -o far61.npy >/dev/null
"$noisegen" render --hash mod61 --size 256x64 --origin 27.25,0.5,0.5 -o near61.npy >/dev/null
cmp -s far61.npy near61.npy || fail "mod61 at x = 1e6 differs from x = 27"
"$noisegen" render --hash mod289 --size 256x64 --origin 1000000.25,0.5,0.5 -o far289.npy >/dev/null
"$noisegen" render --hash mod289 --size 256x64 --origin 60.25,0.5,0.5 -o near289.npy >/dev/null
cmp -s far289.npy near289.npy || fail "mod289 at x = 1e6 differs from x = 60"
say "mod61 and mod289 renders at x = 1e6 equal their periodic images bit for bit"
say "passed"
