#!/usr/bin/env bash
# docs/cli.md's promises about outputs, tried as an attacker would (issue 19):
# special files (device nodes made here with mknod, never the system's),
# failed writes to stdout, one transaction per command, signals, aliases,
# numbers, names, checks before work, bounded inputs and bad data.
# Usage: outputs_test.sh NOISEGEN_BINARY REPOSITORY
set -uo pipefail
noisegen=$1
repository=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME="$work/cache"
cd "$work"
failures=0
fail() { echo "outputs test: FAIL: $*" >&2; failures=$((failures + 1)); }
say() { echo "outputs test: $*"; }

# expect CODE CMD...: runs CMD (stderr in err.txt, stdout in out.txt) and
# checks its exit status; a refusal (2) or failure (1) says one line first.
expect() {
  local want=$1 rc
  shift
  "$@" >out.txt 2>err.txt
  rc=$?
  if [ "$rc" != "$want" ]; then
    fail "exit $rc, wanted $want: $* :: $(head -c 300 err.txt)"
    return 1
  fi
  if [ "$want" != 0 ] && ! head -1 err.txt | grep -q '^noisegen: error: '; then
    fail "no one-line error: $* :: $(head -c 300 err.txt)"
    return 1
  fi
  return 0
}
# says TEXT: the last command's first error line holds TEXT.
says() { head -1 err.txt | grep -qF -- "$1" || fail "message lacks '$1': $(head -1 err.txt)"; }
no_temporaries() {
  local leftover
  leftover=$(find . -name '.*.tmp-*' | head -3)
  [ -z "$leftover" ] || fail "temporaries left behind ($1): $leftover"
  find . -name '.*.tmp-*' -delete
}
is_char() { [ -c "$1" ] || fail "$1 is no longer a character device ($2)"; }

small=(--size 16x16)
bench_small=(--spec d1-corner-mod61-quintic-compute --size 16x16 --repeat 1)

# ---------------------------------------------------------------- 1. special files
if mknod null.npy c 1 3 2>mknod.txt; then
  for name in null.png null.spv null.json null.csv null.d null.glsl; do mknod "$name" c 1 3; done
  for name in full.npy full.spv full.json full.d full.csv; do mknod "$name" c 1 7; done
  mknod zero c 1 5
  expect 0 "$noisegen" render "${small[@]}" -o null.npy && is_char null.npy render
  expect 0 "$noisegen" render "${small[@]}" -o null.png && is_char null.png render
  expect 0 "$noisegen" emit -o null.spv && is_char null.spv emit
  expect 0 "$noisegen" emit --format glsl -o null.glsl --json null.json && is_char null.json emit
  expect 0 "$noisegen" emit -o e.spv -MF null.d && is_char null.d depfile
  expect 0 "$noisegen" compare --panel 16 -o null.png && is_char null.png compare
  expect 0 "$noisegen" bench "${bench_small[@]}" --json null.json --csv null.csv &&
    is_char null.csv bench
  # A sidecar on a device gets the bytes; the EXR itself must seek: refused.
  mknod sidecar.json c 1 3
  expect 0 "$noisegen" bake --split texture --dim 2 -o sidecar.exr && is_char sidecar.json bake
  # A full device: exit 1, one line, the device stays.
  expect 1 "$noisegen" emit -o full.spv && says "No space left on device"
  expect 1 "$noisegen" render "${small[@]}" -o full.npy && says "No space left on device"
  expect 1 "$noisegen" bench "${bench_small[@]}" --json full.json && says "No space left"
  is_char full.spv "full device"
  # Block devices and sockets are refused (2) and left as they are.
  if mknod block.npy b 7 0 2>mknod.txt; then
    expect 2 "$noisegen" render "${small[@]}" -o block.npy && says "block device"
    [ -b block.npy ] || fail "block.npy replaced"
  fi
  python3 -c 'import socket,sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])' socket.spv
  expect 2 "$noisegen" emit -o socket.spv && says "socket"
  [ -S socket.spv ] || fail "socket.spv replaced"
  say "devices: written through (full: exit 1); block devices and sockets refused"
else
  say "skipped the device-node cases: mknod needs root"
fi
mkdir folder.spv
expect 2 "$noisegen" emit -o folder.spv && says "directory"
# A FIFO gets the bytes, except an EXR: OpenEXR seeks back to write its
# offset table, so an EXR output must be seekable (refused, not opened).
mkfifo fifo.exr
expect 2 timeout 20 "$noisegen" bake --split texture --dim 2 -o fifo.exr && says "seek"
expect 2 timeout 20 "$noisegen" render "${small[@]}" -o fifo.exr && says "seek"
[ -p fifo.exr ] || fail "fifo.exr replaced"
mkfifo fifo.spv
cat fifo.spv >from-fifo.spv &
reader=$!
expect 0 "$noisegen" emit -o fifo.spv
wait "$reader"
"$noisegen" emit -o plain.spv
cmp -s from-fifo.spv plain.spv || fail "the FIFO's reader got other bytes than a file"
[ -p fifo.spv ] || fail "fifo.spv replaced"
# Symbolic links stay links; their target gets the bytes (created if missing).
printf old >target.spv
ln -s target.spv link.spv
ln -s missing-target.spv dangling.spv
ln -s loop-b.spv loop-a.spv
ln -s loop-a.spv loop-b.spv
expect 0 "$noisegen" emit -o link.spv
expect 0 "$noisegen" emit -o dangling.spv
[ -L link.spv ] && [ -L dangling.spv ] || fail "a symbolic link was replaced"
cmp -s target.spv plain.spv || fail "the link's target did not get the output"
cmp -s missing-target.spv plain.spv || fail "the dangling link's target was not created"
expect 1 "$noisegen" emit -o loop-a.spv && says "symbolic links"
no_temporaries "special files"
say "FIFOs written through, links followed (dangling ones create their target), folders refused"

# ---------------------------------------------------------------- 2. stdout
if [ -c full.spv ]; then
  echo "0.5 0.5 0.5" >points.txt
  "$noisegen" eval -i points.txt >full.spv 2>err.txt
  [ $? = 1 ] || fail "eval > full device did not exit 1"
  [ "$(wc -l <err.txt)" = 1 ] || fail "eval > full: not one line: $(cat err.txt)"
  "$noisegen" emit -o - >full.spv 2>err.txt
  [ $? = 1 ] || fail "emit -o - > full device did not exit 1"
fi
"$noisegen" emit -o - >&- 2>err.txt
[ $? = 1 ] || fail "emit -o - with stdout closed did not exit 1"
grep -q "closed" err.txt || fail "closed stdout: $(cat err.txt)"
echo "0.5 0.5 0.5" | "$noisegen" eval >&- 2>err.txt
[ $? = 1 ] || fail "eval with stdout closed did not exit 1"
say "failed or closed stdout: exit 1 with one line"

# ---------------------------------------------------------------- 3. transactions
if [ -c full.json ]; then
  printf old >e.spv
  expect 1 "$noisegen" emit -o e.spv --json full.json
  [ "$(cat e.spv)" = old ] || fail "emit -o e.spv --json <full> replaced e.spv"
  expect 1 "$noisegen" emit -o e.spv -MF full.d
  [ "$(cat e.spv)" = old ] || fail "emit -o e.spv -MF <full> replaced e.spv"
  printf old >a.spv
  printf '{"outputs": [{"spec": "d1-corner-mod61-quintic-compute", "output": "a.spv"},
                       {"spec": "d2-corner-mod61-quintic-compute", "output": "full.spv"}]}' >m.json
  expect 1 "$noisegen" emit --manifest m.json
  [ "$(cat a.spv)" = old ] || fail "a manifest whose second output failed replaced the first"
  printf old >r.npy
  expect 1 "$noisegen" render "${small[@]}" -o r.npy -o full.npy
  [ "$(cat r.npy)" = old ] || fail "render -o r.npy -o <full> replaced r.npy"
  mknod fullside.json c 1 7
  printf old >fullside.exr
  expect 1 "$noisegen" bake --split texture --dim 2 -o fullside.exr
  [ "$(cat fullside.exr)" = old ] || fail "bake replaced the EXR although its sidecar failed"
  no_temporaries "transactions"
  say "a failed second output leaves the first as it was (emit, manifest, bake)"
fi

# ---------------------------------------------------------------- 4. signals
# kill SIGNAL once the command's temporary exists; the status is 128 + N.
signal_test() {
  local signal=$1 number=$2 pattern=$3 pid rc i
  shift 3
  "$@" >sig-out.txt 2>sig-err.txt &
  pid=$!
  for ((i = 0; i < 2000; ++i)); do
    compgen -G "$pattern" >compgen.txt && break
    sleep 0.01
  done
  kill -"$signal" "$pid"
  wait "$pid" 2>>sig-wait.txt  # bash's own "Hangup" notice
  rc=$?
  [ "$rc" = $((128 + number)) ] || fail "SIG$signal: exit $rc, wanted $((128 + number)) ($*)"
  no_temporaries "SIG$signal during $2"
}
for pair in INT:2 TERM:15 HUP:1 PIPE:13; do
  signal_test "${pair%%:*}" "${pair##*:}" '.s.npy.tmp-*' "$noisegen" render --size 8192x8192 -o s.npy
  [ ! -e s.npy ] || fail "s.npy exists after SIG${pair%%:*}"
done
signal_test TERM 15 '.s.exr.tmp-*' "$noisegen" bake --split factorized --dim 4 --texels-per-unit 32 -o s.exr
[ ! -e s.exr ] && [ ! -e s.json ] || fail "a bake stopped by SIGTERM left an output"
say "SIGINT, SIGTERM, SIGHUP and SIGPIPE remove the temporaries and exit 128+N"

# ---------------------------------------------------------------- 5. aliases
printf keep >keep.npy
ln keep.npy hard.npy
ln -s keep.npy soft.npy
expect 2 "$noisegen" render "${small[@]}" -o a.npy -o ./a.npy
expect 2 "$noisegen" render "${small[@]}" -o a.npy -o a.npy
expect 2 "$noisegen" render "${small[@]}" -o keep.npy -o hard.npy
expect 2 "$noisegen" render "${small[@]}" -o keep.npy -o soft.npy
expect 2 "$noisegen" emit -o e2.spv --json e2.spv
expect 2 "$noisegen" emit -o e2.spv -MF e2.spv
printf '{"outputs": [{"spec": "d1-corner-mod61-quintic-compute", "output": "self.json"}]}' >self.json
expect 2 "$noisegen" emit --manifest self.json
[ ! -e a.npy ] && [ ! -e e2.spv ] || fail "a refused alias wrote a file"
[ "$(cat keep.npy)" = keep ] || fail "an alias refusal changed keep.npy"
say "two outputs naming one file (path, ./path, hard link, symlink, manifest) refused"

# ---------------------------------------------------------------- 6. numbers
name_of() { "$noisegen" render "${small[@]}" "$@" -o name.npy | sed -n 's/.*(16x16, \([^,]*\),.*/\1/p'; }
[ "$(name_of --fractal fbm --octaves 010)" = "$(name_of --fractal fbm --octaves 10)" ] ||
  fail "--octaves 010 is not 10"
expect 2 "$noisegen" render "${small[@]}" --fractal fbm --octaves 017 -o n.npy && says "017"
expect 2 "$noisegen" render "${small[@]}" --split texture --dim 2 --texels-per-unit 040 -o n.npy
# 0377 is 377, not 255: 19x19 = 361 fits, 20x20 = 400 does not.
expect 0 "$noisegen" render --size 19x19 --max-pixels 0377 -o n.npy
expect 2 "$noisegen" render --size 20x20 --max-pixels 0377 -o n.npy
zero=$(name_of --pattern marble --pattern-strength 0)
[ "$(name_of --pattern marble --pattern-strength -0)" = "$zero" ] || fail "-0 is not 0 in the name"
expect 0 "$noisegen" render "${small[@]}" --spec "$zero" -o n.npy
expect 2 "$noisegen" render "${small[@]}" --fractal fbm --gain 4.9e-324 -o n.npy
echo "3e9 0 0" >far.txt
expect 2 "$noisegen" eval -i far.txt && says "1e9"
expect 2 "$noisegen" eval -i far.txt --backend cpu
say "leading zeros are decimal, -0 canonical, subnormal gain and far points refused"

# ---------------------------------------------------------------- 7. names
expect 2 "$noisegen" emit -o c.h --name int && says "int"
expect 2 "$noisegen" emit --as library --prefix gl_ -o l.glsl && says "gl_"
expect 2 "$noisegen" emit --as library --prefix "$(printf 'p%.0s' {1..1100})" -o l.glsl
for binding in 0 -1 100000; do
  expect 2 "$noisegen" emit --preset improved --tables-binding "$binding" -o t.spv
done
[ ! -e c.h ] && [ ! -e l.glsl ] && [ ! -e t.spv ] || fail "a refused name wrote a file"
say "C keywords, gl_ prefixes, long prefixes and bad bindings refused"

# ---------------------------------------------------------------- 8. check before work
expect 2 "$noisegen" bench "${bench_small[@]}" --json missing/x.json
[ ! -s out.txt ] || fail "bench timed before finding its --json folder missing: $(head -2 out.txt)"
expect 2 "$noisegen" bench "${bench_small[@]}" --csv missing/x.csv
[ ! -s out.txt ] || fail "bench timed before finding its --csv folder missing"
say "bench checks --json and --csv before timing"

# ---------------------------------------------------------------- 9. bounded inputs
if [ -c zero ]; then
  expect 2 timeout 20 "$noisegen" emit --manifest zero && says "regular file"
  expect 2 timeout 20 "$noisegen" bench --custom zero --entry f && says "regular file"
  expect 2 timeout 20 "$noisegen" eval -i zero
fi
head -c 2000000 /dev/urandom | base64 -w0 >long-line.txt
expect 2 timeout 20 "$noisegen" eval -i long-line.txt
head -c 5000000 /dev/urandom | base64 >big-custom.glsl
expect 2 timeout 20 "$noisegen" bench --custom big-custom.glsl --entry f && says "MiB"
token=$(head -c 10000000 /dev/zero | tr '\0' x)
"$noisegen" render --preset "$token" -o t.npy 2>err.txt
[ "$(wc -c <err.txt)" -lt 1000 ] || fail "a 10 MB token gave a $(wc -c <err.txt)-byte error"
unset token
mkdir -p fifo-templates
cp -r "$repository/templates" fifo-templates/templates
rm fifo-templates/templates/fade.glsl
mkfifo fifo-templates/templates/fade.glsl
expect 2 timeout 20 "$noisegen" emit --template-dir fifo-templates -o f.spv && says "regular file"
rm fifo-templates/templates/fade.glsl
mkdir fifo-templates/templates/fade.glsl
expect 2 timeout 20 "$noisegen" emit --template-dir fifo-templates -o f.spv && says "directory"
# A dispatch past the fence timeout: one line, exit 1, nothing left behind
# (the command ends at once: a hung device still writes into its buffers).
printf old >hung.npy
NOISEGEN_FENCE_TIMEOUT_MS=1 expect 1 "$noisegen" render --size 4096x4096 -o hung.npy &&
  says "did not finish"
[ "$(cat hung.npy)" = old ] || fail "a hung render changed hung.npy"
long=$(printf 'n%.0s' {1..251}).spv
expect 0 "$noisegen" emit -o "$long"
[ -f "$long" ] || fail "a legal 255-byte name was not written"
no_temporaries "bounded inputs"
say "devices, FIFOs, folders and oversized files refused as inputs; long tokens quoted short"

# ---------------------------------------------------------------- 10. bad data
"$noisegen" bake --split texture --dim 2 -o nan.exr >bake.txt 2>&1 || fail "bake: $(cat bake.txt)"
# The file ends with the last scanline's last float: make it a NaN.
size=$(stat -c %s nan.exr)
printf '\x00\x00\xc0\x7f' | dd of=nan.exr bs=1 seek=$((size - 4)) conv=notrunc status=none
expect 2 "$noisegen" render "${small[@]}" --split texture --dim 2 --lookup nan.exr -o nan.npy &&
  says "NaN"
[ ! -e nan.npy ] || fail "a NaN lookup rendered"
printf 'float f(vec3 p) { return p.x +; }\nfloat g(vec3 p) { return q; }\n' >bad.glsl
"$noisegen" bench --custom bad.glsl --entry f --dim 3 >out.txt 2>err.txt
[ "$(wc -l <err.txt)" -le 2 ] || fail "a compile error took $(wc -l <err.txt) lines"
says "GLSL compile failed: bad.glsl:1:"
sed -n 2p err.txt | grep -q "^glslang: " || fail "glslang's messages not on the second line"
say "NaN lookups refused; compile errors as a summary line and glslang's log"

# ---------------------------------------------------------------- 11. compare memory
ASAN_OPTIONS="${ASAN_OPTIONS:-}:quarantine_size_mb=0" \
  /usr/bin/time -f "%M" -o rss.txt "$noisegen" compare --shaping --panel 3072 -o fig.png >out.txt
rss_kb=$(tail -1 rss.txt)
[ "$rss_kb" -lt 614400 ] || fail "compare --shaping --panel 3072 peaked at ${rss_kb} KB (limit 600 MB)"
say "compare --shaping --panel 3072: peak RSS ${rss_kb} KB"

[ "$failures" = 0 ] || { echo "outputs test: $failures failures" >&2; exit 1; }
say "passed"
