#!/usr/bin/env bash
# cgc-scan end to end (tools/cgc-scan): over tests/scan/fixture (an OGRE program + material, a
# RetroArch preset and a broken one, a CgFX effect, plain .cg files, one with a deliberate
# error) and over tests/cg_corpus. Checks the job and link counts, which checks fail and with
# which code, the JUnit XML (well-formed, failures listed), the JSON, and the exit status.
#
# Usage: run_scan_tests.sh PATH/TO/cgc-scan SOURCE_DIR SCRATCH_DIR
set -u
if [ $# -ne 3 ]; then
    echo "usage: $0 path/to/cgc-scan source-dir scratch-dir" >&2
    exit 2
fi
SCAN=$1
SRC=$2
SCRATCH=$3
rm -rf "$SCRATCH" && mkdir -p "$SCRATCH" || exit 2

passed=0
failed=0
check() { # NAME COMMAND...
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

# ---- the fixture, GLSL 3.30 ----
"$SCAN" "$SRC/tests/scan/fixture" -j 4 --junit "$SCRATCH/fx.xml" --json "$SCRATCH/fx.json" \
    >"$SCRATCH/fx.out" 2>"$SCRATCH/fx.err"
rc=$?
check "fixture: exit status 1 (one compile and one preset fail)" [ $rc -eq 1 ]
check "fixture: no progress bar when stderr is not a terminal" [ ! -s "$SCRATCH/fx.err" ]
check "fixture: one FAIL line per failure" \
    bash -c "[ \$(grep -c '^FAIL ' '$SCRATCH/fx.out') -eq 2 ]"
check "fixture: the broken file's failure names its code" \
    grep -q '^FAIL fixture/plain/broken.cg broken_f (glslf): C1008: ' "$SCRATCH/fx.out"
check "fixture: per-folder table" grep -Eq '^fixture/retro +7 +6 +1$' "$SCRATCH/fx.out"
check "fixture: per-code table" grep -Eq '^C1008 +1$' "$SCRATCH/fx.out"
check "fixture: JSON counts, folders, codes, origins" python3 - "$SCRATCH/fx.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
def expect(what, got, want):
    if got != want: sys.exit(f"{what}: {got!r}, expected {want!r}")
expect("checks", d["checks"], 19)
expect("failed", d["failed"], 2)
expect("passed", d["passed"], 17)
expect("profileSet", d["profileSet"], "glsl330")
expect("folders", {k: (v["checks"], v["failed"]) for k, v in d["folders"].items()},
       {"fixture/fx": (5, 0), "fixture/ogre": (3, 0), "fixture/plain": (4, 1), "fixture/retro": (7, 1)})
expect("codes", d["codes"], {"C0018": 1, "C1008": 1})
compiles = [r for r in d["results"] if r["kind"] == "compile"]
links = [r for r in d["results"] if r["kind"] == "link"]
expect("compiles", len(compiles), 12)
expect("links", len(links), 6)
expect("every link passes", all(r["ok"] for r in links), True)
byOrigin = {}
for r in compiles:
    byOrigin.setdefault(r["origin"], set()).add((r["entry"], r["stage"]))
expect("cgfx entries", byOrigin["cgfx"], {("glowVS", "vertex"), ("basePS", "fragment"), ("glowPS", "fragment")})
expect("ogre entries", byOrigin["ogre"], {("tint_vp", "vertex"), ("tint_fp", "fragment")})
expect("cgp entries", byOrigin["cgp"], {("main_vertex", "vertex"), ("main_fragment", "fragment")})
expect("semantic entries", byOrigin["semantics"],
       {("plain_v", "vertex"), ("plain_f", "fragment"), ("broken_f", "fragment")})
bad = [r for r in d["results"] if not r["ok"]]
expect("failures", sorted((r["kind"], r["code"]) for r in bad), [("compile", "C1008"), ("scan", "C0018")])
broken = next(r for r in bad if r["kind"] == "compile")
expect("broken log", "broken.cg(3) : error C1008" in broken["log"], True)
PY
check "fixture: JUnit XML well-formed, failures listed" python3 - "$SCRATCH/fx.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
def expect(what, got, want):
    if got != want: sys.exit(f"{what}: {got!r}, expected {want!r}")
expect("root", root.tag, "testsuites")
expect("tests", root.get("tests"), "19")
expect("failures", root.get("failures"), "2")
suites = {s.get("name"): s for s in root.findall("testsuite")}
expect("suites", sorted(suites), ["fixture/fx", "fixture/ogre", "fixture/plain", "fixture/retro"])
for name, s in suites.items():
    cases = s.findall("testcase")
    expect(name + " tests", s.get("tests"), str(len(cases)))
    expect(name + " failures", s.get("failures"), str(sum(1 for c in cases if c.find("failure") is not None)))
fails = [(c.get("name"), c.find("failure").get("type")) for c in root.iter("testcase") if c.find("failure") is not None]
expect("failed cases", sorted(fails), [("fixture/plain/broken.cg broken_f (glslf)", "C1008"),
                                       ("fixture/retro/broken_preset.cgp", "C0018")])
PY

# ---- the fixture without its failures: exit 0 ----
mkdir -p "$SCRATCH/clean"
cp -r "$SRC/tests/scan/fixture/ogre" "$SRC/tests/scan/fixture/fx" "$SCRATCH/clean/"
"$SCAN" "$SCRATCH/clean" >"$SCRATCH/clean.out" 2>&1
check "all checks pass: exit status 0" bash -c "[ $? -eq 0 ] && grep -q '8 of 8 checks passed' '$SCRATCH/clean.out'"

# ---- other profile sets ----
for set in glsl110 es300 spirv; do
    "$SCAN" "$SRC/tests/scan/fixture" -profile-set $set --json "$SCRATCH/$set.json" >/dev/null 2>&1
    rc=$?
    check "$set: the same jobs, the same two failures" python3 - "$SCRATCH/$set.json" $set $rc <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
ok = d["profileSet"] == sys.argv[2] and d["checks"] == 19 and d["failed"] == 2 and sys.argv[3] == "1"
ok = ok and d["codes"] == {"C0018": 1, "C1008": 1}
sys.exit(0 if ok else f"{sys.argv[2]}: {d['checks']} checks, {d['failed']} failed, {d['codes']}, rc {sys.argv[3]}")
PY
done

# ---- the corpus: every book/real-world/CgFX entry found by itself ----
"$SCAN" "$SRC/tests/cg_corpus" --json "$SCRATCH/corpus.json" --junit "$SCRATCH/corpus.xml" \
    >"$SCRATCH/corpus.out" 2>&1
rc=$?
check "corpus: exit status 1 (the book's error examples fail)" [ $rc -eq 1 ]
check "corpus: counts, and only the expected files fail" python3 - "$SCRATCH/corpus.json" "$SCRATCH/corpus.xml" <<'PY'
import json, sys, xml.etree.ElementTree as ET
d = json.load(open(sys.argv[1]))
compiles = [r for r in d["results"] if r["kind"] == "compile"]
links = [r for r in d["results"] if r["kind"] == "link"]
def expect(what, got, want):
    if got != want: sys.exit(f"{what}: {got!r}, expected {want!r}")
expect("compiles", len(compiles), 147)
expect("links", len(links), 59)
failing = {r["file"].rsplit("/", 1)[-1] for r in d["results"] if not r["ok"]}
# The book's deliberate error examples (err_*, and the three listings printed with an error
# whose _fixed twin compiles), CgFX's bad_entry, and blur_multipass.cg, which needs
# -DHORIZONTAL or -DVERTICAL (its //! variants) and stops at #error without them.
allowed = {f for f in failing if f.startswith("err_")} | {
    "l11_bank_brdf_f.cg", "l12_envmap.cg", "l21_shadow_f.cg", "bad_entry.cgfx", "blur_multipass.cg"}
expect("unexpected failures", sorted(failing - allowed), [])
expect("book error examples found", len([f for f in failing if f.startswith("err_")]), 11)
expect("no _fixed file fails", [f for f in failing if "_fixed" in f], [])
expect("failed", d["failed"], 19)
root = ET.parse(sys.argv[2]).getroot()
expect("JUnit tests", int(root.get("tests")), d["checks"])
expect("JUnit failures", int(root.get("failures")), d["failed"])
PY

# ---- usage errors ----
"$SCAN" >/dev/null 2>"$SCRATCH/u1"
check "no folder: C0014, exit 2" bash -c "[ $? -eq 2 ] && grep -q 'error C0014' '$SCRATCH/u1'"
"$SCAN" "$SRC/tests/scan/fixture" -profile-set glsl999 >/dev/null 2>"$SCRATCH/u2"
check "unknown profile set: C0014, exit 2" bash -c "[ $? -eq 2 ] && grep -q 'error C0014' '$SCRATCH/u2'"
"$SCAN" "$SCRATCH/no-such-folder" >/dev/null 2>"$SCRATCH/u3"
check "missing folder: C0014, exit 2" bash -c "[ $? -eq 2 ] && grep -q 'error C0014' '$SCRATCH/u3'"
"$SCAN" "$SRC/tests/scan/fixture/fx" --json "$SCRATCH/no/such/dir/x.json" >/dev/null 2>"$SCRATCH/u4"
check "unwritable report: C0017, exit 2" bash -c "[ $? -eq 2 ] && grep -q 'error C0017' '$SCRATCH/u4'"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
