// Preprocessor unit tests: macros (object, function, variadic, #, ##, painting), the C99
// standard's own examples, #define and argument errors, conditionals and the #if evaluator.
// The virtual loader and helpers are in preprocessor_fixtures.h.
#include "preprocessor_fixtures.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace cgc;

// ============================================================ plain text and basics

TEST(Preprocessor, PlainTokensPassThrough) {
    PP p;
    p.run("float4 main(float2 p : POSITION) : COLOR { return 1.0h; }");
    EXPECT_EQ(p.text(), "float4 main ( float2 p : POSITION ) : COLOR { return 1.0h ; }");
    EXPECT_EQ(p.toks().back().kind, TokenKind::EndOfFile);
    EXPECT_TRUE(p.diags.all().empty());
    EXPECT_TRUE(p.result.pragmas.empty());
}

TEST(Preprocessor, EmptyInput) {
    PP p;
    p.run("");
    ASSERT_EQ(p.toks().size(), 1u);
    EXPECT_EQ(p.toks()[0].kind, TokenKind::EndOfFile);
    EXPECT_EQ(p.toks()[0].loc.file, p.mainFile);
}

TEST(Preprocessor, NoHashTokensRemain) {
    PP p;
    p.run("a # b ## c\n#define H #\nH");
    for (const Token& t : p.toks()) {
        EXPECT_NE(t.kind, TokenKind::Hash);
        EXPECT_NE(t.kind, TokenKind::HashHash);
    }
    EXPECT_EQ(p.text(), "a # b ## c #");
    EXPECT_EQ(p.tok("#").kind, TokenKind::Unknown); // the parser reports it
}

TEST(Preprocessor, DirectivesOnlyAtLineStart) {
    PP p;
    p.run("a # define X 1\nX\n   #   define Y 2\nY\n/* c */ #define Z 3\nZ");
    EXPECT_EQ(p.text(), "a # define X 1 X 2 3");
}

TEST(Preprocessor, NullDirective) {
    PP p;
    p.run("#\n# /* comment */\na");
    EXPECT_EQ(p.text(), "a");
    EXPECT_TRUE(p.diags.all().empty());
}

// ============================================================ object-like and function-like

TEST(Preprocessor, ObjectLikeMacro) {
    EXPECT_EQ(pp("#define N 4\nfloat a[N];"), "float a [ 4 ] ;");
    EXPECT_EQ(pp("#define EMPTY\na EMPTY b"), "a b");
    EXPECT_EQ(pp("#define A B\n#define B C\n#define C 7\nA"), "7");
}

TEST(Preprocessor, FunctionLikeMacro) {
    EXPECT_EQ(pp("#define ADD(a,b) ((a)+(b))\nADD(1,2)"), "( ( 1 ) + ( 2 ) )");
    EXPECT_EQ(pp("#define F(x) [x]\nF((1,2)) F(f(a,b))"), "[ ( 1 , 2 ) ] [ f ( a , b ) ]");
    EXPECT_EQ(pp("#define E(x) [x]\nE() E( )"), "[ ] [ ]");
    EXPECT_EQ(pp("#define Z() zero\nZ() Z( )"), "zero zero");
    EXPECT_EQ(pp("#define T(a,b,c) c b a\nT(,,) T(1,,3)"), "3 1");
}

TEST(Preprocessor, FunctionLikeNameWithoutParensIsNotExpanded) {
    EXPECT_EQ(pp("#define f(x) x\nf + f(1) f"), "f + 1 f");
    // A space before '(' in the definition makes it object-like.
    EXPECT_EQ(pp("#define g (x) x\ng(1)"), "( x ) x ( 1 )");
}

TEST(Preprocessor, InvocationSpansLinesAndDirectives) {
    PP p;
    p.run("#define F(a, b) a + b\nF(1,\n#define TWO 2\n TWO\n)\nend");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "1 + 2 end");
}

TEST(Preprocessor, ArgumentsArePreExpanded) {
    EXPECT_EQ(pp("#define f(x) x\n#define ONE 1\nf(ONE) f(f(f(2)))"), "1 2");
    EXPECT_EQ(pp("#define LPAREN (\n#define f(x) [x]\nf LPAREN 1)"), "f ( 1 )");
}

TEST(Preprocessor, MacroAtEndOfArgumentCanTakeFollowingParens) {
    // `g` ends the argument; the '(' after the call is seen when the result is rescanned.
    EXPECT_EQ(pp("#define id(x) x\n#define g(y) <y>\nid(g)(5)"), "< 5 >");
}

TEST(Preprocessor, Variadic) {
    EXPECT_EQ(pp("#define V(fmt, ...) f(fmt, __VA_ARGS__)\nV(a, b, c)"), "f ( a , b , c )");
    EXPECT_EQ(pp("#define V(fmt, ...) f(fmt, __VA_ARGS__)\nV(a)"), "f ( a , )");
    EXPECT_EQ(pp("#define W(...) g(__VA_ARGS__)\nW() W(1) W((1,2),3)"),
              "g ( ) g ( 1 ) g ( ( 1 , 2 ) , 3 )");
    EXPECT_EQ(pp("#define S(...) #__VA_ARGS__\nS(a,b,  c)"), "\"a,b, c\"");
}

TEST(Preprocessor, GnuCommaPasteWithVaArgs) {
    EXPECT_EQ(pp("#define G(fmt, ...) f(fmt, ## __VA_ARGS__)\nG(a) G(a, b, c)"),
              "f ( a ) f ( a , b , c )");
}

TEST(Preprocessor, Stringizing) {
    PP p;
    p.run("#define S(x) #x\nS(a  +  \"b\\n\") S(  lead  ) S() S(1.0h) S(a\n  b) S(@\\n)");
    EXPECT_FALSE(p.diags.hasErrors());
    ASSERT_EQ(p.toks().size(), 7u);
    EXPECT_EQ(p.toks()[0].text, R"("a + \"b\\n\"")");
    EXPECT_EQ(p.toks()[1].text, R"("lead")");
    EXPECT_EQ(p.toks()[2].text, R"("")");
    EXPECT_EQ(p.toks()[3].text, R"("1.0h")");
    EXPECT_EQ(p.toks()[4].text, R"("a b")");
    EXPECT_EQ(p.toks()[5].text, R"("@\n")");
    for (int i = 0; i < 6; ++i) EXPECT_EQ(p.toks()[i].kind, TokenKind::StringLiteral);
}

TEST(Preprocessor, StringizeDoesNotExpandButXstrDoes) {
    EXPECT_EQ(pp("#define STR(x) #x\n#define XSTR(x) STR(x)\n#define V 3\nSTR(V) XSTR(V)"),
              "\"V\" \"3\"");
}

TEST(Preprocessor, Pasting) {
    PP p;
    p.run("#define CAT(a,b) a##b\nCAT(x,y) CAT(1,2) CAT(<<,=) CAT(,y) CAT(x,) CAT(,) CAT(1,.5) "
          "CAT(1.,f) CAT(:,:)");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "xy 12 <<= y x 1.5 1.f ::");
    EXPECT_EQ(p.tok("xy").kind, TokenKind::Identifier);
    EXPECT_EQ(p.tok("12").kind, TokenKind::IntLiteral);
    EXPECT_EQ(p.tok("<<=").kind, TokenKind::LessLessEqual);
    EXPECT_EQ(p.tok("1.5").kind, TokenKind::FloatLiteral);
    EXPECT_EQ(p.tok("1.f").kind, TokenKind::FloatLiteral);
    EXPECT_EQ(p.tok("::").kind, TokenKind::ColonColon);
}

TEST(Preprocessor, PastedNameIsRescanned) {
    EXPECT_EQ(pp("#define CAT(a,b) a##b\n#define xy 42\nCAT(x,y)"), "42");
    EXPECT_EQ(pp("#define OBJ a ## b\n#define ab done\nOBJ"), "done");
    // Operands of ## are not pre-expanded.
    EXPECT_EQ(pp("#define CAT(a,b) a##b\n#define x X\nCAT(x,1)"), "x1");
}

TEST(Preprocessor, PasteWithMultiTokenArguments) {
    EXPECT_EQ(pp("#define CAT(a,b) a##b\nCAT(p q, r s)"), "p qr s");
    EXPECT_EQ(pp("#define C3(a,b,c) a##b##c\nC3(1,2,3) C3(,,z)"), "123 z");
}

TEST(Preprocessor, InvalidPasteIsC0111) {
    PP p;
    p.run("#define CAT(a,b) a##b\n\nx CAT(+,-) y");
    EXPECT_EQ(p.codes(), (Strings{"C0111"}));
    const Diagnostic& d = p.first("C0111");
    EXPECT_EQ(d.message, "pasting \"+\" and \"-\" does not give a valid preprocessing token");
    EXPECT_EQ(d.expansionLoc.line, 3u); // the user's line
    EXPECT_EQ(d.expansionLoc.column, 3u);
    EXPECT_EQ(p.text(), "x + - y"); // both tokens are kept
    PP q;
    q.run("#define CAT(a,b) a##b\nCAT(/,/) CAT(\"a\",\"b\") CAT(1,abc)");
    EXPECT_EQ(q.codes(), (Strings{"C0111", "C0111", "C0111"}));
}

TEST(Preprocessor, PaintedBlueSelfReference) {
    EXPECT_EQ(pp("#define foo foo bar\nfoo"), "foo bar");
    EXPECT_EQ(pp("#define a a a\na"), "a a");
    EXPECT_EQ(pp("#define a b\n#define b a\na b"), "a b");
    EXPECT_EQ(pp("#define f(x) f(x + 1)\nf(2)"), "f ( 2 + 1 )");
    EXPECT_EQ(pp("#define f(x) x f\nf(1)(2)"), "1 f ( 2 )");
}

TEST(Preprocessor, PaintedTokenStaysPainted) {
    // `g` painted inside g's own expansion stays unexpanded even when passed on later.
    EXPECT_EQ(pp("#define id(x) x\n#define g id(g)\ng"), "g");
    EXPECT_EQ(pp("#define foo() bar foo\n#define id(x) x\nid(foo())()"), "bar foo ( )");
}

TEST(Preprocessor, StandardRescanAmbiguityMatchesGcc) {
    // C99 6.10.3.4p4: either result is allowed; GCC gives 2*9*g.
    EXPECT_EQ(pp("#define f(a) a*g\n#define g(a) f(a)\nf(2)(9)"), "2 * 9 * g");
}

TEST(Preprocessor, C99Example3) {
    PP p;
    p.run(R"(#define x 3
#define f(a) f(x * (a))
#undef x
#define x 2
#define g f
#define z z[0]
#define h g(~
#define m(a) a(w)
#define w 0,1
#define t(a) a
#define p() int
#define q(x) x
#define r(x,y) x ## y
#define str(x) # x
f(y+1) + f(f(z)) % t(t(g)(0) + t)(1);
g(x+(3,4)-w) | h 5) & m
(f)^m(m);
p() i[q()] = { q(1), r(2,3), r(4,), r(,5), r(,) };
char c[2][6] = { str(hello), str() };
)");
    EXPECT_FALSE(p.diags.hasErrors()) << formatDiagnostics(p.diags.all(), p.sm, false);
    EXPECT_EQ(p.compact(), "f(2*(y+1))+f(2*(f(2*(z[0]))))%f(2*(0))+t(1);"
                           "f(2*(2+(3,4)-0,1))|f(2*(~5))&f(2*(0,1))^m(0,1);"
                           "inti[]={1,23,4,5,};"
                           "charc[2][6]={\"hello\",\"\"};");
}

TEST(Preprocessor, C99Example4) {
    PP p;
    p.files["vers2.h"] = "included_vers2\n";
    p.run(R"(#define str(s) # s
#define xstr(s) str(s)
#define debug(s, t) printf("x" # s "= %d, x" # t "= %s", \
 x ## s, x ## t)
#define INCFILE(n) vers ## n
#define glue(a, b) a ## b
#define xglue(a, b) glue(a, b)
#define HIGHLOW "hello"
#define LOW LOW ", world"
debug(1, 2);
fputs(str(strncmp("abc\0d", "abc", '\4') // this goes away
 == 0) str(: @\n), s);
#include xstr(INCFILE(2).h)
glue(HIGH, LOW);
xglue(HIGH, LOW)
)");
    EXPECT_FALSE(p.diags.hasErrors()) << formatDiagnostics(p.diags.all(), p.sm, false);
    EXPECT_EQ(p.text(), R"(printf ( "x" "1" "= %d, x" "2" "= %s" , x1 , x2 ) ; )"
                        R"(fputs ( "strncmp(\"abc\\0d\", \"abc\", '\\4') == 0" ": @\n" , s ) ; )"
                        R"(included_vers2 "hello" ; "hello" ", world")");
}

TEST(Preprocessor, C99Example5PlacemarkersInPasting) {
    EXPECT_EQ(pp("#define t(x,y,z) x ## y ## z\nint j[] = { t(1,2,3), t(,4,5), t(6,,7), t(8,9,),\n"
                 " t(10,,), t(,11,), t(,,12), t(,,) };"),
              "int j [ ] = { 123 , 45 , 67 , 89 , 10 , 11 , 12 , } ;");
}

TEST(Preprocessor, C99Example7Variadic) {
    PP p;
    p.run(R"(#define debug(...) fprintf(stderr, __VA_ARGS__)
#define showlist(...) puts(#__VA_ARGS__)
#define report(test, ...) ((test)?puts(#test):\
 printf(__VA_ARGS__))
debug("Flag");
debug("X = %d\n", x);
showlist(The first, second, and third items.);
report(x>y, "x is %d but y is %d", x, y);
)");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.compact(), R"(fprintf(stderr,"Flag");)"
                           R"(fprintf(stderr,"X = %d\n",x);)"
                           R"(puts("The first, second, and third items.");)"
                           R"(((x>y)?puts("x>y"):printf("x is %d but y is %d",x,y));)");
}

TEST(Preprocessor, UndefAndRedefinition) {
    PP p;
    p.run("#define A 1\nA\n#undef A\nA\n#define A 2\nA\n#undef NEVER_DEFINED");
    EXPECT_EQ(p.text(), "1 A 2");
    EXPECT_TRUE(p.diags.all().empty());
}

TEST(Preprocessor, IdenticalRedefinitionIsSilent) {
    PP p;
    p.run("#define OBJ_LIKE (1-1)\n#define OBJ_LIKE /* white space */ (1-1) /* other */\n"
          "#define FUNC_LIKE(a) ( a )\n#define FUNC_LIKE( a )( /* note */ \\\n a /* x */ )\n");
    EXPECT_TRUE(p.diags.all().empty()) << formatDiagnostics(p.diags.all(), p.sm, false);
}

TEST(Preprocessor, DifferentRedefinitionIsWarningC0104) {
    for (const char* redef : {"#define OBJ_LIKE (0)", "#define OBJ_LIKE (1 - 1)",
                              "#define OBJ_LIKE(b) (1-1)", "#define OBJ_LIKE"}) {
        PP p;
        p.run(std::string("#define OBJ_LIKE (1-1)\n") + redef + "\nOBJ_LIKE");
        SCOPED_TRACE(redef);
        EXPECT_FALSE(p.diags.hasErrors());
        ASSERT_EQ(p.codes(), (Strings{"C0104"}));
        EXPECT_EQ(p.diags.all()[0].severity, Severity::Warning);
        EXPECT_EQ(p.diags.all()[0].message, "macro \"OBJ_LIKE\" redefined");
        EXPECT_EQ(p.diags.all()[0].loc.line, 2u);
        ASSERT_EQ(p.diags.all().size(), 2u); // plus a note at the first definition
        EXPECT_EQ(p.diags.all()[1].severity, Severity::Note);
        EXPECT_EQ(p.diags.all()[1].loc.line, 1u);
    }
    PP f;
    f.run("#define FUNC_LIKE(a) ( a )\n#define FUNC_LIKE(b) ( b )\nFUNC_LIKE(1)");
    EXPECT_EQ(f.codes(), (Strings{"C0104"}));
    EXPECT_EQ(f.text(), "( 1 )"); // the new definition wins
}

TEST(Preprocessor, RedefinitionWarningSuppressedLeavesNoNote) {
    PP p;
    p.diags.setWarningsSuppressed(true);
    p.run("#define A 1\n#define A 2\n");
    EXPECT_TRUE(p.diags.all().empty());
}

// ============================================================ #define errors (C0112)

TEST(Preprocessor, BadDefinesAreC0112) {
    const char* bad[] = {
        "#define",
        "#define 3 x",
        "#define \"s\" x",
        "#define F(a,a) a",
        "#define F(a) #b",
        "#define F(a) #",
        "#define X ## a",
        "#define X a ##",
        "#define defined 1",
        "#define __LINE__ 3",
        "#define __FILE__ x",
        "#define X __VA_ARGS__",
        "#define F(a __VA_ARGS__",
        "#define F(a",
        "#define F(a,) a",
        "#define F(1) a",
        "#define F(__VA_ARGS__) a",
        "#define F(... x) a",
        "#undef",
        "#undef 3",
        "#undef __LINE__",
        "#undef defined",
    };
    for (const char* src : bad) {
        PP p;
        p.run(std::string(src) + "\nok");
        SCOPED_TRACE(src);
        EXPECT_EQ(p.codes(), (Strings{"C0112"}));
        EXPECT_EQ(p.text(), "ok"); // recovery: the line is dropped, the rest goes on
    }
    PP m;
    m.run("#define F(a) #b");
    EXPECT_EQ(m.first("C0112").message, "\"#\" is not followed by a macro parameter");
    EXPECT_EQ(m.first("C0112").loc.column, 14u);
}

TEST(Preprocessor, HashInObjectLikeBodyIsNotAnOperator) {
    PP p;
    p.run("#define H # x\nH");
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "# x");
}

// ============================================================ argument errors

TEST(Preprocessor, WrongArgumentCountIsC0110) {
    PP p;
    p.run("#define F(a,b) a b\nF(1) F(1,2,3) F(x, y)");
    EXPECT_EQ(p.codes(), (Strings{"C0110", "C0110"}));
    EXPECT_EQ(p.first("C0110").message, "macro \"F\" requires 2 arguments, but 1 given");
    EXPECT_EQ(p.first("C0110").loc.line, 2u);
    EXPECT_EQ(p.first("C0110").loc.column, 1u);
    EXPECT_EQ(p.text(), "x y");
    PP z;
    z.run("#define Z() 0\nZ(1)");
    EXPECT_EQ(z.codes(), (Strings{"C0110"}));
    PP v;
    v.run("#define V(a, b, ...) a\nV(1)");
    EXPECT_EQ(v.codes(), (Strings{"C0110"}));
}

TEST(Preprocessor, UnterminatedInvocationIsC0114) {
    PP p;
    p.run("#define F(a) a\nx F(1, (2)");
    EXPECT_EQ(p.codes(), (Strings{"C0114"}));
    EXPECT_EQ(p.first("C0114").message, "unterminated invocation of macro \"F\"");
    EXPECT_EQ(p.first("C0114").loc.line, 2u);
    EXPECT_EQ(p.first("C0114").loc.column, 3u);
    EXPECT_EQ(p.text(), "x");
}

TEST(Preprocessor, InvocationDoesNotCrossIncludedFileEnd) {
    PP p;
    p.files["h.h"] = "#define F(a) a\nF(1\n";
    p.run("#include \"h.h\"\n)");
    EXPECT_TRUE(p.has("C0114"));
}

// ============================================================ conditionals

TEST(Preprocessor, IfElifElse) {
    EXPECT_EQ(pp("#if 1\na\n#else\nb\n#endif"), "a");
    EXPECT_EQ(pp("#if 0\na\n#else\nb\n#endif"), "b");
    EXPECT_EQ(pp("#if 0\na\n#elif 1\nb\n#elif 1\nc\n#else\nd\n#endif"), "b");
    EXPECT_EQ(pp("#if 0\na\n#elif 0\nb\n#else\nd\n#endif"), "d");
    EXPECT_EQ(pp("#if 1\na\n#elif 1/0\nb\n#endif"),
              "a"); // #elif after a taken group: not evaluated
    EXPECT_EQ(pp("#if 0\n#if 1\nx\n#else\ny\n#endif\n#else\nz\n#endif"), "z");
}

TEST(Preprocessor, IfdefIfndefDefined) {
    const std::string pre = "#define FOO 2\n";
    EXPECT_EQ(pp(pre + "#ifdef FOO\na\n#endif\n#ifdef BAR\nb\n#endif"), "a");
    EXPECT_EQ(pp(pre + "#ifndef FOO\na\n#endif\n#ifndef BAR\nb\n#endif"), "b");
    EXPECT_EQ(ifValue("defined FOO && defined(FOO) && !defined BAR && FOO == 2", pre), "yes");
    EXPECT_EQ(ifValue("defined ( FOO )", pre), "yes");
    EXPECT_EQ(ifValue("defined __LINE__ && defined __FILE__ && defined __CGC__"), "yes");
    // `defined` produced by a macro is evaluated too (as GCC does); its operand is not
    // expanded, but a function-like macro's argument already was.
    EXPECT_EQ(ifValue("D", pre + "#define D defined(FOO)\n"), "yes");
    EXPECT_EQ(ifValue("D(BAR)", "#define D(x) defined(x)\n"), "no");
    EXPECT_EQ(ifValue("D(FOO)", pre + "#define D(x) defined(x)\n"), "error");
}

TEST(Preprocessor, SkippedGroupsIgnoreGarbage) {
    PP p;
    p.run("#if 0\n#bogus directive\n#define X (\n#include \"nope.h\"\n#error no\n#line x\n"
          "#if garbage ((\n#endif\n#else\nok\n#endif\n");
    EXPECT_TRUE(p.diags.all().empty()) << formatDiagnostics(p.diags.all(), p.sm, false);
    EXPECT_EQ(p.text(), "ok");
    EXPECT_TRUE(p.loads.empty());
}

TEST(Preprocessor, UnterminatedIfIsC0106) {
    PP p;
    p.run("a\n#if 1\nb\n  #ifdef X\nc\n");
    EXPECT_EQ(p.codes(), (Strings{"C0106", "C0106"}));
    EXPECT_EQ(p.diags.all()[0].loc.line, 2u);
    EXPECT_EQ(p.diags.all()[0].message, "unterminated #if");
    EXPECT_EQ(p.diags.all()[1].loc.line, 4u);
    EXPECT_EQ(p.diags.all()[1].loc.column, 3u);
    EXPECT_EQ(p.diags.all()[1].message, "unterminated #ifdef");
    EXPECT_EQ(p.text(), "a b");
}

TEST(Preprocessor, ConditionalsMustBalancePerFile) {
    PP p;
    p.files["open.h"] = "#if 1\n";
    p.run("#include \"open.h\"\n#endif\n");
    EXPECT_EQ(p.codes(), (Strings{"C0106", "C0107"}));
    EXPECT_EQ(p.sm.name(p.diags.all()[0].loc.file), "open.h");
}

TEST(Preprocessor, MisplacedElseEndifAreC0107) {
    for (const char* src : {"#endif", "#else", "#elif 1", "#if 1\n#else\n#else\n#endif",
                            "#if 1\n#else\n#elif 1\n#endif"}) {
        PP p;
        p.run(src);
        SCOPED_TRACE(src);
        EXPECT_EQ(p.codes(), (Strings{"C0107"}));
    }
    PP p;
    p.run("\n#endif");
    EXPECT_EQ(p.first("C0107").message, "#endif without #if");
    EXPECT_EQ(p.first("C0107").loc.line, 2u);
}

TEST(Preprocessor, ExtraTokensAreWarningC0115) {
    PP p;
    p.run("#ifdef X junk\n#endif junk\n#if 1\n#else junk\n#endif\n#undef X Y\n");
    EXPECT_EQ(p.codes(), (Strings{"C0115", "C0115", "C0115", "C0115"}));
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.diags.all()[0].message, "extra tokens at end of #ifdef directive");
}

TEST(Preprocessor, IfdefWithoutNameIsC0102) {
    PP p;
    p.run("#ifdef\n#endif\n#ifndef 3\n#endif\n");
    EXPECT_EQ(p.codes(), (Strings{"C0102", "C0102"}));
}

TEST(Preprocessor, DeeplyNestedIfs) {
    std::string s;
    const int n = 20000;
    for (int i = 0; i < n; ++i) s += i % 2 ? "#ifdef __CGC__\n" : "#if 1\n";
    s += "deep\n";
    for (int i = 0; i < n; ++i) s += "#endif\n";
    PP p;
    p.run(s);
    EXPECT_FALSE(p.diags.hasErrors());
    EXPECT_EQ(p.text(), "deep");
}

// ============================================================ #if expressions

TEST(Preprocessor, IfArithmeticAndPrecedence) {
    EXPECT_EQ(ifValue("1 + 2 * 3 == 7"), "yes");
    EXPECT_EQ(ifValue("(1 + 2) * 3 == 9"), "yes");
    EXPECT_EQ(ifValue("10 - 4 - 3 == 3"), "yes");
    EXPECT_EQ(ifValue("7 % 3 == 1 && 7 / 2 == 3"), "yes");
    EXPECT_EQ(ifValue("-7 / 2 == -3 && -7 % 2 == -1"), "yes");
    EXPECT_EQ(ifValue("(3 & 5 | 8 ^ 1) == 9"), "yes");
    EXPECT_EQ(ifValue("1 == 1 == 1"), "yes");
    EXPECT_EQ(ifValue("5 > 3 > 1"), "no");
    EXPECT_EQ(ifValue("2 <= 2 && 2 >= 2 && 1 < 2 && 2 > 1 && 1 != 2"), "yes");
    EXPECT_EQ(ifValue("~0 == -1 && -(-3) == 3 && +4 == 4 && !0 && !!5"), "yes");
    EXPECT_EQ(ifValue("0 || 2"), "yes");
    EXPECT_EQ(ifValue("0 || 0"), "no");
    EXPECT_EQ(ifValue("017 == 15 && 0x1F == 31 && 0XffU == 255"), "yes");
    EXPECT_EQ(ifValue("(2, 3) == 3"), "yes");
}

TEST(Preprocessor, IfConditionalOperator) {
    EXPECT_EQ(ifValue("(1 ? 2 : 3) == 2"), "yes");
    EXPECT_EQ(ifValue("(0 ? 2 : 3) == 3"), "yes");
    EXPECT_EQ(ifValue("(0 ? 1 : 0 ? 2 : 3) == 3"), "yes");
    EXPECT_EQ(ifValue("(1 ? -1 : 0u) > 0"), "yes"); // usual arithmetic conversions
}

TEST(Preprocessor, IfSignedAndUnsigned) {
    EXPECT_EQ(ifValue("-1 < 0"), "yes");
    EXPECT_EQ(ifValue("-1 < 0u"), "no");
    EXPECT_EQ(ifValue("0xFFFFFFFFFFFFFFFF == -1"), "yes");
    EXPECT_EQ(ifValue("18446744073709551615 == -1"), "yes");
    EXPECT_EQ(ifValue("18446744073709551615 > 0"), "yes"); // too big for int64: unsigned
    EXPECT_EQ(ifValue("~0u == 18446744073709551615"), "yes");
    EXPECT_EQ(ifValue("0x7FFFFFFFFFFFFFFF + 1 < 0"), "yes"); // wraps, no UB
    EXPECT_EQ(ifValue("-9223372036854775807 - 1 < 0"), "yes");
    EXPECT_EQ(ifValue("(-9223372036854775807 - 1) / -1 < 0"), "yes");
    EXPECT_EQ(ifValue("(-9223372036854775807 - 1) % -1 == 0"), "yes");
    EXPECT_EQ(ifValue("4294967296 * 4294967296 == 0"), "yes");
}

TEST(Preprocessor, IfShifts) {
    EXPECT_EQ(ifValue("(1 << 62) > 0 && (1 << 63) < 0"), "yes");
    EXPECT_EQ(ifValue("-16 >> 2 == -4"), "yes");
    EXPECT_EQ(ifValue("(1 << 64) == 0 && (1 << 100) == 0"), "yes");
    EXPECT_EQ(ifValue("(-1 >> 64) == -1 && (8 >> 64) == 0"), "yes");
    EXPECT_EQ(ifValue("(1 >> -1) == 2 && (8 << -2) == 2"), "yes");
    EXPECT_EQ(ifValue("(0x8000000000000000u >> 63) == 1"), "yes");
}

TEST(Preprocessor, IfIdentifiersAreZeroAndMacrosExpand) {
    EXPECT_EQ(ifValue("UNDEFINED == 0"), "yes");
    EXPECT_EQ(ifValue("UNDEFINED"), "no");
    EXPECT_EQ(ifValue("TWO * 2 == 4", "#define TWO 1+1\n"), "no"); // 1+1*2 == 3
    EXPECT_EQ(ifValue("SQ(3) == 9", "#define SQ(x) ((x)*(x))\n"), "yes");
    EXPECT_EQ(ifValue("__LINE__ == 1"), "yes");
    EXPECT_EQ(ifValue("__CGC__ == 1"), "yes");
    EXPECT_EQ(ifValue("F", "#define F(x) 1\n"), "no"); // F without ( is an identifier: 0
}

TEST(Preprocessor, IfShortCircuitSuppressesDivisionErrors) {
    EXPECT_EQ(ifValue("0 && (1 / 0)"), "no");
    EXPECT_EQ(ifValue("1 || (1 / 0)"), "yes");
    EXPECT_EQ(ifValue("1 ? 2 : (1 / 0)"), "yes");
    EXPECT_EQ(ifValue("0 ? (1 % 0) : 1"), "yes");
}

TEST(Preprocessor, BadIfExpressionsAreC0105) {
    const char* bad[] = {"",
                         "1 / 0",
                         "1 % 0",
                         "(1",
                         "1 +",
                         "1.0",
                         "\"s\"",
                         "defined",
                         "defined(",
                         "defined(X",
                         "1 2",
                         "08",
                         "99999999999999999999",
                         "a = 1",
                         "1 ? 2",
                         "x++",
                         "[1]",
                         ")",
                         "@"};
    for (const char* e : bad) {
        PP p;
        p.run(std::string("#if ") + e + "\nyes\n#else\nno\n#endif\n");
        SCOPED_TRACE(e);
        EXPECT_EQ(p.codes(), (Strings{"C0105"}));
        EXPECT_EQ(p.text(), "no"); // an erroneous #if is false
    }
    PP p;
    p.run("\n#if 1 / 0\n#endif");
    EXPECT_EQ(p.first("C0105").message, "division by zero in #if");
    EXPECT_EQ(p.first("C0105").loc.line, 2u);
    EXPECT_EQ(p.first("C0105").loc.column, 7u);
    PP e;
    e.run("#if\n#endif");
    EXPECT_EQ(e.first("C0105").message, "#if with no expression");
}

TEST(Preprocessor, IfExpressionNestingIsBounded) {
    std::string deep(20000, '(');
    deep += "1";
    deep += std::string(20000, ')');
    EXPECT_EQ(ifValue(deep), "error");
    std::string unary;
    for (int i = 0; i < 20000; ++i) unary += "- ~ ! ";
    EXPECT_EQ(ifValue(unary + "1"), "error");
    std::string ternary;
    for (int i = 0; i < 10000; ++i) ternary += "0 ? 1 : ";
    EXPECT_EQ(ifValue(ternary + "1"), "error");
    EXPECT_EQ(ifValue(std::string(100, '(') + "1" + std::string(100, ')')), "yes");
}
