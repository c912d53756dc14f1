// Preprocessor unit tests: every limit (token, output, depth, errors), -E printing, and
// robustness against bombs and random input.
// The virtual loader and helpers are in preprocessor_fixtures.h.
#include "preprocessor_fixtures.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace cgc;

// ============================================================ limits and bombs

TEST(Preprocessor, ExponentialBombHitsTokenLimitC0109) {
    std::string s = "#define a0 x\n";
    for (int i = 1; i <= 40; ++i)
        s += "#define a" + std::to_string(i) + " a" + std::to_string(i - 1) + " a" +
             std::to_string(i - 1) + "\n";
    s += "a40\n";
    PP p;
    p.opts.maxOutputTokens = 100000;
    auto start = std::chrono::steady_clock::now();
    p.run(s);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
    EXPECT_EQ(p.codes(), (Strings{"C0109"}));
    EXPECT_LE(p.toks().size(), 100001u);
}

TEST(Preprocessor, ArgumentBombHitsTokenLimit) {
    std::string call = "1";
    for (int i = 0; i < 30; ++i) call = "f(" + call + ")";
    PP p;
    p.opts.maxOutputTokens = 50000;
    p.run("#define f(x) x x x x\n" + call);
    EXPECT_EQ(p.codes(), (Strings{"C0109"}));
}

TEST(Preprocessor, BombUnderLargeLimitStopsQuickly) {
    // The work counter also covers argument pre-expansion, which never reaches the output.
    std::string call = "1";
    for (int i = 0; i < 40; ++i) call = "f(" + call + ")";
    PP p;
    p.opts.maxOutputTokens = 1'000'000;
    auto start = std::chrono::steady_clock::now();
    p.run("#define f(x) x x\n" + call);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
    EXPECT_EQ(p.codes(), (Strings{"C0109"}));
    EXPECT_EQ(p.first("C0109").message, "macro expansion produces more than 1000000 tokens");
    EXPECT_EQ(p.toks().size(), 1u); // the stop happens before anything is output
}

TEST(Preprocessor, OutputLimitC0109) {
    std::string s;
    for (int i = 0; i < 300; ++i) s += "t ";
    PP p;
    p.opts.maxOutputTokens = 100;
    p.run(s);
    EXPECT_EQ(p.codes(), (Strings{"C0109"}));
    EXPECT_EQ(p.first("C0109").message, "preprocessed output exceeds 100 tokens");
    EXPECT_EQ(p.toks().size(), 101u);
    PP ok;
    ok.opts.maxOutputTokens = 300;
    ok.run(s);
    EXPECT_FALSE(ok.diags.hasErrors());
}

TEST(Preprocessor, ExpansionDepthLimitC0109) {
    auto chain = [](int n) {
        std::string s;
        for (int i = 0; i < n; ++i)
            s += "#define m" + std::to_string(i) + " m" + std::to_string(i + 1) + "\n";
        return s + "m0\n";
    };
    PP ok;
    ok.opts.maxExpansionDepth = 50;
    ok.run(chain(40));
    EXPECT_FALSE(ok.diags.hasErrors());
    EXPECT_EQ(ok.text(), "m40");
    PP bad;
    bad.opts.maxExpansionDepth = 50;
    bad.run(chain(60));
    EXPECT_EQ(bad.codes(), (Strings{"C0109"}));
    EXPECT_EQ(bad.first("C0109").message, "macro expansion nested too deeply (limit 50)");
}

TEST(Preprocessor, DefaultExpansionDepthLimit) {
    auto chain = [](int n) {
        std::string s;
        for (int i = 0; i < n; ++i)
            s += "#define m" + std::to_string(i) + " m" + std::to_string(i + 1) + "\n";
        return s + "m0\n";
    };
    PP ok;
    ok.run(chain(150));
    EXPECT_FALSE(ok.diags.hasErrors());
    PP bad;
    bad.run(chain(300));
    EXPECT_EQ(bad.codes(), (Strings{"C0109"}));
    EXPECT_EQ(bad.first("C0109").message, "macro expansion nested too deeply (limit 200)");
}

TEST(Preprocessor, DeeplyNestedArgumentsHitDepthLimit) {
    std::string call = "1";
    for (int i = 0; i < 1000; ++i) call = "f(" + call + ")";
    PP p;
    p.run("#define f(x) x\n" + call);
    EXPECT_EQ(p.codes(), (Strings{"C0109"}));
    PP ok;
    ok.run("#define f(x) x\nf(f(f(f(f(f(f(f(f(f(1))))))))))");
    EXPECT_EQ(ok.text(), "1");
}

TEST(Preprocessor, ErrorLimitStopsEarly) {
    std::string s;
    for (int i = 0; i < 1000; ++i) s += "#bogus\n";
    PP p;
    p.diags.setErrorLimit(10);
    p.run(s);
    EXPECT_EQ(p.diags.errorCount(), 10);
}

// ============================================================ -E printing

TEST(Preprocessor, PrintSimple) {
    PP p;
    p.run("#define N 4\nfloat a[N];\n  int b = N+1;\n");
    EXPECT_EQ(p.printed(), "#line 2 \"main.cg\"\nfloat a[4];\n  int b = 4+1;\n");
}

TEST(Preprocessor, PrintKeepsShortGapsAndMarksLongOnes) {
    PP p;
    p.run("a\n\n\nb\n" + std::string(20, '\n') + "c d\n");
    EXPECT_EQ(p.printed(), "#line 1 \"main.cg\"\na\n\n\nb\n#line 25 \"main.cg\"\nc d\n");
}

TEST(Preprocessor, PrintMarksFileChanges) {
    PP p;
    p.files["h.h"] = "h1\nh2\n";
    p.run("m1\n#include \"h.h\"\nm3\n");
    EXPECT_EQ(p.printed(), "#line 1 \"main.cg\"\nm1\n#line 1 \"h.h\"\nh1\nh2\n#line 3 "
                           "\"main.cg\"\nm3\n");
}

TEST(Preprocessor, PrintAvoidsAccidentalPasting) {
    PP p;
    p.run("#define P +\n#define E\n#define I x\nP+ -E- I+1 a/E/b I I");
    EXPECT_EQ(p.printed(), "#line 4 \"main.cg\"\n+ + - - x+1 a/ /b x x\n");
}

TEST(Preprocessor, PrintRoundTripKeepsTokensAndLines) {
    PP p;
    p.files["inc/h.h"] = "float4 h;\n";
    p.opts.includeDirs = {"inc"};
    p.run("#define SQ(x) ((x)*(x))\n#include <h.h>\nfloat y = SQ(2.0h);\n" + std::string(15, '\n') +
          "int z = -(-1);\n#line 200 \"virtual.cg\"\nw\n");
    ASSERT_FALSE(p.diags.hasErrors());
    std::string printed = p.printed();
    PP q;
    q.run(printed, "printed.cg");
    ASSERT_FALSE(q.diags.hasErrors()) << printed;
    EXPECT_EQ(q.text(), p.text());
    ASSERT_EQ(q.toks().size(), p.toks().size());
    for (size_t i = 0; i + 1 < p.toks().size(); ++i) {
        SCOPED_TRACE(p.toks()[i].text);
        SourceLoc a = p.toks()[i].userLoc(), b = q.toks()[i].userLoc();
        EXPECT_EQ(a.line, b.line);
        EXPECT_EQ(p.sm.name(a.file), q.sm.name(b.file));
    }
}

// ============================================================ robustness

TEST(Preprocessor, RecursiveMacrosTerminate) {
    PP p;
    p.run("#define f(x) f(f(x))\n#define g(x) x g\n#define h h(h)\nf(1) g(1)(2)(3) h\n");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "f ( f ( 1 ) ) 1 g ( 2 ) ( 3 ) h ( h )");
}

TEST(Preprocessor, UndefInsideOwnArgumentsIsSafe) {
    PP p;
    p.run("#define F(x) [x]\nF(1\n#undef F\n)\nF(2)");
    EXPECT_EQ(p.text(), "[ 1 ] F ( 2 )");
}

TEST(Preprocessor, ChineseCommentsInShader) {
    PP p;
    p.run("// 顶点程序：绿色\n#define GREEN float3(0,1,0) /* 绿色 */\nfloat3 c = GREEN; // 注释\n");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "float3 c = float3 ( 0 , 1 , 0 ) ;");
}

TEST(Preprocessor, RandomBytesNeverCrashOrHang) {
    std::mt19937 rng(4242);
    for (int iter = 0; iter < 200; ++iter) {
        std::string s;
        size_t len = rng() % 600;
        for (size_t i = 0; i < len; ++i) s += static_cast<char>(rng() % 256);
        PP p;
        p.opts.maxOutputTokens = 5000;
        p.run(s);
        ASSERT_FALSE(p.toks().empty());
        EXPECT_EQ(p.toks().back().kind, TokenKind::EndOfFile);
    }
}

TEST(Preprocessor, RandomDirectiveSoupNeverCrashOrHang) {
    // Fragments chosen to hit every directive, operator and macro path in odd orders.
    const char* frags[] = {"#define ",
                           "#undef ",
                           "#if ",
                           "#ifdef ",
                           "#elif ",
                           "#else",
                           "#endif",
                           "#include \"r.h\"",
                           "#line 5",
                           "#pragma x",
                           "#error e",
                           "\n",
                           "\n",
                           "\n",
                           "a",
                           "b",
                           "f",
                           "g",
                           "(",
                           ")",
                           ",",
                           "##",
                           "#",
                           "...",
                           "__VA_ARGS__",
                           "defined",
                           "1",
                           "0",
                           "/",
                           "?",
                           ":",
                           "\"s\"",
                           " ",
                           "x(",
                           "f(a)",
                           "a a",
                           "g(x,y) x##y",
                           "f(...) #__VA_ARGS__",
                           "_Pragma(\"p\")",
                           "__LINE__",
                           "/*",
                           "*/",
                           "\\\n"};
    std::mt19937 rng(777);
    auto soup = [&](size_t n) {
        std::string s;
        for (size_t i = 0; i < n; ++i) s += frags[rng() % (sizeof(frags) / sizeof(frags[0]))];
        return s;
    };
    auto start = std::chrono::steady_clock::now();
    for (int iter = 0; iter < 300; ++iter) {
        PP p;
        p.files["r.h"] = soup(60);
        p.opts.maxOutputTokens = 20000;
        p.opts.maxIncludeDepth = 8;
        p.run(soup(200));
        ASSERT_FALSE(p.toks().empty());
        EXPECT_EQ(p.toks().back().kind, TokenKind::EndOfFile);
        EXPECT_LE(p.toks().size(), 20001u);
        (void)p.printed();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
}

TEST(Preprocessor, ManyUnterminatedIfsRespectErrorLimit) {
    std::string s;
    for (int i = 0; i < 5000; ++i) s += "#if 1\n";
    PP p;
    p.run(s);
    EXPECT_EQ(p.diags.errorCount(), 100); // the engine's default limit
}
