#!/usr/bin/env bash
# Regenerates the bundled stroke paintings from the photos in samples/photos (see samples/README.md).
# The painter is deterministic, so the output is byte-identical to what is committed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
paint() { rm -rf "samples/$2"; ./treps paint "samples/photos/$1" "samples/$2" "${@:3}"; }
paint astronaut.jpg astronaut-strokes --width 1024 --strokes 5200 --seed 1 --style impressionist
paint chelsea.jpg   chelsea-strokes   --strokes 400 --seed 1 --style impressionist
paint coffee.jpg    coffee-strokes    --strokes 300 --seed 1 --style expressionist
paint astronaut.jpg astronaut-dabs    --width 320 --strokes 1500 --seed 1 --style pointillist
