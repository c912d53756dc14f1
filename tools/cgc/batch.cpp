// cgc -batch JOBS [-j N]: every compile of a build in one process.
//
// Design note
// -----------
// Why: a build that runs cgc once per shader pays a process start (exec, dynamic loading,
// static initialisers) per shader, which costs more than compiling a small shader
// (docs/performance.md, "Process start"). One process that reads the whole list and compiles
// it on N threads pays that once.
//   * A JOBS line is the arguments of one cgc command, parsed by the same parseArgs as the
//     command line (options.h), so a line means what the same words mean to cgc. Words split
//     at blanks; '...' and "..." quote, a backslash escapes the next character; a word that
//     starts with '#' starts a comment. Relative paths (the input, -o, -l, -reflect, -I) are
//     relative to the JOBS file's folder, so a jobs file works from any current directory.
//   * Jobs run on N threads (default: the hardware's), the printing one among them, each job
//     independent: the library keeps no mutable global state (every cache lives in the
//     compile's own objects; the only shared tables are function-local `static const` built
//     once, which C++ makes thread-safe). tests/unit/parallel_compile_test.cpp compiles the corpus
//     on many threads against the serial result.
//   * Each job's messages are buffered and printed as one group, in the JOBS file's order
//     (not completion order), so the output is the same for every N. A job's program text
//     without -o goes to stdout, also in order. Groups are headed by the job's line; a job
//     that succeeds silently prints nothing. Then one summary line on stderr:
//     `N jobs: P succeeded, F failed`. Exit status 1 if any job failed.
//   * A job's compile is the command line's own (compile_job.h: read, compile, -reflect, -o,
//     -MD, several inputs, -fdiagnostics-format), its messages into a buffer; -l as cgc's.
// Errors: C0010 the JOBS file cannot be read, C0011 bad batch command line, C0012 a line
// with an unterminated quote, C0013 a line that does not compile files (help, version,
// stdin). A line's own option errors keep their C0004 / C0001, located at the line.
#include "batch.h"

#include "base/output_file.h"
#include "base/source_file.h"
#include "cgc/compiler.h"
#include "cgc/reflection_output.h"
#include "compile_job.h"
#include "diagnostic_output.h"
#include "options.h"
#include "standard_streams.h"
#include "text_out.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace cgc_cli {

namespace {

namespace fs = std::filesystem;

struct JobLine {
    int lineNumber = 0;
    std::vector<std::string> words;
};

struct JobResult {
    bool ok = false;
    std::string messages; // the listing: diagnostics and driver messages
    std::string program;  // text for stdout (jobs without -o)
};

// Splits one line into words; nullopt on an unterminated quote.
std::optional<std::vector<std::string>> splitWords(std::string_view line) {
    std::vector<std::string> words;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        if (i >= line.size() || line[i] == '#') break;
        std::string word;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') {
            char c = line[i++];
            if (c == '\\' && i < line.size()) {
                word += line[i++];
            } else if (c == '\'' || c == '"') {
                size_t close = line.find(c, i);
                if (close == std::string_view::npos) return std::nullopt;
                word += line.substr(i, close - i);
                i = close + 1;
            } else {
                word += c;
            }
        }
        words.push_back(std::move(word));
    }
    return words;
}

std::string relativeTo(const fs::path& folder, const std::string& path) {
    if (path.empty() || path == "-" || fs::path(path).is_absolute()) return path;
    return (folder / path).lexically_normal().string();
}

// One job: every input of the line compiled as the command line compiles it (compile_job.h),
// its messages and program text kept in `result` for printing in order.
void compileJob(const Options& o, JobResult& result) {
    std::string messages;
    TextOut out(messages);
    int status = 0;
    {
        DiagnosticSink sink(out, o.compile.diagnosticFormat);
        for (auto& w : o.warnings) sink.driverMessage("warning", "", w, "cgc: warning: " + w);
        for (size_t i = 0; i < o.inputs.size(); ++i)
            status |= compileOne(o, i, sink, &result.program);
        sink.finish();
    }
    result.messages = std::move(messages);
    result.ok = status == 0;
}

// Parses, checks and runs one line of the JOBS file.
JobResult runJobLine(const JobLine& job, const std::string& jobsName, const fs::path& folder) {
    JobResult result;
    const std::string where = jobsName + "(" + std::to_string(job.lineNumber) + ") : ";
    std::vector<char*> argv{const_cast<char*>("cgc")};
    for (const std::string& w : job.words) argv.push_back(const_cast<char*>(w.c_str()));
    Options o;
    if (auto err = parseArgs(int(argv.size()), argv.data(), o)) {
        result.messages = where + "error " + err->code + ": " + err->message + '\n';
        return result;
    }
    if (o.action != Action::Compile ||
        std::find(o.inputs.begin(), o.inputs.end(), "-") != o.inputs.end()) {
        result.messages = where + "error C0013: a batch job compiles files (no -h, -help, "
                                  "--version, -profiles, or stdin)\n";
        return result;
    }
    for (std::string& input : o.inputs) input = relativeTo(folder, input);
    for (std::string* path : {&o.outputFile, &o.reflectFile, &o.depfilePath})
        *path = relativeTo(folder, *path);
    for (PerFileOption* list : {&o.outputs, &o.reflects, &o.depfiles})
        for (std::string& path : list->values) path = relativeTo(folder, path);
    for (std::string& dir : o.compile.includeDirs) dir = relativeTo(folder, dir);
    if (o.listingFile.empty()) {
        compileJob(o, result);
        return result;
    }
    // -l: the messages go to the job's listing file (created even when empty).
    o.listingFile = relativeTo(folder, o.listingFile);
    compileJob(o, result);
    TextOut listing(TextOut::NewFile{o.listingFile});
    listing << result.messages;
    result.messages.clear();
    if (!listing.close()) {
        result.ok = false;
        result.messages = "cgc: error C0005: cannot write listing file \"" + o.listingFile + "\"\n";
    }
    return result;
}

struct BatchCommand {
    std::string jobsFile;
    unsigned threads = 0; // 0: the hardware's
};

std::optional<std::string> parseBatchCommand(int argc, char** argv, BatchCommand& c) {
    for (int i = 2; i < argc; ++i) {
        std::string_view arg = argv[i];
        std::string_view count;
        if (arg == "-j") {
            if (i + 1 >= argc) return "option \"-j\" requires a thread count";
            count = argv[++i];
        } else if (arg.starts_with("-j")) {
            count = arg.substr(2);
        } else if (c.jobsFile.empty() && !arg.starts_with("-")) {
            c.jobsFile = arg;
            continue;
        } else {
            return "unexpected argument \"" + std::string(arg) +
                   "\" (usage: cgc -batch JOBS [-j N])";
        }
        unsigned n = 0;
        for (char ch : count) {
            if (ch < '0' || ch > '9' || n > 10000)
                return "bad thread count \"" + std::string(count) + "\"";
            n = n * 10 + unsigned(ch - '0');
        }
        if (count.empty() || n == 0) return "bad thread count \"" + std::string(count) + "\"";
        c.threads = n;
    }
    if (c.jobsFile.empty()) return "no jobs file (usage: cgc -batch JOBS [-j N])";
    return std::nullopt;
}

} // namespace

bool isBatchCommand(int argc, char** argv) {
    return argc >= 2 && std::string_view(argv[1]) == "-batch";
}

int runBatch(int argc, char** argv) {
    BatchCommand command;
    if (auto err = parseBatchCommand(argc, argv, command)) {
        standardError() << "cgc: error C0011: " << *err << '\n';
        return 1;
    }
    cgc::SourceFileRead read = cgc::readSourceFile(command.jobsFile);
    if (read.status != cgc::SourceFileRead::Status::Ok) {
        standardError() << "cgc: error C0010: cannot read jobs file \"" << command.jobsFile
                        << "\": " << (read.reason.empty() ? "no such file" : read.reason) << '\n';
        return 1;
    }
    std::vector<JobLine> jobs;
    std::vector<std::string> lineErrors; // by job index: a line that did not split
    {
        size_t start = 0;
        int lineNumber = 0;
        const std::string& text = read.text;
        while (start < text.size()) {
            size_t end = text.find('\n', start);
            if (end == std::string::npos) end = text.size();
            ++lineNumber;
            std::string_view line(text.data() + start, end - start);
            start = end + 1;
            std::optional<std::vector<std::string>> words = splitWords(line);
            if (words && words->empty()) continue;
            jobs.push_back({lineNumber, words ? std::move(*words) : std::vector<std::string>{}});
            lineErrors.resize(jobs.size());
            if (!words)
                lineErrors.back() = command.jobsFile + "(" + std::to_string(lineNumber) +
                                    ") : error C0012: unterminated quote\n";
        }
    }
    const fs::path folder = fs::path(command.jobsFile).parent_path();

    std::vector<JobResult> results(jobs.size());
    auto runJob = [&](size_t i) {
        if (!lineErrors[i].empty())
            results[i].messages = lineErrors[i];
        else
            results[i] = runJobLine(jobs[i], command.jobsFile, folder);
    };
    // N threads compile, this one among them: it prints the next job's result as soon as it
    // is done and otherwise takes a job itself, so no thread sits waiting while jobs are
    // left, and it sleeps only when every job is taken and the one it must print next is not
    // done. A worker wakes it only for that job (waking it per job cost more than a book
    // shader's compile). seq_cst on `done` and `awaited` closes the race between the two
    // checks.
    std::unique_ptr<std::atomic<bool>[]> done(new std::atomic<bool>[jobs.size()]());
    constexpr size_t kNone = size_t(-1);
    std::atomic<size_t> awaited{kNone};
    std::mutex mutex;
    std::condition_variable finished;
    std::atomic<size_t> next{0};
    // Takes the next job not taken yet and runs it; false when none is left.
    auto runNext = [&] {
        size_t i = next.fetch_add(1);
        if (i >= jobs.size()) return false;
        runJob(i);
        done[i].store(true);
        if (awaited.load() == i) {
            std::lock_guard lock(mutex);
            finished.notify_one();
        }
        return true;
    };
    auto worker = [&] {
        while (runNext()) {
        }
    };
    unsigned threads = command.threads ? command.threads : std::thread::hardware_concurrency();
    threads = std::max(1u, std::min<unsigned>(threads, unsigned(jobs.size())));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);

    // Print in the JOBS file's order as results arrive.
    size_t succeeded = 0;
    for (size_t i = 0; i < jobs.size(); ++i) {
        while (!done[i].load()) {
            if (runNext()) continue;
            std::unique_lock lock(mutex);
            awaited.store(i);
            finished.wait(lock, [&] { return done[i].load(); });
            awaited.store(kNone);
        }
        JobResult& r = results[i];
        succeeded += r.ok;
        if (!r.program.empty()) {
            standardOutput() << r.program;
            standardOutput().flush();
        }
        if (!r.ok || !r.messages.empty()) {
            std::string heading =
                "--- " + command.jobsFile + "(" + std::to_string(jobs[i].lineNumber) + "):";
            for (const std::string& w : jobs[i].words) heading += " " + w;
            heading += r.ok ? "\n" : " [failed]\n";
            standardError() << heading << r.messages;
            standardError().flush();
        }
        r = JobResult{}; // free the buffers early
    }
    for (std::thread& t : pool) t.join();
    const size_t failed = jobs.size() - succeeded;
    standardError() << jobs.size() << " jobs: " << succeeded << " succeeded, " << failed
                    << " failed\n";
    if (!standardOutput().flush()) {
        standardError() << "cgc: error C0005: cannot write to standard output\n";
        return 1;
    }
    return failed ? 1 : 0;
}

} // namespace cgc_cli
