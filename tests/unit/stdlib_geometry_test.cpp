// The stdlib table test (stdlib_table_test.cpp) for the geometry stage: every overload of
// every library function called from a generated geometry program, compiled for glslg (GLSL
// 1.50 and 4.50, validated by glslang as a geometry shader) and spirvg (validated by cgc).
// Fragment-only functions (derivatives, the *bias lookups) and vertex-only ones must be
// refused with C3004; any other refusal must be a profile limit (C3004, C35xx, C36xx).
//
// Why a file of its own: the vertex/fragment test derives its programs from one fragment
// template; a geometry program has another shape (AttribArray input, emitVertex), and keeping
// it apart leaves that test as it was.
#include "builtin_overloads.h"
#include "glslang_geometry_check.h"

#include "cgc/compiler.h"
#include "ir/builtins.h"

#include <gtest/gtest.h>

#include <map>

namespace {

using cgc::ir::TypePattern;

// The first component of a value of Cg type t, as a float expression.
std::string firstComponent(const std::string& t, const std::string& v) {
    if (t.find('x') != std::string::npos) return "float(" + v + "[0][0])";
    bool vector = !t.empty() && t.back() >= '2' && t.back() <= '4';
    return "float(" + v + (vector ? ".x" : "") + ")";
}

struct Generated {
    std::string name;
    std::string source;
    cgc::ir::BuiltinStages stages;
};

std::vector<Generated> generateGeometryPrograms() {
    std::vector<Generated> out;
    cgc::test::forEachBuiltinOverload([&](cgc::ir::BuiltinFn, const cgc::ir::BuiltinInfo& info,
                                          size_t oi) {
        const auto& sig = info.overloads[oi];
        std::map<char, int> sizes{{'N', 3}, {'R', 2}, {'C', 3}, {'K', 4}};
        std::string params, args, outs;
        for (size_t i = 0; i < sig.params.size(); ++i) {
            std::string t = cgc::test::spellPattern(sig.params[i], sizes);
            std::string a = "a" + std::to_string(i);
            if (sig.params[i].texelOffset) {
                args += std::string(i ? ", " : "") + "-1";
                continue;
            }
            if (sig.params[i].isOut)
                outs += "    " + t + " " + a + ";\n";
            else
                params += ", uniform " + t + " " + a;
            args += (i ? ", " : "") + a;
        }
        std::string rt = cgc::test::spellPattern(sig.result, sizes);
        std::string call = std::string(info.name) + "(" + args + ")";
        std::string body = outs;
        std::string color = "float4(1)";
        if (rt == "void") {
            body += "    " + call + ";\n";
        } else {
            body += "    " + rt + " r = " + call + ";\n";
            color = "float4(" + firstComponent(rt, "r") + ")";
        }
        body += "    emitVertex(p[0] : POSITION, " + color + " : COLOR0);\n";
        out.push_back(
            {std::string(info.name) + "#" + std::to_string(oi),
             "POINT void main(AttribArray<float4> p : POSITION" + params + ") {\n" + body + "}\n",
             info.stages});
    });
    return out;
}

bool refusedByProfile(const cgc::CompileResult& r, bool stageOnly) {
    bool any = false;
    for (const auto& d : r.diagnostics) {
        if (d.severity < cgc::Severity::Error) continue;
        any = true;
        bool limit = d.code == "C3004" ||
                     (!stageOnly && (d.code.rfind("C35", 0) == 0 || d.code.rfind("C36", 0) == 0));
        if (!limit) return false;
    }
    return any;
}

TEST(StdlibTableGeometry, EveryOverloadCompilesOrIsRefusedByTheStage) {
    int validated = 0, refused = 0;
    for (const Generated& g : generateGeometryPrograms()) {
        bool otherStage = g.stages != cgc::ir::BuiltinStages::Any;
        for (const char* profile : {"glslg", "spirvg"}) {
            for (const char* version : {"", "version=450"}) {
                if (std::string(profile) == "spirvg" && *version) continue;
                SCOPED_TRACE(g.name + " " + profile + " " + version + "\n" + g.source);
                cgc::CompileOptions o;
                o.profile = profile;
                if (*version) o.profileOptions = {version};
                cgc::CompileResult r = cgc::compileSource(g.source, "stdlib.cg", o);
                if (otherStage) {
                    EXPECT_FALSE(r.success);
                    EXPECT_TRUE(refusedByProfile(r, true)) << r.diagnosticText;
                    ++refused;
                    continue;
                }
                if (!r.success) {
                    EXPECT_TRUE(refusedByProfile(r, false)) << r.diagnosticText;
                    ++refused;
                    continue;
                }
                if (std::string(profile) == "glslg") {
                    auto check = cgc::test::compileGeometryGlsl(r.output);
                    EXPECT_TRUE(check.ok) << check.log << "\n" << r.output;
                } else {
                    EXPECT_FALSE(r.spirv.empty());
                }
                ++validated;
            }
        }
    }
    std::printf("stdlib table (geometry): %d outputs validated, %d refused by the stage or a "
                "profile limit\n",
                validated, refused);
    EXPECT_GT(validated, refused);
}

} // namespace
