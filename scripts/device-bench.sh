#!/bin/bash
# Every GPU bench in one call, on a headless NVIDIA machine that has no Node and no registry
# (the lent device machine): run from the repository root with $OUT set to a folder to fill.
# It needs, beside the working tree (all ignored by git, carried to the machine):
#   .device/node.xz          an xz-compressed Node 20 binary
#   .device/modules.tar.xz   node_modules built here: gl (headless-gl, its src/javascript
#                            included: gl/index.js requires it), lygia, glsl-worley,
#                            fastnoise-lite, webgpu (Dawn for Node) and their dependencies
#   .device/peers/webgl-noise  the reference GLSL, for the K mode's reference rows (optional)
#   .gl/*.deb                Debian's libglvnd and libvulkan1 packages, unpacked, not installed
# headless-gl's ANGLE finds the Vulkan loader only beside its own binary, hence the copy.
# Usage: bash scripts/device-bench.sh [k16]
exec > >(tee "$OUT/log.txt") 2>&1
set -x
mkdir -p /tmp/debs && for d in .gl/*.deb; do dpkg -x "$d" /tmp/debs; done
mkdir -p /tmp/n && xz -dc .device/node.xz > /tmp/n/node && chmod +x /tmp/n/node
export PATH=/tmp/n:$PATH
tar xJf .device/modules.tar.xz
SYSVK=$(ldconfig -p | awk '/libvulkan.so.1 /{print $NF; exit}')
cp -L "${SYSVK:-/tmp/debs/usr/lib/x86_64-linux-gnu/libvulkan.so.1}" node_modules/gl/build/Release/libvulkan.so.1
export LD_LIBRARY_PATH=/tmp/debs/usr/lib/x86_64-linux-gnu
mkdir -p ../shared/peers && cp -r .device/peers/webgl-noise ../shared/peers/ 2>/dev/null
export ANGLE_DEFAULT_PLATFORM=vulkan
nvidia-smi -L
GPU=$(nvidia-smi --query-gpu=name --format=csv,noheader | head -1)
node scripts/build-glsl.js || exit 1
NOTE="device machine, $GPU, not shared"
# Each step is bounded so that one slow step leaves time for the rest; results are copied after each.
timeout 200 node bench/index.js --evaluations 16 --repeats 5 --machine "$GPU" --note "$NOTE"
cp -r bench/results "$OUT/"
# With the argument "k16", the K-evaluation run alone (when little device time is left).
[ "$1" = k16 ] && exit 0
timeout 90 node bench/function-cost.js --rounds 7 --size 2048
cp -r bench/results "$OUT/"
timeout 90 node bench/index.js --only gpu --repeats 5 --machine "$GPU" --note "$NOTE"
cp -r bench/results "$OUT/"
timeout 45 node bench/dawn.js --size 4096 --repeats 5 --machine "$GPU"
cp -r bench/results "$OUT/"
