#!/usr/bin/env bash
# Takes the user guide's screenshots (docs/images/ui-*.png) of the real designer window under a
# virtual X server: opens samples/astronaut-strokes, builds it, edits a filter, opens the Phong
# viewer and the camera dialog on a replay, and the capture dialog on the test photos. Needs xvfb-run (apt-get install xvfb xauth).
# The captures are then re-encoded as 256-colour palette PNGs (about a third of the size, text still
# sharp): with pngquant and optipng when installed (apt-get install pngquant optipng), else with
# ImageMagick's convert, else they stay as captured.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
xvfb-run -a -s "-screen 0 1920x1080x24" \
    mvn -o -q test -Dtest=org.treps.ui.ScreenshotsTest -Dtreps.screenshots="$PWD/docs/images" -Dsurefire.failIfNoSpecifiedTests=false
shrink() {
    local f=$1
    if command -v pngquant >/dev/null; then
        pngquant --quality=70-95 --speed 1 --strip --force --output "$f.tmp" "$f" && mv "$f.tmp" "$f"
        if command -v optipng >/dev/null; then optipng -quiet -o2 "$f"; fi
    elif command -v convert >/dev/null; then
        convert "$f" -strip -colors 256 "PNG8:$f.tmp" && mv "$f.tmp" "$f"
    fi
}
for f in docs/images/ui-*.png; do shrink "$f"; done
ls -l docs/images/ui-*.png
