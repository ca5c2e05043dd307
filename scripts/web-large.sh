#!/usr/bin/env bash
# A large painting's page, end to end (docs/performance.md, "Web page"): makes SIDE x SIDE maps (scripts/web-large.py),
# exports them with treps web (timed), weighs the folder, and measures it in headless Chromium (scripts/web-large.cjs:
# first frame from the overview, the tiles a view fetches, the texture budget). Software WebGL (SwiftShader) here.
# Usage: scripts/web-large.sh [SIDE [--reuse]]   (default 16384; --reuse measures the page exported last time again;
# a 16k export from map files needs some 2.5 GB of heap since the tiles go a band of rows at a time: TREPS_HEAP, 3g by
# default here; scripts/web-heap.sh finds the least heap at a size)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
side="${1:-16384}"
out=target/web-large
mkdir -p "$out/in"
uptime
if [ ! -f "$out/in/side" ] || [ "$(cat "$out/in/side")" != "$side" ]; then
  /usr/bin/time -f "maps made in %e s, %M KB peak" python3 scripts/web-large.py "$side" "$out/in"
  echo "$side" > "$out/in/side"
fi
if [ "${2:-}" != "--reuse" ] || [ ! -f "$out/page/.treps-web" ]; then
  rm -rf "$out/page"
  TREPS_HEAP="${TREPS_HEAP:-3g}" /usr/bin/time -f "treps web: %e s, %M KB peak" ./treps web --colour "$out/in/colour.png" --normal "$out/in/normal.png" \
    --height "$out/in/height.png" --shader blinn-phong --out "$out/page"
fi
echo "folder: $(du -sb "$out/page" | cut -f1) bytes in $(find "$out/page" -type f | wc -l) files;" \
     "preview.js $(stat -c %s "$out/page/preview.js") bytes, tiles $(du -sb "$out/page/tiles" | cut -f1) bytes"
# the corner of four full-resolution tiles nearest the centre: the middle cut of the full level
corner=$(python3 -c "
s=$side; k=1 if s<=2048 else -(-s//(2048-64)); c=[round(i*s/k) for i in range(k+1)]; print(c[len(c)//2])")
node scripts/web-large.cjs "$PWD/target/node/node_modules/playwright-core" "$(command -v chromium)" \
    "file://$PWD/$out/page/index.html" "$side" "$corner"
uptime
