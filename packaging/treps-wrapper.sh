#!/usr/bin/env bash
# treps as installed: /usr/bin/treps of the .deb (a link to /opt/treps/bin/treps) or bin/treps of the unpacked
# app-image. Runs the bundled Java runtime on the bundled jar, with the JVM settings the source-tree launcher
# gives the GUI and the kiosk (heap share, kiosk malloc arenas and crash-report folder, stderr tty); no Maven,
# no apt, no root. The JVM's module openings come from the jar's manifest (java -jar).
set -euo pipefail
app="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")/.." && pwd)"
java="$app/lib/runtime/bin/java"
jar="$app/lib/app/treps.jar"

# TREPS_HEAP: a size (2g, 1500m) or a share of the memory (60%); half the memory by default (docs/cli.md, "Memory")
heap="${TREPS_HEAP:-50%}"
if [[ $heap =~ ^[0-9]+[kKmMgG]?$ ]]; then
    heap_opts=(-Xmx"$heap")
    bytes="${heap%[kKmMgG]}"
    case "${heap: -1}" in k|K) bytes=$((bytes * 1024)) ;; m|M) bytes=$((bytes * 1048576)) ;; g|G) bytes=$((bytes * 1073741824)) ;; esac
    # under 256 MB the serial collector gives up at once where G1 kept retrying (the launcher's reason)
    if [ "$bytes" -lt 268435456 ]; then heap_opts+=(-XX:+UseSerialGC); fi
elif [[ $heap =~ ^([0-9]+(\.[0-9]+)?)%$ ]]; then
    heap_opts=(-XX:MaxRAMPercentage="${BASH_REMATCH[1]}")
else
    echo "treps: TREPS_HEAP=$heap: give a size such as 2g or 1500m, or a share of the memory such as 60%" >&2
    exit 2
fi

jvm_opts=()
export OPENCV_LOG_LEVEL="${OPENCV_LOG_LEVEL:-ERROR}"
if [ "${1:-}" = kiosk ]; then
    export MALLOC_ARENA_MAX="${MALLOC_ARENA_MAX:-2}"
    kiosk_state="${XDG_STATE_HOME:-${HOME:-/tmp}/.local/state}/treps"
    mkdir -p "$kiosk_state" && jvm_opts+=("-XX:ErrorFile=$kiosk_state/hs_err_pid%p.log" "-Dtreps.state.dir=$kiosk_state")
fi
if [ -t 2 ]; then stderr_tty=true; else stderr_tty=false; fi
exec "$java" "${jvm_opts[@]}" "${heap_opts[@]}" ${TREPS_JAVA_OPTS:-} -Dtreps.home="$app/lib/app" -Dtreps.stderr.tty="$stderr_tty" -jar "$jar" "$@"
