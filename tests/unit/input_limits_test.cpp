// Inputs and includes (issue 12): size caps and non-regular files (C0116, C0117), unreadable
// includes (C9999 with the reason), includes above / (C0119), the case-insensitive include
// fallback (C0118), the UTF-8 byte order mark, bounds on directive lines and macro bodies
// (C0109), linear time in macro parameters, and peak memory of the streaming lexer measured
// in a child process.
#include "base/source_file.h"
#include "cgc/compiler.h"
#include "frontend/lexer.h"
#include "frontend/preprocessor.h"
#include "sanitizer_build.h"

#include "temp_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

using namespace cgc;
namespace fs = std::filesystem;

namespace {

using cgc::test::TempDir;

// Preprocesses a file from the disk (the default loader: real folders, real errors).
struct DiskPP {
    SourceManager sm;
    DiagnosticEngine diags;
    PreprocessorOptions opts;
    PreprocessResult result;

    DiskPP& run(const std::string& path) {
        std::optional<uint32_t> id = sm.loadFile(path);
        EXPECT_TRUE(id) << path;
        if (id) result = preprocess(sm, *id, opts, diags);
        return *this;
    }
    DiskPP& runText(const std::string& name, const std::string& text) {
        result = preprocess(sm, sm.addFile(name, text), opts, diags);
        return *this;
    }
    std::string text() const {
        std::string s;
        for (const Token& t : result.tokens) {
            if (t.kind == TokenKind::EndOfFile) break;
            if (!s.empty()) s += ' ';
            s += t.text;
        }
        return s;
    }
    const Diagnostic* find(const std::string& code) const {
        for (const Diagnostic& d : diags.all())
            if (d.code == code) return &d;
        return nullptr;
    }
    std::string all() const { return formatDiagnostics(diags.all(), sm, false); }
};

// ---------------------------------------------------------------- files that are not text

TEST(InputLimits, IncludeOfADirectoryIsAnError) {
    TempDir dir;
    fs::create_directories(dir.path / "shaders");
    std::string main = dir.write("main.cg", "#include \"shaders\"\nfloat x;\n");
    DiskPP p;
    p.run(main);
    const Diagnostic* d = p.find("C0117");
    ASSERT_NE(d, nullptr) << p.all();
    EXPECT_EQ(d->loc.line, 1u);
    EXPECT_NE(d->message.find("is a directory"), std::string::npos) << d->message;
    EXPECT_TRUE(p.diags.hasErrors());
}

TEST(InputLimits, IncludeOfADeviceIsRefusedWithoutReadingIt) {
    DiskPP p;
    auto start = std::chrono::steady_clock::now();
    p.runText("main.cg", "#include \"/dev/zero\"\nfloat x;\n");
    const Diagnostic* d = p.find("C0117");
    ASSERT_NE(d, nullptr) << p.all();
    EXPECT_NE(d->message.find("character device"), std::string::npos) << d->message;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(InputLimits, IncludeOfAFifoIsRefusedWithoutBlocking) {
    TempDir dir;
    std::string fifo = dir / "pipe.cgh";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    DiskPP p;
    p.runText(dir / "main.cg", "#include \"pipe.cgh\"\n");
    const Diagnostic* d = p.find("C0117");
    ASSERT_NE(d, nullptr) << p.all();
    EXPECT_NE(d->message.find("FIFO"), std::string::npos) << d->message;
}

TEST(InputLimits, UnreadableIncludeIsAnErrorWithTheReason) {
    // /proc/self/mem is a regular file whose first page cannot be read (EIO), even for
    // root; before, such a file was silently empty.
    DiskPP p;
    p.runText("main.cg", "#include \"/proc/self/mem\"\nfloat x;\n");
    const Diagnostic* d = p.find("C9999");
    ASSERT_NE(d, nullptr) << p.all();
    EXPECT_NE(d->message.find("cannot read include file"), std::string::npos) << d->message;
    EXPECT_TRUE(p.diags.hasErrors());
}

TEST(InputLimits, IncludeOverTheFileSizeLimitIsC0116) {
    SourceManager sm([](const std::string& path) -> std::optional<std::string> {
        if (path == "big.cgh") return std::string(5000, ' ');
        return std::nullopt;
    });
    DiagnosticEngine diags;
    PreprocessorOptions opts;
    opts.maxFileBytes = 4096;
    preprocess(sm, sm.addFile("main.cg", "#include \"big.cgh\"\nfloat x;\n"), opts, diags);
    ASSERT_EQ(diags.all().size(), 1u) << formatDiagnostics(diags.all(), sm, false);
    EXPECT_EQ(diags.all()[0].code, "C0116");
    EXPECT_EQ(diags.all()[0].loc.line, 1u);
    EXPECT_NE(diags.all()[0].message.find("4096 bytes"), std::string::npos);
}

TEST(InputLimits, MainFileOverTheLimitIsC0116WithoutLocation) {
    SourceManager sm;
    DiagnosticEngine diags;
    PreprocessorOptions opts;
    opts.maxFileBytes = 100;
    PreprocessResult r = preprocess(sm, sm.addFile("main.cg", std::string(101, ';')), opts, diags);
    ASSERT_EQ(diags.all().size(), 1u);
    EXPECT_EQ(diags.all()[0].code, "C0116");
    EXPECT_FALSE(diags.all()[0].loc.valid());
    ASSERT_EQ(r.tokens.size(), 1u); // just the end of file
}

TEST(InputLimits, TotalSourceBytesAreBounded) {
    SourceManager sm([](const std::string& path) -> std::optional<std::string> {
        return std::string(700, ' ') + "float " + path.substr(0, 1) + ";\n";
    });
    DiagnosticEngine diags;
    PreprocessorOptions opts;
    opts.maxTotalSourceBytes = 2000;
    std::string main;
    for (char c = 'a'; c <= 'e'; ++c) main += std::string("#include \"") + c + ".cgh\"\n";
    preprocess(sm, sm.addFile("main.cg", main), opts, diags);
    ASSERT_FALSE(diags.all().empty());
    EXPECT_EQ(diags.all()[0].code, "C0116");
    EXPECT_EQ(diags.all()[0].loc.line, 3u); // main, a, b fit; c brings the total past 2000
}

TEST(InputLimits, ReaderRefusesLargeFilesBeforeReadingThem) {
    TempDir dir;
    std::string big = dir / "big.cg";
    { std::ofstream(big) << "float x;\n"; }
    fs::resize_file(big, kMaxSourceFileBytes + 1); // sparse: costs no disk or memory
    SourceFileRead r = readSourceFile(big);
    EXPECT_EQ(r.status, SourceFileRead::Status::TooLarge);
    EXPECT_NE(r.reason.find("64 MiB"), std::string::npos) << r.reason;
    EXPECT_TRUE(r.text.empty());
    fs::resize_file(big, kMaxSourceFileBytes);
    EXPECT_EQ(readSourceFile(big).status, SourceFileRead::Status::Ok);
}

TEST(InputLimits, CompileFileSaysWhyAFileCannotBeUsed) {
    TempDir dir;
    fs::create_directories(dir.path / "d.cg");
    CompileResult r = compileFile(dir / "d.cg", {});
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].code, "C0117");
    EXPECT_NE(r.diagnosticText.find("is a directory"), std::string::npos) << r.diagnosticText;
    std::string big = dir / "big.cg";
    { std::ofstream(big) << "float x;\n"; }
    fs::resize_file(big, size_t{100} << 20);
    r = compileFile(big, {});
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].code, "C0116");
    EXPECT_FALSE(r.success);
}

// ---------------------------------------------------------------- include search

TEST(InputLimits, IncludeAboveTheRootIsC0119WithAHint) {
    TempDir dir;
    std::string ups;
    for (int i = 0; i < 40; ++i) ups += "../";
    DiskPP p;
    p.runText(dir / "main.cg", "float a;\n#include \"" + ups + "etc/passwd\"\n");
    const Diagnostic* d = p.find("C0119");
    ASSERT_NE(d, nullptr) << p.all();
    EXPECT_EQ(d->loc.line, 2u);
    EXPECT_NE(d->message.find("goes up 40 times"), std::string::npos) << d->message;
    EXPECT_NE(d->message.find("folders below /"), std::string::npos) << d->message;
    EXPECT_EQ(p.text(), "float a ;"); // nothing of /etc/passwd
}

TEST(InputLimits, ParentFolderIncludesStillWork) {
    TempDir dir;
    dir.write("common.cgh", "float shared;\n");
    std::string main = dir.write("sub/deeper/main.cg", "#include \"../../common.cgh\"\n");
    DiskPP p;
    p.run(main);
    EXPECT_TRUE(p.diags.all().empty()) << p.all();
    EXPECT_EQ(p.text(), "float shared ;");
}

TEST(InputLimits, CaseInsensitiveIncludeFallbackWarnsAndNamesTheFile) {
    TempDir dir;
    dir.write("include/common.cgh", "float fromCommon;\n");
    std::string main = dir.write("main.cg", "#include \"Include/Common.CGH\"\n");
    DiskPP p;
    p.run(main);
    const Diagnostic* d = p.find("C0118");
    ASSERT_NE(d, nullptr) << p.all();
    EXPECT_EQ(d->severity, Severity::Warning);
    EXPECT_NE(d->message.find(dir / "include/common.cgh"), std::string::npos) << d->message;
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "float fromCommon ;");
}

TEST(InputLimits, CaseInsensitiveFallbackTakesBackslashesAndIDirectories) {
    TempDir dir;
    dir.write("lib/Sub/Light.cgh", "float light;\n");
    DiskPP p;
    p.opts.includeDirs.push_back(dir / "lib");
    p.runText(dir / "main.cg", "#include <sub\\light.cgh>\n");
    EXPECT_NE(p.find("C0118"), nullptr) << p.all();
    EXPECT_EQ(p.text(), "float light ;");
}

TEST(InputLimits, ExactNamesWinAndAmbiguousCaseIsNotGuessed) {
    TempDir dir;
    dir.write("a.cgh", "float lower;\n");
    dir.write("A.cgh", "float upper;\n");
    DiskPP exact;
    exact.runText(dir / "main.cg", "#include \"A.cgh\"\n");
    EXPECT_TRUE(exact.diags.all().empty()) << exact.all();
    EXPECT_EQ(exact.text(), "float upper ;");
    DiskPP ambiguous;
    ambiguous.runText(dir / "main.cg", "#include \"a.CGH\"\n");
    EXPECT_NE(ambiguous.find("C9999"), nullptr) << ambiguous.all();
    EXPECT_EQ(ambiguous.find("C0118"), nullptr);
}

// ---------------------------------------------------------------- byte order mark

TEST(InputLimits, Utf8ByteOrderMarkIsIgnoredInMainAndIncludedFiles) {
    SourceManager sm([](const std::string& path) -> std::optional<std::string> {
        if (path == "inc.cgh") return std::string("\xEF\xBB\xBF") + "float2 g;\n";
        return std::nullopt;
    });
    DiagnosticEngine diags;
    PreprocessResult r = preprocess(
        sm, sm.addFile("main.cg", "\xEF\xBB\xBF#include \"inc.cgh\"\nfloat f;\n"), {}, diags);
    EXPECT_TRUE(diags.all().empty()) << formatDiagnostics(diags.all(), sm, false);
    ASSERT_EQ(r.tokens.size(), 7u);
    EXPECT_EQ(r.tokens[0].text, "float2");
    EXPECT_EQ(r.tokens[0].loc.column, 1u);
    EXPECT_EQ(r.tokens[3].text, "float");
    for (const Token& t : r.tokens) EXPECT_NE(t.kind, TokenKind::Unknown) << t.text;
}

TEST(InputLimits, ByteOrderMarkFileCompiles) {
    CompileOptions o;
    o.profile = "glslf";
    o.entry = "main_f";
    CompileResult r = compileSource("\xEF\xBB\xBF"
                                    "float4 main_f() : COLOR { return 1; }\n",
                                    "bom.cg", o);
    EXPECT_TRUE(r.success) << r.diagnosticText;
}

TEST(InputLimits, ByteOrderMarkOnlyCountsAtTheStart) {
    SourceManager sm;
    DiagnosticEngine diags;
    std::vector<Token> t = lexFile(sm, sm.addFile("x.cg", "a \xEF\xBB\xBF b"), diags);
    ASSERT_EQ(t.size(), 4u); // a, the mark as one stray character, b, end of file
    EXPECT_EQ(t[1].kind, TokenKind::Unknown);
}

// ---------------------------------------------------------------- bounded directives

TEST(InputLimits, OverlongDirectiveLineIsC0109) {
    SourceManager sm;
    DiagnosticEngine diags;
    PreprocessorOptions opts;
    opts.maxOutputTokens = 1000;
    std::string body;
    for (int i = 0; i < 1500; ++i) body += " x";
    preprocess(sm, sm.addFile("main.cg", "#define M" + body + "\nM\n"), opts, diags);
    ASSERT_FALSE(diags.all().empty());
    EXPECT_EQ(diags.all()[0].code, "C0109");
    EXPECT_NE(diags.all()[0].message.find("directive longer than 1000 tokens"), std::string::npos);
}

TEST(InputLimits, MacroBodiesTogetherAreBounded) {
    SourceManager sm;
    DiagnosticEngine diags;
    PreprocessorOptions opts;
    opts.maxOutputTokens = 1000;
    std::string text, body;
    for (int i = 0; i < 300; ++i) body += " x";
    for (int m = 0; m < 5; ++m) text += "#define M" + std::to_string(m) + body + "\n";
    preprocess(sm, sm.addFile("main.cg", text), opts, diags);
    ASSERT_FALSE(diags.all().empty());
    EXPECT_EQ(diags.all()[0].code, "C0109");
    EXPECT_EQ(diags.all()[0].loc.line, 4u); // 3 x 300 + 1 (__CGC__) fit, the fourth does not
    // Redefining and undefining give the tokens back.
    DiagnosticEngine again;
    std::string cycle;
    for (int m = 0; m < 10; ++m) cycle += "#define M" + body + "\n#undef M\n";
    preprocess(sm, sm.addFile("cycle.cg", cycle), opts, again);
    EXPECT_TRUE(again.all().empty()) << formatDiagnostics(again.all(), sm, false);
}

// ---------------------------------------------------------------- time and memory

TEST(InputLimits, MacroParametersAreLinear) {
    constexpr int kParams = 100000;
    std::string text = "#define M(";
    std::string call = "M(";
    for (int i = 0; i < kParams; ++i) {
        text += (i ? ",p" : "p") + std::to_string(i);
        call += i ? ",1" : "1";
    }
    text += ") p0 + p99999\n" + call + ")\n";
    SourceManager sm;
    DiagnosticEngine diags;
    auto start = std::chrono::steady_clock::now();
    PreprocessResult r = preprocess(sm, sm.addFile("main.cg", text), {}, diags);
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(diags.all().empty());
    ASSERT_EQ(r.tokens.size(), 4u);
    EXPECT_EQ(r.tokens[0].text, "1");
    EXPECT_LT(seconds, cgc::test::timeBound(3.0))
        << "quadratic in the number of parameters? (13 s before)";
    // A duplicate among many is still found.
    DiagnosticEngine dup;
    preprocess(sm, sm.addFile("dup.cg", "#define D(" + text.substr(10, 5000) + ",p7) x\n"), {},
               dup);
    ASSERT_FALSE(dup.all().empty());
    EXPECT_EQ(dup.all()[0].code, "C0112");
}

// Sanitizers keep freed memory in quarantine: peaks mean nothing there (sanitizer_build.h).
using cgc::test::kSanitized;

// A field of /proc/self/status in KiB ("VmRSS", "VmHWM").
long statusKiB(const std::string& field) {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.starts_with(field + ":")) return std::atol(line.c_str() + field.size() + 1);
    return -1;
}

// Runs `work` in a child process and returns how far its peak resident memory rose above
// what it held before `work` (KiB); -1 if the child failed.
template <typename Work> long peakGrowthKiB(Work work) {
    int fds[2];
    if (::pipe(fds) != 0) return -1;
    pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        // Reset the peak (VmHWM) to the current size, so only `work` can raise it.
        { std::ofstream("/proc/self/clear_refs") << "5"; }
        long before = statusKiB("VmRSS");
        work();
        long peak = statusKiB("VmHWM");
        long growth = before < 0 || peak < 0 ? -1 : peak - before;
        ssize_t n = ::write(fds[1], &growth, sizeof growth);
        ::_exit(n == sizeof growth ? 0 : 1);
    }
    ::close(fds[1]);
    long growth = -1;
    if (::read(fds[0], &growth, sizeof growth) != sizeof growth) growth = -1;
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? growth : -1;
}

TEST(InputLimits, TwentyMegabytesOfSemicolonsStayWithinAFewTimesTheInput) {
    // Before: 2.7 GB (about 130 bytes per input byte), the whole file lexed up front.
    constexpr size_t kBytes = size_t{20} << 20;
    long growth = peakGrowthKiB([&] {
        SourceManager sm;
        DiagnosticEngine diags;
        PreprocessResult r =
            preprocess(sm, sm.addFile("semi.cg", std::string(kBytes, ';')), {}, diags);
        if (diags.all().empty() || diags.all()[0].code != "C0109") ::_exit(2);
    });
    ASSERT_GT(growth, 0);
    if (kSanitized) GTEST_SKIP() << "peak memory is not meaningful under a sanitizer";
    // The source (and its logical copy) plus the 2,000,000 output tokens the cap allows.
    EXPECT_LT(growth * 1024, static_cast<long>(16 * kBytes)) << growth << " KiB";
}

TEST(InputLimits, SixtyFourMegabytesOfCommentsCostAboutTheText) {
    constexpr size_t kBytes = kMaxSourceFileBytes;
    long growth = peakGrowthKiB([&] {
        std::string text;
        text.reserve(kBytes);
        text += "/*";
        text.append(kBytes - 64, 'c');
        text += "*/\nfloat x;\n";
        SourceManager sm;
        DiagnosticEngine diags;
        uint32_t id = sm.addFile("comments.cg", std::move(text));
        PreprocessResult r = preprocess(sm, id, {}, diags);
        if (!diags.all().empty() || r.tokens.size() != 4) ::_exit(2);
    });
    ASSERT_GT(growth, 0);
    if (kSanitized) GTEST_SKIP() << "peak memory is not meaningful under a sanitizer";
    EXPECT_LT(growth * 1024, static_cast<long>(4 * kBytes)) << growth << " KiB";
}

} // namespace
