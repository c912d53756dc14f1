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
# For each program: cgrender renders it 8x8 (rgba32f) through cgc's SPIR-V and through cgc's GLSL
# + glslang and probes pixel 4,4 (uv = 0.5625, 0.4375); then cgc compiles it for glslf at
# version=110, 330 and 300es and glslangValidator validates each output, unless a refuse line
# says that target cannot express the program (then the compile must fail with that code).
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
    local f=$1 name want tol sets out rc got path target ver code dir
    name=$(basename "$f" .cg)
    dir=$SCRATCH/$name
    rm -rf "$dir" && mkdir -p "$dir"
    want=$(header "$f" expect | head -n 1)
    tol=$(header "$f" tol | head -n 1)
    tol=${tol:-1e-4}
    local setargs=()
    for sets in $(header "$f" set); do setargs+=(--set "$sets"); done
    if [ -z "$want" ]; then
        echo "not ok - $name: no '// expect:' line"
        return
    fi
    for path in spirv glsl; do
        out=$(timeout 60 "$CGRENDER" --fs "$f:main_f" --path "$path" --size 8x8 --format rgba32f \
              --probe 4,4 "${setargs[@]}" 2>&1)
        rc=$?
        got=$(sed -n 's/^probe 4,4: //p' <<<"$out")
        if [ $rc -eq 0 ] && near "$got" "$want" "$tol"; then
            echo "ok - $name: render $path = $want"
        else
            echo "not ok - $name: render $path (rc=$rc) got [$got] expected [$want] tol $tol"
            sed -n '1,6s/^/#   /p' <<<"$out"
        fi
    done
    for target in 110 330 300es; do
        code=$(header "$f" refuse | awk -v t="glslf-$target" '$1 == t { print $2; exit }')
        ver=$target
        timeout 20 "$CGC" -profile glslf -po "version=$ver" -entry main_f -o "$dir/$ver.frag" "$f" \
            >"$dir/$ver.out" 2>"$dir/$ver.err"
        rc=$?
        if [ -n "$code" ]; then
            if [ $rc -ne 0 ] && grep -Eq "(error|fatal) $code:" "$dir/$ver.err"; then
                echo "ok - $name: glslf-$target refused with $code"
            else
                echo "not ok - $name: glslf-$target should be refused with $code (rc=$rc)"
                sed -n '1,4s/^/#   /p' "$dir/$ver.err"
            fi
            continue
        fi
        if [ $rc -ne 0 ]; then
            echo "not ok - $name: glslf-$target compile (rc=$rc)"
            sed -n '1,4s/^/#   /p' "$dir/$ver.err"
            continue
        fi
        if [ -z "$GLSLANG" ]; then
            echo "ok - $name: glslf-$target compiles (glslangValidator not found; not validated)"
        elif timeout 20 "$GLSLANG" "$dir/$ver.frag" >"$dir/$ver.glslang" 2>&1; then
            echo "ok - $name: glslf-$target compiles and validates"
        else
            echo "not ok - $name: glslf-$target output rejected by glslangValidator"
            sed -n '1,4s/^/#   /p' "$dir/$ver.glslang"
        fi
    done
}

files=("$HERE"/${SEMANTIC_ONLY:-*}.cg)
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
