// cgc-scan DIR... [-j N] [--junit FILE] [--json FILE] [-profile-set glsl330|glsl110|es300|spirv]
//
// Design note
// -----------
// Why: moving a project from NVIDIA's cgc to this one starts with "which of my shaders
// translate?", and a project rarely has a list of its compiles. cgc-scan finds them from what
// the project already declares (discover.cpp: CgFX passes, OGRE scripts, RetroArch presets,
// else entry functions found by their output semantics), translates each in-process on N
// threads, checks the output as a driver would (glslang for GLSL, SPIRV-Tools for SPIR-V) and
// links each vertex/fragment pair (run_jobs.cpp). It ends with a table per folder and per
// error code and can write JUnit XML and JSON (report.cpp) for CI (docs/ci.md).
//   * Progress: a bar on stderr when it is a terminal; otherwise nothing until the end, so CI
//     logs hold one plain `FAIL ...` line per failure (in a stable order) and the tables.
//   * Exit status: 0 when every check passed, 1 when any failed, 2 for a usage error (C0014)
//     or a report that cannot be written (C0017).
#include "scan.h"

#include "base/output_file.h"

#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include <unistd.h>

namespace {

using namespace cgc_scan;

constexpr const char* kUsage = "usage: cgc-scan DIR... [-j N] [--junit FILE] [--json FILE] "
                               "[-profile-set glsl330|glsl110|es300|spirv]\n";

struct Arguments {
    std::vector<std::filesystem::path> roots;
    unsigned threads = 0;
    std::string junitFile, jsonFile;
    std::string profileSet = "glsl330";
};

int usageError(const std::string& message) {
    std::cerr << "cgc-scan: error C0014: " << message << '\n' << kUsage;
    return 2;
}

void drawProgress(size_t done, size_t total) {
    constexpr int kWidth = 40;
    int filled = total ? int(done * kWidth / total) : kWidth;
    std::string bar(size_t(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r[%s] %zu/%zu", bar.c_str(), done, total);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
}

} // namespace

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    Arguments a;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        auto value = [&](std::string& out) {
            if (i + 1 >= argc) return false;
            out = argv[++i];
            return true;
        };
        std::string v;
        if (arg == "-h" || arg == "--help") {
            std::cout << kUsage;
            return 0;
        } else if (arg == "-j" || (arg.starts_with("-j") && arg.size() > 2)) {
            if (arg == "-j" && !value(v)) return usageError("-j needs a thread count");
            if (arg != "-j") v = arg.substr(2);
            char* end = nullptr;
            long n = std::strtol(v.c_str(), &end, 10);
            if (v.empty() || *end || n < 1 || n > 1024)
                return usageError("bad thread count \"" + v + "\"");
            a.threads = unsigned(n);
        } else if (arg == "--junit") {
            if (!value(a.junitFile)) return usageError("--junit needs a file name");
        } else if (arg == "--json") {
            if (!value(a.jsonFile)) return usageError("--json needs a file name");
        } else if (arg == "-profile-set" || arg == "--profile-set") {
            if (!value(a.profileSet)) return usageError(arg + " needs a name");
        } else if (arg.starts_with("-") && arg != "-") {
            return usageError("unknown option \"" + arg + "\"");
        } else {
            if (!std::filesystem::exists(arg)) return usageError("no such folder \"" + arg + "\"");
            a.roots.emplace_back(arg);
        }
    }
    if (a.roots.empty()) return usageError("no folder to scan");
    ProfileSet set;
    if (!profileSetNamed(a.profileSet, set))
        return usageError("unknown profile set \"" + a.profileSet + "\"");
    const unsigned threads =
        a.threads ? a.threads : std::max(1u, std::thread::hardware_concurrency());

    ScanPlan plan = discoverJobs(a.roots);
    const bool terminal = ::isatty(STDERR_FILENO) == 1;
    std::vector<Outcome> outcomes = runScan(plan, set, threads, [&](size_t done, size_t total) {
        if (terminal) drawProgress(done, total);
    });

    size_t failed = 0;
    for (const Outcome& o : outcomes) {
        if (o.ok) continue;
        ++failed;
        std::cout << "FAIL " << o.name << ": " << o.code << ": " << o.message << '\n';
    }
    std::cout << "cgc-scan (" << set.name << "): " << plan.jobs.size() << " compiles, "
              << plan.links.size() << " links, " << plan.problems.size() << " script problems; "
              << outcomes.size() - failed << " of " << outcomes.size() << " checks passed\n";
    printSummaryTables(std::cout, outcomes);
    std::cout.flush();

    int status = failed ? 1 : 0;
    auto write = [&](const std::string& file, const std::string& text) {
        if (file.empty()) return;
        if (auto err = cgc::writeOutputFile(file, text)) {
            std::cerr << "cgc-scan: error C0017: " << *err << '\n';
            status = 2;
        }
    };
    write(a.junitFile, junitXml(outcomes, set));
    write(a.jsonFile, jsonReport(outcomes, set));
    return status;
}
