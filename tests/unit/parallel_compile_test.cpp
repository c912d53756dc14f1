// The library's compile path on many threads at once (cgc -batch, cgc-scan): every corpus entry
// compiled concurrently must give byte for byte what it gives alone. A shared mutable cache or
// table built on first use without synchronisation shows up here as a differing output or
// diagnostic (or, in the sanitizer build, as a race report).
#include "corpus.h"
#include "test_files.h"

#include "cgc/compiler.h"

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

struct Job {
    std::string file, source, entry, profile;
};

struct Outcome {
    bool success = false;
    std::string output, diagnostics;
    std::vector<uint32_t> spirv;
    bool operator==(const Outcome&) const = default;
};

Outcome compileJob(const Job& j) {
    cgc::CompileOptions o;
    o.profile = j.profile;
    o.entry = j.entry;
    o.reflectionHeader = true;
    cgc::CompileResult r = cgc::compileSource(j.source, j.file, o);
    return {r.success, r.output, r.diagnosticText, r.spirv};
}

// Every vertex / fragment entry of the book and real-world corpora, for GLSL and SPIR-V.
std::vector<Job> corpusJobs() {
    std::vector<Job> jobs;
    for (const char* folder : {"book", "realworld"}) {
        fs::path dir = cgc::test::sourceDir() / "tests/cg_corpus" / folder;
        for (const auto& e : fs::directory_iterator(dir)) {
            if (e.path().extension() != ".cg") continue;
            fs::path manifest = e.path();
            manifest.replace_extension(".manifest");
            cgc::test::CorpusHeader h =
                cgc::test::readCorpusHeader(fs::exists(manifest) ? manifest : e.path());
            std::string source = cgc::test::readFile(e.path());
            for (const char* suffix : {"", "spirv"}) {
                std::string v = *suffix ? "spirvv" : "glslv", f = *suffix ? "spirvf" : "glslf";
                for (auto& entry : h.vertexEntries)
                    jobs.push_back({e.path().string(), source, entry, v});
                for (auto& entry : h.fragmentEntries)
                    jobs.push_back({e.path().string(), source, entry, f});
            }
        }
    }
    return jobs;
}

TEST(ParallelCompile, ManyThreadsGiveTheSerialResults) {
    std::vector<Job> jobs = corpusJobs();
    ASSERT_GE(jobs.size(), 100u);
    std::vector<Outcome> serial;
    for (const Job& j : jobs) serial.push_back(compileJob(j));

    // Each job several times, interleaved across threads, so the same program and different
    // programs are compiled at the same moment.
    constexpr int kRounds = 3;
    constexpr unsigned kThreads = 8;
    const size_t total = jobs.size() * kRounds;
    std::vector<Outcome> parallel(total);
    std::atomic<size_t> next{0};
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < kThreads; ++t)
        pool.emplace_back([&] {
            for (size_t i; (i = next.fetch_add(1)) < total;)
                parallel[i] = compileJob(jobs[i % jobs.size()]);
        });
    for (auto& t : pool) t.join();

    int successes = 0;
    for (size_t i = 0; i < total; ++i) {
        const Job& j = jobs[i % jobs.size()];
        const Outcome& want = serial[i % jobs.size()];
        successes += want.success;
        EXPECT_TRUE(parallel[i] == want)
            << j.file << " " << j.profile << " " << j.entry << " differs when compiled in parallel";
    }
    EXPECT_GT(successes, int(total) / 2); // the corpus mostly compiles: outputs were compared
}

} // namespace
