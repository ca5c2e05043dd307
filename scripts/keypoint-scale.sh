#!/usr/bin/env bash
# How far apart BlazeFace puts the eye keypoints of real faces, against their hand-marked pupils (KeypointScaleDump):
# resolves src/test/resources/track/keypoint-faces.csv to files and writes target/keypoint-scale.md.
# Usage: scripts/keypoint-scale.sh [MEDIAPIPE_GIT_DIR]   (a clone or bare mirror of google/mediapipe; without it the
# two portraits from scikit-image and matplotlib are measured alone)
set -euo pipefail
cd "$(dirname "$0")/.."
mediapipe="${1:-}"
out=target/keypoint-faces
mkdir -p "$out"
list="$out/faces.csv"
: >"$list"
skimage="$(python3 -c 'import skimage.data, os; print(os.path.dirname(skimage.data.__file__))')"
matplotlib="$(python3 -c 'import matplotlib, os; print(os.path.join(os.path.dirname(matplotlib.__file__), "mpl-data", "sample_data"))')"
grep -v '^#' src/test/resources/track/keypoint-faces.csv | while IFS=, read -r source path lx ly rx ry; do
    case "$source" in
        skimage) file="$skimage/$path" ;;
        matplotlib) file="$matplotlib/$path" ;;
        mediapipe)
            [ -n "$mediapipe" ] || continue
            file="$PWD/$out/$(basename "$path")"
            git --git-dir="$(git -C "$mediapipe" rev-parse --absolute-git-dir)" show "9d8807788567c01dbd998c0a3d0f730b9686912d:$path" >"$file" ;;
        *) echo "keypoint-faces.csv: unknown source '$source'" >&2; exit 3 ;;
    esac
    echo "$file,$lx,$ly,$rx,$ry" >>"$list"
done
xvfb-run -a -s "-screen 0 1280x720x24" mvn -o -q -B test -Dtest=KeypointScaleDump -Dsurefire.failIfNoSpecifiedTests=false \
    -Dtreps.dump=true -Dtreps.faces="$PWD/$list" ${POINT_SAMPLED:+-Dtreps.pointSampled=true}
cat target/keypoint-scale.md
