// Lexer unit tests: token kinds and spellings, locations and line flags, comments,
// splicing, line endings, error codes, and robustness on arbitrary bytes.
#include "frontend/lexer.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

using namespace cgc;

namespace {

struct Lexed {
    SourceManager sm;
    DiagnosticEngine diags;
    uint32_t file = 0;
    std::vector<Token> toks;

    explicit Lexed(std::string text, std::string name = "test.cg") {
        file = sm.addFile(std::move(name), std::move(text));
        toks = lexFile(sm, file, diags);
    }
    // Tokens without the final EndOfFile.
    size_t count() const { return toks.size() - 1; }
    std::vector<std::string> texts() const {
        std::vector<std::string> r;
        for (const Token& t : toks)
            if (t.kind != TokenKind::EndOfFile) r.push_back(t.text);
        return r;
    }
    std::vector<TokenKind> kinds() const {
        std::vector<TokenKind> r;
        for (const Token& t : toks)
            if (t.kind != TokenKind::EndOfFile) r.push_back(t.kind);
        return r;
    }
    std::vector<std::string> codes() const {
        std::vector<std::string> r;
        for (const Diagnostic& d : diags.all()) r.push_back(d.code);
        return r;
    }
};

using Strings = std::vector<std::string>;
using Kinds = std::vector<TokenKind>;

} // namespace

TEST(Lexer, EmptyFileIsJustEndOfFile) {
    Lexed l("");
    ASSERT_EQ(l.toks.size(), 1u);
    EXPECT_EQ(l.toks[0].kind, TokenKind::EndOfFile);
    EXPECT_EQ(l.toks[0].loc.file, l.file);
    EXPECT_EQ(l.toks[0].loc.line, 1u);
    EXPECT_EQ(l.toks[0].loc.column, 1u);
    EXPECT_TRUE(l.toks[0].atLineStart);
    EXPECT_FALSE(l.diags.hasErrors());
}

TEST(Lexer, EndOfFileLocation) {
    Lexed a("x\n");
    EXPECT_EQ(a.toks.back().loc.line, 2u);
    EXPECT_EQ(a.toks.back().loc.column, 1u);
    Lexed b("abc");
    EXPECT_EQ(b.toks.back().loc.line, 1u);
    EXPECT_EQ(b.toks.back().loc.column, 4u);
}

TEST(Lexer, Identifiers) {
    Lexed l("float4x3 _a1 b __VA_ARGS__ x_y_9");
    EXPECT_EQ(l.texts(), (Strings{"float4x3", "_a1", "b", "__VA_ARGS__", "x_y_9"}));
    for (TokenKind k : l.kinds()) EXPECT_EQ(k, TokenKind::Identifier);
    EXPECT_TRUE(l.toks[0].isIdent("float4x3"));
}

TEST(Lexer, IntegerLiterals) {
    Lexed l("12 0x1F 017 7u 0XffU 0 42U");
    EXPECT_EQ(l.texts(), (Strings{"12", "0x1F", "017", "7u", "0XffU", "0", "42U"}));
    for (TokenKind k : l.kinds()) EXPECT_EQ(k, TokenKind::IntLiteral);
}

TEST(Lexer, IntegerSizeAndUnsignedSuffixes) {
    // Cg_language.txt: i int, l long, s short, t char, u unsigned (optionally then i l s t).
    Lexed l("5s 6ul 7t 8i 9l 10us 11UT 0x1Fu 0x10L 012ui");
    EXPECT_EQ(l.texts(),
              (Strings{"5s", "6ul", "7t", "8i", "9l", "10us", "11UT", "0x1Fu", "0x10L", "012ui"}));
    for (TokenKind k : l.kinds()) EXPECT_EQ(k, TokenKind::IntLiteral);
    // A size letter before u, two size letters, or one after a float are not literals.
    Lexed bad("2lu 3ss 1.5s 4uis");
    for (TokenKind k : bad.kinds()) EXPECT_EQ(k, TokenKind::Unknown);
}

TEST(Lexer, FloatLiterals) {
    Lexed l("1.0 .5 1. 1e3 1.5e-3 2.f 1.0h 3x 3f 2h 1E+2F 0.5H 7X .25e1x");
    EXPECT_EQ(l.texts(), (Strings{"1.0", ".5", "1.", "1e3", "1.5e-3", "2.f", "1.0h", "3x", "3f",
                                  "2h", "1E+2F", "0.5H", "7X", ".25e1x"}));
    for (TokenKind k : l.kinds()) EXPECT_EQ(k, TokenKind::FloatLiteral);
}

TEST(Lexer, NumberFollowedByPunctuation) {
    Lexed l("1..2 a.b 1.0.x 3+4 1e+ x");
    EXPECT_EQ(l.texts(),
              (Strings{"1.", ".2", "a", ".", "b", "1.0", ".", "x", "3", "+", "4", "1e", "+", "x"}));
    EXPECT_EQ(l.toks[0].kind, TokenKind::FloatLiteral);
    EXPECT_EQ(l.toks[1].kind, TokenKind::FloatLiteral);
    EXPECT_EQ(l.toks[11].kind, TokenKind::Unknown); // "1e": exponent without digits
}

TEST(Lexer, MalformedNumbersAreSingleUnknownTokens) {
    Lexed l("123abc 1.0ff 0x 2uu 0x1G");
    EXPECT_EQ(l.texts(), (Strings{"123abc", "1.0ff", "0x", "2uu", "0x1G"}));
    for (TokenKind k : l.kinds()) EXPECT_EQ(k, TokenKind::Unknown);
    EXPECT_FALSE(l.diags.hasErrors()); // the parser reports them
}

TEST(Lexer, StringLiteralsWithEscapes) {
    Lexed l(R"("abc" "a\"b\\" "x\ny" "" "tab\t")");
    EXPECT_EQ(l.texts(), (Strings{R"("abc")", R"("a\"b\\")", R"("x\ny")", R"("")", R"("tab\t")"}));
    for (TokenKind k : l.kinds()) EXPECT_EQ(k, TokenKind::StringLiteral);
    EXPECT_FALSE(l.diags.hasErrors());
}

TEST(Lexer, UnterminatedStringIsC0101) {
    Lexed l("a \"abc\nb");
    EXPECT_EQ(l.codes(), (Strings{"C0101"}));
    EXPECT_EQ(l.diags.all()[0].loc.line, 1u);
    EXPECT_EQ(l.diags.all()[0].loc.column, 3u);
    EXPECT_EQ(l.diags.all()[0].message, "unterminated string literal");
    EXPECT_EQ(l.texts(), (Strings{"a", "\"abc", "b"}));
    EXPECT_TRUE(l.toks[2].atLineStart);
    Lexed eof("\"abc\\");
    EXPECT_EQ(eof.codes(), (Strings{"C0101"}));
}

TEST(Lexer, EveryPunctuator) {
    Lexed l("( ) [ ] { } ; , : ? . + - * / % ++ -- & | ^ ~ ! && || < > <= >= == != << >> = += -= "
            "*= /= %= &= |= ^= <<= >>= :: # ##");
    Kinds want = {TokenKind::LParen,
                  TokenKind::RParen,
                  TokenKind::LBracket,
                  TokenKind::RBracket,
                  TokenKind::LBrace,
                  TokenKind::RBrace,
                  TokenKind::Semicolon,
                  TokenKind::Comma,
                  TokenKind::Colon,
                  TokenKind::Question,
                  TokenKind::Dot,
                  TokenKind::Plus,
                  TokenKind::Minus,
                  TokenKind::Star,
                  TokenKind::Slash,
                  TokenKind::Percent,
                  TokenKind::PlusPlus,
                  TokenKind::MinusMinus,
                  TokenKind::Amp,
                  TokenKind::Pipe,
                  TokenKind::Caret,
                  TokenKind::Tilde,
                  TokenKind::Bang,
                  TokenKind::AmpAmp,
                  TokenKind::PipePipe,
                  TokenKind::Less,
                  TokenKind::Greater,
                  TokenKind::LessEqual,
                  TokenKind::GreaterEqual,
                  TokenKind::EqualEqual,
                  TokenKind::BangEqual,
                  TokenKind::LessLess,
                  TokenKind::GreaterGreater,
                  TokenKind::Equal,
                  TokenKind::PlusEqual,
                  TokenKind::MinusEqual,
                  TokenKind::StarEqual,
                  TokenKind::SlashEqual,
                  TokenKind::PercentEqual,
                  TokenKind::AmpEqual,
                  TokenKind::PipeEqual,
                  TokenKind::CaretEqual,
                  TokenKind::LessLessEqual,
                  TokenKind::GreaterGreaterEqual,
                  TokenKind::ColonColon,
                  TokenKind::Hash,
                  TokenKind::HashHash};
    EXPECT_EQ(l.kinds(), want);
    for (const Token& t : l.toks) {
        if (t.kind == TokenKind::EndOfFile) continue;
        EXPECT_EQ(t.text, tokenKindSpelling(t.kind));
    }
}

TEST(Lexer, MaximalMunch) {
    Lexed l("a<<=b>>=c:::d###e+++f----g&&&h|||i");
    EXPECT_EQ(l.texts(),
              (Strings{"a", "<<=", "b",  ">>=", "c", "::", ":", "d", "##", "#", "e", "++",
                       "+", "f",   "--", "--",  "g", "&&", "&", "h", "||", "|", "i"}));
    Lexed m("x<<y>>=z<=w");
    EXPECT_EQ(m.texts(), (Strings{"x", "<<", "y", ">>=", "z", "<=", "w"}));
}

TEST(Lexer, Comments) {
    Lexed l("a // line comment ***\nb /* block */ c/**/d");
    EXPECT_EQ(l.texts(), (Strings{"a", "b", "c", "d"}));
    EXPECT_TRUE(l.toks[1].atLineStart);
    EXPECT_TRUE(l.toks[2].leadingSpace);
    EXPECT_TRUE(l.toks[3].leadingSpace); // a comment is whitespace
    EXPECT_FALSE(l.diags.hasErrors());
}

TEST(Lexer, NewlineInBlockCommentEndsTheLine) {
    Lexed l("a /* one\n two */ b");
    ASSERT_EQ(l.count(), 2u);
    EXPECT_TRUE(l.toks[1].atLineStart);
    EXPECT_EQ(l.toks[1].loc.line, 2u);
    EXPECT_EQ(l.toks[1].loc.column, 9u);
    Lexed m("a /* one */ b");
    EXPECT_FALSE(m.toks[1].atLineStart);
}

TEST(Lexer, CommentsDoNotNest) {
    Lexed l("/* a /* b */ c */");
    EXPECT_EQ(l.texts(), (Strings{"c", "*", "/"}));
}

TEST(Lexer, UnterminatedBlockCommentIsC0100) {
    Lexed l("x\n  /* never closed\n more");
    EXPECT_EQ(l.codes(), (Strings{"C0100"}));
    EXPECT_EQ(l.diags.all()[0].loc.line, 2u);
    EXPECT_EQ(l.diags.all()[0].loc.column, 3u);
    EXPECT_EQ(l.diags.all()[0].message, "unterminated comment");
    EXPECT_EQ(l.texts(), (Strings{"x"}));
    EXPECT_EQ(l.toks.back().kind, TokenKind::EndOfFile);
}

TEST(Lexer, CommentMarkersInsideStringsAreText) {
    Lexed l(R"("// not a comment" "/* nor this */")");
    EXPECT_EQ(l.texts(), (Strings{R"("// not a comment")", R"("/* nor this */")"}));
}

TEST(Lexer, LineSplicing) {
    Lexed l("ab\\\ncd e\\\n  f");
    EXPECT_EQ(l.texts(), (Strings{"abcd", "e", "f"}));
    EXPECT_EQ(l.toks[0].loc.line, 1u);
    EXPECT_EQ(l.toks[0].loc.column, 1u);
    EXPECT_EQ(l.toks[1].loc.line, 2u);
    EXPECT_EQ(l.toks[1].loc.column, 4u);
    EXPECT_FALSE(l.toks[2].atLineStart); // the splice joined the lines
    EXPECT_EQ(l.toks[2].loc.line, 3u);
    EXPECT_EQ(l.toks[2].loc.column, 3u);
}

TEST(Lexer, SplicedDirectiveStaysOneLine) {
    Lexed l("#define X \\\n  1\ny");
    EXPECT_EQ(l.texts(), (Strings{"#", "define", "X", "1", "y"}));
    EXPECT_TRUE(l.toks[0].atLineStart);
    EXPECT_FALSE(l.toks[3].atLineStart);
    EXPECT_TRUE(l.toks[4].atLineStart);
    EXPECT_EQ(l.toks[4].loc.line, 3u);
}

TEST(Lexer, SpliceInsideTokensAndComments) {
    Lexed l("<\\\n<= // comment \\\n still comment\nz \"st\\\nr\"");
    EXPECT_EQ(l.texts(), (Strings{"<<=", "z", "\"str\""}));
    EXPECT_EQ(l.toks[1].loc.line, 4u);
}

TEST(Lexer, CrLfLineEndings) {
    Lexed l("a\r\n  b\r\n#x \\\r\n y\r\n");
    EXPECT_EQ(l.texts(), (Strings{"a", "b", "#", "x", "y"}));
    EXPECT_EQ(l.toks[1].loc.line, 2u);
    EXPECT_EQ(l.toks[1].loc.column, 3u);
    EXPECT_TRUE(l.toks[1].atLineStart);
    EXPECT_TRUE(l.toks[2].atLineStart);
    EXPECT_FALSE(l.toks[4].atLineStart);
    EXPECT_EQ(l.toks[4].loc.line, 4u);
    EXPECT_EQ(l.toks.back().loc.line, 5u);
    // The lines agree with SourceManager's.
    EXPECT_EQ(l.sm.lineText(l.file, l.toks[1].loc.line), "  b");
}

TEST(Lexer, LoneCarriageReturnIsWhitespace) {
    Lexed l("a\rb");
    EXPECT_EQ(l.texts(), (Strings{"a", "b"}));
    EXPECT_EQ(l.toks[1].loc.line, 1u);
    EXPECT_TRUE(l.toks[1].leadingSpace);
}

TEST(Lexer, LocationsAndFlags) {
    Lexed l("float x;\n\tint  y = 3;\n\n  z\n");
    ASSERT_EQ(l.count(), 9u);
    struct Want {
        const char* text;
        uint32_t line, col;
        bool atStart, space;
    };
    Want want[] = {
        {"float", 1, 1, true, false}, {"x", 1, 7, false, true},   {";", 1, 8, false, false},
        {"int", 2, 2, true, true},    {"y", 2, 7, false, true},   {"=", 2, 9, false, true},
        {"3", 2, 11, false, true},    {";", 2, 12, false, false}, {"z", 4, 3, true, true}};
    for (size_t i = 0; i < 9; ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(l.toks[i].text, want[i].text);
        EXPECT_EQ(l.toks[i].loc.file, l.file);
        EXPECT_EQ(l.toks[i].loc.line, want[i].line);
        EXPECT_EQ(l.toks[i].loc.column, want[i].col);
        EXPECT_EQ(l.toks[i].atLineStart, want[i].atStart);
        EXPECT_EQ(l.toks[i].leadingSpace, want[i].space);
        EXPECT_FALSE(l.toks[i].expansion.valid());
    }
}

TEST(Lexer, NonAsciiOutsideCommentsIsUnknown) {
    // "é" is 2 bytes, "中" is 3 bytes in UTF-8.
    Lexed l("a \xC3\xA9 \xE4\xB8\xAD\xE6\x96\x87 b \xFF");
    EXPECT_EQ(l.texts(), (Strings{"a", "\xC3\xA9", "\xE4\xB8\xAD", "\xE6\x96\x87", "b", "\xFF"}));
    EXPECT_EQ(l.kinds(), (Kinds{TokenKind::Identifier, TokenKind::Unknown, TokenKind::Unknown,
                                TokenKind::Unknown, TokenKind::Identifier, TokenKind::Unknown}));
    EXPECT_EQ(l.toks[4].loc.column, 13u); // columns count bytes, like the caret printer
    EXPECT_FALSE(l.diags.hasErrors());
}

TEST(Lexer, Utf8InCommentsAndStringsIsFine) {
    Lexed l("// 顶点着色器：绿色\nfloat4 c; /* 注释\n 第二行 */ \"颜色\"");
    EXPECT_EQ(l.texts(), (Strings{"float4", "c", ";", "\"颜色\""}));
    EXPECT_FALSE(l.diags.hasErrors());
}

TEST(Lexer, StrayAsciiCharactersAreUnknown) {
    Lexed l("@ $ ` ' \\ x");
    EXPECT_EQ(l.texts(), (Strings{"@", "$", "`", "'", "\\", "x"}));
    for (size_t i = 0; i < 5; ++i) EXPECT_EQ(l.toks[i].kind, TokenKind::Unknown);
    Lexed end("a\\");
    EXPECT_EQ(end.texts(), (Strings{"a", "\\"}));
}

TEST(Lexer, NulBytesAreUnknownTokens) {
    std::string s = "a";
    s += '\0';
    s += "b";
    Lexed l(s);
    ASSERT_EQ(l.count(), 3u);
    EXPECT_EQ(l.toks[1].kind, TokenKind::Unknown);
    EXPECT_EQ(l.toks[1].text, std::string(1, '\0'));
}

TEST(Lexer, TruncatedUtf8AtEndOfFile) {
    Lexed l("x \xE4\xB8");
    EXPECT_EQ(l.texts(), (Strings{"x", "\xE4\xB8"}));
}

TEST(Lexer, TokenKindSpellings) {
    EXPECT_STREQ(tokenKindSpelling(TokenKind::LessLessEqual), "<<=");
    EXPECT_STREQ(tokenKindSpelling(TokenKind::Identifier), "identifier");
    EXPECT_STREQ(tokenKindSpelling(TokenKind::EndOfFile), "end of file");
    EXPECT_STREQ(tokenKindSpelling(TokenKind::HashHash), "##");
}

TEST(Lexer, RandomBytesNeverCrashOrHang) {
    std::mt19937 rng(12345);
    const char alphabet[] = "/*\\\"\n\r \t#.0123456789eExXuUfFhH_abc+-<>=&|:'\0\x80\xC3\xE4\xFF";
    for (int iter = 0; iter < 300; ++iter) {
        std::string s;
        size_t len = rng() % 400;
        for (size_t i = 0; i < len; ++i) {
            if (rng() % 4 == 0)
                s += static_cast<char>(rng() % 256);
            else
                s += alphabet[rng() % (sizeof(alphabet) - 1)];
        }
        Lexed l(s);
        ASSERT_FALSE(l.toks.empty());
        EXPECT_EQ(l.toks.back().kind, TokenKind::EndOfFile);
        EXPECT_LE(l.count(), s.size());
        for (const Token& t : l.toks) {
            if (t.kind == TokenKind::EndOfFile) continue;
            EXPECT_FALSE(t.text.empty());
            EXPECT_GE(t.loc.line, 1u);
            EXPECT_GE(t.loc.column, 1u);
        }
    }
}

TEST(Lexer, LargeInputIsLinear) {
    std::string s;
    for (int i = 0; i < 20000; ++i) s += "float4 x" + std::to_string(i) + " = 1.0h; // c\n";
    Lexed l(s);
    EXPECT_EQ(l.count(), 20000u * 5);
    EXPECT_EQ(l.toks[5].loc.line, 2u);
}
