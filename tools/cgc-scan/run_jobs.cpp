// Running a scan: compile every job, validate what came out, link the pairs.
//
// Design note: everything in-process and on a thread pool (the library and glslang's
// per-thread pools are safe to use concurrently; tests/unit/parallel_compile_test.cpp). GLSL
// is compiled by glslang as a GL driver would (tests/support/glslang_check.*, the same check
// the test suite applies, so a scan and the tests agree on "valid"); SPIR-V is validated by the
// library itself before it returns it. Pairs link after both stages compiled: GLSL through
// glslang's linker plus the interface check, SPIR-V by location and type, as the corpus test
// does. A failure's code is the first error's cgc code, C0015 when glslang rejects our GLSL,
// C0016 when a pair does not link, C0018 for a problem with the scanned file itself.
#include "glslang_check.h"
#include "scan.h"

#include "base/source_file.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace cgc_scan {

bool profileSetNamed(const std::string& name, ProfileSet& out) {
    if (name == "glsl330" || name == "glsl110" || name == "es300") {
        std::string version = name == "es300" ? "300es" : name.substr(4);
        out = {name, "glslv", "glslf", {"version=" + version}, false};
        return true;
    }
    if (name == "spirv") {
        out = {name, "spirvv", "spirvf", {}, true};
        return true;
    }
    return false;
}

namespace {

struct Compiled {
    bool ok = false;
    std::string glsl;
    cgc::Reflection reflection;
};

std::string firstLine(const std::string& s) {
    size_t nl = s.find('\n');
    return nl == std::string::npos ? s : s.substr(0, nl);
}

std::string stageProfile(const Job& j, const ProfileSet& set) {
    return j.stage == cgc::ShaderStage::Vertex ? set.vertexProfile : set.fragmentProfile;
}

Outcome compileOne(const Job& j, const ProfileSet& set, Compiled& compiled) {
    auto start = std::chrono::steady_clock::now();
    Outcome o;
    o.kind = Outcome::Kind::Compile;
    o.folder = j.folder;
    o.file = j.file.generic_string();
    const std::string profile = stageProfile(j, set);
    o.entry = j.entry;
    o.stage = j.stage == cgc::ShaderStage::Vertex ? "vertex" : "fragment";
    o.profile = profile;
    o.origin = originName(j.origin);
    o.name = j.declaredIn + " " + j.entry + " (" + profile + ")";
    if (j.file.filename() != std::filesystem::path(j.declaredIn).filename())
        o.name = j.declaredIn + ": " + j.file.filename().generic_string() + " " + j.entry + " (" +
                 profile + ")";
    cgc::SourceFileRead read = cgc::readSourceFile(j.file.string());
    if (read.status != cgc::SourceFileRead::Status::Ok) {
        o.code = "C9999";
        o.message = "cannot read " + j.file.string() + ": " + read.reason;
        o.log = o.message;
    } else {
        cgc::CompileOptions opts;
        opts.profile = profile;
        opts.entry = j.entry;
        opts.profileOptions = set.profileOptions;
        for (const std::string& m : j.macros) {
            cgc::MacroDefinition d;
            size_t eq = m.find('=');
            d.name = m.substr(0, eq);
            if (eq != std::string::npos) d.value = m.substr(eq + 1);
            opts.macros.push_back(d);
        }
        cgc::CompileResult r;
        try {
            r = cgc::compileSource(read.text, j.file.string(), opts);
        } catch (const std::exception& e) {
            r.success = false;
            r.diagnosticText = std::string("internal error: ") + e.what();
        }
        o.log = r.diagnosticText;
        if (!r.success) {
            for (const cgc::Diagnostic& d : r.diagnostics)
                if (d.severity >= cgc::Severity::Error && !d.code.empty()) {
                    o.code = d.code;
                    o.message = d.message;
                    break;
                }
            if (o.code.empty()) o.code = "C9998";
            if (o.message.empty()) o.message = firstLine(r.diagnosticText);
        } else if (set.spirv) {
            o.ok = true; // validated by the library before it is returned
        } else {
            auto stage = j.stage == cgc::ShaderStage::Vertex ? cgc::test::GlslStage::Vertex
                                                             : cgc::test::GlslStage::Fragment;
            cgc::test::GlslCheckResult check = cgc::test::compileGlsl(stage, r.output);
            o.ok = check.ok;
            if (!check.ok) {
                o.code = "C0015";
                o.message = "glslang rejects the generated GLSL: " + firstLine(check.log);
                o.log += check.log;
            }
        }
        if (o.ok) {
            compiled.ok = true;
            compiled.glsl = std::move(r.output);
            compiled.reflection = std::move(r.reflection);
        }
    }
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return o;
}

Outcome linkOne(const ScanPlan& plan, const LinkPair& l, const ProfileSet& set,
                const std::vector<Compiled>& compiled) {
    const Job& v = plan.jobs[l.vertex];
    const Job& f = plan.jobs[l.fragment];
    Outcome o;
    o.kind = Outcome::Kind::Link;
    o.folder = v.folder;
    o.file = v.file.generic_string();
    std::string where = v.declaredIn;
    if (v.file.filename() != std::filesystem::path(v.declaredIn).filename())
        where += ": " + v.file.filename().generic_string();
    o.name = "link " + where + " " + v.entry + " + " + f.entry + " (" + set.name + ")";
    const Compiled& cv = compiled[l.vertex];
    const Compiled& cf = compiled[l.fragment];
    if (!cv.ok || !cf.ok) {
        o.code = "C0016";
        o.message = "not linked: the " + std::string(!cv.ok ? "vertex" : "fragment") +
                    " program did not compile";
        o.log = o.message;
        return o;
    }
    if (set.spirv) {
        // SPIR-V stages link by location: each fragment input needs a vertex output there.
        for (const auto& in : cf.reflection.inputs) {
            if (in.location < 0) continue;
            bool matched = false;
            for (const auto& out : cv.reflection.outputs)
                matched = matched || (out.location == in.location && out.type == in.type);
            if (!matched) {
                o.code = "C0016";
                o.message = "fragment input " + in.semantic + " (" + in.type +
                            ") has no vertex output at location " + std::to_string(in.location);
                o.log += o.message + "\n";
            }
        }
        o.ok = o.code.empty();
        return o;
    }
    cgc::test::GlslCheckResult link = cgc::test::linkGlsl(cv.glsl, cf.glsl);
    o.ok = link.ok;
    if (!link.ok) {
        o.code = "C0016";
        o.message = "the stages do not link: " + firstLine(link.log);
        o.log = link.log;
    }
    return o;
}

// Runs work(i) for i in [0, n) on `threads` threads; progress(done) on the calling thread.
template <typename Work>
void parallelFor(size_t n, unsigned threads, Work work, const std::function<void(size_t)>& tick) {
    std::atomic<size_t> next{0};
    std::mutex m;
    std::condition_variable cv;
    size_t done = 0;
    std::vector<std::thread> pool;
    threads = std::max(1u, std::min<unsigned>(threads, unsigned(std::max<size_t>(n, 1))));
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&] {
            for (size_t i; (i = next.fetch_add(1)) < n;) {
                work(i);
                std::lock_guard lock(m);
                ++done;
                cv.notify_one();
            }
        });
    for (size_t seen = 0; seen < n;) {
        std::unique_lock lock(m);
        cv.wait(lock, [&] { return done > seen; });
        seen = done;
        lock.unlock();
        tick(seen);
    }
    for (auto& t : pool) t.join();
}

} // namespace

std::vector<Outcome> runScan(const ScanPlan& plan, const ProfileSet& set, unsigned threads,
                             const std::function<void(size_t, size_t)>& progress) {
    const size_t total = plan.jobs.size() + plan.links.size();
    std::vector<Outcome> outcomes(total);
    std::vector<Compiled> compiled(plan.jobs.size());
    parallelFor(
        plan.jobs.size(), threads,
        [&](size_t i) { outcomes[i] = compileOne(plan.jobs[i], set, compiled[i]); },
        [&](size_t done) { progress(done, total); });
    parallelFor(
        plan.links.size(), threads,
        [&](size_t i) {
            outcomes[plan.jobs.size() + i] = linkOne(plan, plan.links[i], set, compiled);
        },
        [&](size_t done) { progress(plan.jobs.size() + done, total); });
    for (const ScanProblem& p : plan.problems) {
        Outcome o;
        o.kind = Outcome::Kind::Scan;
        o.folder = p.folder;
        o.file = p.file;
        o.name = p.file;
        o.code = p.code;
        o.message = p.message;
        o.log = p.message;
        outcomes.push_back(o);
    }
    return outcomes;
}

} // namespace cgc_scan
