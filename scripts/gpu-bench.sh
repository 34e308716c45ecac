#!/usr/bin/env bash
# The GPU measurement of docs/performance.md, in one go on a fresh machine: install what is
# missing (scripts/install-deps.sh), build the CLI in Release, then
#   eyesim bench --backend B --json --frame 1920x1080x17 --frame 1920x1080x65
# (the bench's scenes, rays and 512×512×17 frames, plus 1920×1080 Whitted frames at 17 and 65
# pupil samples of every scene), writing the JSON and a log to OUT_DIR (default gpu-bench-out/).
# Meant to fit in 8 minutes on a GPU machine with 16 cores: every step is bounded by what is left
# of EYESIM_GPU_BENCH_SECONDS (default 480), so the run ends in time with whatever it measured.
#
#   scripts/gpu-bench.sh [OUT_DIR]
#   EYESIM_GPU_BENCH_BACKEND=egl-surfaceless EYESIM_GPU_BENCH_SMALL=1 scripts/gpu-bench.sh /tmp/out
#
# EYESIM_GPU_BENCH_BACKEND  the GL backend (default egl-device: the GPU; egl-surfaceless: llvmpipe)
# EYESIM_GPU_BENCH_SMALL=1  the bench's quick size and 192×108 frames: the dry run for CPU machines
# EYESIM_GPU_BENCH_BUILD    the build folder (default build-gpu-bench)
# EYESIM_GPU_BENCH_SKIP_DEPS=1  do not run scripts/install-deps.sh (packages already there)
# EYESIM_GPU_BENCH_EYESIM   a CLI already built (e.g. /opt/eyesim/bin/eyesim-run from
#                           scripts/gpu-bundle-unpack.sh on a bare, offline GPU machine): no
#                           install, no build
# EYESIM_GPU_BENCH_SECONDS  the whole run's budget (default 480); EYESIM_GPU_BENCH_BUILD_SECONDS the
#                           build's share (default 300) — raise both on a small CPU machine
set -euo pipefail
cd "$(dirname "$0")/.."

out=${1:-gpu-bench-out}
backend=${EYESIM_GPU_BENCH_BACKEND:-egl-device}
build=${EYESIM_GPU_BENCH_BUILD:-build-gpu-bench}
mkdir -p "$out"
log="$out/gpu-bench.log"
: >"$log"
start=$(date +%s)
deadline=$((start + ${EYESIM_GPU_BENCH_SECONDS:-480}))
say() { echo "gpu-bench: $* ($(($(date +%s) - start)) s)" | tee -a "$log" >&2; }
# Seconds a step may take: at most $1, and never past the deadline.
left() {
  local rest=$((deadline - $(date +%s)))
  [ "$rest" -gt 5 ] || { say "out of time"; exit 124; }
  echo $((rest < $1 ? rest : $1))
}

jobs=$(nproc)
if [ -n "${EYESIM_GPU_BENCH_EYESIM:-}" ]; then
  eyesim=$EYESIM_GPU_BENCH_EYESIM
  [ -x "$eyesim" ] || { say "EYESIM_GPU_BENCH_EYESIM: $eyesim is not an executable"; exit 2; }
  say "using the CLI at $eyesim (no install, no build)"
else
  if [ "${EYESIM_GPU_BENCH_SKIP_DEPS:-0}" != 1 ]; then
    say "installing what is missing"
    timeout "$(left 240)" scripts/install-deps.sh >>"$log" 2>&1
  fi

  say "configuring and building the CLI (Release)"
  launcher=()
  command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  timeout "$(left "${EYESIM_GPU_BENCH_BUILD_SECONDS:-300}")" cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DEYESIM_BUILD_TESTS=OFF \
    -DEYESIM_BUILD_BENCH=OFF "${launcher[@]}" >>"$log" 2>&1
  timeout "$(left "${EYESIM_GPU_BENCH_BUILD_SECONDS:-300}")" ninja -C "$build" -j "$jobs" eyesim >>"$log" 2>&1
  eyesim="$build/app/cli/eyesim"
fi

if [ "${EYESIM_GPU_BENCH_SMALL:-0}" = 1 ]; then
  size=(--quick --frame 192x108x17 --frame 192x108x65)
else
  size=(--frame 1920x1080x17 --frame 1920x1080x65)
fi

say "$eyesim info --backend $backend"
timeout "$(left 30)" "$eyesim" info --backend "$backend" >"$out/info.txt" 2>>"$log" || true

say "bench: --backend $backend --json ${size[*]}"
# llvmpipe's threads and Embree's: the machine's cores unless LP_NUM_THREADS says otherwise.
export LP_NUM_THREADS=${LP_NUM_THREADS:-$jobs}
status=0
timeout "$(left 480)" "$eyesim" bench --backend "$backend" --json "${size[@]}" >"$out/bench.json" 2>>"$log" || status=$?
say "bench exit code $status; JSON in $out/bench.json, log in $log"
exit "$status"
