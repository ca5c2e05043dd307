#!/usr/bin/env bash
# The kiosk soak test (docs/performance.md, "Kiosk soak"): a locked kiosk replaying a recording in a loop,
# sampled every 30 s for heap after GC, RSS, threads, open files and frame rate; fails on a trend.
# Usage: scripts/soak-kiosk.sh [rig] [MINUTES]   (default 10; results in target/soak/: CSV, one PNG per series, summary)
#   rig: three cameras' replays fused, with --room-light on, one camera unplugged once a minute (RigKioskSoakTest;
#   docs/performance.md, "Kiosk soak, three cameras and room light")
# The virtual screen is 1280x720 so that software GL (llvmpipe) keeps a usable frame rate on a small machine.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
test=KioskSoakTest
if [[ "${1:-}" == rig ]]; then test=RigKioskSoakTest; shift; fi
minutes="${1:-10}"
uptime
exec xvfb-run -a -s "-screen 0 1280x720x24" mvn -B -q -Psoak test -Dtreps.soak.minutes="$minutes" -Dtreps.soak.test="$test"
