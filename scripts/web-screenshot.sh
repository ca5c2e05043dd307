#!/usr/bin/env bash
# The web page's figure in docs/web.md (docs/images/web-page.jpg): the bundled sample exported by `treps web` and shown
# in headless Chromium at 1280x720, the light moved to the upper left by the mouse and linear light switched on by a
# click on its button, as a visitor would. Needs chromium, node and playwright-core (`./treps test` installs them under
# target/node), and python3 with Pillow. Chromium draws WebGL 2 in software here (SwiftShader); a GPU browser shows the same picture.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=target/web-screenshot
rm -rf "$out"; mkdir -p "$out"
./treps web samples/astronaut-strokes --out "$out/page" >/dev/null
cat > "$out/plan.json" <<JSON
{ "playwright": "$PWD/target/node/node_modules/playwright-core", "chromium": "$(command -v chromium)",
  "url": "file://$PWD/$out/page/index.html", "width": 1280, "height": 720,
  "steps": [ { "do": "mouse", "x": 360, "y": 180 }, { "do": "click", "selector": "#linear" },
             { "do": "mouse", "x": 360, "y": 180 }, { "do": "screenshot", "path": "$PWD/$out/web-page.png" } ] }
JSON
result=$(node src/test/resources/web/drive.cjs "$out/plan.json")
case "$result" in *'"fatal"'*|*'"pageErrors":["'*) echo "$result" >&2; exit 1;; esac
# a painting's texture is no palette image's: a JPEG at quality 88 is a fifth of the PNG's size
python3 -c 'import sys; from PIL import Image; Image.open(sys.argv[1]).convert("RGB").save(sys.argv[2], quality=88, optimize=True)' \
    "$out/web-page.png" docs/images/web-page.jpg
ls -l docs/images/web-page.jpg
