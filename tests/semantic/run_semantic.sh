#!/usr/bin/env bash
# Semantic suite: every tests/semantic/*.cg is a fragment program (entry main_f) whose colour at
# the probed pixel was worked out by hand from the Cg spec and is written in the file.
#
# usage: run_semantic.sh CGC CGRENDER SCRATCH_DIR
#
# Header comments a program may carry (one per line, anywhere in the file):
#   // expect: R G B A        the probed RGBA (required)
#   // tol: T                 per-channel tolerance (default 1e-4: cgrender prints 4 decimals)
#   // set: N=v,... N=v,...   uniform values passed to cgrender with --set
#   // refuse: TARGET CODE    cgc must reject TARGET (glslf-110, glslf-330, glslf-300es) with CODE
#   // optimize: yes          also render each path with cgrender -O (cgc -O3, docs/optimization.md)
# For each program: cgrender renders it 8x8 (rgba32f) through cgc's SPIR-V and through cgc's GLSL
# + glslang and probes pixel 4,4 (uv = 0.5625, 0.4375); then cgc compiles it for glslf at
# version=110, 330 and 300es and glslangValidator validates each output, unless a refuse line
# says that target cannot express the program (then the compile must fail with that code).
#
# Subfolders vertex/ (stage interface: varyings, vertex inputs, WPOS, FACE, DEPTH, MRT) and
# textures/ (tex* forms) hold programs that may also carry a vertex program (entry main_v,
# rendered with --vs) and these headers:
#   // texture: NAME=SPEC     a --texture for cgrender (SPEC data:FILE is relative to the .cg)
#   // probe: X,Y             the probed pixel (default 4,4)
#   // render: no             compile and validate only (e.g. vertex inputs cgrender's meshes
#                             lack, MRT outputs: cgrender writes COLOR0 only)
#   // render: spirv          render through cgc's SPIR-V only (e.g. rectangle textures: cgc's
#                             SPIR-V reads them as 2D images; GLSL's sampler2DRect has no Vulkan
#                             equivalent)
#   // refuse: TARGET CODE    as above; TARGET also glslv-110/330/300es, spirvv, spirvf
# Programs with a main_v are also compiled for glslv 110/330/300es and spirvv, and every
# program for spirvf (SPIR-V is validated inside cgc).
# Prints "ok - NAME" / "not ok - NAME" per check and "N passed, M failed"; exits non-zero on any
# failure. Every tool call runs under `timeout`.
set -u
if [ $# -ne 3 ]; then
    echo "usage: $0 CGC CGRENDER SCRATCH_DIR" >&2
    exit 2
fi
CGC=$1
CGRENDER=$2
SCRATCH=$3
HERE=$(cd "$(dirname "$0")" && pwd)
for tool in "$CGC" "$CGRENDER"; do
    [ -x "$tool" ] || { echo "error: $tool is not an executable" >&2; exit 2; }
done
GLSLANG=$(command -v glslangValidator || true)
mkdir -p "$SCRATCH" || exit 2
SCRATCH=$(cd "$SCRATCH" && pwd) || exit 2
JOBS=${SEMANTIC_JOBS:-$(nproc 2>/dev/null || echo 2)}

# near GOT WANT TOL: every channel of GOT within TOL of WANT (4 numbers each).
near() {
    awk -v got="$1" -v want="$2" -v tol="$3" 'BEGIN {
        n = split(got, g, " "); m = split(want, w, " ");
        if (n != 4 || m != 4) exit 1;
        for (i = 1; i <= 4; i++) { d = g[i] - w[i]; if (d < 0) d = -d; if (d > tol) exit 1; }
        exit 0 }'
}

# header FILE KEY: the text after "// KEY:" on each such line.
header() { sed -n "s|^[[:space:]]*//[[:space:]]*$2:[[:space:]]*||p" "$1"; }

# check FILE: writes "ok - ..." / "not ok - ..." lines (and "#" detail lines) to stdout.
check() {
    local f=$1 name want tol sets out rc got path target ver code dir probe render stage prof
    local ext entry fdir
    fdir=$(dirname "$f")
    name=$(basename "$f" .cg)
    [ "$fdir" != "$HERE" ] && name="$(basename "$fdir")/$name"
    dir=$SCRATCH/$name
    rm -rf "$dir" && mkdir -p "$dir"
    want=$(header "$f" expect | head -n 1)
    tol=$(header "$f" tol | head -n 1)
    tol=${tol:-1e-4}
    local setargs=()
    for sets in $(header "$f" set); do setargs+=(--set "$sets"); done
    local tex
    while read -r tex; do
        [ -z "$tex" ] && continue
        case "$tex" in
        *=data:/*) ;;
        *=data:*) tex="${tex%%=*}=data:$fdir/${tex#*=data:}" ;;
        esac
        setargs+=(--texture "$tex")
    done < <(header "$f" texture)
    probe=$(header "$f" probe | head -n 1)
    probe=${probe:-4,4}
    render=$(header "$f" render | head -n 1)
    local hasvs=0 vsargs=()
    if grep -Eq '\bmain_v[[:space:]]*\(' "$f"; then
        hasvs=1
        vsargs=(--vs "$f:main_v")
    fi
    if [ "$render" = no ]; then
        want=${want:-"0 0 0 0"}
    elif [ -z "$want" ]; then
        echo "not ok - $name: no '// expect:' line"
        return
    fi
    local oflag oflags=(none)
    [ "$(header "$f" optimize | head -n 1)" = yes ] && oflags+=(-O)
    for path in spirv glsl; do
        [ "$render" = no ] && break
        [ "$render" = spirv ] && [ "$path" = glsl ] && continue
        for oflag in "${oflags[@]}"; do
        local optargs=()
        [ "$oflag" = -O ] && optargs=(-O)
        out=$(timeout 60 "$CGRENDER" "${vsargs[@]}" --fs "$f:main_f" --path "$path" --size 8x8 \
              --format rgba32f --probe "$probe" "${setargs[@]}" "${optargs[@]}" 2>&1)
        rc=$?
        got=$(sed -n "s/^probe $probe: //p" <<<"$out")
        if [ $rc -eq 0 ] && near "$got" "$want" "$tol"; then
            echo "ok - $name: render $path${optargs[*]:+ -O} = $want"
        else
            echo "not ok - $name: render $path${optargs[*]:+ -O} (rc=$rc) got [$got] expected [$want] tol $tol"
            sed -n '1,6s/^/#   /p' <<<"$out"
        fi
        done
    done
    local targets=(glslf-110 glslf-330 glslf-300es spirvf)
    [ $hasvs -eq 1 ] && targets+=(glslv-110 glslv-330 glslv-300es spirvv)
    # Top-level programs keep their original checks (glslf only).
    [ "$fdir" = "$HERE" ] && targets=(glslf-110 glslf-330 glslf-300es)
    for target in "${targets[@]}"; do
        code=$(header "$f" refuse | awk -v t="$target" '$1 == t { print $2; exit }')
        prof=${target%%-*}
        ver=${target#*-}
        [ "$ver" = "$target" ] && ver=""
        case $prof in
        glslv | spirvv) stage=vert; entry=main_v ;;
        *) stage=frag; entry=main_f ;;
        esac
        case $prof in
        spirv*) ext=spv ;;
        *) ext=$stage ;;
        esac
        local po=()
        [ -n "$ver" ] && po=(-po "version=$ver")
        timeout 20 "$CGC" -profile "$prof" "${po[@]}" -entry "$entry" -o "$dir/$target.$ext" "$f" \
            >"$dir/$target.out" 2>"$dir/$target.err"
        rc=$?
        if [ -n "$code" ]; then
            if [ $rc -ne 0 ] && grep -Eq "(error|fatal) $code:" "$dir/$target.err"; then
                echo "ok - $name: $target refused with $code"
            else
                echo "not ok - $name: $target should be refused with $code (rc=$rc)"
                sed -n '1,4s/^/#   /p' "$dir/$target.err"
            fi
            continue
        fi
        if [ $rc -ne 0 ]; then
            echo "not ok - $name: $target compile (rc=$rc)"
            sed -n '1,4s/^/#   /p' "$dir/$target.err"
            continue
        fi
        if [ "$ext" = spv ]; then
            echo "ok - $name: $target compiles (validated by cgc)"
        elif [ -z "$GLSLANG" ]; then
            echo "ok - $name: $target compiles (glslangValidator not found; not validated)"
        elif timeout 20 "$GLSLANG" "$dir/$target.$ext" >"$dir/$target.glslang" 2>&1; then
            echo "ok - $name: $target compiles and validates"
        else
            echo "not ok - $name: $target output rejected by glslangValidator"
            sed -n '1,4s/^/#   /p' "$dir/$target.glslang"
        fi
    done
}

shopt -s nullglob
files=("$HERE"/${SEMANTIC_ONLY:-*}.cg "$HERE"/vertex/${SEMANTIC_ONLY:-*}.cg "$HERE"/textures/${SEMANTIC_ONLY:-*}.cg)
shopt -u nullglob
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
files=("${existing[@]}")
running=0
for i in "${!files[@]}"; do
    check "${files[$i]}" >"$SCRATCH/result.$i" 2>&1 &
    running=$((running + 1))
    if [ $running -ge "$JOBS" ]; then
        wait -n
        running=$((running - 1))
    fi
done
wait

passed=0
failed=0
for i in "${!files[@]}"; do
    cat "$SCRATCH/result.$i"
    passed=$((passed + $(grep -c '^ok - ' "$SCRATCH/result.$i")))
    failed=$((failed + $(grep -c '^not ok - ' "$SCRATCH/result.$i")))
done
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
