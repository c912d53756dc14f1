// The book corpus (tests/cg_corpus/book): every program, as its manifest says.
//
// For each `vertex:`/`fragment:` entry: compiles at GLSL 110, 330 and 300 es, checks
// the output with glslang and against its snapshot in tests/golden/book/. For each
// `link:`, compiles both sides at each version and links them with glslang. For each
// `error:`/`warning:`, checks the code is reported at that line (and that an error
// fails the compile), and snapshots the diagnostic text in tests/golden/diagnostics/.
// Every entry also goes through spirvv/spirvf, validated and snapshotted as disassembly
// (tests/golden/book/<base>.<entry>.<profile>.spv10.spvasm), and its lowered IR is
// snapshotted as `cgc -ir` prints it (<base>.<entry>.<profile>.ir). Manifests are read by the
// shared corpus header parser (tests/support/corpus.h). Snapshots are rewritten only with
// UPDATE_GOLDEN=1.
#include "corpus.h"
#include "glslang_check.h"
#include "spirv_check.h"
#include "test_files.h"

#include "cgc/compiler.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using cgc::test::checkSnapshot;
using cgc::test::readFile;
using cgc::test::sourceDir;

fs::path corpusDir() {
    return sourceDir() / "tests/cg_corpus/book";
}

struct Version {
    const char* option;
    const char* tag;
};
const Version kVersions[] = {
    {"version=110", "110"}, {"version=330", "330"}, {"version=300es", "300es"}};

cgc::CompileResult compileEntry(const std::string& file, const std::string& stage,
                                const std::string& entry, const char* versionOption) {
    cgc::CompileOptions o;
    o.profile = stage == "vertex" ? "glslv" : "glslf";
    o.entry = entry;
    if (versionOption) o.profileOptions.push_back(versionOption);
    fs::path path = corpusDir() / file;
    return cgc::compileSource(readFile(path), file, o);
}

class BookCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(BookCorpus, MatchesManifest) {
    const std::string base = GetParam();
    cgc::test::CorpusHeader m = cgc::test::readCorpusHeader(corpusDir() / (base + ".manifest"));
    for (const std::string& p : m.problems) ADD_FAILURE() << base << ".manifest " << p;
    std::string file = base + ".cg";
    ASSERT_TRUE(fs::exists(corpusDir() / file));

    auto checkEntry = [&](const std::string& stage, const std::string& entry) {
        for (const Version& v : kVersions) {
            SCOPED_TRACE(file + ":" + entry + " " + stage + " " + v.tag);
            cgc::CompileResult r = compileEntry(file, stage, entry, v.option);
            ASSERT_TRUE(r.success) << r.diagnosticText;
            auto check = cgc::test::compileGlsl(stage == "vertex" ? cgc::test::GlslStage::Vertex
                                                                  : cgc::test::GlslStage::Fragment,
                                                r.output);
            EXPECT_TRUE(check.ok) << check.log << "\n" << r.output;
            std::string profile = stage == "vertex" ? "glslv" : "glslf";
            checkSnapshot(sourceDir() / "tests/golden/book" /
                              (base + "." + entry + "." + profile + "." + v.tag + ".glsl"),
                          r.output);
        }
    };
    // The same entries through the SPIR-V backend (Vulkan 1.0), validated by SPIRV-Tools.
    auto checkSpirv = [&](const std::string& stage, const std::string& entry) {
        SCOPED_TRACE(file + ":" + entry + " " + stage + " spirv");
        cgc::CompileOptions o;
        o.profile = stage == "vertex" ? "spirvv" : "spirvf";
        o.entry = entry;
        cgc::CompileResult r = cgc::compileSource(readFile(corpusDir() / file), file, o);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        ASSERT_FALSE(r.spirv.empty());
        EXPECT_EQ(cgc::test::validateSpirv(r.spirv, 0x00010000), "");
        checkSnapshot(sourceDir() / "tests/golden/book" /
                          (base + "." + entry + "." + o.profile + ".spv10.spvasm"),
                      cgc::test::disassembleSpirv(r.spirv, 0x00010000));
    };
    // The lowered IR of every entry (what every backend starts from), as `cgc -ir` prints it.
    auto checkIr = [&](const std::string& stage, const std::string& entry) {
        SCOPED_TRACE(file + ":" + entry + " " + stage + " ir");
        cgc::CompileOptions o;
        o.profile = stage == "vertex" ? "glslv" : "glslf";
        o.entry = entry;
        o.dumpIr = true;
        o.noCode = true;
        cgc::CompileResult r = cgc::compileSource(readFile(corpusDir() / file), file, o);
        ASSERT_TRUE(r.success) << r.diagnosticText;
        checkSnapshot(sourceDir() / "tests/golden/book" /
                          (base + "." + entry + "." + o.profile + ".ir"),
                      r.ir);
    };
    for (const auto& e : m.vertexEntries) checkIr("vertex", e);
    for (const auto& e : m.fragmentEntries) checkIr("fragment", e);
    for (const auto& e : m.vertexEntries) checkSpirv("vertex", e);
    for (const auto& e : m.fragmentEntries) checkSpirv("fragment", e);

    for (const auto& e : m.vertexEntries) checkEntry("vertex", e);
    for (const auto& e : m.fragmentEntries) checkEntry("fragment", e);

    for (const cgc::test::CorpusLink& l : m.links) {
        const std::string& vEntry = l.vertexEntry;
        const std::string& fEntry = l.fragmentEntry;
        std::string fFile = l.fragmentFile.empty() ? file : l.fragmentFile;
        for (const Version& v : kVersions) {
            SCOPED_TRACE("link " + file + ":" + vEntry + " with " + fFile + ":" + fEntry + " " +
                         v.tag);
            auto vs = compileEntry(file, "vertex", vEntry, v.option);
            auto fsr = compileEntry(fFile, "fragment", fEntry, v.option);
            ASSERT_TRUE(vs.success && fsr.success) << vs.diagnosticText << fsr.diagnosticText;
            auto link = cgc::test::linkGlsl(vs.output, fsr.output);
            EXPECT_TRUE(link.ok) << link.log << "\n--- vertex\n"
                                 << vs.output << "\n--- fragment\n"
                                 << fsr.output;
        }
        // SPIR-V stages link by location: every fragment input needs a vertex output at
        // the same location with the same type.
        cgc::CompileOptions vo, fo;
        vo.profile = "spirvv", vo.entry = vEntry;
        fo.profile = "spirvf", fo.entry = fEntry;
        auto vs = cgc::compileSource(readFile(corpusDir() / file), file, vo);
        auto fsr = cgc::compileSource(readFile(corpusDir() / fFile), fFile, fo);
        ASSERT_TRUE(vs.success && fsr.success) << vs.diagnosticText << fsr.diagnosticText;
        for (const auto& in : fsr.reflection.inputs) {
            if (in.location < 0) continue; // built-ins (FragCoord, FrontFacing)
            bool matched = false;
            for (const auto& out : vs.reflection.outputs)
                matched = matched || (out.location == in.location && out.type == in.type);
            EXPECT_TRUE(matched) << "SPIR-V fragment input " << in.semantic << " (location "
                                 << in.location << ", " << in.type
                                 << ") has no matching vertex output";
        }
    }

    for (const cgc::test::ExpectedDiagnostic& x : m.expectedDiagnostics) {
        SCOPED_TRACE(file + ": expect " + x.code + " at line " + std::to_string(x.line));
        cgc::CompileResult r = compileEntry(file, x.stage, x.entry, nullptr);
        if (x.isError) {
            EXPECT_FALSE(r.success) << "compile should fail";
        }
        bool found = false;
        for (const auto& d : r.diagnostics)
            if (d.code == x.code && d.loc.line == static_cast<uint32_t>(x.line) &&
                (d.severity >= cgc::Severity::Error) == x.isError)
                found = true;
        EXPECT_TRUE(found) << "diagnostics were:\n" << r.diagnosticText;
        checkSnapshot(sourceDir() / "tests/golden/diagnostics" /
                          (base + "." + x.entry + "." + x.stage + ".txt"),
                      r.diagnosticText);
    }
}

std::vector<std::string> corpusNames() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(corpusDir()))
        if (e.path().extension() == ".manifest") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

INSTANTIATE_TEST_SUITE_P(Book, BookCorpus, ::testing::ValuesIn(corpusNames()),
                         [](const auto& info) { return info.param; });

} // namespace
