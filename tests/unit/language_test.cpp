// Cg language rules the semantic suite (tests/semantic) cannot show by rendering: what the
// spec forbids, each with its code and line; plus the compile-only sides of the features the
// suite renders (unsized arrays specialised per length, calls through interfaces).
#include "cgc/compiler.h"
#include "compile_cg.h"

#include <gtest/gtest.h>

#include <string>

namespace {

cgc::CompileResult compile(const std::string& src, const std::string& profile = "glslf",
                           const std::string& version = "version=330") {
    return cgc::test::CgCompile(profile).profileOption(version).file("lang.cg").run(src);
}

// "CODE:LINE" of every error, space separated. `everyFunction`: -noentry, so that a rule is
// checked in a function the entry does not call (otherwise one warning, C1080).
std::string errors(const std::string& src, const std::string& version = "version=330",
                   bool everyFunction = false) {
    cgc::CompileResult r = compile(src, "glslf", version);
    if (everyFunction) {
        cgc::CompileOptions o;
        o.profile = "glslf";
        o.noEntry = true;
        r = cgc::compileSource(src, "lang.cg", o);
    }
    std::string s;
    for (const auto& d : r.diagnostics) {
        if (d.severity != cgc::Severity::Error) continue;
        if (!s.empty()) s += " ";
        s += d.code + ":" + std::to_string(d.loc.line);
    }
    return s;
}

TEST(Language, ModuloNeedsIntegers) {
    // Spec: "%" "may only be applied to two operands of cint or int types".
    EXPECT_EQ(errors("float4 main() : COLOR {\n float a = 2.5;\n return a % 2; }"), "C1021:3");
    EXPECT_EQ(errors("float4 main() : COLOR {\n float2 f = 1.5;\n return (f << 1).x; }"),
              "C1021:3");
}

TEST(Language, UnsignedShortCharLongAreIntegerTypes) {
    // Cg_language.txt, Types: unsigned (alone or before int / short / char / long) is an
    // ordinal, short / char / long two's complement integers; every target has 32-bit ones.
    const char* src = "float4 main(float4 t : TEXCOORD0) : COLOR {\n"
                      "    unsigned int a = 7u;\n"
                      "    unsigned b = 2;\n"
                      "    unsigned short c = 3us;\n"
                      "    short d = -4s;\n"
                      "    char e = 5t;\n"
                      "    long f = 6l;\n"
                      "    unsigned int4 v = unsigned int4(1, 2, 3, 4);\n"
                      "    unsigned long g = (unsigned int)t.x;\n"
                      "    return float4(a / b + c, d + e + f, v.w + g, 1);\n"
                      "}\n";
    cgc::CompileResult r = compile(src);
    ASSERT_TRUE(r.success) << r.diagnosticText;
    for (const char* want :
         {"uint a = 7u;", "uint b = 2u;", "uint c = 3u;", "int d = -4;", "int e = 5;", "int f = 6;",
          "uvec4 v = uvec4(1u, 2u, 3u, 4u);", "uint g = uint(t.x);", "a / b + c"})
        EXPECT_NE(r.output.find(want), std::string::npos) << want << "\n" << r.output;
    // `signed` is not a Cg type word; it stays reserved.
    EXPECT_EQ(errors("float4 main() : COLOR {\n signed int i = 1;\n return i; }"), "C0502:2");
}

TEST(Language, EveryPrefixOfIntegerTypeWordsIsDiagnosed) {
    // The folded type words (`unsigned int4` is one type word) and integer samplers cut at
    // every character: each prefix compiles or is refused with a diagnostic; none crashes.
    const std::string src = "uniform isampler2D s; uniform usamplerBUF b;\n"
                            "float4 main(float2 uv : TEXCOORD0) : COLOR {\n"
                            "    unsigned int4 u = unsigned int4(1u, 2ul, 3us, 4);\n"
                            "    unsigned short k = (unsigned)uv.x; long l = 5l; char c = 6t;\n"
                            "    int4 t = tex2D(s, uv) + int4(texBUF(b, int(k)));\n"
                            "    return float4(t) + float4(u) + l + c;\n"
                            "}\n";
    ASSERT_TRUE(compile(src).success) << compile(src).diagnosticText;
    for (size_t n = 0; n < src.size(); ++n) {
        cgc::CompileResult r = compile(src.substr(0, n));
        if (!r.success) {
            EXPECT_FALSE(r.diagnostics.empty()) << n;
        }
    }
}

TEST(Language, SwitchIsReserved) {
    // Spec: switch, case and default are reserved and not supported. One error each, with
    // the file, line and column of the word.
    EXPECT_EQ(errors("float4 main() : COLOR {\n switch (1) { }\n return 1; }"), "C0502:2");
    cgc::CompileResult r =
        compile("float4 main() : COLOR {\n  int i = 1;\n    switch (i) { case 0: break; }\n"
                " return 1; }");
    EXPECT_FALSE(r.success);
    ASSERT_FALSE(r.diagnostics.empty());
    const cgc::Diagnostic& d = r.diagnostics.front();
    EXPECT_EQ(d.code, "C0502");
    EXPECT_EQ(d.loc.line, 3u);
    EXPECT_EQ(d.loc.column, 5u);
    EXPECT_NE(r.diagnosticText.find("lang.cg(3) : error C0502: \"switch\" is reserved and not "
                                    "supported"),
              std::string::npos)
        << r.diagnosticText;
    EXPECT_EQ(errors("float4 main() : COLOR {\n int case = 1;\n return 1; }"), "C0502:2");
    EXPECT_EQ(errors("float4 main() : COLOR {\n int i = 1;\n while (i) { default: break; }\n"
                     " return 1; }"),
              "C0502:3");
}

TEST(Language, WriteMaskMayNotRepeat) {
    EXPECT_EQ(
        errors("float4 main() : COLOR {\n float4 v = 0;\n v.xx = float2(1, 2);\n return v; }"),
        "C1011:3");
}

TEST(Language, SwizzleSetsDoNotMix) {
    EXPECT_EQ(errors("float4 main() : COLOR {\n float4 v = 1;\n return v.xg.xxyy; }"), "C1061:3");
    EXPECT_EQ(errors("float4 main() : COLOR {\n float4x4 m = 0;\n return m._m44; }"), "C1061:3");
    EXPECT_EQ(errors("float4 main() : COLOR {\n float4x4 m = 0;\n return m._00; }"), "C1061:3");
}

TEST(Language, ConstantIndexOutOfRange) {
    EXPECT_EQ(errors("float4 main() : COLOR {\n float a[2] = { 1, 2 };\n return a[2]; }"),
              "C1063:3");
}

TEST(Language, BreakOutsideLoop) {
    EXPECT_EQ(errors("float4 main() : COLOR {\n break;\n return 1; }"), "C1050:2");
}

TEST(Language, IncrementOfConst) {
    EXPECT_EQ(errors("float4 main() : COLOR {\n const float4 v = 1;\n v++;\n return v; }"),
              "C1026:3");
}

TEST(Language, ComponentwiseOperatorsNeedEqualSizes) {
    EXPECT_EQ(errors("float4 main() : COLOR {\n bool2 a = true; bool3 b = false;\n"
                     " return (a && b).x; }"),
              "C1020:3");
    EXPECT_EQ(errors("float4 main() : COLOR {\n float4 v = 1;\n return (v < float3(1, 2, 3)).x; }"),
              "C1020:3");
}

TEST(Language, UnsizedArrays) {
    // Without an initializer only a parameter may be unsized; with one it takes its size.
    EXPECT_EQ(errors("float4 main() : COLOR {\n float c[];\n return 1; }"), "C1060:2");
    EXPECT_EQ(errors("float4 main() : COLOR {\n float c[] = { 1, 2, 3 };\n return c.length; }"),
              "");
    EXPECT_EQ(errors("float4 main() : COLOR {\n float c[] = { 1, 2 };\n return c[2]; }"),
              "C1063:3");
}

TEST(Language, UnsizedParameterIsSpecialisedPerLength) {
    const char* src = "float n(float x[]) { return x.length; }\n"
                      "float4 main() : COLOR { float a[2]; float b[3];\n"
                      " a[0] = 0; a[1] = 0; b[0] = 0; b[1] = 0; b[2] = 0;\n"
                      " return float4(n(a), n(b), n(a), 1); }";
    for (const char* profile : {"glslf", "spirvf"}) {
        cgc::CompileResult r = compile(src, profile, profile[0] == 'g' ? "version=330" : "");
        ASSERT_TRUE(r.success) << profile << ": " << r.diagnosticText;
    }
    cgc::CompileResult r = compile(src);
    EXPECT_NE(r.output.find("float x[2]"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("float x[3]"), std::string::npos) << r.output;
}

TEST(Language, NonSquareMatricesAtGlsl110) {
    // GLSL 1.10 stores non-square matrices as arrays of rows (ir/passes/matrices_as_row_arrays.h):
    // everything compiles; functions return them through an `out` parameter.
    const char* ok = "uniform float4x3 M;\n"
                     "float3 f(float2x3 a, float3 v) { return mul(v, transpose(a)).xyx; }\n"
                     "float4 main(float3 n : TEXCOORD0) : COLOR {\n"
                     " float2x3 a = float2x3(n, n.zyx) * 2;\n"
                     " return float4(f(a, n), mul(M, n).x); }";
    EXPECT_EQ(errors(ok, "version=110"), "");
    // Returning one goes through an `out` parameter (ReturnThroughOutParam).
    EXPECT_EQ(errors("float3x2 f(float x) { return float3x2(x, 1, 2, 3, 4, 5); }\n"
                     "float4 main() : COLOR {\n return f(0)[0].xyxy; }",
                     "version=110"),
              "");
    EXPECT_EQ(errors("float3x2 f(float x) { return float3x2(x, 1, 2, 3, 4, 5); }\n"
                     "float4 main() : COLOR {\n return f(0)[0].xyxy; }",
                     "version=120"),
              "");
    // A non-square stage input at 1.10 is read one row per gl_TexCoord[n] (consecutive
    // semantics, docs/semantics.md); GLSL ES 1.00 has no such built-ins: C3501.
    EXPECT_EQ(errors("float4 main(float2x3 m : TEXCOORD0) : COLOR {\n return m[0].xyzx; }",
                     "version=110"),
              "");
    EXPECT_EQ(errors("float4 main(float2x3 m : TEXCOORD0) : COLOR {\n return m[0].xyzx; }",
                     "version=100es"),
              "C3501:1");
}

TEST(Language, PackedArraysAreVectorsAndMatrices) {
    // Spec, "Arrays": typedef packed TYPE TYPE4[4]; packed TYPE4 TYPE3x4[3].
    EXPECT_EQ(errors("float f(float4 v) { return v.w; }\n"
                     "float4 main() : COLOR {\n packed float a[4] = {1, 2, 3, 4};\n"
                     " packed float m[3][4] = float3x4(a, a, a);\n"
                     " typedef packed float2 R[2];\n R q = float2x2(1, 2, 3, 4);\n"
                     " return float4(f(a), mul(m, a).xy, determinant(q)); }"),
              "");
    // A packed array of unpacked arrays cannot be declared.
    EXPECT_EQ(errors("typedef float A[4];\npacked A x[3];\nfloat4 main() : COLOR { return 1; }"),
              "C1064:2");
    // Packed arrays are vectors and matrices only: at most 4 elements, numeric elements,
    // no packed arrays of matrices, always sized.
    EXPECT_EQ(errors("float4 main() : COLOR {\n packed float a[5];\n return 1; }"), "C1064:2");
    EXPECT_EQ(errors("struct T { float x; };\nfloat4 main() : COLOR {\n packed T t[2];\n"
                     " return 1; }"),
              "C1064:3");
    EXPECT_EQ(errors("float4 main() : COLOR {\n packed float4x4 q[2];\n return 1; }"), "C1064:2");
    EXPECT_EQ(errors("float f(packed float v[]) { return 1; }\n"
                     "float4 main() : COLOR { return 1; }",
                     "version=330", true),
              "C1064:1");
    // An unpacked array of a packed typedef is an ordinary array of vectors.
    EXPECT_EQ(errors("typedef packed float V[2];\nfloat4 main() : COLOR {\n V a[3];\n"
                     " a[2] = float2(1, 2);\n return a[2].yxyx; }"),
              "");
}

TEST(Language, InterfaceRules) {
    // Interfaces hold member functions only, without bodies; a struct inherits one interface
    // and defines all of its member functions.
    EXPECT_EQ(errors("interface I { float k; float f(); };\nfloat4 main() : COLOR { return 1; }"),
              "C1070:1");
    EXPECT_EQ(errors("interface I {\n float f() { return 1; } };\n"
                     "float4 main() : COLOR { return 1; }"),
              "C1070:2");
    EXPECT_EQ(errors("struct A { float x; };\nstruct S : A { float y; };\n"
                     "float4 main() : COLOR { return 1; }"),
              "C1070:2");
    EXPECT_EQ(errors("interface I { float f(); };\nstruct S : I { float g() { return 1; } };\n"
                     "float4 main() : COLOR { return 1; }"),
              "C1071:2");
    // A struct that does not implement the interface cannot be passed as it.
    EXPECT_EQ(errors("interface I { float f(); };\nstruct S { float f() { return 1; } };\n"
                     "float g(I i) { return i.f(); }\n"
                     "float4 main() : COLOR { S s;\n return g(s); }"),
              "C1102:5");
}

TEST(Language, InterfaceObjectsAreResolvedAtCompileTime) {
    const char* decls = "interface Op { float get(float x); };\n"
                        "struct Half : Op { float get(float x) { return x / 2; } };\n"
                        "struct Twice : Op { float get(float x) { return x * 2; } };\n";
    std::string d = decls;
    // A local holds one implementation: the first assigned.
    EXPECT_EQ(errors(d + "float4 main() : COLOR { Half h; Twice t;\n Op o = h;\n o = t;\n"
                         " return o.get(1); }"),
              "C1072:6");
    // Used before any implementation is assigned (call, argument).
    EXPECT_EQ(errors(d + "float4 main() : COLOR {\n Op o;\n return o.get(1); }"), "C1072:6");
    EXPECT_EQ(errors(d + "float f(Op o) { return o.get(1); }\nfloat4 main() : COLOR {\n"
                         " Op o;\n return f(o); }"),
              "C1072:7");
    // An entry parameter of an interface with several implementations, or none.
    EXPECT_EQ(errors(d + "float4 main(uniform Op op) : COLOR {\n return op.get(1); }"), "C1072:4");
    EXPECT_EQ(errors("interface I { float get(); };\n"
                     "float4 main(uniform I i) : COLOR {\n return i.get(); }"),
              "C1072:2");
    // ... and one that is not a uniform.
    EXPECT_EQ(errors("interface I { float get(); };\nstruct S : I { float get() { return 1; } };\n"
                     "float4 main(I i : TEXCOORD0) : COLOR {\n return i.get(); }"),
              "C1072:3");
    // A struct member, or an array member, of interface type cannot say what it holds.
    EXPECT_EQ(errors(d + "struct Holder { float k;\n Op op; };\n"
                         "float4 main() : COLOR { return 1; }"),
              "C1072:5");
    EXPECT_EQ(errors(d + "struct Holder {\n Op ops[2]; };\nfloat4 main() : COLOR { return 1; }"),
              "C1072:5");
    // An out / inout parameter of interface type would hand an implementation back.
    EXPECT_EQ(errors(d + "void pick(\n out Op o) { Twice t; o = t; }\n"
                         "float4 main() : COLOR { return 1; }",
                     "version=330", true),
              "C1072:5");
    EXPECT_EQ(errors(d + "float use(\n inout Op o) { return o.get(1); }\n"
                         "float4 main() : COLOR { return 1; }",
                     "version=330", true),
              "C1072:5");
    // A local assigned in both branches of an if, with the same implementation, is fine.
    EXPECT_EQ(errors(d + "float4 main(float2 uv : TEXCOORD0) : COLOR { Half h, g;\n Op o;\n"
                         " if (uv.x > 0) o = h; else o = g;\n return o.get(1); }"),
              "");
}

TEST(Language, CallThroughInterfaceOnEveryTarget) {
    const char* src = "interface Op { float get(float x); };\n"
                      "struct Half : Op { float get(float x) { return x / 2; } };\n"
                      "struct Add : Op { float k; float get(float x) { return x + k; } };\n"
                      "float apply(Op o, float x) { return o.get(x); }\n"
                      "float4 main(float2 uv : TEXCOORD0) : COLOR { Half h; Add a; a.k = uv.x;\n"
                      " return float4(apply(h, uv.x), apply(a, uv.y), 0, 1); }";
    for (const char* v : {"version=110", "version=330", "version=300es"}) {
        cgc::CompileResult r = compile(src, "glslf", v);
        EXPECT_TRUE(r.success) << v << ": " << r.diagnosticText;
    }
    cgc::CompileResult r = compile(src, "spirvf", "");
    EXPECT_TRUE(r.success) << r.diagnosticText;
}

} // namespace
