#!/usr/bin/env bash
# The main job: set up, build, translate a book program (per-fragment Phong, listings 4-6) to
# GLSL and SPIR-V, check that the GLSL stages link, then render it on lavapipe (Mesa's CPU
# Vulkan driver) to out/phong.png -- the image of docs/gallery.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build-release -G Ninja -DCMAKE_BUILD_TYPE=Release -DCGC_BUILD_TESTS=OFF >/dev/null
cmake --build build-release --target cgc_cli cgrender
src=tests/cg_corpus/book/l04_06_phong.cg
mkdir -p out
build-release/cgc -profile glslv -entry main_v "$src" -o out/phong.vert
build-release/cgc -profile glslf -entry main_f "$src" -o out/phong.frag
build-release/cgc -profile spirvv -entry main_v "$src" -o out/phong.vert.spv
build-release/cgc -profile spirvf -entry main_f "$src" -o out/phong.frag.spv
echo "=== out/phong.vert"; cat out/phong.vert
echo "=== out/phong.frag"; cat out/phong.frag
glslangValidator -l out/phong.vert out/phong.frag >/dev/null && echo "=== glslang: compiled and linked"
build-release/cgrender --vs "$src:main_v" --fs "$src:main_f" --mesh torus --world "rotate=35,1,0,0" \
    --set Kd=0.8,0.25,0.2 --set Ks=1,1,1 --set shininess=32 -o out/phong.png
echo "=== rendered out/phong.png (same scene as tests/scenes/l04_06_phong_fragment.scene)"
