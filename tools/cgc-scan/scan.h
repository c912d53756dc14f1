// cgc-scan's data: the compiles it found (discover.cpp), what became of them (run_jobs.cpp),
// and the reports (report.cpp). Design note in main.cpp.
#pragma once

#include "cgc/compiler.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace cgc_scan {

// Where a job was found.
enum class Origin { CgFX, Ogre, Preset, Heuristic };
const char* originName(Origin o);

// One entry to translate.
struct Job {
    std::filesystem::path file; // the Cg source
    std::string folder; // the reporting folder: the declaring file's, relative to the scanned root
    std::string declaredIn; // the file that named the job (the .cgfx, .material, .cgp, .cg), shown
    std::string entry;
    cgc::ShaderStage stage = cgc::ShaderStage::Vertex;
    std::vector<std::string> macros; // NAME or NAME=VALUE
    Origin origin = Origin::Heuristic;
};

// A vertex job and a fragment job that run together (a CgFX pass, an OGRE pass, a preset's
// shader, a .cg file with one entry of each stage): their outputs must link.
struct LinkPair {
    size_t vertex = 0, fragment = 0; // indices into ScanPlan::jobs
};

// A problem with a scanned file itself (a malformed script, a missing referenced source).
struct ScanProblem {
    std::string folder, file, code, message;
};

struct ScanPlan {
    std::vector<Job> jobs;
    std::vector<LinkPair> links;
    std::vector<ScanProblem> problems;
};

// Walks `roots` (folders, or single files) and collects every job in a stable order.
ScanPlan discoverJobs(const std::vector<std::filesystem::path>& roots);

// Heuristic entry finder (entry_heuristic.cpp): functions of `source` whose outputs carry a
// POSITION (vertex) or COLOR / DEPTH (fragment) semantic.
struct FoundEntry {
    std::string name;
    cgc::ShaderStage stage;
};
std::vector<FoundEntry> findEntriesBySemantics(const std::string& source);

// The target a scan compiles for.
struct ProfileSet {
    std::string name; // glsl330, glsl110, es300, spirv
    std::string vertexProfile, fragmentProfile;
    std::vector<std::string> profileOptions; // version=330 ...
    bool spirv = false;
};
bool profileSetNamed(const std::string& name, ProfileSet& out);

// What became of one compile or link.
struct Outcome {
    enum class Kind { Compile, Link, Scan };
    Kind kind = Kind::Compile;
    std::string folder, name; // name: "file.cg main_f (glslf)" or "link file.cg main_v + main_f"
    std::string file;
    std::string entry, stage, profile, origin; // compiles only
    bool ok = false;
    std::string code;    // first error code (cgc's, or C0015/C0016/C0018); empty when ok
    std::string message; // first error line
    std::string log;     // every message
    double seconds = 0;
};

// Compiles, validates and links every job on `threads` threads; `progress(done, total)` is
// called from the calling thread as work finishes.
std::vector<Outcome> runScan(const ScanPlan& plan, const ProfileSet& set, unsigned threads,
                             const std::function<void(size_t, size_t)>& progress);

// Reports (report.cpp).
void printSummaryTables(std::ostream& os, const std::vector<Outcome>& outcomes);
std::string junitXml(const std::vector<Outcome>& outcomes, const ProfileSet& set);
std::string jsonReport(const std::vector<Outcome>& outcomes, const ProfileSet& set);

} // namespace cgc_scan
