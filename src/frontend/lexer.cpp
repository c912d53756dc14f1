// Lexer for Cg / C preprocessing tokens.
//
// Design notes (why, not what):
// - Backslash-newline splicing and CR LF folding happen first, into an array of logical
//   characters that remember their physical line and column. Every later rule then sees
//   plain C text, and locations still point at the bytes the user wrote, even when a
//   token is split across physical lines.
// - A lone CR is whitespace, not a line break, so our line numbers always agree with
//   SourceManager::lineText (which only counts '\n').
// - Numbers follow the C literal grammar rather than the looser pp-number rule: Cg code
//   writes 1.0h, 2x, 3f. Anything that glues letters onto a number in a way no literal
//   allows (`123abc`, `1.0ff`) becomes one Unknown token, so the parser reports it once
//   and the preprocessor can still stringize it; no error here, because the text may sit
//   in a group that #if skips.
// - Non-ASCII bytes only matter outside comments and strings; there each UTF-8 sequence
//   becomes one Unknown token so the parser's message quotes a whole character.
// - Every loop step consumes at least one byte, so no input (NUL, truncated UTF-8, a lone
//   backslash at end of file) can hang the lexer.
#include "lexer.h"

#include "pp_lex.h"

#include <cstring>

namespace cgc {

const char* tokenKindSpelling(TokenKind k) {
    switch (k) {
    case TokenKind::EndOfFile:
        return "end of file";
    case TokenKind::Identifier:
        return "identifier";
    case TokenKind::IntLiteral:
        return "integer constant";
    case TokenKind::FloatLiteral:
        return "floating-point constant";
    case TokenKind::StringLiteral:
        return "string literal";
    case TokenKind::LParen:
        return "(";
    case TokenKind::RParen:
        return ")";
    case TokenKind::LBracket:
        return "[";
    case TokenKind::RBracket:
        return "]";
    case TokenKind::LBrace:
        return "{";
    case TokenKind::RBrace:
        return "}";
    case TokenKind::Semicolon:
        return ";";
    case TokenKind::Comma:
        return ",";
    case TokenKind::Colon:
        return ":";
    case TokenKind::Question:
        return "?";
    case TokenKind::Dot:
        return ".";
    case TokenKind::Plus:
        return "+";
    case TokenKind::Minus:
        return "-";
    case TokenKind::Star:
        return "*";
    case TokenKind::Slash:
        return "/";
    case TokenKind::Percent:
        return "%";
    case TokenKind::PlusPlus:
        return "++";
    case TokenKind::MinusMinus:
        return "--";
    case TokenKind::Amp:
        return "&";
    case TokenKind::Pipe:
        return "|";
    case TokenKind::Caret:
        return "^";
    case TokenKind::Tilde:
        return "~";
    case TokenKind::Bang:
        return "!";
    case TokenKind::AmpAmp:
        return "&&";
    case TokenKind::PipePipe:
        return "||";
    case TokenKind::Less:
        return "<";
    case TokenKind::Greater:
        return ">";
    case TokenKind::LessEqual:
        return "<=";
    case TokenKind::GreaterEqual:
        return ">=";
    case TokenKind::EqualEqual:
        return "==";
    case TokenKind::BangEqual:
        return "!=";
    case TokenKind::LessLess:
        return "<<";
    case TokenKind::GreaterGreater:
        return ">>";
    case TokenKind::Equal:
        return "=";
    case TokenKind::PlusEqual:
        return "+=";
    case TokenKind::MinusEqual:
        return "-=";
    case TokenKind::StarEqual:
        return "*=";
    case TokenKind::SlashEqual:
        return "/=";
    case TokenKind::PercentEqual:
        return "%=";
    case TokenKind::AmpEqual:
        return "&=";
    case TokenKind::PipeEqual:
        return "|=";
    case TokenKind::CaretEqual:
        return "^=";
    case TokenKind::LessLessEqual:
        return "<<=";
    case TokenKind::GreaterGreaterEqual:
        return ">>=";
    case TokenKind::ColonColon:
        return "::";
    case TokenKind::Hash:
        return "#";
    case TokenKind::HashHash:
        return "##";
    case TokenKind::Unknown:
        return "unknown character";
    }
    return "token";
}

namespace {

struct LChar {
    char c;
    uint32_t line;
    uint32_t column;
};

// Splices lines and folds CR LF into LF; columns are 1-based byte offsets in the line.
std::vector<LChar> logicalChars(std::string_view s) {
    std::vector<LChar> out;
    out.reserve(s.size());
    uint32_t line = 1, col = 1;
    size_t i = 0, n = s.size();
    while (i < n) {
        char c = s[i];
        if (c == '\\') {
            if (i + 1 < n && s[i + 1] == '\n') {
                i += 2, ++line, col = 1;
                continue;
            }
            if (i + 2 < n && s[i + 1] == '\r' && s[i + 2] == '\n') {
                i += 3, ++line, col = 1;
                continue;
            }
        }
        if (c == '\r' && i + 1 < n && s[i + 1] == '\n') {
            out.push_back({'\n', line, col});
            i += 2, ++line, col = 1;
            continue;
        }
        out.push_back({c, line, col});
        if (c == '\n') {
            ++line, col = 1;
        } else {
            ++col;
        }
        ++i;
    }
    return out;
}

struct Punct {
    const char* text;
    TokenKind kind;
};

// Longest first, so the first match is the maximal munch.
const Punct kPuncts[] = {
    {"<<=", TokenKind::LessLessEqual},
    {">>=", TokenKind::GreaterGreaterEqual},
    {"++", TokenKind::PlusPlus},
    {"--", TokenKind::MinusMinus},
    {"&&", TokenKind::AmpAmp},
    {"||", TokenKind::PipePipe},
    {"<=", TokenKind::LessEqual},
    {">=", TokenKind::GreaterEqual},
    {"==", TokenKind::EqualEqual},
    {"!=", TokenKind::BangEqual},
    {"<<", TokenKind::LessLess},
    {">>", TokenKind::GreaterGreater},
    {"+=", TokenKind::PlusEqual},
    {"-=", TokenKind::MinusEqual},
    {"*=", TokenKind::StarEqual},
    {"/=", TokenKind::SlashEqual},
    {"%=", TokenKind::PercentEqual},
    {"&=", TokenKind::AmpEqual},
    {"|=", TokenKind::PipeEqual},
    {"^=", TokenKind::CaretEqual},
    {"::", TokenKind::ColonColon},
    {"##", TokenKind::HashHash},
    {"(", TokenKind::LParen},
    {")", TokenKind::RParen},
    {"[", TokenKind::LBracket},
    {"]", TokenKind::RBracket},
    {"{", TokenKind::LBrace},
    {"}", TokenKind::RBrace},
    {";", TokenKind::Semicolon},
    {",", TokenKind::Comma},
    {":", TokenKind::Colon},
    {"?", TokenKind::Question},
    {".", TokenKind::Dot},
    {"+", TokenKind::Plus},
    {"-", TokenKind::Minus},
    {"*", TokenKind::Star},
    {"/", TokenKind::Slash},
    {"%", TokenKind::Percent},
    {"&", TokenKind::Amp},
    {"|", TokenKind::Pipe},
    {"^", TokenKind::Caret},
    {"~", TokenKind::Tilde},
    {"!", TokenKind::Bang},
    {"<", TokenKind::Less},
    {">", TokenKind::Greater},
    {"=", TokenKind::Equal},
    {"#", TokenKind::Hash},
};

bool isIdentStart(int c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isDigit(int c) {
    return c >= '0' && c <= '9';
}
bool isIdentChar(int c) {
    return isIdentStart(c) || isDigit(c);
}
bool isHexDigit(int c) {
    return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool isFloatSuffix(int c) {
    return c == 'f' || c == 'F' || c == 'h' || c == 'H' || c == 'x' || c == 'X';
}

class Lexer {
public:
    Lexer(std::string_view text, uint32_t file, DiagnosticEngine* diags)
        : chars_(logicalChars(text)), file_(file), diags_(diags) {}

    std::vector<Token> run() {
        std::vector<Token> toks;
        bool atStart = true, space = false;
        const size_t n = chars_.size();
        while (p_ < n) {
            int c = at(p_);
            if (c == '\n') {
                atStart = true;
                space = false;
                ++p_;
                continue;
            }
            if (c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r') {
                space = true;
                ++p_;
                continue;
            }
            if (c == '/' && at(p_ + 1) == '/') {
                while (p_ < n && at(p_) != '\n') ++p_;
                space = true;
                continue;
            }
            if (c == '/' && at(p_ + 1) == '*') {
                SourceLoc start = locAt(p_);
                p_ += 2;
                bool closed = false;
                while (p_ < n) {
                    if (at(p_) == '*' && at(p_ + 1) == '/') {
                        p_ += 2;
                        closed = true;
                        break;
                    }
                    if (at(p_) == '\n') atStart = true;
                    ++p_;
                }
                if (!closed && diags_) diags_->error("C0100", start, "unterminated comment");
                space = true;
                continue;
            }
            Token t;
            t.loc = locAt(p_);
            t.atLineStart = atStart;
            t.leadingSpace = space;
            atStart = space = false;
            size_t start = p_;
            t.kind = lexOne();
            t.text.reserve(p_ - start);
            for (size_t i = start; i < p_; ++i) t.text += chars_[i].c;
            toks.push_back(std::move(t));
        }
        Token eof;
        eof.kind = TokenKind::EndOfFile;
        if (chars_.empty()) {
            eof.loc = {file_, 1, 1};
        } else {
            const LChar& last = chars_.back();
            eof.loc = last.c == '\n' ? SourceLoc{file_, last.line + 1, 1}
                                     : SourceLoc{file_, last.line, last.column + 1};
        }
        eof.atLineStart = true;
        eof.leadingSpace = space;
        toks.push_back(std::move(eof));
        return toks;
    }

private:
    int at(size_t i) const {
        return i < chars_.size() ? static_cast<unsigned char>(chars_[i].c) : -1;
    }
    SourceLoc locAt(size_t i) const { return {file_, chars_[i].line, chars_[i].column}; }

    // Consumes one token starting at p_ (which is not whitespace) and returns its kind.
    TokenKind lexOne() {
        int c = at(p_);
        if (isIdentStart(c)) {
            while (isIdentChar(at(p_))) ++p_;
            return TokenKind::Identifier;
        }
        if (isDigit(c) || (c == '.' && isDigit(at(p_ + 1)))) return lexNumber();
        if (c == '"') return lexString();
        for (const Punct& pu : kPuncts) {
            size_t len = std::strlen(pu.text);
            bool match = true;
            for (size_t k = 0; k < len && match; ++k) match = at(p_ + k) == pu.text[k];
            if (match) {
                p_ += len;
                return pu.kind;
            }
        }
        ++p_;
        if (c >= 0xC0) {
            // A UTF-8 lead byte: take its continuation bytes with it.
            int more = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : 1;
            while (more-- > 0 && at(p_) >= 0x80 && at(p_) <= 0xBF) ++p_;
        }
        return TokenKind::Unknown;
    }

    // Cg_language.txt's integer suffixes: a size letter (i int, l long, s short, t char), or
    // u (unsigned) optionally followed by one.
    void lexIntSuffix() {
        auto sizeLetter = [](int c) {
            return c == 'i' || c == 'I' || c == 'l' || c == 'L' || c == 's' || c == 'S' ||
                   c == 't' || c == 'T';
        };
        if (at(p_) == 'u' || at(p_) == 'U') ++p_;
        if (sizeLetter(at(p_))) ++p_;
    }

    TokenKind lexNumber() {
        bool isFloat = false, bad = false;
        if (at(p_) == '0' && (at(p_ + 1) == 'x' || at(p_ + 1) == 'X')) {
            p_ += 2;
            size_t digits = p_;
            while (isHexDigit(at(p_))) ++p_;
            if (p_ == digits) bad = true;
            lexIntSuffix();
        } else {
            while (isDigit(at(p_))) ++p_;
            if (at(p_) == '.') {
                isFloat = true;
                ++p_;
                while (isDigit(at(p_))) ++p_;
            }
            if (at(p_) == 'e' || at(p_) == 'E') {
                size_t q = p_ + 1;
                if (at(q) == '+' || at(q) == '-') ++q;
                if (isDigit(at(q))) {
                    isFloat = true;
                    p_ = q;
                    while (isDigit(at(p_))) ++p_;
                }
            }
            if (isFloatSuffix(at(p_))) {
                isFloat = true;
                ++p_;
            } else if (!isFloat) {
                lexIntSuffix();
            }
        }
        if (isIdentChar(at(p_))) {
            bad = true;
            while (isIdentChar(at(p_))) ++p_;
        }
        if (bad) return TokenKind::Unknown;
        return isFloat ? TokenKind::FloatLiteral : TokenKind::IntLiteral;
    }

    TokenKind lexString() {
        SourceLoc start = locAt(p_);
        ++p_;
        bool closed = false;
        while (p_ < chars_.size()) {
            int c = at(p_);
            if (c == '"') {
                ++p_;
                closed = true;
                break;
            }
            if (c == '\n') break;
            if (c == '\\' && p_ + 1 < chars_.size() && at(p_ + 1) != '\n') {
                p_ += 2;
                continue;
            }
            ++p_;
        }
        if (!closed && diags_) diags_->error("C0101", start, "unterminated string literal");
        return TokenKind::StringLiteral;
    }

    std::vector<LChar> chars_;
    uint32_t file_;
    DiagnosticEngine* diags_;
    size_t p_ = 0;
};

} // namespace

namespace detail {
std::vector<Token> lexText(std::string_view text, uint32_t file, DiagnosticEngine* diags) {
    return Lexer(text, file, diags).run();
}
} // namespace detail

std::vector<Token> lexFile(const SourceManager& sm, uint32_t file, DiagnosticEngine& diags) {
    return detail::lexText(sm.text(file), file, &diags);
}

} // namespace cgc
