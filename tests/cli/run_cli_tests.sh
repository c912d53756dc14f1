#!/usr/bin/env bash
# Command-line tests for the cgc driver (tools/cgc/main.cpp).
#
# Usage: run_cli_tests.sh PATH/TO/cgc SCRATCH_DIR
# Prints "ok - NAME" / "not ok - NAME" per case and a final "N passed, M failed";
# exits non-zero if any case failed. Every cgc call runs under `timeout 10`.
# The harness (argument checks, begin/cgc/checks/report/t): cli_harness.sh.
source "$(dirname "${BASH_SOURCE[0]}")/cli_harness.sh"
write_vp() {
    cat >"$1" <<'CG'
void main(float4 p : POSITION, out float4 o : POSITION) { o = p; }
CG
}
write_bad() {
    cat >"$1" <<'CG'
void main(float4 p : POSITION, out float4 o : POSITION)
{
    o = p + undefined_variable;
}
CG
}

# ---- cases ----

case_help() {
    cgc -h
    expect_rc 0 && out_has '-profile'
}
case_long_help() {
    cgc -help
    expect_rc 0 && out_has '-profile' && out_has 'glslv'
}
case_version() {
    cgc --version
    expect_rc 0 && out_has '[0-9]'
}
case_version_short() {
    cgc -v
    expect_rc 0 && out_has '[0-9]'
}
case_profiles() {
    cgc -profiles
    expect_rc 0 && out_has '^glslv$' && out_has '^glslf$'
}
case_unknown_option() {
    write_vp a.cg
    cgc -bogus a.cg
    expect_rc 1 && err_has 'cgc: error C0004: unknown option "-bogus"' && out_empty
}
case_missing_argument() {
    write_vp a.cg
    cgc a.cg -o
    expect_rc 1 && err_has 'cgc: error C0004: .*requires an argument'
}
case_missing_file() {
    cgc -profile glslv nosuchfile.cg
    expect_rc 1 && err_has 'fatal error C9999' && err_has 'nosuchfile\.cg' && out_empty
}
case_two_inputs() {
    write_vp a.cg
    write_vp b.cg
    # Several inputs compile in turn (run_cli_options_tests.sh); one -o cannot take both.
    cgc -profile glslv a.cg b.cg -o out.vert
    expect_rc 1 && err_has 'cgc: error C0004: .*input' && out_empty
}
case_no_input() {
    cgc -profile glslv
    expect_rc 1 && err_has 'cgc: error C0004: no input file'
}
case_unsupported_profile() {
    write_vp a.cg
    cgc -profile nosuchprofile a.cg
    expect_rc 1 && err_has 'cgc: error C0001: .*nosuchprofile'
}
case_compile_stdout() {
    write_vp a.cg
    cgc -profile glslv a.cg
    expect_rc 0 && out_has '#version' && only_files a.cg
}
case_default_entry_and_profile() {
    write_vp a.cg
    cgc a.cg
    expect_rc 0 && out_has '#version'
}
case_stdin_input() {
    write_vp a.cg
    timeout 10 "$CGC" -profile glslv - <a.cg >"$OUT" 2>"$ERR"
    RC=$?
    expect_rc 0 && out_has '#version'
}
case_output_file() {
    write_vp a.cg
    cgc -profile glslv -o out.vert a.cg
    expect_rc 0 && file_has out.vert '#version' && out_empty && only_files a.cg out.vert
}
case_output_replaces_file() {
    write_vp a.cg
    echo stale >out.vert
    cgc -profile glslv a.cg -o out.vert
    expect_rc 0 && file_has out.vert '#version' && ! grep -q stale out.vert && only_files a.cg out.vert
}
case_output_dash_is_stdout() {
    write_vp a.cg
    cgc -profile glslv -o - a.cg
    expect_rc 0 && out_has '#version' && only_files a.cg
}
case_output_unwritable() {
    write_vp a.cg
    cgc -profile glslv -o nosuchdir/out.vert a.cg
    expect_rc 1 && err_has 'cgc: error C0005' && only_files a.cg
}
case_compile_error() {
    write_bad bad.cg
    printf 'previous output\n' >out.vert
    cp out.vert expected.vert
    cgc -profile glslv -o out.vert bad.cg
    expect_rc 1 && err_has 'bad\.cg\([0-9]+\) : error C1008' &&
        { cmp -s out.vert expected.vert || why "out.vert changed"; } &&
        only_files bad.cg out.vert expected.vert && out_empty
}
case_compile_error_stdout() {
    write_bad bad.cg
    cgc -profile glslv bad.cg
    expect_rc 1 && err_has 'error C1008' && out_empty
}
case_listing_file() {
    write_bad bad.cg
    cgc -profile glslv -l list.txt bad.cg
    expect_rc 1 && file_has list.txt 'bad\.cg\([0-9]+\) : error C1008' && err_lacks 'C1008'
}
case_listing_file_success() {
    write_vp a.cg
    cgc -profile glslv -l list.txt -o out.vert a.cg
    expect_rc 0 && { [ -f list.txt ] || why "no list.txt"; } && file_has out.vert '#version'
}
# Write failures on the driver's own streams (stdout, the -l listing) are errors (C0005).
case_stdout_unwritable() {
    [ -c /dev/full ] || { echo "# skipped: no /dev/full"; return 0; }
    write_vp a.cg
    timeout 10 "$CGC" -profile glslv a.cg >/dev/full 2>"$ERR"
    RC=$?
    expect_rc 1 && err_has 'cgc: error C0005: cannot write to standard output'
}
case_listing_unwritable() {
    [ -c /dev/full ] || { echo "# skipped: no /dev/full"; return 0; }
    write_bad bad.cg
    cgc -profile glslv -l /dev/full bad.cg
    expect_rc 1 && err_has 'cgc: error C0005: cannot write listing file "/dev/full"'
}
case_listing_unopenable() {
    write_vp a.cg
    cgc -profile glslv -l nosuchdir/list.txt -o out.vert a.cg
    expect_rc 1 && err_has 'cgc: error C0005: cannot open listing file "nosuchdir/list.txt"' &&
        only_files a.cg
}
case_preprocess_define() {
    printf 'int value_of_foo = FOO;\n' >p.cg
    cgc -E -DFOO=3 p.cg
    expect_rc 0 && out_has 'value_of_foo *= *3' && out_lacks '\bFOO\b'
}
case_preprocess_define_separate() {
    printf 'int value_of_foo = FOO;\n' >p.cg
    cgc -E -D FOO p.cg
    expect_rc 0 && out_has 'value_of_foo *= *1'
}
case_preprocess_undefine() {
    printf '#ifdef FOO\nint foo_is_defined;\n#else\nint foo_is_not_defined;\n#endif\n' >p.cg
    cgc -E -DFOO -UFOO p.cg
    expect_rc 0 && out_has 'foo_is_not_defined' && out_lacks 'foo_is_defined'
}
case_include_dir() {
    mkdir inc
    printf '#define FROM_HEADER 7\n' >inc/h.cgh
    printf '#include "h.cgh"\nint v = FROM_HEADER;\n' >p.cg
    cgc -E -I inc p.cg
    expect_rc 0 && out_has 'v *= *7' && rm -r inc && cgc -E -Iinc p.cg && expect_rc 1
}
case_profile_option_version() {
    write_vp a.cg
    cgc -profile glslv -po version=110 a.cg
    expect_rc 0 && out_has '^#version 110'
}
case_profileopts_long_form() {
    write_vp a.cg
    cgc -profile glslv -profileopts version=120 a.cg
    expect_rc 0 && out_has '^#version 120'
}
case_spirv_binary() {
    write_vp a.cg
    cgc -profile spirvv a.cg -o a.spv
    # SPIR-V magic number 0x07230203, little-endian.
    expect_rc 0 && [ "$(od -An -tx1 -N4 a.spv | tr -d ' ')" = 03022307 ] || why "a.spv is not SPIR-V"
}
# Geometry programs (docs/geometry.md): -profile glslg / spirvg, primitives and the vertex
# limit from -po, version 1.20 refused (C3520).
case_geometry_profiles() {
    cat >g.cg <<'CG'
void gs(AttribArray<float4> p : POSITION) { emitVertex(p[0] : POSITION); }
CG
    cgc -profile glslg -entry gs -po LINE,LINE_OUT,MaxVertices=4 g.cg &&
        expect_rc 0 && out_has '^layout\(lines\) in;' &&
        out_has '^layout\(line_strip, max_vertices = 4\) out;' &&
        cgc -profile spirvg -entry gs -po text g.cg && expect_rc 0 &&
        out_has 'OpEntryPoint Geometry' && out_has 'OutputVertices 1' &&
        cgc -profile glslg -entry gs -po version=120 g.cg && expect_rc 1 && err_has 'error C3520' &&
        cgc -profiles && out_has '^glslg$' && out_has '^spirvg$'
}
case_spirv_text() {
    write_vp a.cg
    cgc -profile spirvv -po text a.cg
    expect_rc 0 && out_has 'OpEntryPoint Vertex' && out_has 'BuiltIn Position'
}
case_entry_select() {
    cat >two.cg <<'CG'
void first_vp(float4 p : POSITION, out float4 o : POSITION) { o = p; }
void second_vp(float4 p : POSITION, out float4 o : POSITION) { o = p * 0.5; }
CG
    cgc -profile glslv -entry first_vp two.cg
    expect_rc 0 && out_has '#version' && cp "$OUT" first.out &&
        cgc -profile glslv -entry second_vp two.cg && expect_rc 0 && out_has '#version' &&
        { ! cmp -s "$OUT" first.out || why "both entries gave the same code"; } &&
        cgc -profile glslv -entry no_such_entry two.cg && expect_rc 1
}
case_not_implemented_options() {
    write_vp a.cg
    cgc -profile glslv -fastmath -unroll all -looplimit 10 a.cg
    expect_rc 0 && out_has '#version' &&
        err_has 'cgc: warning: option "-fastmath" is not implemented; ignored' &&
        err_has 'option "-unroll" is not implemented'
}
write_optimizable_fp() {
    cat >"$1" <<'CG'
float4 main(float2 uv : TEXCOORD0, uniform sampler2D tex, uniform float4 tint,
            uniform float weights[4]) : COLOR
{
    float sum = 0;
    for (int i = 0; i < 4; i++) sum += weights[i];
    return tex2D(tex, uv) * tint * sum;
}
CG
}
# spirv_magic FILE: FILE starts with the SPIR-V magic number (little-endian).
spirv_magic() {
    [ "$(od -An -tx1 -N4 "$1" | tr -d ' ')" = 03022307 ] || why "$1 is not SPIR-V"
}
case_spirv_optimize() {
    write_optimizable_fp a.cg
    cgc -profile spirvf a.cg -o plain.spv && expect_rc 0 && spirv_magic plain.spv &&
        cgc -profile spirvf -O a.cg -o opt.spv && expect_rc 0 && err_empty && spirv_magic opt.spv &&
        { [ "$(wc -c <opt.spv)" -le "$(wc -c <plain.spv)" ] || why "-O output is larger"; } &&
        { ! cmp -s plain.spv opt.spv || why "-O changed nothing"; } &&
        cgc -profile spirvf -O3 a.cg -o opt3.spv && expect_rc 0 &&
        { cmp -s opt.spv opt3.spv || why "-O3 differs from -O"; } &&
        cgc -profile spirvf -O2 a.cg -o opt2.spv && expect_rc 0 && spirv_magic opt2.spv &&
        { [ "$(wc -c <opt2.spv)" -le "$(wc -c <plain.spv)" ] || why "-O2 output is larger"; } &&
        cgc -profile spirvf -O3 -O0 a.cg -o off.spv && expect_rc 0 &&
        { cmp -s plain.spv off.spv || why "-O0 did not turn -O off"; }
}
case_spirv_optimize_names() {
    write_optimizable_fp a.cg
    cgc -profile spirvf -O -po text a.cg
    expect_rc 0 && out_has 'OpMemberName %cgc_Uniforms 0 "tint"' &&
        out_has 'OpMemberName %cgc_Uniforms 1 "weights"' && out_has 'OpName %tex "tex"'
}
case_glsl_optimization_levels() {
    # docs/optimization.md: -O1 folds `if (false)` and drops the dead code and the uniform only
    # it read (reflected as unreferenced); -O0 (the default) leaves the output as written.
    cat >a.cg <<'CG'
float4 main(float4 p : POSITION, uniform float4x4 mvp, uniform float4 debugTint) : POSITION
{
    float4 r = mul(mvp, p);
    if (false) r = debugTint;
    return r;
}
CG
    # -nocomments: the reflection header repeats the command line, which differs.
    cgc -profile glslv -nocomments a.cg -o plain.vert && expect_rc 0 &&
        cgc -profile glslv -nocomments -O0 a.cg -o o0.vert && expect_rc 0 &&
        { cmp -s plain.vert o0.vert || why "-O0 changed the default output"; } &&
        cgc -profile glslv -nocomments -O1 a.cg -o o1.vert && expect_rc 0 && err_empty &&
        { grep -q debugTint plain.vert || why "-O0 dropped debugTint"; } &&
        { ! grep -q debugTint o1.vert || why "-O1 kept debugTint"; } &&
        cgc -profile glslv -O1 a.cg && expect_rc 0 &&
        out_has '//var float4 debugTint :  :  : ' && out_has '//var float4x4 mvp :  : mvp'
}
write_retro_fp() {
    cat >"$1" <<'CG'
#pragma parameter SHARP "Sharpness" 0.5 0.0 1.0 0.05
struct input { float2 video_size; float2 texture_size; };
uniform float SHARP = 0.5;
float4 main_fragment(float2 tex : TEXCOORD0, uniform sampler2D decal : TEXUNIT0,
                     uniform input IN) : COLOR
{
    return tex2D(decal, tex * IN.video_size / IN.texture_size) * SHARP;
}
CG
}
case_reflection_header() {
    write_retro_fp a.cg
    cgc -profile glslf -entry main_fragment a.cg
    expect_rc 0 && out_has '^//profile glslf$' && out_has '^//program main_fragment$' &&
        out_has '^//var float2 IN\.video_size :  : IN\.video_size : [0-9]+ : 1$' &&
        out_has '^//var sampler2D decal : TEXUNIT0 : decal 0 : [0-9]+ : 1$' &&
        out_has '^//var float[24] tex : \$vin\.TEXCOORD0 : ' && out_has '^//default SHARP = 0\.5$' &&
        out_has '^#version'
}
case_reflection_header_es() {
    write_retro_fp a.cg
    cgc -profile glesf -po version=300es -entry main_fragment a.cg -o a.frag
    expect_rc 0 && { head -1 a.frag | grep -q '^#version 300 es$' || why "#version not first"; } &&
        file_has a.frag '^//var sampler2D decal : TEXUNIT0 : decal 0 : '
}
case_nocomments() {
    write_retro_fp a.cg
    cgc -profile glslf -entry main_fragment -nocomments a.cg -o one.frag && expect_rc 0 &&
        cgc -profile glslf -entry main_fragment -po nocomments a.cg -o two.frag && expect_rc 0 &&
        { head -1 one.frag | grep -q '^#version' || why "-nocomments kept the header"; } &&
        { cmp -s one.frag two.frag || why "-po nocomments differs from -nocomments"; }
}
case_spirv_has_no_header() {
    write_retro_fp a.cg
    cgc -profile spirvf -entry main_fragment -po text a.cg
    expect_rc 0 && out_lacks '//var' && out_has 'OpCapability'
}
case_reflect_json() {
    write_retro_fp a.cg
    cgc -profile glslf -entry main_fragment -reflect a.json -o a.frag a.cg
    expect_rc 0 && file_has a.json '"name": "IN.video_size"' && file_has a.json '"unit": 0' &&
        file_has a.json '"label": "Sharpness"' && file_has a.frag '^//var' &&
        only_files a.cg a.json a.frag
}
case_reflect_json_untouched_on_failure() {
    write_bad bad.cg
    printf 'previous reflection\n' >a.json
    cp a.json expected.json
    cgc -profile glslv -reflect a.json bad.cg
    expect_rc 1 && err_has 'error C1008' &&
        { cmp -s a.json expected.json || why "a.json changed"; } &&
        only_files bad.cg a.json expected.json
}
case_reflect_json_unwritable() {
    write_vp a.cg
    cgc -profile glslv -reflect nosuchdir/a.json a.cg
    expect_rc 1 && err_has 'cgc: error C0005' && only_files a.cg
}
case_nowarn_numbers() {
    write_vp a.cg
    cgc -profile glslv -nowarn=3,7 a.cg
    expect_rc 0 && out_has '#version' && err_empty
}
case_nowarn() {
    write_vp a.cg
    cgc -profile glslv -nowarn -strict a.cg
    expect_rc 0 && out_has '#version' && err_empty
}
case_werror_unreached_function() {
    # An error in a function the entry does not reach is warning C1080; -Werror makes it fail.
    cat >a.cg <<'CG'
void main(float4 p : POSITION, out float4 o : POSITION) { o = p; }
vertout unused(appin IN) { return IN; }
CG
    cgc -profile glslv a.cg
    expect_rc 0 && out_has '#version' && err_has 'warning C1080' &&
        { cgc -profile glslv -Werror a.cg; expect_rc 1; } && err_has 'error C1080'
}
case_quiet() {
    write_vp a.cg
    cgc -quiet -profile glslv -o out.vert a.cg
    expect_rc 0 && out_empty && err_empty && file_has out.vert '#version'
}
case_nocode() {
    write_vp a.cg
    cgc -profile glslv -nocode -o out.vert a.cg
    expect_rc 0 && out_empty && only_files a.cg
}
case_nocode_error() {
    write_bad bad.cg
    cgc -profile glslv -nocode bad.cg
    expect_rc 1 && err_has 'error C1008'
}
write_effect() {
    cat >"$1" <<'CG'
float4 main_f(float4 c : COLOR, uniform float4 tint) : COLOR { return c * tint; }
sampler2D decal = sampler_state { MinFilter = Linear; };
technique Main <string ui = "main";> {
    pass P0 { FragmentProgram = compile glslf main_f(); DepthTestEnable = true; }
}
CG
}
# Effect syntax is on by default whatever the file's name (NVIDIA's cgc.txt: -fx "defaults to
# on in Cg mode"); -nofx turns it off.
case_cgfx_on_by_default() {
    write_effect a.cgfx
    cgc -profile glslf -entry main_f a.cgfx
    expect_rc 0 && out_has 'cg_out_COLOR0' &&
        { cp a.cgfx a.cg; cgc -profile glslf -entry main_f a.cg; expect_rc 0; } &&
        { cgc -profile glslf -entry main_f -nofx a.cg; expect_rc 1; } && err_has 'C0502' &&
        { cgc -profile glslf -entry main_f -nofx a.cgfx; expect_rc 1; } && err_has 'C0502'
}
case_ir() {
    write_vp a.cg
    cgc -profile glslv -ir a.cg
    expect_rc 0 && { [ -s "$OUT" ] || why "no IR text"; } && out_lacks '^#version'
}
case_werror_compat_warning() {
    # A form NVIDIA's cgc accepted (docs/compatibility.md) warns; -Werror refuses it.
    printf 'struct S { float a; };\nfloat4 main(float4 c : COLOR) : COLOR { S s = S(c.x); return s.a; }\n' >a.cg
    cgc -profile glslf a.cg -o ok.frag
    expect_rc 0 && err_has 'warning C7201' && file_has ok.frag '#version' &&
        { cgc -profile glslf -Werror a.cg -o bad.frag; expect_rc 1; } && err_has 'error C7201' &&
        { [ ! -e bad.frag ] || why "-o written on failure"; }
}

# docs/compatibility.md: compat warnings compile by default; -Werror / -glslWerror make them
# errors; -strict adds warnings (C7530, C7531) and does not make them errors.
write_compat() {
    cat >"$1" <<'CG'
float4 main_f(float2 uv : TEXCOORD0) : COLOR { vec4 a = vec4(fract(uv), mod(uv.x, 0.3), mix(0.0, 1.0, 0.5)); float b[3] = float[3](1,2,3); return a + b[1]; }
CG
}
case_compat_warnings() {
    write_compat a.cg
    cgc -profile glslf -entry main_f a.cg
    expect_rc 0 && out_has 'mod\(uv.x, 0.3\)' && err_has 'warning C7501' && err_has 'warning C7502' &&
        err_has 'warning C7503' && err_has 'warning C7504' && err_has 'warning C7505'
}
case_werror() {
    write_compat a.cg
    cgc -profile glslf -entry main_f -Werror -o out.frag a.cg
    expect_rc 1 && err_has 'error C7504' && err_lacks 'warning C75' && no_file out.frag &&
        echo 'float4 main_f(float4 c : TEXCOORD0) : COLOR { return fract(c); }' >b.cg &&
        { cgc -profile glslf -entry main_f -glslWerror b.cg; expect_rc 1; } &&
        err_has 'error C7501' && { cgc -profile glslf -entry main_f b.cg; expect_rc 0; }
}
case_strict_warns_without_failing() {
    cat >a.cg <<'CG'
float4 main_f(float4 c : TEXCOORD0) : COLOR { int i = c.x; bool b = false; if (b = c.y > 0) return i; return c; }
CG
    cgc -profile glslf -entry main_f a.cg
    expect_rc 0 && err_lacks 'C753' && cgc -profile glslf -entry main_f -strict a.cg &&
        expect_rc 0 && out_has '#version' && err_has 'warning C7530' && err_has 'warning C7531' &&
        { cgc -profile glslf -entry main_f -strict -Werror a.cg; expect_rc 1; } &&
        err_has 'error C7530'
}

# ---- inputs and includes (issue 12): regular files only, 64 MiB, coded errors ----

case_input_dev_zero() {
    cgc -profile glslv /dev/zero
    expect_rc 1 && err_has 'fatal error C0117: .*/dev/zero.*character device' && out_empty
}
case_input_directory() {
    mkdir shaders
    cgc -profile glslv shaders
    expect_rc 1 && err_has 'fatal error C0117: .*is a directory' && out_empty
}
case_input_fifo() {
    mkfifo in.cg
    cgc -profile glslv in.cg # must not block waiting for a writer
    expect_rc 1 && err_has 'fatal error C0117: .*FIFO'
}
case_input_too_large() {
    write_vp big.cg
    truncate -s 65M big.cg # sparse: no disk, and cgc must not read it
    cgc -profile glslv big.cg
    expect_rc 1 && err_has 'fatal error C0116: .*64 MiB' && out_empty
}
case_stdin_too_large() {
    head -c 70000000 /dev/zero | timeout 10 "$CGC" -profile glslv - >"$OUT" 2>"$ERR"
    RC=$?
    expect_rc 1 && err_has 'fatal error C0116: .*<stdin>'
}
case_input_bom() {
    printf '\357\273\277' >a.cg
    write_vp body.cg
    cat body.cg >>a.cg
    cgc -profile glslv a.cg
    expect_rc 0 && out_has '#version' && err_empty
}
case_include_bom() {
    printf '\357\273\277float4 twice(float4 p) { return p * 2; }\n' >inc.cgh
    printf '#include "inc.cgh"\nvoid main(float4 p : POSITION, out float4 o : POSITION) { o = twice(p); }\n' >a.cg
    cgc -profile glslv a.cg
    expect_rc 0 && out_has '#version' && err_empty
}
case_include_directory() {
    mkdir inc
    printf '#include "inc"\n' >a.cg
    write_vp body.cg
    cat body.cg >>a.cg
    cgc -profile glslv a.cg
    expect_rc 1 && err_has 'a\.cg\(1\) : error C0117: .*is a directory' && out_empty
}
case_include_dev_zero() {
    printf '#include "/dev/zero"\n' >a.cg
    cgc -profile glslv a.cg
    expect_rc 1 && err_has 'a\.cg\(1\) : error C0117: .*character device' && out_empty
}
case_include_unreadable() {
    # /proc/self/mem cannot be read at offset 0 (EIO), even by root.
    printf '#include "/proc/self/mem"\n' >a.cg
    write_vp body.cg
    cat body.cg >>a.cg
    cgc -profile glslv a.cg
    expect_rc 1 && err_has 'a\.cg\(1\) : error C9999: cannot read include file' && out_empty
}
case_include_too_large() {
    truncate -s 65M big.cgh
    printf '#include "big.cgh"\n' >a.cg
    cgc -profile glslv a.cg
    expect_rc 1 && err_has 'a\.cg\(1\) : error C0116: .*64 MiB' && out_empty
}
case_include_above_root() {
    printf '#include "../../../../../../../../../../../../../../../../../../etc/passwd"\n' >a.cg
    write_vp body.cg
    cat body.cg >>a.cg
    cgc -profile glslv a.cg
    expect_rc 1 && err_has 'a\.cg\(1\) : error C0119: .*above the root' &&
        err_has 'folders below /, and goes up 18 times' && err_lacks 'root:' && out_empty
}
case_include_case_fallback() {
    mkdir Include
    printf 'float4 twice(float4 p) { return p * 2; }\n' >Include/common.cgh
    printf '#include "include/Common.CGH"\nvoid main(float4 p : POSITION, out float4 o : POSITION) { o = twice(p); }\n' >a.cg
    cgc -profile glslv a.cg
    expect_rc 0 && out_has '#version' &&
        err_has 'a\.cg\(1\) : warning C0118: .*"Include/common\.cgh"'
}
case_semicolons_memory() {
    # 20 MB of `;`: stopped by the 2,000,000-token output cap. Before: 2.7 GB peak.
    head -c 20971520 /dev/zero | tr '\0' ';' >semi.cg
    # A sanitizer build's peak (quarantine, shadow memory) says nothing about cgc's.
    # (GCC links the runtime as libasan.so; clang links it statically, so look for its symbols.)
    if [ -x /usr/bin/time ] && ! ldd "$CGC" 2>/dev/null | grep -q 'lib[at]san' &&
        ! grep -qa '__asan_init' "$CGC"; then
        timeout 60 /usr/bin/time -f '%M' -o rss.txt "$CGC" -profile glslv semi.cg >"$OUT" 2>"$ERR"
        RC=$?
        local kib
        kib=$(tail -n 1 rss.txt) # time(1) may first say the command failed
        expect_rc 1 && err_has 'C0109' &&
            { [ "$kib" -lt 512000 ] || why "peak RSS $kib KiB (limit 500 MiB)"; }
    else
        # Under a sanitizer (a debug build, every access checked) only the outcome counts.
        timeout 120 "$CGC" -profile glslv semi.cg >"$OUT" 2>"$ERR"
        RC=$?
        expect_rc 1 && err_has 'C0109'
    fi
}

# ---- -o: write through devices and FIFOs, replace a link's target, keep a file's mode ----

case_output_symlink_target() {
    write_vp a.cg
    echo stale >real.vert
    chmod 640 real.vert
    ln -s real.vert link.vert
    cgc -profile glslv -o link.vert a.cg
    expect_rc 0 && { [ -L link.vert ] || why "link.vert is no longer a symbolic link"; } &&
        file_has real.vert '#version' && ! grep -q stale real.vert &&
        { [ "$(stat -c %a real.vert)" = 640 ] || why "mode $(stat -c %a real.vert)"; } &&
        only_files a.cg real.vert link.vert
}
case_output_dangling_symlink() {
    write_vp a.cg
    mkdir out
    ln -s out/new.vert link.vert
    cgc -profile glslv -o link.vert a.cg
    expect_rc 0 && [ -L link.vert ] && file_has out/new.vert '#version' &&
        { [ "$(ls -A out)" = new.vert ] || why "out holds $(ls -A out)"; }
}
case_output_keeps_mode() {
    write_vp a.cg
    echo stale >out.vert
    chmod 600 out.vert
    cgc -profile glslv -o out.vert a.cg
    expect_rc 0 && file_has out.vert '#version' &&
        { [ "$(stat -c %a out.vert)" = 600 ] || why "mode $(stat -c %a out.vert)"; } &&
        only_files a.cg out.vert
}
case_output_fifo() {
    write_vp a.cg
    mkfifo out.pipe
    timeout 10 cat out.pipe >got.txt &
    local reader=$!
    cgc -profile glslv -o out.pipe a.cg
    wait "$reader"
    expect_rc 0 && { [ -p out.pipe ] || why "out.pipe is no longer a FIFO"; } &&
        file_has got.txt '#version' && only_files a.cg out.pipe got.txt
}
case_output_device() {
    write_vp a.cg
    # A null device node of our own (root only); never the system's /dev/null.
    if ! mknod null.dev c 1 3 2>/dev/null; then
        echo "# skipped: mknod not permitted"
        return 0
    fi
    cgc -profile glslv -o null.dev a.cg
    expect_rc 0 && { [ -c null.dev ] || why "null.dev is no longer a character device"; } &&
        only_files a.cg null.dev
}
case_output_dev_stdout() {
    write_vp a.cg
    # Only where the write-through cases above hold, so a regression cannot touch /dev.
    [ -c /dev/null ] || { why "/dev/null is not a character device before the test"; return 1; }
    mkfifo probe.pipe
    timeout 10 cat probe.pipe >/dev/null &
    local reader=$!
    timeout 10 "$CGC" -profile glslv -o probe.pipe a.cg >/dev/null 2>&1
    wait "$reader"
    [ -p probe.pipe ] || { why "write-through broken: not testing /dev/stdout"; return 1; }
    cgc -profile glslv -o /dev/stdout a.cg
    expect_rc 0 && out_has '#version' && { [ -c /dev/null ] || why "/dev/null replaced"; } &&
        { [ ! -f /dev/stdout ] || why "/dev/stdout became a regular file"; }
}

for c in help long_help version version_short profiles unknown_option missing_argument \
    missing_file two_inputs no_input unsupported_profile compile_stdout \
    default_entry_and_profile stdin_input output_file output_replaces_file \
    output_dash_is_stdout output_unwritable compile_error compile_error_stdout listing_file \
    listing_file_success stdout_unwritable listing_unwritable listing_unopenable preprocess_define preprocess_define_separate preprocess_undefine \
    include_dir profile_option_version profileopts_long_form spirv_binary spirv_text entry_select \
    geometry_profiles not_implemented_options spirv_optimize spirv_optimize_names glsl_optimization_levels \
    nowarn_numbers nowarn werror_unreached_function quiet nocode nocode_error cgfx_on_by_default ir \
    compat_warnings werror strict_warns_without_failing werror_compat_warning \
    input_dev_zero input_directory input_fifo input_too_large stdin_too_large input_bom \
    include_bom include_directory include_dev_zero include_unreadable include_too_large \
    include_above_root include_case_fallback semicolons_memory output_symlink_target \
    output_dangling_symlink output_keeps_mode output_fifo output_device output_dev_stdout \
    reflection_header reflection_header_es nocomments spirv_has_no_header reflect_json \
    reflect_json_untouched_on_failure reflect_json_unwritable; do
    t "$c"
done

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
