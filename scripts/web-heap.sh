#!/usr/bin/env bash
# The least Java heap a large painting's `treps web` export runs in (docs/performance.md, "A 16k × 16k painting's
# page"): makes SIDE x SIDE maps once (scripts/web-large.py, as scripts/web-large.sh does), then halves the interval
# [LO, HI] MB of -Xmx until it is within STEP MB, exporting at each try with the given jar; prints every try (heap,
# exit status, wall time, peak RSS), the least heap that passed, and the largest live heap the GC log saw in that run.
# Usage: scripts/web-heap.sh SIDE [JAR [LO HI [STEP]]]   (default target/treps.jar, 64..16384 MB, step 32 MB)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
side="$1"; jar="${2:-target/treps.jar}"; lo="${3:-64}"; hi="${4:-16384}"; step="${5:-32}"
out=target/web-heap
in="target/web-large-in/$side"
mkdir -p "$in" "$out"
if [ ! -f "$in/height.png" ]; then python3 scripts/web-large.py "$side" "$in"; fi
uptime
try() {
  rm -rf "$out/page"
  local t0 t1 rc=0
  t0=$(date +%s.%N)
  /usr/bin/time -o "$out/time" -f "%M" java -Xmx"$1"m -Xlog:gc:file="$out/gc.log" -Dtreps.home="$PWD" -jar "$jar" web \
    --colour "$in/colour.png" --normal "$in/normal.png" --height "$in/height.png" --shader blinn-phong --out "$out/page" \
    >"$out/stdout" 2>"$out/stderr" || rc=$?
  t1=$(date +%s.%N)
  live=$(grep -oE '[0-9]+M->[0-9]+M' "$out/gc.log" | awk -F'->' '{a=$2+0; if (a>m) m=a} END {print m+0}')
  echo "-Xmx${1}m: rc $rc, $(python3 -c "print(round($t1-$t0,1))") s, peak RSS $(( $(tail -1 "$out/time") / 1024 )) MB, largest heap after a GC ${live} MB"
  return $rc
}
best="" failed="none tried"
if try "$hi"; then best="$hi"; else echo "fails even at ${hi} MB"; exit 1; fi
while [ $((hi - lo)) -gt "$step" ]; do
  mid=$(( (lo + hi) / 2 ))
  if try "$mid"; then hi=$mid; best=$mid; else lo=$mid; failed="${mid} MB"; fi
done
echo "least heap that passed: ${best} MB (the most that failed: ${failed})"
uptime
