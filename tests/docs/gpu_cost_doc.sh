#!/usr/bin/env bash
# docs/gpu-cost.md's tables are `noisegen stats` output: each is a fenced
# block whose first line is "$ noisegen stats ARGS" and whose rest is what
# that command prints. Checked (the default), every block is run again and
# must print exactly its text, except blocks with --custom FILE outside the
# repository (webgl-noise's functions are measured from /tmp, never copied
# into the project; those blocks are refreshed by --update when FILE exists).
#   tests/docs/gpu_cost_doc.sh NOISEGEN [--update]
set -euo pipefail
noisegen=$1
mode=${2:-check}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
doc=$root/docs/gpu-cost.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$root"

# Splits the document into numbered blocks: block N's command in N.cmd, its
# text in N.txt; everything else is kept in order in parts.
awk -v dir="$work" '
  BEGIN { n = 0; state = 0 }
  state == 0 && /^```$/ { state = 1; pending = $0; next }
  state == 1 {
    if ($0 ~ /^\$ noisegen stats /) {
      n++; print "@@BLOCK " n >> (dir "/parts");
      print substr($0, 3) > (dir "/" n ".cmd"); close(dir "/" n ".cmd");
      printf "" > (dir "/" n ".txt"); state = 2; next
    }
    print pending >> (dir "/parts"); print $0 >> (dir "/parts"); state = ($0 ~ /^```/) ? 0 : 3
    next
  }
  state == 3 { print $0 >> (dir "/parts"); if ($0 ~ /^```$/) state = 0; next }
  state == 2 && /^```$/ { close(dir "/" n ".txt"); state = 0; next }
  state == 2 { print $0 >> (dir "/" n ".txt"); next }
  { print $0 >> (dir "/parts") }
' "$doc"

blocks=0
checked=0
failures=0
for cmdfile in "$work"/*.cmd; do
  [ -e "$cmdfile" ] || continue
  n=$(basename "$cmdfile" .cmd)
  blocks=$((blocks + 1))
  read -r -a words < "$cmdfile"
  args=("${words[@]:1}")
  custom=""
  for ((i = 0; i < ${#args[@]}; i++)); do
    [ "${args[$i]}" = "--custom" ] && custom=${args[$((i + 1))]}
  done
  if [ -n "$custom" ] && [[ "$custom" = /* ]]; then
    if [ "$mode" != "--update" ] || [ ! -f "$custom" ]; then
      echo "gpu-cost doc: block $n measures $custom (not part of noisegen): not rerun"
      continue
    fi
  fi
  "$noisegen" "${args[@]}" > "$work/$n.new" 2> "$work/$n.err" || {
    echo "gpu-cost doc: block $n failed: $(cat "$cmdfile")"; cat "$work/$n.err"; exit 1; }
  checked=$((checked + 1))
  if [ "$mode" = "--update" ]; then
    cp "$work/$n.new" "$work/$n.txt"
  elif ! cmp -s "$work/$n.new" "$work/$n.txt"; then
    echo "gpu-cost doc: block $n differs from what its command prints: $(cat "$cmdfile")"
    diff "$work/$n.txt" "$work/$n.new" | head -20 || true
    failures=$((failures + 1))
  fi
done

if [ "$blocks" -eq 0 ]; then echo "gpu-cost doc: no stats blocks in $doc"; exit 1; fi
if [ "$mode" = "--update" ]; then
  out=$work/doc.md
  : > "$out"
  while IFS= read -r line; do
    if [[ "$line" = "@@BLOCK "* ]]; then
      n=${line#@@BLOCK }
      { echo '```'; echo "\$ $(cat "$work/$n.cmd")"; cat "$work/$n.txt"; echo '```'; } >> "$out"
    else
      printf '%s\n' "$line" >> "$out"
    fi
  done < "$work/parts"
  cp "$out" "$doc"
  echo "gpu-cost doc: $checked of $blocks blocks rerun and written"
  exit 0
fi
echo "gpu-cost doc: $checked of $blocks blocks rerun, $failures differ"
[ "$failures" -eq 0 ]
