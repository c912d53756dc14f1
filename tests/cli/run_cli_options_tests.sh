#!/usr/bin/env bash
# Command-line tests for the cgc options of issue 15 (diagnostic formats, -nowarn=N,
# -P, -MD/-MF/-MT, several input files, -v); run_cli_tests.sh holds the others.
#
# Usage: run_cli_options_tests.sh PATH/TO/cgc SCRATCH_DIR
# Prints "ok - NAME" / "not ok - NAME" per case and a final "N passed, M failed";
# exits non-zero if any case failed. Every cgc call runs under `timeout 10`.
# The harness (argument checks, begin/cgc/checks/report/t): cli_harness.sh.
source "$(dirname "${BASH_SOURCE[0]}")/cli_harness.sh"
write_vp() {
    cat >"$1" <<'CG'
void main(float4 p : POSITION, out float4 o : POSITION) { o = p; }
CG
}
# Two entries in one file: a vertex program main_v and a fragment program main_f.
write_pair() {
    cat >"$1" <<'CG'
void main_v(float4 p : POSITION, out float4 o : POSITION, out float4 c : COLOR0) { o = p; c = p; }
float4 main_f(float4 c : COLOR0) : COLOR { return c; }
CG
}
# Line 3: an undefined variable with a hint; line 4: a narrowing warning (C7011).
write_problems() {
    cat >"$1" <<'CG'
float4 main(float4 c : COLOR0) : COLOR {
  float level = 1;
  float x = levl;
  float3 v = c;
  return c;
}
CG
}
# A warning only: C7011 on line 2, C7501 (fract) on line 3.
write_warnings() {
    cat >"$1" <<'CG'
float4 main(float4 c : COLOR0) : COLOR {
  float3 v = c;
  return float4(fract(v), 1);
}
CG
}

# ---- cases ----

case_format_default_is_cgc() {
    write_problems a.cg
    cgc -profile glslf a.cg
    expect_rc 1 && err_has '^a\.cg\(3\) : error C1008: undefined variable "levl"$' &&
        err_has '^a\.cg\(3\) : note: did you mean "level"\?$'
}
case_format_gcc() {
    write_problems a.cg
    cgc -profile glslf -fdiagnostics-format=gcc a.cg
    expect_rc 1 && err_has '^a\.cg:3:13: error: C1008: undefined variable "levl"$' &&
        err_has '^a\.cg:3:13: note: did you mean "level"\?$' &&
        err_has '^a\.cg:4:14: warning: C7011: ' && err_lacks '\^' && out_empty
}
case_format_json() {
    write_problems a.cg
    cgc -profile glslf -fdiagnostics-format=json a.cg
    expect_rc 1 && out_empty &&
        python3 - "$ERR" <<'PY' || why "stderr is not the expected JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert isinstance(d, list) and len(d) == 2, d
e = d[0]
assert (e["file"], e["line"], e["column"], e["severity"], e["code"]) == ("a.cg", 3, 13, "error", "C1008"), e
assert e["message"] == 'undefined variable "levl"', e
assert [n["message"] for n in e["notes"]] == ['did you mean "level"?'], e
assert (d[1]["severity"], d[1]["code"], d[1]["line"]) == ("warning", "C7011", 4), d[1]
PY
}
case_format_json_success_is_empty_array() {
    write_vp a.cg
    cgc -profile glslv -fdiagnostics-format=json a.cg
    expect_rc 0 && out_has '#version' && { [ "$(tr -d ' \n' <"$ERR")" = "[]" ] || why "stderr is not []"; }
}
case_format_json_driver_messages() {
    # The driver's own messages (an ignored option, a missing file) are entries of the array.
    write_vp a.cg
    cgc -profile glslv -fdiagnostics-format=json -fastmath a.cg nosuch.cg
    expect_rc 1 && python3 - "$ERR" <<'PY' || why "stderr is not one JSON array"
import json, sys
d = json.load(open(sys.argv[1]))
assert [e["severity"] for e in d] == ["warning", "fatal error"], d
assert d[1]["code"] == "C9999" and "nosuch.cg" in d[1]["message"], d
PY
}
case_format_gcc_driver_messages() {
    write_vp a.cg
    cgc -profile glslv -fdiagnostics-format=gcc -fastmath a.cg nosuch.cg
    expect_rc 1 && err_has '^cgc: warning: option "-fastmath" is not implemented; ignored$' &&
        err_has '^cgc: fatal error: C9999: Can.t open file:nosuch\.cg$'
}
case_format_unknown() {
    write_vp a.cg
    cgc -fdiagnostics-format=msvc a.cg
    expect_rc 1 && err_has 'cgc: error C0004: option "-fdiagnostics-format=msvc": the format is cgc, gcc or json'
}
case_nowarn_by_number() {
    write_warnings a.cg
    cgc -profile glslf -nowarn=7011 a.cg
    expect_rc 0 && err_has 'warning C7501' && err_lacks 'C7011' &&
        cgc -profile glslf -nowarn=C7501,7011 a.cg && expect_rc 0 && err_empty &&
        cgc -profile glslf -nowarn a.cg && expect_rc 0 && err_empty
}
case_nowarn_bad_number() {
    write_vp a.cg
    cgc -nowarn=7011,abc a.cg
    expect_rc 1 && err_has 'cgc: error C0004: option "-nowarn=7011,abc": "abc" is not a warning number'
}
case_preprocess_no_line_markers() {
    printf 'float twice(float x) { return 2 * x; }\n' >inc.cgh
    printf '#include "inc.cgh"\nvoid main(float4 p : POSITION, out float4 o : POSITION) { o = twice(p.x); }\n' >a.cg
    cgc -E a.cg
    expect_rc 0 && out_has '^#line' &&
        cgc -E -P a.cg && expect_rc 0 && out_lacks '#line' && out_has 'float twice' && out_has 'o = twice'
}
write_includes() {
    mkdir -p inc "with space"
    printf 'float one() { return 1; }\n' >inc/one.cgh
    printf '#include "one.cgh"\nfloat two() { return one() * 2; }\n' >inc/two.cgh
    printf 'float three() { return 3; }\n' >"with space/three.cgh"
    printf '#include "two.cgh"\n#include "with space/three.cgh"\nvoid main(float4 p : POSITION, out float4 o : POSITION) { o = p * two() * three(); }\n' >a.cg
}
case_depfile_md() {
    write_includes
    cgc -Iinc -MD -o out.vert a.cg
    expect_rc 0 && file_has out.vert '#version' &&
        { printf 'out.vert: \\\n  a.cg \\\n  inc/two.cgh \\\n  inc/one.cgh \\\n  with\\ space/three.cgh\n' | cmp -s - out.d ||
            why "out.d is [$(cat out.d 2>/dev/null)]"; }
}
case_depfile_mf_mt() {
    write_includes
    cgc -Iinc -MF deps/a.dep -MT 'build/$x' -o out.vert a.cg
    expect_rc 1 && err_has 'cgc: error C0005' && mkdir deps &&
        cgc -Iinc -MF deps/a.dep -MT 'build/$x' -o out.vert a.cg && expect_rc 0 &&
        file_has deps/a.dep '^build/\$\$x: \\$' && file_has deps/a.dep '^  inc/one\.cgh \\$' &&
        no_file out.d
}
case_depfile_needs_target() {
    write_vp a.cg
    cgc -MD a.cg
    expect_rc 1 && err_has 'cgc: error C0004: option "-MD" / "-MF" needs -o FILE' &&
        cgc -MD -MT x -o - a.cg && expect_rc 1 && err_has 'C0004: option "-MD" needs -o FILE or -MF FILE' &&
        cgc -MF a.d -MT x -o - a.cg && expect_rc 0 && out_has '#version' && file_has a.d '^x: \\$'
}
case_depfile_not_written_on_failure() {
    printf 'void main(float4 p : POSITION, out float4 o : POSITION) { o = q; }\n' >a.cg
    cgc -MD -o out.vert a.cg
    expect_rc 1 && only_files a.cg
}
case_two_files_in_turn() {
    write_vp a.cg
    write_pair b.cg
    cgc -profile glslv -entry main -profile glslf -entry main_f a.cg b.cg -o a.vert -o b.frag
    expect_rc 0 && out_empty && file_has a.vert '^// glslv output' && file_has b.frag '^// glslf output' &&
        file_has b.frag 'main_f' &&
        { glslangValidator a.vert b.frag >glslang.log 2>&1 || why "glslang: $(cat glslang.log)"; }
}
case_two_entries_of_one_file() {
    write_pair b.cg
    cgc -profile glslv -entry main_v -profile glslf -entry main_f b.cg b.cg -o b.vert -o b.frag
    expect_rc 0 && file_has b.vert '^// glslv output' && file_has b.frag '^// glslf output' &&
        file_has b.vert 'gl_Position' &&
        { glslangValidator -l b.vert b.frag >glslang.log 2>&1 || why "glslang: $(cat glslang.log)"; }
}
case_two_files_to_stdout() {
    write_vp a.cg
    write_vp b.cg
    cgc -profile glslv -nocomments a.cg b.cg
    expect_rc 0 && { [ "$(grep -c '^#version' "$OUT")" -eq 2 ] || why "not two programs on stdout"; }
}
case_two_files_one_fails() {
    # The second file still compiles when the first fails; the exit status says one failed.
    printf 'void main(float4 p : POSITION, out float4 o : POSITION) { o = q; }\n' >bad.cg
    write_vp good.cg
    cgc -profile glslv bad.cg good.cg -o bad.vert -o good.vert
    expect_rc 1 && err_has 'bad\.cg\(1\) : error C1008' && file_has good.vert '#version' && no_file bad.vert
}
case_two_files_counts() {
    write_vp a.cg
    write_vp b.cg
    write_vp c.cg
    cgc -entry main -entry main a.cg b.cg c.cg
    expect_rc 1 && err_has 'cgc: error C0004: option "-entry" given 2 times for 3 input files' &&
        cgc -profile glslv a.cg b.cg -reflect one.json && expect_rc 1 &&
        err_has 'option "-reflect" given 1 time for 2 input files: give it once per input file, in the same order$'
}
case_two_files_bad_profile() {
    write_vp a.cg
    write_vp b.cg
    cgc -profile glslv -profile nosuch a.cg b.cg
    expect_rc 1 && err_has 'cgc: error C0001: unsupported profile "nosuch"'
}
case_version_then_compile() {
    write_vp a.cg
    cgc -v -profile glslv a.cg
    expect_rc 0 && err_has '^version ' && out_has '#version' &&
        cgc -v && expect_rc 0 && out_has '^version ' &&
        cgc -v -fdiagnostics-format=json a.cg && expect_rc 0 &&
        python3 - "$ERR" <<'PY' || why "-v with json: stderr is not one array with the version"
import json, sys
d = json.load(open(sys.argv[1]))
assert len(d) == 1 and d[0]["severity"] == "note" and d[0]["message"].startswith("version "), d
PY
}
case_did_you_mean_glsl_spelling() {
    cat >a.cg <<'CG'
float4 main(float2 uv : TEXCOORD0, uniform sampler2D t) : COLOR {
  return texture2D(t, uv);
}
CG
    cgc -profile glslf a.cg
    expect_rc 1 && err_has '^a\.cg\(2\) : error C1012: undefined function "texture2D"$' &&
        err_has '^a\.cg\(2\) : note: "texture2D" is GLSL; Cg spells it "tex2D"$'
}
case_missing_entry_lists_functions() {
    write_pair b.cg
    cgc -profile glslf -entry mainf b.cg
    expect_rc 1 && err_has '^error C1041: entry function "mainf" not found$' &&
        err_has '^note: functions defined: main_v, main_f \(choose one with -entry\)$' &&
        err_has '^note: did you mean "main_f"\?$'
}

for c in format_default_is_cgc format_gcc format_json format_json_success_is_empty_array \
    format_json_driver_messages format_gcc_driver_messages format_unknown nowarn_by_number nowarn_bad_number \
    preprocess_no_line_markers depfile_md depfile_mf_mt depfile_needs_target \
    depfile_not_written_on_failure two_files_in_turn two_entries_of_one_file two_files_to_stdout \
    two_files_one_fails two_files_counts two_files_bad_profile version_then_compile \
    did_you_mean_glsl_spelling missing_entry_lists_functions; do
    t "$c"
done

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
