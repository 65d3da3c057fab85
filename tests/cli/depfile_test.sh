#!/usr/bin/env bash
# Depfiles as Make and Ninja read them: an output and a template folder whose
# names hold a space, '#', '$' and ':' are listed so that both tools find the
# dependency, rebuild when a template changes and do nothing otherwise; a name
# with a newline is refused. Usage: depfile_test.sh NOISEGEN_BINARY REPOSITORY
set -euo pipefail
noisegen=$1
repository=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "depfile test: FAIL: $*" >&2; exit 1; }
say() { echo "depfile test: $*"; }
for tool in make ninja; do
  [ -n "$(command -v "$tool")" ] || fail "$tool is not installed (scripts/lib.sh installs it)"
done

templates='tpl dir#$:x'
mkdir "$templates"
cp -r "$repository/templates" "$templates/templates"
corner="$work/$templates/templates/gradient/corner.glsl"
[ -f "$corner" ] || fail "no $corner"

# --- Make: the depfile is included by a Makefile whose rule runs noisegen.
output='out put#$:x.glsl'
"$noisegen" emit -MF deps.d --template-dir "$work/$templates" -o "$output"
grep -qF 'out\ put\#$$\:x.glsl:' deps.d || fail "target not escaped: $(head -1 deps.d)"
cat >Makefile <<MAKE
all: out\ put\#\$\$\:x.glsl
out\ put\#\$\$\:x.glsl:
	'$noisegen' emit -MF deps.d --template-dir "\$\$TEMPLATES" -o '\$@'
include deps.d
MAKE
export TEMPLATES="$work/$templates"  # a '$' in a recipe would be make's
make -q || fail "make sees work to do right after the emit"
database=$(make -pq 2>&1 || true)
grep -qF "$corner" <<<"$database" || fail "make did not read $corner from the depfile"
# (noisegen rewrites an output only when its bytes change, so the edit must
# reach the GLSL: a comment does.)
sleep 1
echo "// edited" >>"$corner"
if make -q; then fail "make sees nothing to do after a template changed"; fi
make -s >make.log 2>&1 || fail "make failed: $(cat make.log)"
make -q || fail "make sees work to do after rebuilding"
grep -q "// edited" "$output" || fail "the rebuilt output lacks the edit"
say "make reads the escaped target and template paths"

# --- Ninja: deps = gcc, the depfile read into ninja's log.
{
  echo "noisegen = $noisegen"
  cat <<'NINJA'
rule emit
  command = $noisegen emit -MD --template-dir "$$TEMPLATES" -o $out
  depfile = $out.d
  deps = gcc
build n$ put#$$$:x.glsl: emit
NINJA
} >build.ninja
ninja >ninja.log 2>&1 || fail "ninja failed: $(cat ninja.log)"
deps=$(ninja -t deps)
grep -qF "$corner" <<<"$deps" || fail "ninja did not record $corner: $deps"
grep -q "STALE" <<<"$deps" && fail "ninja records stale deps: $deps"
ninja -n | grep -q "no work to do" || fail "ninja sees work to do right after the build"
sleep 1
echo "// edited again" >>"$corner"
ninja -n | grep -q "no work to do" && fail "ninja sees nothing to do after a template changed"
say "ninja reads the escaped target and template paths"

# --- A newline has no escape in either: refused, nothing written.
if "$noisegen" emit -MD -o $'new\nline.spv' 2>err.txt; then fail "a newline in a depfile target was accepted"; fi
grep -q "depfile cannot name" err.txt || fail "unexpected message: $(cat err.txt)"
[ "$(ls | grep -c line)" = 0 ] || fail "a refused emit wrote a file"
say "passed"
