// The cg_* helper functions behind the builtin lowerings (see builtin_helpers.h): each one
// registers its GLSL text with the program's helper set once per type and returns its name.
// Split from builtins.cpp, which decides when a call needs a helper; this file says what the
// helper computes.
#include "builtin_helpers.h"

namespace cgc::glsl {

using namespace cgc::ir;

namespace {
const Type* floatShape(EmitContext& ctx, const Type* t) {
    return ctx.module.types().withScalarKind(t, ScalarKind::Float);
}

} // namespace

std::string requireTrunc(EmitContext& ctx, const Type* t) {
    if (ctx.target.truncRoundFns()) return "trunc";
    std::string T = ctx.typeName(floatShape(ctx, t));
    ctx.helpers.add("cg_trunc:" + T,
                    T + " cg_trunc(" + T + " x) {\n    return sign(x) * floor(abs(x));\n}\n");
    return "cg_trunc";
}

std::string simpleHelper(EmitContext& ctx, const std::string& name, const Type* t,
                         const std::string& params, const std::string& body,
                         const std::string& ret) {
    std::string T = ctx.typeName(floatShape(ctx, t));
    std::string rt = ret.empty() ? T : ret;
    std::string p = params;
    for (size_t pos; (pos = p.find('@')) != std::string::npos;) p.replace(pos, 1, T);
    std::string b = body;
    for (size_t pos; (pos = b.find('@')) != std::string::npos;) b.replace(pos, 1, T);
    ctx.helpers.add(name + ":" + T, rt + " " + name + "(" + p + ") {\n" + b + "}\n");
    return name;
}

std::string requireFrexp(EmitContext& ctx, const Type* t) {
    std::string T = ctx.typeName(floatShape(ctx, t));
    int n = laneCount(t);
    if (ctx.target.frexpFn()) {
        std::string I = n == 1 ? "int" : "ivec" + std::to_string(n);
        ctx.helpers.add("cg_frexp:" + T, T + " cg_frexp(" + T + " x, out " + T + " e) {\n    " + I +
                                             " i;\n    " + T + " m = frexp(x, i);\n    e = " + T +
                                             "(i);\n    return m;\n}\n");
        return "cg_frexp";
    }
    ctx.helpers.add("cg_frexp:float", "float cg_frexp(float x, out float e) {\n"
                                      "    if (x == 0.0) {\n"
                                      "        e = 0.0;\n"
                                      "        return 0.0;\n"
                                      "    }\n"
                                      "    float ex = floor(log2(abs(x))) + 1.0;\n"
                                      "    float m = x * exp2(-ex);\n"
                                      "    if (abs(m) >= 1.0) {\n"
                                      "        m *= 0.5;\n"
                                      "        ex += 1.0;\n"
                                      "    }\n"
                                      "    if (abs(m) < 0.5) {\n"
                                      "        m *= 2.0;\n"
                                      "        ex -= 1.0;\n"
                                      "    }\n"
                                      "    e = ex;\n"
                                      "    return m;\n"
                                      "}\n");
    if (n > 1) {
        std::string body = "    return " + T + "(";
        for (int i = 0; i < n; ++i) {
            std::string l(1, "xyzw"[i]);
            body += std::string(i ? ", " : "") + "cg_frexp(x." + l + ", e." + l + ")";
        }
        body += ");\n";
        ctx.helpers.add("cg_frexp:" + T,
                        T + " cg_frexp(" + T + " x, out " + T + " e) {\n" + body + "}\n");
    }
    return "cg_frexp";
}

std::string requireDot(EmitContext& ctx, const Type* t) {
    std::string I = ctx.typeName(t);
    std::string S = ctx.typeName(ctx.module.types().scalar(t->scalarKind()));
    std::string body = "    return ";
    for (int i = 0; i < t->vectorSize(); ++i) {
        std::string l(1, "xyzw"[i]);
        body += std::string(i ? " + " : "") + "a." + l + " * b." + l;
    }
    body += ";\n";
    ctx.helpers.add("cg_dot:" + I, S + " cg_dot(" + I + " a, " + I + " b) {\n" + body + "}\n");
    return "cg_dot";
}

// GLSL 4.00 / ES 3.10 have bitCount, bitfieldExtract/Insert/Reverse, findLSB, findMSB.
bool nativeBitFns(const Target& t) {
    return t.desktopAtLeast(400) || t.esAtLeast(310);
}

std::string requireFmodHelper(EmitContext& ctx, const Type* t) {
    std::string trunc = requireTrunc(ctx, t);
    return simpleHelper(ctx, "cg_fmod", t, "@ x, @ y",
                        "    return x - y * " + trunc + "(x / y);\n");
}

std::string requireIntModHelper(EmitContext& ctx, const Type* t) {
    std::string I = ctx.typeName(t);
    ctx.helpers.add("cg_imod:" + I,
                    I + " cg_imod(" + I + " a, " + I + " b) {\n    return a - b * (a / b);\n}\n");
    return "cg_imod";
}

std::string requireBoolVectorHelper(EmitContext& ctx, const Type* t, bool isAnd) {
    std::string B = ctx.typeName(t);
    std::string name = isAnd ? "cg_and" : "cg_or";
    const char* op = isAnd ? " && " : " || ";
    std::string body = "    return " + B + "(";
    for (int i = 0; i < t->vectorSize(); ++i) {
        std::string l(1, "xyzw"[i]);
        body += std::string(i ? ", " : "") + "a." + l + op + "b." + l;
    }
    body += ");\n";
    ctx.helpers.add(name + ":" + B,
                    B + " " + name + "(" + B + " a, " + B + " b) {\n" + body + "}\n");
    return name;
}

std::string requireSelectHelper(EmitContext& ctx, const Type* t) {
    std::string T = ctx.typeName(t);
    int n = t->vectorSize();
    std::string B = "bvec" + std::to_string(n);
    std::string body = "    return " + T + "(";
    for (int i = 0; i < n; ++i) {
        std::string l(1, "xyzw"[i]);
        body += std::string(i ? ", " : "") + "c." + l + " ? a." + l + " : b." + l;
    }
    body += ");\n";
    ctx.helpers.add("cg_select:" + T,
                    T + " cg_select(" + B + " c, " + T + " a, " + T + " b) {\n" + body + "}\n");
    return "cg_select";
}

} // namespace cgc::glsl
