#!/usr/bin/env bash
# Writes cmake/cgc_hot_functions.txt, the link order of the cgc executable (CMakeLists.txt,
# CGC_HOT_LINK_ORDER). A cold process maps its code 64 KiB at a time (the kernel's fault-around
# window), and on a paravirtualised machine every page mapped is a hypercall, so a cold compile
# pays for every window its functions touch (docs/performance.md, "Third round"). lld lays the
# listed functions out first, in the listed order:
#   1. each of the book's vertex/fragment entries is compiled once to GLSL (-o, replacing one
#      file) and once to SPIR-V (stdout), each in its own process under callgrind, plus
#      `cgc --version`;
#   2. a function comes earlier the more of the GLSL processes run it, then the more of the
#      SPIR-V ones (start-up and the common compile path first, then what most shaders need,
#      then one stage's code; SPIR-V's own code, mostly SPIRV-Tools, after all that GLSL
#      compiles run, so that a rarely needed front-end or GLSL function does not land beyond
#      it), ties in the order the first process met it;
#   3. every processor-specific variant of a C library routine the profile met is listed next
#      to it: valgrind runs the AVX2 memcpy where the machine itself picks the AVX-512 one;
#   4. then the data symbols (.rodata, .data.rel.ro, .data, .bss) that `--version` and a
#      quarter of the compiles touch (valgrind's lackey, scripts/lib/touched_data.py), ranked
#      the same way: their pages fault in one at a time too (docs/performance.md, "Fourth
#      round").
# Mangled names, one per line; the linker ignores a name that no longer exists, and a function
# missing from the list is only laid out as it would be anyway.
#
# Usage: scripts/hot_functions.sh   (CGC=path/to/cgc, default build/cgc: a GCC release build)
# Rerun it after large changes and commit the file.
set -euo pipefail
cd "$(dirname "$0")/.."
cgc=${CGC:-build/cgc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The GLSL compiles write with -o (one file, so all but the first replace it), the SPIR-V ones
# to stdout: both ways out are ranked with the compile path.
{
    echo "--version"
    python3 scripts/lib/book_entries.py glsl | sed "s|\$| -o $tmp/written.glsl|"
    python3 scripts/lib/book_entries.py spirv
} >"$tmp/commands"
# One callgrind run per command, two at a time; out.N keeps the command's line number N.
nl -ba -w1 -s' ' "$tmp/commands" | xargs -P "$(nproc)" -L1 sh -c '
    n=$1; shift
    valgrind --tool=callgrind --demangle=no --callgrind-out-file="'"$tmp"'/out.$n" \
        "'"$cgc"'" "$@" >/dev/null 2>&1 || true' sh
# The data the same kinds of process touch, from valgrind's lackey (every load and store; too
# slow for every command): `--version` and every fourth compile of each backend.
awk 'NR == 1 || NR % 4 == 2' "$tmp/commands" | nl -ba -w1 -s' ' | xargs -P "$(nproc)" -L1 sh -c '
    n=$1; shift
    python3 scripts/lib/touched_data.py "'"$cgc"'" "$@" >"'"$tmp"'/data.$n" || true' sh
nm "$cgc" >"$tmp/symbols"
python3 - "$tmp" <<'PY' >cmake/cgc_hot_functions.txt
import glob, os, re, sys
tmp = sys.argv[1]
name_re = re.compile(r"^c?fn=\(\d+\) ([A-Za-z_.$][A-Za-z0-9_.$]*)$", re.M)
runs = sorted(glob.glob(os.path.join(tmp, "out.*")), key=lambda p: int(p.rsplit(".", 1)[1]))
commands = open(os.path.join(tmp, "commands")).read().splitlines()
glsl, spirv, first = {}, {}, {}
for run in runs:
    # out.N profiles line N of the commands; `--version` counts with the GLSL compiles.
    counts = spirv if "-profile spirv" in commands[int(run.rsplit(".", 1)[1]) - 1] else glsl
    # fn=/cfn= lines name a function the first time the file mentions it.
    for name in dict.fromkeys(name_re.findall(open(run).read())):
        counts[name] = counts.get(name, 0) + 1
        first.setdefault(name, len(first))
order = sorted(first, key=lambda f: (-glsl.get(f, 0), -spirv.get(f, 0), first[f]))
# libc's string routines: __memmove_avx_unaligned_erms -> family __memmove
variant = re.compile(r"^(__[a-z0-9]+?)_(sse|ssse|avx|evex|erms)")
families = {}
for line in open(os.path.join(tmp, "symbols")):
    parts = line.split()
    if len(parts) == 3 and parts[1] in "tTiI" and (m := variant.match(parts[2])):
        families.setdefault(m.group(1), []).append(parts[2])
# crtbegin's start-up and exit helpers run in every process; callgrind does not name them.
order = ["_start", "frame_dummy", "register_tm_clones", "deregister_tm_clones",
         "__do_global_dtors_aux"] + order
seen, listed = set(), []
for f in order:
    m = variant.match(f)
    for g in [f] + (sorted(families.get(m.group(1), [])) if m else []):
        if g not in seen:
            seen.add(g)
            listed.append(g)
# Then the data symbols, by how many of the profiled processes touch them: lld lays out
# .rodata, .data.rel.ro, .data and .bss by the same file, so what a cold process reads shares
# its pages.
data_count, data_first = {}, {}
for run in sorted(glob.glob(os.path.join(tmp, "data.*")), key=lambda p: int(p.rsplit(".", 1)[1])):
    for name in open(run).read().split():
        data_count[name] = data_count.get(name, 0) + 1
        data_first.setdefault(name, len(data_first))
listed += [d for d in sorted(data_count, key=lambda d: (-data_count[d], data_first[d]))
           if d not in seen]
print("\n".join(listed))
PY
echo "cmake/cgc_hot_functions.txt: $(wc -l <cmake/cgc_hot_functions.txt) symbols"
