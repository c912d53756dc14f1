#!/usr/bin/env bash
# Tests of `cgc -batch JOBS [-j N]` (tools/cgc/batch.cpp): paths relative to the JOBS file,
# comments, per-job grouped messages in file order for every thread count, the summary line,
# exit status, stdout order, -l per job, and the C0010-C0013 errors.
#
# Usage: batch_tests.sh PATH/TO/cgc SCRATCH_DIR
set -u
if [ $# -ne 2 ]; then
    echo "usage: $0 path/to/cgc scratch-dir" >&2
    exit 2
fi
CGC=$1
BOOK=$(cd "$(dirname "$0")/../cg_corpus/book" && pwd) || exit 2
case $CGC in /*) ;; *) CGC=$(pwd)/$CGC ;; esac
SCRATCH=$2
rm -rf "$SCRATCH" && mkdir -p "$SCRATCH" && SCRATCH=$(cd "$SCRATCH" && pwd) || exit 2

passed=0
failed=0
check() { # NAME CONDITION...
    local name=$1
    shift
    if "$@"; then
        passed=$((passed + 1))
        echo "ok - $name"
    else
        failed=$((failed + 1))
        echo "not ok - $name"
    fi
}
has() { grep -Eq -- "$2" "$1"; }
lacks() { ! grep -Eq -- "$2" "$1"; }

J=$SCRATCH/proj
mkdir -p "$J/shaders" "$J/inc" "$J/out"
cat >"$J/inc/common.h" <<'EOF'
#define TINT float4(1, 0.5, 0.25, 1)
EOF
cat >"$J/shaders/v.cg" <<'EOF'
float4 main_v(float4 p : POSITION, uniform float4x4 mvp) : POSITION { return mul(mvp, p); }
EOF
cat >"$J/shaders/f.cg" <<'EOF'
#include "common.h"
float4 main_f() : COLOR { return TINT; }
EOF
cat >"$J/shaders/bad.cg" <<'EOF'
float4 main_f() : COLOR {
    return undeclared_thing;
}
EOF
cat >"$J/build.jobs" <<'EOF'
# the project's shaders
-profile glslv -entry main_v shaders/v.cg -o out/v.vert

-profile glslf -entry main_f -Iinc shaders/f.cg -o out/f.frag   # with an include
-profile glslf -entry main_f shaders/bad.cg -o out/bad.frag
-profile spirvf -entry main_f -I inc shaders/f.cg -o "out/f.spv"
EOF

# Run from another folder: paths resolve against the JOBS file's folder.
cd "$SCRATCH" || exit 2
"$CGC" -batch proj/build.jobs -j 3 >"$SCRATCH/out1" 2>"$SCRATCH/err1"
rc=$?
check "a failed job makes the exit status 1" [ $rc -eq 1 ]
check "summary line counts jobs" has "$SCRATCH/err1" '^4 jobs: 3 succeeded, 1 failed$'
check "outputs written relative to the jobs file" \
    bash -c "[ -s '$J/out/v.vert' ] && [ -s '$J/out/f.frag' ] && [ -s '$J/out/f.spv' ]"
check "include dir relative to the jobs file" has "$J/out/f.frag" 'vec4\(1(\.0)?, 0\.5, 0\.25, 1(\.0)?\)'
check "failed job leaves no output" bash -c "[ ! -e '$J/out/bad.frag' ]"
check "failed job's heading names its line" has "$SCRATCH/err1" '^--- proj/build.jobs\(5\): .*bad\.cg.*\[failed\]$'
check "failed job's diagnostic follows its heading" \
    bash -c "grep -A1 'build.jobs(5)' '$SCRATCH/err1' | grep -q 'bad.cg(2) : error C1008'"
check "successful silent jobs print nothing" lacks "$SCRATCH/err1" 'build.jobs\((2|4)\)'
check "stdout is empty when every job has -o" bash -c "[ ! -s '$SCRATCH/out1' ]"

# Many failing jobs on many threads: every group stays whole and in file order.
mkdir -p "$J/many"
: >"$J/many.jobs"
for i in $(seq 1 40); do
    printf 'float4 main_f() : COLOR {\n    return missing_%d;\n}\n' "$i" >"$J/many/s$i.cg"
    echo "-profile glslf -entry main_f many/s$i.cg -o out/m$i.frag" >>"$J/many.jobs"
done
for j in 1 8; do
    "$CGC" -batch "$J/many.jobs" -j$j >/dev/null 2>"$SCRATCH/many$j"
    check "-j$j: 40 failures counted" has "$SCRATCH/many$j" '^40 jobs: 0 succeeded, 40 failed$'
    check "-j$j: each heading is followed by its own job's messages, in order" python3 - "$SCRATCH/many$j" <<'PY'
import re, sys
lines = open(sys.argv[1]).read().splitlines()
expected = 1
for i, line in enumerate(lines):
    m = re.match(r"^--- .*many\.jobs\((\d+)\):", line)
    if not m:
        continue
    n = int(m.group(1))
    if n != expected: sys.exit(f"heading {n} where {expected} was due")
    body = lines[i + 1:i + 4]
    if f"many/s{n}.cg(2)" not in body[0] or f"missing_{n}" not in body[0] or "C1008" not in body[0]:
        sys.exit(f"job {n}: {body[0]!r}")
    expected += 1
if expected != 41: sys.exit(f"saw {expected - 1} headings")
PY
done
check "-j1 and -j8 print the same text" cmp -s "$SCRATCH/many1" "$SCRATCH/many8"

# Jobs without -o: programs on stdout in file order; -l sends a job's messages to its file.
cat >"$J/stdout.jobs" <<'EOF'
-profile glslv -entry main_v shaders/v.cg
-profile glslf -entry main_f -Iinc shaders/f.cg
-profile glslf -entry main_f shaders/bad.cg -l out/bad.log
EOF
"$CGC" -batch "$J/stdout.jobs" >"$SCRATCH/out2" 2>"$SCRATCH/err2"
rc=$?
check "stdout holds both programs, vertex first" python3 -c "
import sys; t = open('$SCRATCH/out2').read()
v, f = t.find('gl_Position'), t.find('0.25')
sys.exit(not (0 <= v < f))"
check "-l gets the job's diagnostics" has "$J/out/bad.log" 'error C1008'
check "-l keeps them off stderr" lacks "$SCRATCH/err2" 'C1008'
check "-l job still counts as failed" bash -c "[ $rc -eq 1 ] && grep -q '^3 jobs: 2 succeeded, 1 failed$' '$SCRATCH/err2'"

# Programs on stdout that cannot be written: C0005 and exit 1. A job's -l listing that cannot
# be written fails that job.
if [ -c /dev/full ]; then
    "$CGC" -batch "$J/stdout.jobs" >/dev/full 2>"$SCRATCH/err2f"
    check "unwritable stdout: C0005 and exit 1" bash -c "[ $? -eq 1 ] &&
        grep -q 'error C0005: cannot write to standard output' '$SCRATCH/err2f'"
fi
printf '%s\n' "-profile glslf -entry main_f shaders/bad.cg -l nosuchdir/bad.log" >"$J/listing.jobs"
"$CGC" -batch "$J/listing.jobs" >/dev/null 2>"$SCRATCH/err2l"
check "unwritable -l listing: C0005, the job failed" bash -c "[ $? -eq 1 ] &&
    grep -q 'error C0005: cannot write listing file' '$SCRATCH/err2l' &&
    grep -q '^1 jobs: 0 succeeded, 1 failed$' '$SCRATCH/err2l'"

# All jobs succeed: exit 0.
printf '%s\n' "-profile glslv -entry main_v shaders/v.cg -o out/v2.vert" >"$J/ok.jobs"
"$CGC" -batch "$J/ok.jobs" >/dev/null 2>"$SCRATCH/err3"
check "all succeeded: exit 0 and summary" bash -c "[ $? -eq 0 ] && grep -q '^1 jobs: 1 succeeded, 0 failed$' '$SCRATCH/err3'"

# Errors of the batch itself and of single lines.
"$CGC" -batch "$J/none.jobs" 2>"$SCRATCH/err4"
check "C0010: missing jobs file" bash -c "[ $? -eq 1 ] && grep -q 'error C0010' '$SCRATCH/err4'"
"$CGC" -batch "$J/ok.jobs" -j zero 2>"$SCRATCH/err5"
check "C0011: bad -j" bash -c "[ $? -eq 1 ] && grep -q 'error C0011' '$SCRATCH/err5'"
"$CGC" -batch 2>"$SCRATCH/err6"
check "C0011: no jobs file" bash -c "[ $? -eq 1 ] && grep -q 'error C0011' '$SCRATCH/err6'"
cat >"$J/lines.jobs" <<'EOF'
-profile glslv -entry main_v "shaders/v.cg -o out/q.vert
-profiles
-profile glslv -bogus shaders/v.cg
-profile glslv -entry main_v - -o out/stdin.vert
-profile nosuch shaders/v.cg
EOF
"$CGC" -batch "$J/lines.jobs" >/dev/null 2>"$SCRATCH/err7"
rc=$?
check "bad lines: exit 1, each counted" bash -c "[ $rc -eq 1 ] && grep -q '^5 jobs: 0 succeeded, 5 failed$' '$SCRATCH/err7'"
check "C0012: unterminated quote, located" has "$SCRATCH/err7" 'lines\.jobs\(1\) : error C0012'
check "C0013: not a compile" has "$SCRATCH/err7" 'lines\.jobs\(2\) : error C0013'
check "C0004: a line's unknown option, located" has "$SCRATCH/err7" 'lines\.jobs\(3\) : error C0004: unknown option "-bogus"'
check "C0013: stdin in a batch" has "$SCRATCH/err7" 'lines\.jobs\(4\) : error C0013'
check "C0001: a line's unknown profile" has "$SCRATCH/err7" 'lines\.jobs\(5\) : error C0001'

# A job is the command line's own compile: several inputs, a depfile and the diagnostic format.
cat >"$J/driver.jobs" <<'EOF'
-profile glslf -entry main_f -Iinc -MD shaders/f.cg -o out/dep.frag
-fdiagnostics-format=gcc -profile glslf -entry main_f shaders/bad.cg -o out/gcc.frag
-profile glslv -entry main_v -profile glslf -entry main_f -Iinc shaders/v.cg shaders/f.cg -o out/two.vert -o out/two.frag
EOF
"$CGC" -batch "$J/driver.jobs" -j 2 >"$SCRATCH/out_driver" 2>"$SCRATCH/err_driver"
rc=$?
check "driver options in a job: one failure, exit 1" [ $rc -eq 1 ]
check "-MD in a job writes the depfile (the -o name with .d), naming the include" \
    bash -c "grep -q 'out/dep\.frag: ' '$J/out/dep.d' && grep -q 'shaders/f\.cg' '$J/out/dep.d' &&
             grep -q 'inc/common\.h' '$J/out/dep.d'"
check "-fdiagnostics-format=gcc in a job" has "$SCRATCH/err_driver" 'shaders/bad\.cg:2:[0-9]+: error: C1008'
check "several inputs in one job, each with its own -o" \
    bash -c "[ -s '$J/out/two.vert' ] && [ -s '$J/out/two.frag' ]"

# The executable's allocator (tools/cgc/small_object_allocator.cpp) keeps freed blocks per
# thread, and -batch's printing thread frees what its workers built: the book's entries, three
# times over on 4 threads, print what one process per shader prints.
: >"$SCRATCH/book.jobs"
: >"$SCRATCH/book_single.out"
for m in "$BOOK"/*.manifest; do
    src=${m%.manifest}.cg
    while read -r kind entry _; do
        case $kind in vertex:) p=glslv ;; fragment:) p=glslf ;; *) continue ;; esac
        "$CGC" -profile $p -entry "$entry" "$src" >>"$SCRATCH/book_single.out" 2>/dev/null || continue
        echo "-profile $p -entry $entry $src" >>"$SCRATCH/book.jobs"
    done <"$m"
done
cat "$SCRATCH/book.jobs" "$SCRATCH/book.jobs" "$SCRATCH/book.jobs" >"$SCRATCH/book3.jobs"
cat "$SCRATCH/book_single.out" "$SCRATCH/book_single.out" "$SCRATCH/book_single.out" >"$SCRATCH/book3.expected"
"$CGC" -batch "$SCRATCH/book3.jobs" -j 4 >"$SCRATCH/book3.out" 2>/dev/null
check "the book three times on 4 threads prints what one process per shader prints" \
    bash -c "[ -s '$SCRATCH/book3.out' ] && cmp -s '$SCRATCH/book3.out' '$SCRATCH/book3.expected'"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
