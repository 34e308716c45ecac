#!/usr/bin/env bash
# The README's first command: installs what is missing, builds eyesim (Release) and renders the
# demo set from the built-in scenes into out/ — the same eyes as the README's pictures.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j"$(nproc)" --target eyesim
export LP_NUM_THREADS=${LP_NUM_THREADS:-$(nproc)}
eyesim="$BUILD_DIR/app/cli/eyesim"
mkdir -p out
"$eyesim" info

W=${DEMO_WIDTH:-480}
H=${DEMO_HEIGHT:-360}
common=(--width "$W" --height "$H" --samples "${DEMO_SAMPLES:-32}" --frames "${DEMO_FRAMES:-2}")
render() { # name, args...
  local name=$1; shift
  echo "== out/$name.png: $*"
  "$eyesim" render "${common[@]}" "$@" --out "out/$name.png"
}

render chart-emmetrope    --scene builtin:acuity-chart --age 30 --pupil-mm 4 --fov-deg 8
render chart-myope        --scene builtin:acuity-chart --sphere -1.5 --age 45 --pupil-mm 4 --focus-m 6 --fov-deg 8
render chart-myope-deutan --scene builtin:acuity-chart --sphere -1.5 --age 45 --pupil-mm 4 --focus-m 6 --fov-deg 8 --cvd deutan
render chart-astigmat     --scene builtin:clock-dial --cylinder -2 --axis 30 --age 30 --pupil-mm 5 --fov-deg 8
render street-myope       --scene builtin:street --sphere -2 --age 30 --pupil-mm 5
render street-presbyope-reading --scene builtin:street --age 60 --pupil-mm 4 --focus-m 0.4
render street-presbyope-readers --scene builtin:street --age 60 --pupil-mm 4 --focus-m 0.4 --add 2.5
render street-deuteranope --scene builtin:street --cvd deutan
render near-card-presbyope --scene builtin:near-card --age 55 --pupil-mm 3 --focus-m 0.4 --fov-deg 20
render color-plates-deutan --scene builtin:color-plates --cvd deutan --fov-deg 50
echo "demo images are in out/"
