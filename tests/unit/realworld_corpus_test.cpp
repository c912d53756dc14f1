// The real-world corpus (tests/cg_corpus/realworld): shaders written in the styles of
// emulator filter chains, engine materials and Cg Toolkit samples (docs/realworld.md).
//
// Each file names its entries and variants in `//!` lines, read by the shared corpus header
// parser (grammar in tests/support/corpus.h): `vertex`, `fragment`, `variant`, `expect-fail`,
// `expect-fail-target`. Every variant is compiled for glslv/glslf at GLSL 110, 330 and 300 es
// (each stage checked by glslang, then both linked with linkGlsl) and for spirvv/spirvf (cgc
// validates SPIR-V itself; the test validates again). Every vertex program must write the
// position. The translation rate is printed; the test requires every file not marked
// expect-fail to translate, and every expect-fail file to still fail (so the list stays honest).
//
// Every output that compiles is a snapshot in tests/golden/realworld/:
// <stem>[.<variant-slug>].<entry>.<profile>.<110|330|300es>.glsl and
// <stem>[.<variant-slug>].<entry>.<spirvv|spirvf>.spv10.spvasm (SPIRV-Tools disassembly) and
// <stem>[.<variant-slug>].<entry>.<glslv|glslf>.ir (the lowered IR, as `cgc -ir` prints it), the
// slug as corpus.h's variantSlug makes it. UPDATE_GOLDEN=1 rewrites them (and removes files no
// entry produces any more); otherwise they are compared, and a stray file fails the test.
#include "corpus.h"
#include "glslang_check.h"
#include "spirv_check.h"
#include "test_files.h"

#include "cgc/compiler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using cgc::test::sourceDir;

fs::path corpusDir() {
    return sourceDir() / "tests/cg_corpus/realworld";
}

using cgc::test::checkSnapshot;

fs::path goldenDir() {
    return sourceDir() / "tests/golden/realworld";
}

struct Entry {
    std::string file;
    std::string vertex, fragment;
    std::vector<cgc::test::MacroList> variants;
    std::string expectFail;
    std::map<std::string, std::string> expectFailTargets; // target -> reason
    std::vector<std::string> problems;                    // of the header
};

Entry readEntry(const fs::path& path) {
    cgc::test::CorpusHeader h = cgc::test::readCorpusHeader(path);
    Entry e;
    e.file = path.filename().string();
    if (h.vertexEntries.size() > 1 || h.fragmentEntries.size() > 1)
        h.problems.push_back("one //! vertex and one //! fragment per file");
    if (!h.links.empty() || !h.expectedDiagnostics.empty())
        h.problems.push_back("link/error/warning directives are not checked by this test");
    if (!h.vertexEntries.empty()) e.vertex = h.vertexEntries.front();
    if (!h.fragmentEntries.empty()) e.fragment = h.fragmentEntries.front();
    e.variants = h.variantsOrDefault();
    e.expectFail = h.expectFail;
    e.expectFailTargets = h.expectFailTargets;
    e.problems = h.problems;
    return e;
}

std::vector<std::string> corpusFiles() {
    std::vector<std::string> names;
    for (const auto& f : fs::directory_iterator(corpusDir()))
        if (f.path().extension() == ".cg") names.push_back(f.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

const char* const kVersions[] = {"version=110", "version=330", "version=300es"};

bool writesPosition(const cgc::Reflection& r) {
    for (const auto& o : r.outputs)
        if (o.semantic == "POSITION" || o.semantic == "HPOS") return true;
    return false;
}

// Translates one file (all variants, all targets); failures go to `problems`.
// Failures of a target listed in expect-fail-target go to `expectedSeen` instead.
// Every snapshot written or compared goes to `snapshots` (file names under goldenDir()).
bool translate(const Entry& e, std::vector<std::string>& problems,
               std::set<std::string>& expectedSeen, std::set<std::string>& snapshots) {
    std::string target; // the target being checked, for expect-fail-target
    auto fail = [&](const std::string& what) {
        if (e.expectFailTargets.count(target)) {
            expectedSeen.insert(target);
            return true; // a known failure keeps the file's verdict
        }
        problems.push_back(e.file + ": " + what);
        return false;
    };
    if (e.vertex.empty() || e.fragment.empty()) return fail("needs //! vertex and //! fragment");
    std::string path = (corpusDir() / e.file).string();
    bool ok = true;
    std::string stem = fs::path(e.file).stem().string();
    std::set<std::string> slugs;
    for (const auto& variant : e.variants) {
        std::string vname = cgc::test::variantLabel(variant);
        std::string slug = cgc::test::variantSlug(variant);
        if (!slugs.insert(slug).second) ok = fail("two variants with one snapshot name" + vname);
        std::string prefix = stem + (slug.empty() ? "" : "." + slug) + ".";
        auto snapshot = [&](const std::string& name, const std::string& text) {
            snapshots.insert(prefix + name);
            checkSnapshot(goldenDir() / (prefix + name), text);
        };
        auto compile = [&](const std::string& profile, const std::string& entry,
                           const char* version) {
            cgc::CompileOptions o;
            o.profile = profile;
            o.entry = entry;
            o.macros = variant;
            if (version) o.profileOptions.push_back(version);
            return cgc::compileFile(path, o);
        };
        for (const char* version : kVersions) {
            std::string where = vname + " " + version;
            std::string tag = std::string(version).substr(8); // "110", "330", "300es"
            target = "glslv:" + tag;
            cgc::CompileResult vs = compile("glslv", e.vertex, version);
            cgc::test::GlslCheckResult cv, cf;
            if (!vs.success) ok = fail("glslv" + where + ":\n" + vs.diagnosticText) && ok;
            if (vs.success) {
                snapshot(e.vertex + ".glslv." + tag + ".glsl", vs.output);
                cv = cgc::test::compileGlsl(cgc::test::GlslStage::Vertex, vs.output);
                if (!cv.ok)
                    ok = fail("glslang, vertex" + where + ":\n" + cv.log + "\n" + vs.output) && ok;
                if (!writesPosition(vs.reflection) ||
                    vs.output.find("gl_Position =") == std::string::npos)
                    ok = fail("vertex program does not write the position" + where) && ok;
            }
            target = "glslf:" + tag;
            cgc::CompileResult fsr = compile("glslf", e.fragment, version);
            if (!fsr.success) ok = fail("glslf" + where + ":\n" + fsr.diagnosticText) && ok;
            if (fsr.success) {
                snapshot(e.fragment + ".glslf." + tag + ".glsl", fsr.output);
                cf = cgc::test::compileGlsl(cgc::test::GlslStage::Fragment, fsr.output);
                if (!cf.ok)
                    ok = fail("glslang, fragment" + where + ":\n" + cf.log + "\n" + fsr.output) &&
                         ok;
            }
            if (cv.ok && cf.ok) {
                target = "link:" + tag;
                auto link = cgc::test::linkGlsl(vs.output, fsr.output);
                if (!link.ok) ok = fail("link" + where + ":\n" + link.log) && ok;
            }
        }
        // The lowered IR of both entries (what every backend starts from), as `cgc -ir` prints it.
        for (const auto& [profile, entry] :
             {std::pair{"glslv", e.vertex}, std::pair{"glslf", e.fragment}}) {
            target = std::string(profile) + ":ir";
            cgc::CompileOptions o;
            o.profile = profile;
            o.entry = entry;
            o.macros = variant;
            o.dumpIr = true;
            o.noCode = true;
            cgc::CompileResult r = cgc::compileFile(path, o);
            if (r.success) snapshot(entry + "." + profile + ".ir", r.ir);
        }
        target = "spirvv";
        cgc::CompileResult sv = compile("spirvv", e.vertex, nullptr);
        if (!sv.success) ok = fail("spirvv" + vname + ":\n" + sv.diagnosticText) && ok;
        if (sv.success) {
            snapshot(e.vertex + ".spirvv.spv10.spvasm", cgc::test::disassembleSpirv(sv.spirv));
            std::string v = cgc::test::validateSpirv(sv.spirv);
            if (!v.empty()) ok = fail("spirvv" + vname + " validation: " + v) && ok;
            if (!writesPosition(sv.reflection))
                ok = fail("spirvv" + vname + ": vertex program does not write the position") && ok;
        }
        target = "spirvf";
        cgc::CompileResult sf = compile("spirvf", e.fragment, nullptr);
        if (!sf.success) ok = fail("spirvf" + vname + ":\n" + sf.diagnosticText) && ok;
        if (sf.success) {
            snapshot(e.fragment + ".spirvf.spv10.spvasm", cgc::test::disassembleSpirv(sf.spirv));
            std::string v = cgc::test::validateSpirv(sf.spirv);
            if (!v.empty()) ok = fail("spirvf" + vname + " validation: " + v) && ok;
        }
        target = "spirv-link";
        // SPIR-V stages link by location: each fragment input needs a vertex output there.
        if (sv.success && sf.success)
            for (const auto& in : sf.reflection.inputs) {
                if (in.location < 0) continue;
                bool matched = false;
                for (const auto& out : sv.reflection.outputs)
                    matched = matched || (out.location == in.location && out.type == in.type);
                if (!matched)
                    ok = fail("spirv" + vname + ": fragment input " + in.semantic +
                              " has no vertex output at location " + std::to_string(in.location)) &&
                         ok;
            }
    }
    return ok;
}

TEST(RealWorldCorpus, TranslatesEveryProgram) {
    std::vector<std::string> files = corpusFiles();
    ASSERT_GE(files.size(), 10u);
    int translated = 0, expected = 0, knownTargets = 0;
    std::set<std::string> snapshots;
    for (const std::string& f : files) {
        SCOPED_TRACE(f);
        Entry e = readEntry(corpusDir() / f);
        for (const std::string& p : e.problems) ADD_FAILURE() << f << " //! header, " << p;
        std::vector<std::string> problems;
        std::set<std::string> expectedSeen;
        bool ok = translate(e, problems, expectedSeen, snapshots);
        translated += ok;
        for (const auto& [target, reason] : e.expectFailTargets) {
            ++knownTargets;
            EXPECT_TRUE(expectedSeen.count(target))
                << f << ": " << target << " is listed as a known failure (" << reason
                << ") but now translates: drop the expect-fail-target line";
        }
        if (!e.expectFail.empty()) {
            ++expected;
            EXPECT_FALSE(ok) << f << " is listed as an expected failure (" << e.expectFail
                             << ") but now translates: drop the expect-fail line";
            continue;
        }
        for (const std::string& p : problems) ADD_FAILURE() << p;
    }
    std::printf("[realworld] %d of %zu programs translate (%d expected failure%s; %d known "
                "single-target failure%s)\n",
                translated, files.size(), expected, expected == 1 ? "" : "s", knownTargets,
                knownTargets == 1 ? "" : "s");
    EXPECT_EQ(translated + expected, int(files.size()));

    // A snapshot no entry produces any more is stale: removed on update, else a failure.
    std::error_code ec;
    for (const auto& g : fs::directory_iterator(goldenDir(), ec)) {
        std::string name = g.path().filename().string();
        if (snapshots.count(name)) continue;
        if (cgc::test::updateGolden())
            fs::remove(g.path());
        else
            ADD_FAILURE() << "stale snapshot " << g.path() << " (run with UPDATE_GOLDEN=1)";
    }
    std::printf("[realworld] %zu snapshots in %s\n", snapshots.size(),
                goldenDir().string().c_str());
}

// `uniform input IN` set by dotted Cg paths through the cgrender binary on both render paths
// (spirv: cgc's block; glsl: glslang's block of cgc's GLSL, with renamed struct members).
// Skipped when cgrender is not built next to this test binary or cannot render.
const char* kDottedSetProgram = R"cg(
struct input { float2 video_size; float2 texture_size; float2 output_size; float frame_count; };
struct sample { float4 texture; float filter; };
struct out_vertex { float4 position : POSITION; float2 tex : TEXCOORD0; };
out_vertex main_vertex(float4 position : POSITION, float2 tex : TEXCOORD0, uniform input IN)
{
    out_vertex OUT;
    OUT.position = position;
    OUT.tex = tex * IN.texture_size.x;
    return OUT;
}
float4 main_fragment(in out_vertex VAR, uniform input IN, uniform sample common) : COLOR
{
    return float4(IN.video_size / 1024.0, IN.frame_count / 100.0,
                  common.texture.y * common.filter + VAR.tex.x * 0.0);
}
)cg";

TEST(RealWorldCorpus, CgrenderSetsStructMembersOnBothPaths) {
    std::error_code ec;
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    fs::path cgrender = self.parent_path().parent_path() / "cgrender";
    if (ec || !fs::exists(cgrender)) GTEST_SKIP() << "no cgrender next to " << self;
    fs::path dir = fs::temp_directory_path() / ("cgc_realworld_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::path cg = dir / "dotted.cg";
    std::ofstream(cg) << kDottedSetProgram;
    for (const char* path : {"spirv", "glsl"}) {
        SCOPED_TRACE(path);
        // Mesa's driver keeps allocations until exit; LeakSanitizer would call that a leak.
        std::string cmd = "ASAN_OPTIONS=detect_leaks=0 " + cgrender.string() + " --vs " +
                          cg.string() + ":main_vertex --fs " + cg.string() +
                          ":main_fragment --mesh quad --size 16x16 --path " + path +
                          " --set IN.video_size=256,224 --set IN.texture_size=1,1" +
                          " --set IN.frame_count=42 --set common.texture=0,2,0,0" +
                          " --set common.filter=0.25 --probe 8,8 -o " +
                          (dir / (std::string(path) + ".png")).string() + " 2>&1";
        std::string out;
        if (FILE* p = popen(cmd.c_str(), "r")) {
            std::array<char, 512> buf;
            while (fgets(buf.data(), int(buf.size()), p)) out += buf.data();
            int rc = pclose(p);
            if (rc != 0 && out.find("Vulkan") != std::string::npos)
                GTEST_SKIP() << "cgrender cannot render here:\n" << out;
            ASSERT_EQ(rc, 0) << out;
        }
        float r = 0, g = 0, b = 0, a = 0;
        auto at = out.find("probe 8,8:");
        ASSERT_NE(at, std::string::npos) << out;
        ASSERT_EQ(std::sscanf(out.c_str() + at, "probe 8,8: %f %f %f %f", &r, &g, &b, &a), 4)
            << out;
        EXPECT_NEAR(r, 0.25f, 0.01f) << out;
        EXPECT_NEAR(g, 0.21875f, 0.01f) << out;
        EXPECT_NEAR(b, 0.42f, 0.01f) << out;
        EXPECT_NEAR(a, 0.5f, 0.01f) << out;
        EXPECT_EQ(out.find("warning"), std::string::npos) << out;
    }
    fs::remove_all(dir, ec);
}

} // namespace
