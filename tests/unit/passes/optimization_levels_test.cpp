// -O0..-O3 (ir/passes/optimization_levels.h, docs/optimization.md) on the book corpus: every
// entry of every manifest compiles at each level to GLSL 1.10, 3.30 and ES 3.00 (glslang
// accepts each output) and to SPIR-V (validated); the IR after the passes is never larger than
// at -O0, nor the SPIR-V at -O1/-O2; at -O2 every `link:` pair still links in GLSL and every
// SPIR-V fragment input still finds its vertex output (locations are kept).
#include "corpus.h"
#include "glslang_check.h"
#include "spirv_check.h"
#include "test_files.h"

#include "cgc/compiler.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using cgc::test::readFile;
using cgc::test::sourceDir;

fs::path bookDir() {
    return sourceDir() / "tests/cg_corpus/book";
}

cgc::CompileResult compileAt(const std::string& file, bool vertex, const std::string& entry,
                             const std::string& language, const std::string& version, int level) {
    cgc::CompileOptions o;
    o.profile = (language == "spirv" ? "spirv" : "glsl") + std::string(vertex ? "v" : "f");
    o.entry = entry;
    if (!version.empty()) o.profileOptions.push_back("version=" + version);
    o.optimizationLevel = level;
    o.optimize = level >= 3;
    o.dumpIr = true;
    return cgc::compileSource(readFile(bookDir() / file), file, o);
}

// Instructions of the printed IR: the indented lines of its functions.
size_t irInstructions(const std::string& ir) {
    std::istringstream in(ir);
    size_t n = 0;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("  ", 0) == 0 && line.find('}') == std::string::npos) ++n;
    return n;
}

class OptimizationLevels : public ::testing::TestWithParam<std::string> {};

TEST_P(OptimizationLevels, EveryLevelValidatesAndNoneGrows) {
    const std::string base = GetParam();
    cgc::test::CorpusHeader m = cgc::test::readCorpusHeader(bookDir() / (base + ".manifest"));
    const std::string file = base + ".cg";
    auto check = [&](bool vertex, const std::string& entry) {
        for (const char* version : {"110", "330", "300es"}) {
            size_t baseline = 0;
            for (int level = 0; level <= 3; ++level) {
                SCOPED_TRACE(file + ":" + entry + " GLSL " + version + " -O" +
                             std::to_string(level));
                cgc::CompileResult r = compileAt(file, vertex, entry, "glsl", version, level);
                ASSERT_TRUE(r.success) << r.diagnosticText;
                auto g = cgc::test::compileGlsl(vertex ? cgc::test::GlslStage::Vertex
                                                       : cgc::test::GlslStage::Fragment,
                                                r.output);
                EXPECT_TRUE(g.ok) << g.log << "\n" << r.output;
                size_t n = irInstructions(r.ir);
                if (level == 0) baseline = n;
                EXPECT_LE(n, baseline);
            }
        }
        size_t baselineWords = 0;
        for (int level = 0; level <= 3; ++level) {
            SCOPED_TRACE(file + ":" + entry + " SPIR-V -O" + std::to_string(level));
            cgc::CompileResult r = compileAt(file, vertex, entry, "spirv", "", level);
            ASSERT_TRUE(r.success) << r.diagnosticText;
            EXPECT_EQ(cgc::test::validateSpirv(r.spirv, 0x00010000), "");
            if (level == 0) baselineWords = r.spirv.size();
            EXPECT_LE(r.spirv.size(), baselineWords);
        }
    };
    for (const auto& e : m.vertexEntries) check(true, e);
    for (const auto& e : m.fragmentEntries) check(false, e);
    for (const cgc::test::CorpusLink& l : m.links) {
        std::string fFile = l.fragmentFile.empty() ? file : l.fragmentFile;
        SCOPED_TRACE("link -O2 " + file + ":" + l.vertexEntry + " with " + fFile + ":" +
                     l.fragmentEntry);
        for (const char* version : {"110", "330", "300es"}) {
            auto vs = compileAt(file, true, l.vertexEntry, "glsl", version, 2);
            auto fsr = compileAt(fFile, false, l.fragmentEntry, "glsl", version, 2);
            ASSERT_TRUE(vs.success && fsr.success) << vs.diagnosticText << fsr.diagnosticText;
            auto link = cgc::test::linkGlsl(vs.output, fsr.output);
            EXPECT_TRUE(link.ok) << version << ": " << link.log;
        }
        auto vs = compileAt(file, true, l.vertexEntry, "spirv", "", 2);
        auto fsr = compileAt(fFile, false, l.fragmentEntry, "spirv", "", 2);
        auto vs0 = compileAt(file, true, l.vertexEntry, "spirv", "", 0);
        ASSERT_TRUE(vs.success && fsr.success && vs0.success);
        for (const auto& in : fsr.reflection.inputs) {
            if (in.location < 0) continue;
            bool matched = false;
            for (const auto& out : vs.reflection.outputs)
                matched = matched || (out.location == in.location && out.type == in.type);
            EXPECT_TRUE(matched) << "fragment input " << in.semantic << " at " << in.location;
        }
        // Outputs are never dropped: the same locations as at -O0.
        ASSERT_EQ(vs.reflection.outputs.size(), vs0.reflection.outputs.size());
        for (size_t i = 0; i < vs.reflection.outputs.size(); ++i)
            EXPECT_EQ(vs.reflection.outputs[i].location, vs0.reflection.outputs[i].location);
    }
}

std::vector<std::string> manifests() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(bookDir()))
        if (e.path().extension() == ".manifest") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

INSTANTIATE_TEST_SUITE_P(Book, OptimizationLevels, ::testing::ValuesIn(manifests()),
                         [](const auto& info) { return info.param; });

} // namespace
