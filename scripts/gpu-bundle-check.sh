#!/usr/bin/env bash
# Proves scripts/gpu-bundle.sh's bundle complete without a GPU machine: unpacks every part into
# a root folder that holds nothing else but glibc and Mesa's EGL driver (as a bare GPU image
# holds only its C library and its GL driver), then, chrooted there, runs
#   eyesim info --backend egl-surfaceless
#   eyesim bench --backend egl-surfaceless --quick --json
# on llvmpipe. A library the bundle forgot makes the loader fail inside the root. Needs root.
#
#   scripts/gpu-bundle-check.sh [BUNDLE_DIR] [ROOT]     (defaults .gpu-bundle, /tmp/eyesim-gpu-root)
set -euo pipefail
cd "$(dirname "$0")/.."
bundle=${1:-.gpu-bundle}
root=${2:-/tmp/eyesim-gpu-root}
multiarch=lib/x86_64-linux-gnu
say() { echo "gpu-bundle-check: $*" >&2; }

rm -rf "$root"
mkdir -p "$root/$multiarch" "$root/lib64" "$root/usr/$multiarch/dri" "$root/usr/share/glvnd/egl_vendor.d" "$root/tmp" "$root/dev"
# glibc alone.
cp -L /lib64/ld-linux-x86-64.so.2 "$root/lib64/"
for lib in libc.so.6 libm.so.6 libmvec.so.1 libpthread.so.0 libdl.so.2 librt.so.1 libresolv.so.2 libutil.so.1; do
  cp -L "/$multiarch/$lib" "$root/$multiarch/"
done
# Mesa's EGL vendor library and its software driver, with what they load: the "GPU driver".
driver=(/usr/$multiarch/libEGL_mesa.so.0 /usr/$multiarch/dri/swrast_dri.so)
for f in "${driver[@]}"; do [ -e "$f" ] || { say "$f is missing (apt-get install libegl-mesa0 libgl1-mesa-dri)"; exit 1; }; done
cp -L /usr/$multiarch/libEGL_mesa.so.0 "$root/usr/$multiarch/"
cp -L /usr/$multiarch/dri/swrast_dri.so "$root/usr/$multiarch/dri/"
cp /usr/share/glvnd/egl_vendor.d/50_mesa.json "$root/usr/share/glvnd/egl_vendor.d/"
ldd "${driver[@]}" | awk '$2 == "=>" && $3 ~ /^\// {print $3}' | sort -u | while read -r lib; do
  [ -e "$root/$multiarch/$(basename "$lib")" ] || cp -L "$lib" "$root/usr/$multiarch/"
done
# The GL dispatch libraries are the bundle's (libEGL, libGLdispatch): remove the driver's copies.
rm -f "$root/usr/$multiarch/libEGL.so.1" "$root/usr/$multiarch/libGLdispatch.so.0"

for part in "$bundle"/part*; do
  scripts/gpu-bundle-unpack.sh "$part" "$root/opt/eyesim" 2>&1 | grep -v "^gpu-bundle-unpack: not complete" >&2 || true
done
[ -f "$root/opt/eyesim/bin/eyesim" ] || { say "no bin/eyesim in $bundle"; exit 1; }

run() { # the CLI inside the root, with only the bundle's libraries on the path
  chroot "$root" /lib64/ld-linux-x86-64.so.2 --library-path /opt/eyesim/lib:/opt/eyesim/lib/fallback /opt/eyesim/bin/eyesim "$@"
}
say "inside $root: eyesim info --backend egl-surfaceless"
run info --backend egl-surfaceless
say "inside $root: eyesim bench --backend egl-surfaceless --quick --json"
LP_NUM_THREADS=${LP_NUM_THREADS:-2} run bench --backend egl-surfaceless --quick --json >"$root/tmp/bench.json"
grep -o '"agreement_passed": *[a-z]*' "$root/tmp/bench.json" >&2
say "the bundle runs with glibc and a GL driver only; bench JSON in $root/tmp/bench.json"
