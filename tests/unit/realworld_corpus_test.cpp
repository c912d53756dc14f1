// The real-world corpus (tests/cg_corpus/realworld): shaders written in the styles of
// emulator filter chains, engine materials and Cg Toolkit samples (docs/realworld.md).
//
// Each file names its entries and variants in `//!` lines:
//   //! vertex ENTRY        //! fragment ENTRY
//   //! variant [-DNAME[=VALUE] ...]   (one compile of both entries per line; none = one)
//   //! expect-fail REASON  (a known failure; the file is then expected NOT to translate)
//   //! expect-fail-target TARGET REASON  (a known failure of one target only, TARGET being
//       glslv:110 ... glslf:300es, spirvv or spirvf; that target must still fail)
// Every variant is compiled for glslv/glslf at GLSL 110, 330 and 300 es (each stage checked
// by glslang, then both linked with linkGlsl) and for spirvv/spirvf (cgc validates SPIR-V
// itself; the test validates again). Every vertex program must write the position. The
// translation rate is printed; the test requires every file not marked expect-fail to
// translate, and every expect-fail file to still fail (so the list stays honest).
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

struct Entry {
    std::string file;
    std::string vertex, fragment;
    std::vector<std::vector<cgc::MacroDefinition>> variants;
    std::string expectFail;
    std::map<std::string, std::string> expectFailTargets; // target -> reason
};

Entry readEntry(const fs::path& path) {
    Entry e;
    e.file = path.filename().string();
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("//!", 0) != 0) continue;
        std::istringstream ss(line.substr(3));
        std::string key;
        ss >> key;
        if (key == "vertex") {
            ss >> e.vertex;
        } else if (key == "fragment") {
            ss >> e.fragment;
        } else if (key == "expect-fail") {
            std::getline(ss, e.expectFail);
            if (e.expectFail.empty()) e.expectFail = "(no reason given)";
        } else if (key == "expect-fail-target") {
            std::string target, reason;
            ss >> target;
            std::getline(ss, reason);
            e.expectFailTargets[target] = reason;
        } else if (key == "variant") {
            std::vector<cgc::MacroDefinition> v;
            std::string arg;
            while (ss >> arg) {
                if (arg.rfind("-D", 0) != 0) continue;
                cgc::MacroDefinition d;
                std::string def = arg.substr(2);
                auto eq = def.find('=');
                d.name = def.substr(0, eq);
                if (eq != std::string::npos) d.value = def.substr(eq + 1);
                v.push_back(d);
            }
            e.variants.push_back(v);
        }
    }
    if (e.variants.empty()) e.variants.emplace_back();
    return e;
}

std::vector<std::string> corpusFiles() {
    std::vector<std::string> names;
    for (const auto& f : fs::directory_iterator(corpusDir()))
        if (f.path().extension() == ".cg") names.push_back(f.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string variantName(const std::vector<cgc::MacroDefinition>& v) {
    std::string s;
    for (const auto& d : v) s += " -D" + d.name + (d.value ? "=" + *d.value : "");
    return s.empty() ? " (no -D)" : s;
}

const char* const kVersions[] = {"version=110", "version=330", "version=300es"};

bool writesPosition(const cgc::Reflection& r) {
    for (const auto& o : r.outputs)
        if (o.semantic == "POSITION" || o.semantic == "HPOS") return true;
    return false;
}

// Translates one file (all variants, all targets); failures go to `problems`.
// Failures of a target listed in expect-fail-target go to `expectedSeen` instead.
bool translate(const Entry& e, std::vector<std::string>& problems,
               std::set<std::string>& expectedSeen) {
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
    for (const auto& variant : e.variants) {
        std::string vname = variantName(variant);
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
        target = "spirvv";
        cgc::CompileResult sv = compile("spirvv", e.vertex, nullptr);
        if (!sv.success) ok = fail("spirvv" + vname + ":\n" + sv.diagnosticText) && ok;
        if (sv.success) {
            std::string v = cgc::test::validateSpirv(sv.spirv);
            if (!v.empty()) ok = fail("spirvv" + vname + " validation: " + v) && ok;
            if (!writesPosition(sv.reflection))
                ok = fail("spirvv" + vname + ": vertex program does not write the position") && ok;
        }
        target = "spirvf";
        cgc::CompileResult sf = compile("spirvf", e.fragment, nullptr);
        if (!sf.success) ok = fail("spirvf" + vname + ":\n" + sf.diagnosticText) && ok;
        if (sf.success) {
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
    for (const std::string& f : files) {
        SCOPED_TRACE(f);
        Entry e = readEntry(corpusDir() / f);
        std::vector<std::string> problems;
        std::set<std::string> expectedSeen;
        bool ok = translate(e, problems, expectedSeen);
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
