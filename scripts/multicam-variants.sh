#!/usr/bin/env bash
# The arc walk rendered several ways and seen by three or five cameras (make_multicam_replays.py's options), and the
# fused tracker's accuracy on each, as a table (docs/head-tracking.md, "The same walk rendered other ways"). Needs python3 with scikit-image
# and matplotlib, and target/treps.jar (`mvn -DskipTests package`). Writes target/multicam-variants/.
set -euo pipefail
cd "$(dirname "$0")/.."
out=target/multicam-variants
mkdir -p "$out"
gen=src/test/resources/track/make_multicam_replays.py
echo "| rendering | eye within 5 cm | before the first triangulation | after it | two-camera frames within 2 cm | median error | 90th percentile | the arc alone (within 5 cm; two-camera frames within 2 cm) |"
echo "|---|---|---|---|---|---|---|---|"
while read -r name opts; do
    dir="$out/$name"
    python3 "$gen" $opts --out "$dir"
    replays=()
    for cam in "$dir"/cam*; do replays+=(--replay "$cam"); done
    ./treps track "${replays[@]}" --settings "$dir/rig.properties" --csv "$dir/fused.csv" >/dev/null
    python3 scripts/multicam_score.py "$dir/fused.csv" "$dir/truth.csv" "$name"
done <<'LIST'
committed
area-averaged --area-averaged
whole-head --whole-head
area-averaged,whole-head --area-averaged --whole-head
seed-777 --seed 777
area-averaged,whole-head,seed-777 --area-averaged --whole-head --seed 777
five-cameras --five-cameras
five-cameras,area-averaged,whole-head --five-cameras --area-averaged --whole-head
five-cameras,seed-777 --five-cameras --seed 777
five-cameras,area-averaged,whole-head,seed-777 --five-cameras --area-averaged --whole-head --seed 777
640x360 --size 640x360
walk-up --walk-up
walk-up,640x360 --walk-up --size 640x360
walk-up,640x360,seed-777 --walk-up --size 640x360 --seed 777
walk-up,640x360,area-averaged,whole-head --walk-up --size 640x360 --area-averaged --whole-head
LIST
