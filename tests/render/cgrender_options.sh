#!/usr/bin/env bash
# cgrender's command line (issue 15): one error and a hint for a bad option, -o checked before
# rendering, --set names under --strict, --version, -v timings.
# usage: cgrender_options.sh PATH/TO/cgrender SCRATCH_DIR
# Prints "ok - name" / "not ok - name" per test, then "N passed, M failed"; exits non-zero if
# any failed. Every cgrender run is under `timeout 60`.
set -u
CGRENDER=${1:?usage: cgrender_options.sh CGRENDER SCRATCH_DIR}
SCRATCH=${2:?usage: cgrender_options.sh CGRENDER SCRATCH_DIR}
case $CGRENDER in /*) ;; *) CGRENDER=$(pwd)/$CGRENDER ;; esac
rm -rf "$SCRATCH" && mkdir -p "$SCRATCH" || exit 2
cd "$SCRATCH" || exit 2
pass=0; fail=0
ok()    { echo "ok - $1"; pass=$((pass + 1)); }
notok() { echo "not ok - $1"; fail=$((fail + 1)); [ -n "${2:-}" ] && sed 's/^/#   /' <<<"$2"; }
check() { if eval "$2"; then ok "$1"; else notok "$1" "$out"; fi; }

cat >uv.cg <<'CG'
uniform float4 tint;
float4 main_f(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0.25, 1) * tint; }
CG
run() { out=$(timeout 60 "$CGRENDER" "$@" 2>&1); rc=$?; }

run --bogus
check "bad option: one error and a hint, not the usage" \
    '[ $rc -eq 1 ] && [ "$out" = "cgrender: unknown argument '"'"'--bogus'"'"'
cgrender: try '"'"'cgrender --help'"'"'" ]'

run --size 12 --fs uv.cg:main_f
check "bad value: one error and a hint" \
    '[ $rc -eq 1 ] && grep -q "^cgrender: bad --size" <<<"$out" && ! grep -q -- "--mesh" <<<"$out"'

run --help
check "--help prints the usage" '[ $rc -eq 0 ] && grep -q -- "--strict" <<<"$out"'

run --version
check "--version" '[ $rc -eq 0 ] && grep -q "^cgrender [0-9]" <<<"$out"'

# The -o problems are found before the program is compiled: a broken program is never read.
printf 'float4 main_f() : COLOR { return undefined_thing; }\n' >broken.cg
run --fs broken.cg:main_f -o out.jpg
check "-o with an unknown extension is refused before rendering" \
    '[ $rc -eq 1 ] && grep -q "cannot write out.jpg: unknown image extension" <<<"$out" &&
     ! grep -q undefined_thing <<<"$out" && [ ! -e out.jpg ]'
run --fs broken.cg:main_f -o nosuchdir/out.png
check "-o into a missing folder is refused before rendering" \
    '[ $rc -eq 1 ] && grep -q "cannot write nosuchdir/out.png: no folder nosuchdir" <<<"$out" &&
     ! grep -q undefined_thing <<<"$out"'
mkdir -p adir.png
run --fs broken.cg:main_f -o adir.png
check "-o naming a folder is refused before rendering" \
    '[ $rc -eq 1 ] && grep -q "cannot write adir.png: is a directory" <<<"$out"'

run --fs uv.cg:main_f --size 8x8 --set tint=1,1,1,1 --set tnit=1,1,1,1 --probe 0,0
check "unknown --set name: a warning, the image is still rendered" \
    '[ $rc -eq 0 ] && grep -q "^cgrender: warning: --set tnit: the programs have no uniform of that name" <<<"$out" &&
     grep -q "^probe 0,0:" <<<"$out"'
run --fs uv.cg:main_f --size 8x8 --set tnit=1,1,1,1 --strict --probe 0,0 -o strict.png
check "unknown --set name with --strict: an error, nothing written" \
    '[ $rc -eq 1 ] && grep -q "^cgrender: --set tnit: the programs have no uniform of that name (--strict)" <<<"$out" &&
     ! grep -q "^probe" <<<"$out" && [ ! -e strict.png ]'

run --fs uv.cg:main_f --size 8x8 --set tint=1,1,1,1 -v
check "-v prints compile and render times" \
    '[ $rc -eq 0 ] && grep -Eq "^cgrender: f:uv.cg:main_f: compiled in [0-9.]+ ms$" <<<"$out" &&
     grep -Eq "^cgrender: rendered in [0-9.]+ ms$" <<<"$out"'

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
