#!/usr/bin/env bash
# The test command of the README and of CI: installs what is missing, builds Release with
# warnings as errors into build/, and runs every test through CTest (GL tests on Mesa llvmpipe).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DEYESIM_WERROR=ON "$@"
cmake --build "$BUILD_DIR" -j"$(nproc)"
export LP_NUM_THREADS=${LP_NUM_THREADS:-$(nproc)}
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" --timeout 900
