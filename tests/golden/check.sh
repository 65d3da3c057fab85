#!/usr/bin/env bash
# check.sh NOISEGEN [--update]: compares (or with --update rewrites) every
# golden file of cases.txt against `noisegen emit ARGUMENTS -o -`.
set -euo pipefail
noisegen=$1
update=${2:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME="$work/cache"
failed=0
checked=0
while read -r file arguments; do
  case "$file" in '' | '#'*) continue ;; esac
  # shellcheck disable=SC2086 # the arguments are words on purpose
  if ! "$noisegen" emit $arguments -o - >"$work/out" 2>"$work/err"; then
    echo "golden: $file: noisegen emit $arguments failed: $(head -n 1 "$work/err")" >&2
    failed=1
    continue
  fi
  checked=$((checked + 1))
  if [ "$update" = --update ]; then
    cmp -s "$work/out" "$here/$file" || { cp "$work/out" "$here/$file"; echo "golden: updated $file"; }
  elif ! cmp -s "$work/out" "$here/$file"; then
    echo "golden: $file differs from noisegen emit $arguments:" >&2
    diff -u "$here/$file" "$work/out" | head -n 40 >&2 || true
    failed=1
  fi
done <"$here/cases.txt"
if [ "$update" != --update ]; then
  # A golden file with no line in cases.txt is stale.
  for path in "$here"/*.comp "$here"/*.glsl; do
    grep -q "^$(basename "$path") " "$here/cases.txt" || { echo "golden: $(basename "$path") has no case" >&2; failed=1; }
  done
fi
[ "$failed" -eq 0 ] || { echo "golden: run ./scripts/update-goldens if the change is meant" >&2; exit 1; }
echo "golden: $checked files checked"
