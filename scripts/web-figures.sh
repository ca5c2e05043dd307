#!/usr/bin/env bash
# The web page's figures (docs/performance.md, "Web page"): page weight of the sample's folder, the first lit frame
# after navigation in headless Chromium (from file:// and from a local static server), and the frame rate at 1280x720
# with shadows on and off. Chromium draws WebGL 2 in software here (SwiftShader): a GPU browser is far faster.
# Usage: scripts/web-figures.sh [RUNS]   (default 5 runs of each first-frame figure; needs chromium, node, playwright-core)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
runs="${1:-5}"
uptime
out=target/web-figures
rm -rf "$out"; mkdir -p "$out"
./treps web samples/astronaut-strokes --out "$out/page" >/dev/null
echo "page weight: $(du -cb "$out"/page/* "$out"/page/.treps-web | tail -1 | cut -f1) bytes in $(ls -A "$out/page" | wc -l) files"
for f in "$out"/page/* ; do echo "  $(basename "$f"): $(stat -c %s "$f") bytes"; done
# a static server on the loopback address, stopped when the script ends
port=$((20000 + RANDOM % 20000))
python3 -m http.server "$port" --bind 127.0.0.1 --directory "$out/page" >/dev/null 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
for _ in $(seq 50); do (exec 3<>/dev/tcp/127.0.0.1/"$port") 2>/dev/null && break; done
node scripts/web-figures.cjs "$PWD/target/node/node_modules/playwright-core" "$(command -v chromium)" \
    "file://$PWD/$out/page/index.html" "http://127.0.0.1:$port/index.html" "$runs"
uptime
