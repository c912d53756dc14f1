#!/usr/bin/env bash
# Frame times of book scenes on the Vulkan device (lavapipe unless DEVICE is set), through
# cgc's SPIR-V, cgc's SPIR-V with -O, and cgc's GLSL compiled by glslang -- measured side by
# side in one run, so the ratios hold on a noisy machine. Copy the table into
# docs/performance.md with the date and machine.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build-release}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCGC_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --target cgrender >/dev/null
frames=${FRAMES:-20}
device=()
[ -n "${DEVICE:-}" ] && device=(--device "$DEVICE")
median() { "$build/cgrender" "$@" "${device[@]}" --frames "$frames" | sed -n 's/^frames [0-9]*: median \([0-9.]*\) ms.*/\1/p'; }
echo "| scene | spirv ms | spirv -O ms | glsl ms | -O / spirv | glsl / spirv |"
echo "|---|---|---|---|---|---|"
for s in ${SCENES:-l04_06_phong_fragment l12_envmap l18_21_shadow_map l22_24_volume_raycast}; do
    f=tests/scenes/$s.scene
    a=$(median "$f"); b=$(median "$f" -O); c=$(median "$f" --path glsl)
    echo "| $s | $a | $b | $c | $(echo "scale=2; $b / $a" | bc) | $(echo "scale=2; $c / $a" | bc) |"
done
