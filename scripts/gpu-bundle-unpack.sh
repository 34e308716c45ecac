#!/usr/bin/env bash
# Unpacks one part of scripts/gpu-bundle.sh's bundle into PREFIX (bin/eyesim, lib/) and, once the
# CLI and all its libraries are there, writes PREFIX/bin/eyesim-run: the CLI with its library
# path, and the NVIDIA EGL vendor file where the machine's driver keeps it outside the default
# search path. Needs only bash and xz (or python3's lzma) — what a bare GPU image has.
#
#   scripts/gpu-bundle-unpack.sh PART_DIR PREFIX
set -euo pipefail
part=${1:?usage: gpu-bundle-unpack.sh PART_DIR PREFIX}
prefix=${2:?usage: gpu-bundle-unpack.sh PART_DIR PREFIX}
[ -d "$part" ] || { echo "gpu-bundle-unpack: $part is not a folder (carry it with the call)" >&2; exit 2; }

unxz_to() { # $1 the .xz file, $2 the output
  if command -v xz >/dev/null 2>&1; then
    xz -dc "$1" >"$2.tmp"
  else
    python3 -c 'import lzma, shutil, sys; shutil.copyfileobj(lzma.open(sys.argv[1]), open(sys.argv[2], "wb"))' "$1" "$2.tmp"
  fi
  mv "$2.tmp" "$2"
}

count=0
while IFS= read -r -d '' f; do
  rel=${f#"$part"/}
  out="$prefix/${rel%.xz}"
  mkdir -p "$(dirname "$out")"
  unxz_to "$f" "$out"
  count=$((count + 1))
done < <(find "$part" -name '*.xz' -print0)
[ -f "$prefix/bin/eyesim" ] && chmod +x "$prefix/bin/eyesim"
echo "gpu-bundle-unpack: $count files from $part into $prefix" >&2

[ -x "$prefix/bin/eyesim" ] || exit 0
# Complete? The loader must resolve everything from lib/ and the machine's own libraries; the
# bundled libstdc++ and libgcc_s are added only where the machine's are missing or too old.
path="$prefix/lib"
if LD_LIBRARY_PATH="$path" ldd "$prefix/bin/eyesim" 2>&1 | grep -q "not found"; then
  path="$prefix/lib:$prefix/lib/fallback"
fi
if LD_LIBRARY_PATH="$path" ldd "$prefix/bin/eyesim" 2>&1 | grep -q "not found"; then
  echo "gpu-bundle-unpack: not complete yet (unpack the other parts):" >&2
  LD_LIBRARY_PATH="$path" ldd "$prefix/bin/eyesim" 2>&1 | grep "not found" | head -5 >&2
  exit 0
fi
# The driver's own folder, where the image keeps it outside the loader's search path.
for drv in /usr/local/nvidia/lib64 /usr/local/nvidia/lib; do
  if [ -d "$drv" ]; then path="$path:$drv"; fi
done
vendor=""
for json in /usr/share/glvnd/egl_vendor.d/10_nvidia.json /usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json; do
  if [ -f "$json" ]; then vendor=$json; break; fi
done
{
  echo '#!/usr/bin/env bash'
  echo "export LD_LIBRARY_PATH=\"$path\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}\""
  if [ -n "$vendor" ]; then echo "export __EGL_VENDOR_LIBRARY_FILENAMES=\${__EGL_VENDOR_LIBRARY_FILENAMES:-$vendor}"; fi
  echo "exec \"$prefix/bin/eyesim\" \"\$@\""
} >"$prefix/bin/eyesim-run"
chmod +x "$prefix/bin/eyesim-run"
echo "gpu-bundle-unpack: complete; run $prefix/bin/eyesim-run (library path $path${vendor:+, EGL vendor $vendor})" >&2
