// GLSL backend: matrices, componentwise operators, numeric literals, and what
// canGenerate refuses.
// Modules built by hand with ir::Builder (the way lowering builds them), generated for every
// version the tests care about, checked for key substrings, and compiled -- and vertex/fragment
// pairs linked -- with glslang in-process (glsl_backend_fixtures.h).
//
// Set CGC_DUMP_GLSL=1 to print every generated shader.
#include "glsl_backend_fixtures.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace cgc {
namespace {

// ---------------------------------------------------------------- matrices

// Cg RxC matrices: mul in all three forms with non-square matrices, row access,
// element access, componentwise *, scalar *, transpose, constructors and constants.
std::unique_ptr<Module> matrixVertex(bool squareOnly) {
    auto m = std::make_unique<Module>(Stage::Vertex);
    Types t(*m);
    const Type* f3x3 = t.T.matrix(SK::Float, 3, 3);
    const Type* f2x2 = t.T.matrix(SK::Float, 2, 2);
    const Type* f4x3 = t.T.matrix(SK::Float, 4, 3);
    const Type* f3x4 = t.T.matrix(SK::Float, 3, 4);
    Instruction* mvp = uniform(*m, "modelViewProj", t.f4x4);
    Instruction* m43 = squareOnly ? nullptr : uniform(*m, "M43", f4x3);
    Instruction* m34 = squareOnly ? nullptr : uniform(*m, "M34", f3x4);
    Instruction* n33 = uniform(*m, "N33", f3x3);
    Shell s = vertexShell(*m, {{"position", t.f4, "POSITION"}},
                          {{"oPosition", t.f4, "POSITION"}, {"oTex", t.f4, "TEXCOORD0"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    Value* pos = s.in[0];
    Value* p3 = b.swizzle(pos, {0, 1, 2});
    // float4 clip = mul(modelViewProj, position);
    b.store(s.out[0], b.builtin(BuiltinFn::Mul, 0, t.f4, {b.load(mvp), pos}));
    Value* acc;
    Value* square;
    if (!squareOnly) {
        // float4 a = mul(M43, position.xyz);  float3 q = mul(position, M43);
        Instruction* a = b.var("a", t.f4, b.builtin(BuiltinFn::Mul, 0, t.f4, {b.load(m43), p3}));
        Instruction* q = b.var("q", t.f3, b.builtin(BuiltinFn::Mul, 1, t.f3, {pos, b.load(m43)}));
        // float3x3 P = mul(M34, M43);  float4x3 T = transpose(M34);
        Instruction* P =
            b.var("P", f3x3, b.builtin(BuiltinFn::Mul, 2, f3x3, {b.load(m34), b.load(m43)}));
        Instruction* T = b.var("T", f4x3, b.builtin(BuiltinFn::Transpose, 0, f4x3, {b.load(m34)}));
        // float3 row = M43[1];  float e = M43[2][1];
        Instruction* row = b.var("row", t.f3, b.load(b.access(m43, {b.constInt(1)}, t.f3)));
        Instruction* e =
            b.var("e", t.f, b.load(b.access(m43, {b.constInt(2), b.constInt(1)}, t.f)));
        acc = b.binary(
            BinaryOp::Add, t.f4, b.load(a),
            b.construct(t.f4, {b.binary(BinaryOp::Add, t.f3, b.load(q), b.load(row)), b.load(e)}));
        acc = b.binary(
            BinaryOp::Add, t.f4, acc,
            b.construct(t.f4, {b.load(b.access(T, {b.constInt(3)}, t.f3)), b.constFloat(0)}));
        square = b.load(P);
    } else {
        acc = b.splat(t.f4, b.constFloat(0));
        square = b.builtin(BuiltinFn::Transpose, 0, f3x3, {b.load(n33)});
    }
    // float3x3 C = P * N33 (componentwise); float3x3 S = C * 2;
    Instruction* C = b.var("C", f3x3, b.binary(BinaryOp::Mul, f3x3, square, b.load(n33)));
    Instruction* S =
        b.var("S", f3x3, b.binary(BinaryOp::Mul, f3x3, b.load(C), b.splat(f3x3, b.constFloat(2))));
    // float2x2 m2 = float2x2(pos.x, pos.y, pos.z, pos.w); constant float2x2(1, 2, 3, 4)
    Value* m2 = b.construct(
        f2x2, {b.swizzle(pos, {0}), b.swizzle(pos, {1}), b.swizzle(pos, {2}), b.swizzle(pos, {3})});
    Value* k2 = m->constant(f2x2, {1, 2, 3, 4});
    Value* v2 = b.builtin(BuiltinFn::Mul, 2, f2x2, {m2, k2});
    Value* d = b.builtin(BuiltinFn::Determinant, 1, t.f, {v2});
    Value* sv = b.builtin(BuiltinFn::Mul, 0, t.f3, {b.load(S), p3});
    b.store(s.out[1], b.binary(BinaryOp::Add, t.f4, acc, b.construct(t.f4, {sv, d})));
    b.ret();
    return m;
}

TEST(GlslBackend, MatricesAreTransposedGlslMatrices) {
    for (Version v : kAllVersions) {
        bool nonSquare = v.es ? v.number >= 300 : v.number >= 120;
        auto m = matrixVertex(false);
        Profile p = profileFor(Stage::Vertex, v);
        if (!nonSquare) {
            // Non-square matrices are arrays of rows (MatricesAsRowArrays): float4x3 is vec3[4].
            Generated rows = generateChecked(*m, p);
            ASSERT_TRUE(rows.ok) << rows.diagnostics;
            const std::string& c = rows.code;
            expectContains(c, "uniform vec3 M43[4];\n");
            expectContains(c, "uniform vec4 M34[3];\n");
            expectContains(c, "    vec4 a = vec4(dot(M43[0], position.xyz), dot(M43[1], "
                              "position.xyz), dot(M43[2], position.xyz), dot(M43[3], "
                              "position.xyz));\n"); // mul(M, v)
            expectContains(c, "    vec3 q = M43[0] * position.x + M43[1] * position.y + M43[2] * "
                              "position.z + M43[3] * position.w;\n"); // mul(v, M)
            expectContains(c, "    mat3 P = mat3(M43[0] * M34[0].x + M43[1] * M34[0].y + "
                              "M43[2] * M34[0].z + M43[3] * M34[0].w, "); // mul(A, B)
            expectContains(c, "    vec3 T[4];\n    T[0] = vec3(M34[0].x, M34[1].x, M34[2].x);\n");
            expectContains(c, "    vec3 row = M43[1];\n");
            expectContains(c, "    float e = M43[2].y;\n"); // Cg M43[2][1]
            // Square matrices stay GLSL matrices.
            Generated g = generateFor([] { return matrixVertex(true); }, Stage::Vertex, v);
            expectContains(g.code, "mat3 C = matrixCompMult(cg_transpose(N33), N33);\n");
            expectContains(g.code, "mat3 S = C * 2.0;\n");
            continue;
        }
        Generated g = generateChecked(*m, p);
        ASSERT_TRUE(g.ok) << g.diagnostics;
        const std::string& c = g.code;
        // Cg float4x3 (4 rows of 3) is GLSL mat4x3 (4 columns of vec3, one per Cg row).
        expectContains(c, "uniform mat4x3 M43;\n");
        expectContains(c, "uniform mat3x4 M34;\n");
        expectContains(c, "    oPosition = position * modelViewProj;\n"); // mul(M, v)
        expectContains(c, "    vec4 a = position.xyz * M43;\n");          // mul(M, v)
        expectContains(c, "    vec3 q = M43 * position;\n");              // mul(v, M)
        expectContains(c, "    mat3 P = M43 * M34;\n");                   // mul(A, B)
        expectContains(c, "    mat4x3 T = transpose(M34);\n");
        expectContains(c, "    vec3 row = M43[1];\n");
        expectContains(c, "    float e = M43[2].y;\n"); // Cg M43[2][1]
        expectContains(c, "vec4(T[3], 0.0)");
        expectContains(c, "    mat3 C = matrixCompMult(P, N33);\n");
        expectContains(c, "    mat3 S = C * 2.0;\n");
        expectContains(
            c, "mat2(1.0, 2.0, 3.0, 4.0) * mat2(position.x, position.y, position.z, position.w)");
        expectContains(c, "vec4(position.xyz * S, ");
    }
}

// ---------------------------------------------------------------- componentwise

std::unique_ptr<Module> componentwiseFragment(bool withBitOps) {
    auto m = std::make_unique<Module>(Stage::Fragment);
    Types t(*m);
    const Type* b4 = t.T.vector(SK::Bool, 4);
    const Type* i3 = t.T.vector(SK::Int, 3);
    Type* pair = t.T.createStruct("Pair");
    t.T.setStructMembers(pair, {{"u", t.f, ""}, {"v", t.f, ""}});
    m->addStruct(pair);
    Instruction* count = uniform(*m, "count", t.i);
    Shell s = fragmentShell(*m, {{"a", t.f4, "TEXCOORD0"}, {"c", t.f4, "TEXCOORD1"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    Value* a = s.in[0];
    Value* c = s.in[1];
    Instruction* lt = b.var("lt", b4, b.binary(BinaryOp::Less, b4, a, c));
    Instruction* eq = b.var("eq", b4, b.binary(BinaryOp::Equal, b4, a, c));
    Instruction* both =
        b.var("both", b4, b.binary(BinaryOp::LogicalAnd, b4, b.load(lt), b.load(eq)));
    Instruction* either = b.var(
        "either", b4,
        b.binary(BinaryOp::LogicalOr, b4, b.load(lt), b.unary(UnaryOp::LogicalNot, b.load(eq))));
    Instruction* sel = b.var("sel", t.f4, b.select(b.load(either), a, c));
    Instruction* isel =
        b.var("isel", i3,
              b.select(b.swizzle(b.load(both), {0, 1, 2}), b.convert(i3, b.swizzle(a, {0, 1, 2})),
                       m->splatConstant(i3, 7)));
    Value* ax = b.swizzle(a, {0});
    Value* cx = b.swizzle(c, {0});
    Instruction* sc = b.var(
        "s", t.f,
        b.select(b.binary(BinaryOp::Greater, t.b, ax, cx), b.swizzle(a, {1}), b.swizzle(c, {1})));
    Instruction* k = b.var("k", t.i, b.convert(t.i, ax));
    Instruction* mm = b.var("m", t.i, b.binary(BinaryOp::Mod, t.i, b.load(k), b.load(count)));
    Instruction* fm = b.var("fm", t.f, b.binary(BinaryOp::Mod, t.f, ax, cx));
    const Type* arr = t.T.array(t.f, 3);
    Instruction* values =
        b.var("values", arr, b.construct(arr, {ax, b.swizzle(a, {1}), b.swizzle(a, {2})}));
    Value* picked = b.load(b.access(values, {b.load(mm)}, t.f));
    Instruction* p = b.var("p", pair, b.construct(pair, {ax, cx}));
    Value* pv = b.load(b.access(p, {b.constInt(1)}, t.f));
    Instruction* copy = b.var("copy", arr);
    b.store(copy, b.load(values));
    Value* half = b.convert(t.T.scalar(SK::Half), pv);
    Value* truth = b.convert(t.b, half);
    Value* num = b.convert(t.f, truth);
    Instruction* r = b.var("r", t.f4, b.load(sel));
    b.storeSwizzle(r, {2, 3}, b.swizzle(c, {0, 1}));
    Value* total = b.binary(BinaryOp::Add, t.f, b.load(sc), picked);
    total = b.binary(BinaryOp::Add, t.f, total, num);
    total = b.binary(BinaryOp::Add, t.f, total, b.load(b.access(copy, {b.constInt(2)}, t.f)));
    total = b.binary(BinaryOp::Add, t.f, total, b.load(fm));
    total = b.binary(BinaryOp::Add, t.f, total, b.convert(t.f, b.swizzle(b.load(isel), {0})));
    if (withBitOps) {
        Value* bits = b.binary(
            BinaryOp::BitOr, t.i, b.binary(BinaryOp::Shl, t.i, b.load(k), b.constInt(2)),
            b.binary(BinaryOp::BitAnd, t.i, b.load(mm), b.unary(UnaryOp::BitNot, b.constInt(1))));
        bits = b.binary(BinaryOp::BitXor, t.i, bits,
                        b.binary(BinaryOp::Shr, t.i, b.load(count), b.constInt(1)));
        total = b.binary(BinaryOp::Add, t.f, total, b.convert(t.f, bits));
    }
    b.store(b.access(r, {b.constInt(0)}, t.f), total);
    b.ret(b.load(r));
    return m;
}

TEST(GlslBackend, ComponentwiseOperators) {
    for (Version v : kAllVersions) {
        bool modern = v.es ? v.number >= 300 : v.number >= 130;
        Generated g =
            generateFor([modern] { return componentwiseFragment(modern); }, Stage::Fragment, v);
        const std::string& c = g.code;
        expectContains(c, "bvec4 lt = lessThan(a, c);\n");
        expectContains(c, "bvec4 eq = equal(a, c);\n");
        expectContains(c, "bvec4 both = cg_and(lt, eq);\n");
        expectContains(c, "bvec4 either = cg_or(lt, not(eq));\n");
        expectContains(c, "bvec4 cg_and(bvec4 a, bvec4 b) {\n    return bvec4(a.x && b.x, a.y && "
                          "b.y, a.z && b.z, a.w && b.w);\n}\n");
        expectContains(c, modern ? "vec4 sel = mix(c, a, either);\n"
                                 : "vec4 sel = cg_select(either, a, c);\n");
        bool mixInt = !v.es && v.number >= 450;
        expectContains(c, mixInt ? "ivec3 isel = mix(ivec3(7), ivec3(a.xyz), both.xyz);\n"
                                 : "ivec3 isel = cg_select(both.xyz, ivec3(a.xyz), ivec3(7));\n");
        expectContains(c, "float s = (a.x > c.x) ? a.y : c.y;\n");
        expectContains(c, "int k = int(a.x);\n");
        expectContains(c, modern ? "int m = k % count;\n" : "int m = cg_imod(k, count);\n");
        expectContains(c, "float fm = cg_fmod(a.x, c.x);\n");
        if (modern || (!v.es && v.number >= 120)) {
            expectContains(c, "float values[3] = float[3](a.x, a.y, a.z);\n");
            expectContains(c, "float copy[3] = values;\n");
        } else {
            // No array constructors or array assignment: element by element.
            expectContains(c, "float values[3];\n    values[0] = a.x;\n    values[1] = a.y;\n    "
                              "values[2] = a.z;\n");
            expectContains(c, "float copy[3];\n    copy[0] = values[0];\n    copy[1] = "
                              "values[1];\n    copy[2] = values[2];\n");
        }
        expectContains(c, "Pair p = Pair(a.x, c.x);\n");
        expectContains(c, "r.zw = c.xy;\n");
        expectContains(c, "float(bool(p.v))");
        expectContains(c, "values[m]");
        if (modern) expectContains(c, "float(((k << 2) | (m & ~1)) ^ (count >> 1))");
    }
    // Bit operators need GLSL 1.30 / ES 3.00.
    for (Version v : {Version{110, false}, Version{120, false}, Version{100, true}}) {
        auto m = componentwiseFragment(true);
        DiagnosticEngine d;
        EXPECT_FALSE(glsl::canGenerate(*m, profileFor(Stage::Fragment, v), d));
        expectContains(diagText(d),
                       "C3504: integer bitwise and shift operators need GLSL 1.30 or GLSL ES 3.00");
        expectContains(diagText(d), "C3504: integer bitwise operators need");
    }
}

// ---------------------------------------------------------------- diagnostics

std::unique_ptr<Module> derivativeInVertex() {
    auto m = std::make_unique<Module>(Stage::Vertex);
    Types t(*m);
    Shell s = vertexShell(*m, {{"position", t.f4, "POSITION"}}, {{"oPosition", t.f4, "POSITION"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    b.store(s.out[0], s.in[0]);
    b.ret();
    // Built separately from the verifier's point of view: a vertex program may not use ddx.
    return m;
}

TEST(GlslBackend, CanGenerateReportsWhatTheTargetCannotExpress) {
    // Some of these modules are ones the verifier rejects, on purpose.
    passes::PassVerificationOff invalidOnPurpose;
    auto check = [](Module& m, Stage st, Version v, const std::string& expected) {
        DiagnosticEngine d;
        EXPECT_FALSE(glsl::canGenerate(m, profileFor(st, v), d)) << expected;
        expectContains(diagText(d), expected);
    };
    { // ddx and discard in a vertex program (the verifier rejects these too).
        auto m = derivativeInVertex();
        Types t(*m);
        Builder b(*m);
        b.setInsertBlock(m->entryPoint()->body());
        b.builtin(BuiltinFn::Ddx, 0, t.f, {b.constFloat(1)});
        b.discard();
        check(*m, Stage::Vertex, {330, false},
              "C3004: function \"ddx\" not supported in this profile (it is only available in "
              "fragment programs)");
        check(*m, Stage::Vertex, {330, false}, "C3503: discard is not allowed in a vertex program");
    }
    { // A vertex module for a fragment profile.
        auto m = lambertVertex();
        check(*m, Stage::Fragment, {330, false},
              "C3500: a vertex program cannot be compiled for a fragment profile");
    }
    { // Matrices with a dimension of 1 and int matrices.
        auto m = std::make_unique<Module>(Stage::Fragment);
        Types t(*m);
        uniform(*m, "row", t.T.matrix(SK::Float, 1, 3));
        uniform(*m, "im", t.T.matrix(SK::Int, 2, 2));
        fragmentShell(*m, {});
        Builder b(*m);
        b.setInsertBlock(m->functions()[0]->body());
        b.ret(m->splatConstant(t.f4, 1));
        check(*m, Stage::Fragment, {460, false},
              "C3501: matrix type float1x3 has a dimension of 1");
        check(*m, Stage::Fragment, {460, false}, "C3501: GLSL has no int matrices (int2x2)");
    }
    { // Array-returning functions before 1.20; arrays of arrays before 4.30.
        auto m = std::make_unique<Module>(Stage::Fragment);
        Types t(*m);
        const Type* arr = t.T.array(t.f, 2);
        Function* f = m->createFunction("pair", arr, {}, {});
        Builder b(*m);
        b.setInsertBlock(f->body());
        b.ret(b.construct(arr, {b.constFloat(1), b.constFloat(2)}));
        uniform(*m, "grid", t.T.array(arr, 2));
        Shell s = fragmentShell(*m, {});
        b.setInsertBlock(s.cg->body());
        Value* v = b.load(b.access(b.call(f, {}), {b.constInt(0)}, t.f));
        (void)v;
        b.ret(m->splatConstant(t.f4, 1));
        check(*m, Stage::Fragment, {110, false},
              "C3505: function 'pair' returns an array, which needs GLSL 1.20 or GLSL ES 3.00");
        // Arrays of arrays are flattened before 4.30 (FlattenArrays), so only C3505 remains.
        DiagnosticEngine d;
        EXPECT_TRUE(glsl::canGenerate(*m, profileFor(Stage::Fragment, {330, false}), d))
            << diagText(d);
    }
    { // ... unless the flat array would exceed Cg's 65536-element limit, or the array of
      // arrays is a stage input/output (varyings must match between stages).
        auto m = std::make_unique<Module>(Stage::Fragment);
        Types t(*m);
        uniform(*m, "huge", t.T.array(t.T.array(t.f, 300), 300));
        fragmentShell(*m, {});
        Builder b(*m);
        b.setInsertBlock(m->functions()[0]->body());
        b.ret(m->splatConstant(t.f4, 1));
        check(*m, Stage::Fragment, {330, false},
              "C3501: array float[300][300] flattened for GLSL 3.30 has 90000 elements, more "
              "than the 65536 an array may have (arrays of arrays need GLSL 4.30)");
        DiagnosticEngine d;
        EXPECT_TRUE(glsl::canGenerate(*m, profileFor(Stage::Fragment, {430, false}), d))
            << diagText(d);
    }
}

// ---------------------------------------------------------------- literals

std::unique_ptr<Module> literalsVertex() {
    auto m = std::make_unique<Module>(Stage::Vertex);
    Types t(*m);
    Shell s = vertexShell(*m, {{"position", t.f4, "POSITION"}},
                          {{"oPosition", t.f4, "POSITION"}, {"oTex", t.f4, "TEXCOORD0"}});
    Builder b(*m);
    b.setInsertBlock(s.cg->body());
    double inf = std::numeric_limits<double>::infinity();
    double nan = std::numeric_limits<double>::quiet_NaN();
    Value* weird = m->constant(t.f4, {inf, -inf, nan, 1e20});
    Value* nums = m->constant(t.f4, {-2.5, 1e-7, 0.1, 100});
    Value* sum = b.binary(BinaryOp::Add, t.f4, s.in[0],
                          b.binary(BinaryOp::Mul, t.f4, nums, b.splat(t.f4, b.constFloat(-0.5))));
    b.store(s.out[0], b.binary(BinaryOp::Sub, t.f4, sum,
                               b.unary(UnaryOp::Negate, b.splat(t.f4, b.constFloat(-3)))));
    Value* ints = b.binary(BinaryOp::Sub, t.i, b.constInt(-7), m->constant(t.i, {-2147483648.0}));
    Value* f = b.convert(t.f, ints);
    b.store(s.out[1], b.binary(BinaryOp::Add, t.f4, weird, b.splat(t.f4, f)));
    b.ret();
    return m;
}

TEST(GlslBackend, NumericLiterals) {
    for (Version v : kAllVersions) {
        Generated g = generateFor(literalsVertex, Stage::Vertex, v);
        const std::string& c = g.code;
        expectContains(c, "vec4(-2.5, 1e-07, 0.1, 100.0) * -0.5");
        expectContains(c, "- -vec4(-3.0)");
        expectContains(c, "-7 - (-2147483647 - 1)");
        if (v.es ? v.number < 300 : v.number < 330)
            expectContains(c, "vec4((1.0 / 0.0), (-1.0 / 0.0), (0.0 / 0.0), 1e+20)");
        else
            expectContains(c, "vec4(uintBitsToFloat(0x7f800000u), uintBitsToFloat(0xff800000u), "
                              "uintBitsToFloat(0x7fc00000u), 1e+20)");
    }
}

} // namespace
} // namespace cgc
