// Preprocessor unit tests: includes through a virtual loader and -I, #line, #error, #pragma,
// predefined macros and -D/-U, and token locations.
// The virtual loader and helpers are in preprocessor_fixtures.h.
#include "preprocessor_fixtures.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace cgc;

// ============================================================ includes

TEST(Preprocessor, IncludeQuotedFromIncludersDirectory) {
    PP p;
    p.files["shaders/common.h"] = "float4 c;\n";
    p.run("#include \"common.h\"\nmain", "shaders/main.cg");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "float4 c ; main");
    const Token& c = p.tok("c");
    EXPECT_EQ(p.sm.name(c.loc.file), "shaders/common.h");
    EXPECT_EQ(c.loc.line, 1u);
    EXPECT_EQ(c.loc.column, 8u);
    EXPECT_EQ(p.tok("main").loc.file, p.mainFile);
    EXPECT_EQ(p.tok("main").loc.line, 2u);
}

TEST(Preprocessor, IncludeSearchOrder) {
    PP p;
    p.files["a.h"] = "local";
    p.files["inc1/a.h"] = "inc1";
    p.files["inc2/a.h"] = "inc2";
    p.files["inc2/b.h"] = "b_from_inc2";
    p.opts.includeDirs = {"inc1", "inc2/"};
    p.run("#include \"a.h\"\n#include <a.h>\n#include \"b.h\"\n#include <b.h>\n");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "local inc1 b_from_inc2 b_from_inc2");
}

TEST(Preprocessor, AngledIncludeDoesNotSearchIncludersDirectory) {
    PP p;
    p.files["dir/x.h"] = "x";
    p.run("#include <x.h>\n", "dir/main.cg");
    EXPECT_EQ(p.codes(), (Strings{"C9999"}));
    EXPECT_EQ(p.loads, Strings{}); // no -I dirs: nowhere to look
}

TEST(Preprocessor, NestedIncludeResolvesRelativeToItsOwnDirectory) {
    PP p;
    p.files["inc/sub/x.h"] = "#include \"y.h\"\nx";
    p.files["inc/sub/y.h"] = "y";
    p.opts.includeDirs = {"inc"};
    p.run("#include <sub/x.h>\n");
    EXPECT_FALSE(p.diags.hasErrors()) << formatDiagnostics(p.diags.all(), p.sm, false);
    EXPECT_EQ(p.text(), "y x");
}

TEST(Preprocessor, MissingIncludeIsC9999) {
    PP p;
    p.opts.includeDirs = {"inc"};
    p.run("a\n#include \"foo.h\"\nb");
    EXPECT_EQ(p.codes(), (Strings{"C9999"}));
    const Diagnostic& d = p.first("C9999");
    EXPECT_EQ(d.message, "cannot open include file \"foo.h\"");
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.loc.line, 2u);
    EXPECT_EQ(p.text(), "a b");
    EXPECT_EQ(p.loads, (Strings{"foo.h", "inc/foo.h"}));
}

TEST(Preprocessor, IncludeWithMacroName) {
    PP p;
    p.files["cfg.h"] = "cfg";
    p.files["sys/lib.h"] = "lib";
    p.opts.includeDirs = {"sys"};
    p.run("#define HDR \"cfg.h\"\n#include HDR\n#define SYS <lib.h>\n#include SYS\n");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "cfg lib");
}

TEST(Preprocessor, BadIncludeSyntaxIsC0102) {
    for (const char* src :
         {"#include", "#include foo", "#include <a.h", "#include \"\"", "#include 42"}) {
        PP p;
        p.run(src);
        SCOPED_TRACE(src);
        EXPECT_EQ(p.codes(), (Strings{"C0102"}));
    }
    PP p;
    p.files["a.h"] = "a";
    p.run("#include \"a.h\" extra");
    EXPECT_EQ(p.codes(), (Strings{"C0115"}));
    EXPECT_EQ(p.text(), "a");
}

TEST(Preprocessor, PragmaOnce) {
    PP p;
    p.files["once.h"] = "#pragma once\nonce\n";
    p.files["twice.h"] = "twice\n";
    p.run("#include \"once.h\"\n#include \"once.h\"\n#include \"twice.h\"\n#include \"twice.h\"\n");
    EXPECT_EQ(p.text(), "once twice twice");
}

TEST(Preprocessor, IncludeGuards) {
    PP p;
    p.files["g.h"] = "#ifndef G_H\n#define G_H\nguarded\n#endif\n";
    p.run("#include \"g.h\"\n#include \"g.h\"\n");
    EXPECT_EQ(p.text(), "guarded");
}

TEST(Preprocessor, SelfIncludeHitsDepthLimitC0108) {
    PP p;
    p.files["self.h"] = "x\n#include \"self.h\"\n";
    p.run("#include \"self.h\"\nafter");
    EXPECT_EQ(p.codes(), (Strings{"C0108"}));
    EXPECT_EQ(p.first("C0108").message, "#include nested too deeply (limit 64)");
    EXPECT_EQ(p.toks().size(), 64u + 1); // 64 nested copies of x, then a graceful stop
}

TEST(Preprocessor, IncludeDepthOption) {
    PP ok;
    ok.opts.maxIncludeDepth = 2;
    ok.files["a.h"] = "#include \"b.h\"\na";
    ok.files["b.h"] = "b";
    ok.run("#include \"a.h\"\n");
    EXPECT_FALSE(ok.diags.hasErrors());
    EXPECT_EQ(ok.text(), "b a");
    PP bad;
    bad.opts.maxIncludeDepth = 1;
    bad.files = ok.files;
    bad.run("#include \"a.h\"\n");
    EXPECT_EQ(bad.codes(), (Strings{"C0108"}));
    EXPECT_EQ(bad.sm.name(bad.first("C0108").loc.file), "a.h");
}

TEST(Preprocessor, IncludeBombStopsQuickly) {
    // Each level includes itself twice: 2^64 inclusions without the graceful stop.
    PP p;
    p.files["bomb.h"] = "#include \"bomb.h\"\n#include \"bomb.h\"\n";
    auto start = std::chrono::steady_clock::now();
    p.run("#include \"bomb.h\"\n");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
    EXPECT_EQ(p.codes(), (Strings{"C0108"}));
}

TEST(Preprocessor, LexerErrorsInIncludedFiles) {
    PP p;
    p.files["bad.h"] = "\"open\n/* open";
    p.run("#include \"bad.h\"\n");
    EXPECT_EQ(p.codes(), (Strings{"C0101", "C0100"}));
    EXPECT_EQ(p.sm.name(p.diags.all()[0].loc.file), "bad.h");
}

// ============================================================ #line, #error, #pragma

TEST(Preprocessor, LineChangesLineNumbers) {
    PP p;
    p.run("a\n#line 100\nb\nc __LINE__\n");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "a b c 101");
    const Token& b = p.tok("b");
    EXPECT_EQ(b.loc.line, 100u);
    EXPECT_EQ(b.loc.column, 1u);
    EXPECT_EQ(p.sm.name(b.loc.file), "main.cg");
    EXPECT_EQ(p.sm.lineText(b.loc.file, 101), "c __LINE__"); // diagnostics show the right line
    EXPECT_EQ(p.tok("a").loc.line, 1u);
}

TEST(Preprocessor, LineWithFileName) {
    PP p;
    p.run("#line 20 \"foo.cg\"\nx __FILE__ __LINE__\n#line 5 \"dir\\\\bar.cg\"\n__FILE__\n#error "
          "here\n");
    EXPECT_EQ(p.text(), "x \"foo.cg\" 20 \"dir\\\\bar.cg\"");
    EXPECT_EQ(p.sm.name(p.tok("x").loc.file), "foo.cg");
    EXPECT_EQ(p.tok("x").loc.line, 20u);
    const Diagnostic& e = p.first("C0103");
    EXPECT_EQ(p.sm.name(e.loc.file), "dir\\bar.cg");
    EXPECT_EQ(e.loc.line, 6u);
    std::string shown = formatDiagnostic(e, p.sm, true);
    EXPECT_EQ(shown, "dir\\bar.cg(6) : error C0103: #error here\n    #error here\n    ^\n");
}

TEST(Preprocessor, LineOperandsAreMacroExpanded) {
    PP p;
    p.run("#define LN 42\n#define FN \"gen.cg\"\n#line LN FN\ny");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.tok("y").loc.line, 42u);
    EXPECT_EQ(p.sm.name(p.tok("y").loc.file), "gen.cg");
}

TEST(Preprocessor, GnuLineMarker) {
    PP p;
    p.run("# 7 \"g.cg\" 1 3\nz\n");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.tok("z").loc.line, 7u);
    EXPECT_EQ(p.sm.name(p.tok("z").loc.file), "g.cg");
}

TEST(Preprocessor, HugeLineNumberHasNoSourceTextButWorks) {
    PP p;
    p.run("#line 2147483647\nq\n");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.tok("q").loc.line, 2147483647u);
}

TEST(Preprocessor, BadLineIsC0113) {
    for (const char* src : {"#line", "#line abc", "#line 0", "#line 2147483648", "#line 5 foo",
                            "#line 5 \"f\" x", "#line 1.5", "#line 0x10"}) {
        PP p;
        p.run(std::string(src) + "\nok");
        SCOPED_TRACE(src);
        EXPECT_EQ(p.codes(), (Strings{"C0113"}));
        EXPECT_EQ(p.tok("ok").loc.line, 2u); // unchanged
    }
}

TEST(Preprocessor, ErrorDirectiveIsC0103) {
    PP p;
    p.run("a\n#error  unsupported   profile \"x\"\nb\n#error\n");
    EXPECT_EQ(p.codes(), (Strings{"C0103", "C0103"}));
    EXPECT_EQ(p.diags.all()[0].message, "#error unsupported profile \"x\"");
    EXPECT_EQ(p.diags.all()[0].loc.line, 2u);
    EXPECT_EQ(p.diags.all()[1].message, "#error");
    EXPECT_EQ(p.text(), "a b"); // preprocessing goes on
}

TEST(Preprocessor, PragmasAreCollectedAndRemoved) {
    PP p;
    p.run("a\n#pragma  optionNV ( fastmath  on )\nb\n#pragma pack(1)\n#if 0\n#pragma no\n#endif\n");
    EXPECT_EQ(p.text(), "a b");
    ASSERT_EQ(p.result.pragmas.size(), 2u);
    EXPECT_EQ(p.result.pragmas[0].text, "optionNV ( fastmath on )");
    EXPECT_EQ(p.result.pragmas[0].loc.line, 2u);
    EXPECT_EQ(p.result.pragmas[1].text, "pack(1)");
}

TEST(Preprocessor, PragmaOperator) {
    PP p;
    p.run("#define P(x) _Pragma(#x) after\nP(unroll 4) _Pragma(\"say \\\"hi\\\"\")\n_Pragma(oops)");
    ASSERT_EQ(p.result.pragmas.size(), 2u);
    EXPECT_EQ(p.result.pragmas[0].text, "unroll 4");
    EXPECT_EQ(p.result.pragmas[1].text, "say \"hi\"");
    EXPECT_EQ(p.codes(), (Strings{"C0102"}));
    EXPECT_EQ(p.text(), "after oops )");
}

TEST(Preprocessor, UnknownDirectiveIsC0102) {
    PP p;
    p.run("#foo bar\n#if 1\n#warning x\n#endif\n#123abc\n");
    EXPECT_EQ(p.codes(), (Strings{"C0102", "C0102", "C0102"}));
    EXPECT_EQ(p.diags.all()[0].message, "unknown preprocessor directive \"foo\"");
    EXPECT_EQ(p.diags.all()[0].loc.column, 2u);
}

// ============================================================ predefined and -D / -U

TEST(Preprocessor, PredefinedMacros) {
    PP p;
    p.run("__LINE__\n\n__LINE__ __FILE__ __CGC__\n#define L __LINE__\n\nL");
    EXPECT_EQ(p.text(), "1 3 \"main.cg\" 1 6");
    EXPECT_EQ(p.tok("\"main.cg\"").kind, TokenKind::StringLiteral);
    EXPECT_EQ(p.tok("6").kind, TokenKind::IntLiteral);
    PP m;
    m.run("#define F(x) x __LINE__\nF(a\n)\n");
    EXPECT_EQ(m.text(), "a 2"); // the line of the macro name
}

TEST(Preprocessor, LineAndFileInsideIncludedFile) {
    PP p;
    p.files["h.h"] = "\n__FILE__ __LINE__\n";
    p.run("#line 50\n#include \"h.h\"\n__FILE__ __LINE__\n");
    EXPECT_EQ(p.text(), "\"h.h\" 2 \"main.cg\" 51");
}

TEST(Preprocessor, NewlineInCommentEndsDirective) {
    // lexer.h: a newline inside /* */ ends the line for directive purposes.
    PP p;
    p.run("#define X 1 /* a\n b */ 2\nX");
    EXPECT_EQ(p.text(), "2 1");
}

TEST(Preprocessor, FileNameIsEscaped) {
    PP p;
    p.run("__FILE__", "C:\\dir\\a\"b.cg");
    EXPECT_EQ(p.text(), "\"C:\\\\dir\\\\a\\\"b.cg\"");
}

TEST(Preprocessor, CommandLineMacros) {
    PP p;
    p.opts.macros = {{"FOO", std::nullopt, false},       {"BAR", std::string(""), false},
                     {"BAZ", std::string("3+4"), false}, {"F(x)", std::string("x*2"), false},
                     {"A", std::string("1"), false},     {"A", std::nullopt, true},
                     {"A", std::string("2"), false},     {"__CGC__", std::nullopt, true}};
    p.run("FOO [BAR] BAZ F(5) A __CGC__");
    EXPECT_FALSE(p.diags.hasErrors()) << formatDiagnostics(p.diags.all(), p.sm, false);
    EXPECT_EQ(p.text(), "1 [ ] 3 + 4 5 * 2 2 __CGC__");
    const Token& three = p.tok("3");
    EXPECT_EQ(p.sm.name(three.loc.file), "<command line>");
    EXPECT_EQ(three.expansion.file, p.mainFile);
    EXPECT_EQ(three.expansion.column, 11u);
}

TEST(Preprocessor, BadCommandLineMacroIsReported) {
    PP p;
    p.opts.macros = {{"1X", std::nullopt, false}};
    p.run("ok");
    EXPECT_EQ(p.codes(), (Strings{"C0112"}));
    EXPECT_EQ(p.sm.name(p.diags.all()[0].loc.file), "<command line>");
    EXPECT_EQ(p.text(), "ok");
}

// ============================================================ locations

TEST(Preprocessor, TokenLocationsFromSource) {
    PP p;
    p.run("#define X 1\n\n  float  y;\n");
    const Token& f = p.tok("float");
    EXPECT_EQ(f.loc.file, p.mainFile);
    EXPECT_EQ(f.loc.line, 3u);
    EXPECT_EQ(f.loc.column, 3u);
    EXPECT_FALSE(f.expansion.valid());
    EXPECT_EQ(p.tok("y").loc.column, 10u);
}

TEST(Preprocessor, MacroExpandedTokenLocations) {
    PP p;
    p.run("#define ADD(a,b) a+b\n\n  ADD(x, y);\n");
    const Token& plus = p.tok("+");
    EXPECT_EQ(plus.loc.line, 1u); // in the body
    EXPECT_EQ(plus.loc.column, 19u);
    EXPECT_EQ(plus.expansion.line, 3u); // the user's use of ADD
    EXPECT_EQ(plus.expansion.column, 3u);
    EXPECT_EQ(plus.userLoc().line, 3u);
    // Argument tokens are where the user wrote them.
    const Token& y = p.tok("y");
    EXPECT_EQ(y.loc.line, 3u);
    EXPECT_EQ(y.loc.column, 10u);
    EXPECT_FALSE(y.expansion.valid());
    EXPECT_FALSE(p.tok(";").expansion.valid());
}

TEST(Preprocessor, NestedExpansionPointsAtOutermostUse) {
    PP p;
    p.run("#define ONE 1\n#define TWO ONE+ONE\n#define WRAP(x) (x)\n\nTWO WRAP(TWO)\n");
    EXPECT_EQ(p.text(), "1 + 1 ( 1 + 1 )");
    for (const Token& t : p.toks()) {
        if (t.kind == TokenKind::EndOfFile) continue;
        SCOPED_TRACE(t.text);
        EXPECT_TRUE(t.expansion.valid());
        EXPECT_EQ(t.expansion.line, 5u);
    }
    EXPECT_EQ(p.tok("1").loc.line, 1u); // spelled in ONE's body
    EXPECT_EQ(p.tok("1").expansion.column, 1u);
    EXPECT_EQ(p.tok("(").loc.line, 3u);
    EXPECT_EQ(p.tok("(").expansion.column, 5u);     // WRAP
    EXPECT_EQ(p.tok("1", 2).expansion.column, 10u); // TWO inside WRAP's argument
}

TEST(Preprocessor, StringizedAndPastedTokenLocations) {
    PP p;
    p.run("#define S(x) #x\n#define C(a,b) a##b\nS(q) C(u,v)");
    const Token& s = p.tok("\"q\"");
    EXPECT_EQ(s.loc.line, 1u);
    EXPECT_EQ(s.loc.column, 14u);
    EXPECT_EQ(s.expansion.line, 3u);
    EXPECT_EQ(s.expansion.column, 1u);
    const Token& uv = p.tok("uv");
    EXPECT_EQ(uv.expansion.line, 3u);
    EXPECT_EQ(uv.expansion.column, 6u);
}

TEST(Preprocessor, DiagnosticInsideMacroPointsAtUser) {
    PP p;
    p.run("#define BAD(x) x ## +\n\nBAD(a)\n");
    const Diagnostic& d = p.first("C0111");
    EXPECT_EQ(d.expansionLoc.line, 3u);
    std::string shown = formatDiagnostic(d, p.sm, false);
    EXPECT_EQ(shown.rfind("main.cg(3) : error C0111:", 0), 0u) << shown;
}
