#!/usr/bin/env bash
# Takes the user guide's screenshots (docs/images/ui-*.png) of the real designer window under a
# virtual X server: opens samples/astronaut-strokes, builds it, edits a filter, opens the Phong
# viewer and the camera dialog on a replay. Needs xvfb-run (apt-get install xvfb xauth).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
xvfb-run -a -s "-screen 0 1920x1080x24" \
    mvn -o -q test -Dtest=org.treps.ui.ScreenshotsTest -Dtreps.screenshots="$PWD/docs/images" -Dsurefire.failIfNoSpecifiedTests=false
ls -l docs/images/ui-*.png
