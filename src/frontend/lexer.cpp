// Lexer for Cg / C preprocessing tokens.
//
// Design notes (why, not what):
// - Backslash-newline splicing and CR LF folding happen first, into a logical text (one
//   byte per character) plus the offsets where spliced lines begin; a forward-only cursor
//   turns an offset into the physical line and column. Every later rule then sees plain C
//   text, and locations still point at the bytes the user wrote, even when a token is
//   split across physical lines. Tokens are produced one at a time (TokenStream): the
//   preprocessor never holds a whole file as tokens, so memory follows the text, not the
//   token count (a file of `;` is a token per byte).
// - A UTF-8 byte order mark at the start of a file is not text (editors on Windows write
//   it); it is dropped, at the start of the main file and of every included file.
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

#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string_view>

namespace cgc {

using detail::LogicalSource;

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

// Splices lines and folds CR LF into LF, keeping where each physical line starts in the
// logical text (a spliced line starts mid-token), so a location costs nothing to store.
LogicalSource makeLogical(std::string_view s) {
    LogicalSource src;
    // Plain text (no CR LF, no backslash-newline) is most files: found line by line.
    bool plain = true;
    for (size_t nl = s.find('\n'); nl != std::string_view::npos && plain; nl = s.find('\n', nl + 1))
        plain = nl == 0 || (s[nl - 1] != '\r' && s[nl - 1] != '\\');
    if (plain) {
        src.text.assign(s);
        return src;
    }
    std::string& out = src.text;
    out.reserve(s.size());
    size_t i = 0, n = s.size();
    while (i < n) {
        char c = s[i];
        if (c == '\\') {
            if (i + 1 < n && s[i + 1] == '\n') {
                i += 2;
                src.splices.push_back(out.size());
                continue;
            }
            if (i + 2 < n && s[i + 1] == '\r' && s[i + 2] == '\n') {
                i += 3;
                src.splices.push_back(out.size());
                continue;
            }
        }
        if (c == '\r' && i + 1 < n && s[i + 1] == '\n') {
            out.push_back('\n');
            i += 2;
            continue;
        }
        out.push_back(c);
        ++i;
    }
    return src;
}

// Identifier characters by byte (a table: the identifier loop is the lexer's inner loop).
constexpr std::array<bool, 256> kIdentChar = [] {
    std::array<bool, 256> t{};
    for (int c = 0; c < 256; ++c)
        t[c] =
            (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || (c >= '0' && c <= '9');
    return t;
}();
bool isDigit(int c) {
    return c >= '0' && c <= '9';
}
bool isBlank(int c) { // whitespace other than a line break
    return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r';
}
bool isIdentStart(int c) {
    return c >= 0 && kIdentChar[c] && !isDigit(c);
}
bool isIdentChar(int c) { // c: a byte, or -1 past the end
    return c >= 0 && kIdentChar[c];
}
bool isHexDigit(int c) {
    return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool isFloatSuffix(int c) {
    return c == 'f' || c == 'F' || c == 'h' || c == 'H' || c == 'x' || c == 'X';
}

} // namespace

namespace detail {

class Lexer {
public:
    Lexer(std::shared_ptr<const LogicalSource> src, uint32_t file, DiagnosticEngine* diags)
        : src_(std::move(src)), text_(src_->text), file_(file), diags_(diags) {}

    // The next token into t (all of its fields set; its string keeps its buffer); EndOfFile
    // at the end (and on every call after it).
    void next(Token& t) {
        // The cursor lives in a local while blanks are skipped: as a member it was stored
        // and reloaded around every byte read (a char access may alias it).
        const size_t n = text_.size();
        const char* s = text_.data();
        size_t p = p_;
        while (p < n) {
            const unsigned char c = static_cast<unsigned char>(s[p]);
            if (c == '\n') {
                atStart_ = true;
                space_ = false;
                ++p;
                continue;
            }
            if (isBlank(c)) {
                space_ = true;
                do ++p;
                while (p < n && isBlank(static_cast<unsigned char>(s[p])));
                continue;
            }
            if (c == '/' && p + 1 < n && s[p + 1] == '/') {
                size_t nl = text_.find('\n', p);
                p = nl == std::string_view::npos ? n : nl;
                space_ = true;
                continue;
            }
            if (c == '/' && p + 1 < n && s[p + 1] == '*') {
                SourceLoc start = locAt(p);
                size_t close = text_.find("*/", p + 2);
                size_t end = close == std::string_view::npos ? n : close;
                if (text_.substr(p + 2, end - (p + 2)).find('\n') != std::string_view::npos)
                    atStart_ = true;
                p = close == std::string_view::npos ? n : close + 2;
                if (close == std::string_view::npos && diags_)
                    diags_->error("C0100", start, "unterminated comment");
                space_ = true;
                continue;
            }
            p_ = p;
            t.loc = locAt(p_);
            t.expansion = SourceLoc{};
            t.atLineStart = atStart_;
            t.leadingSpace = space_;
            atStart_ = space_ = false;
            const size_t start = p_;
            t.kind = lexOne();
            t.text.assign(s + start, p_ - start);
            return;
        }
        p_ = p;
        t.kind = TokenKind::EndOfFile;
        t.text.clear();
        t.expansion = SourceLoc{};
        if (n == 0) {
            t.loc = {file_, 1, 1};
        } else {
            SourceLoc last = locAt(n - 1);
            t.loc = text_[n - 1] == '\n' ? SourceLoc{file_, last.line + 1, 1}
                                         : SourceLoc{file_, last.line, last.column + 1};
        }
        t.atLineStart = true;
        t.leadingSpace = space_;
    }

private:
    int at(size_t i) const { return i < text_.size() ? static_cast<unsigned char>(text_[i]) : -1; }
    // Line and column of logical offset i. Tokens are located in order, so a cursor that
    // only moves forward makes locating the whole file linear.
    SourceLoc locAt(size_t i) {
        if (i < locPos_)
            locPos_ = 0, locLine_ = 1, locLineStart_ = 0, nextSplice_ = 0, nextNewline_ = kUnknown;
        const std::vector<size_t>& splices = src_->splices;
        while (true) {
            if (nextNewline_ < locPos_ || nextNewline_ == kUnknown) {
                nextNewline_ = text_.find('\n', locPos_);
                if (nextNewline_ == std::string_view::npos) nextNewline_ = text_.size();
            }
            size_t nl = nextNewline_;
            size_t nextNewlineStart = nl >= i || nl >= text_.size() ? SIZE_MAX : nl + 1;
            size_t splice = nextSplice_ < splices.size() && splices[nextSplice_] <= i
                                ? splices[nextSplice_]
                                : SIZE_MAX;
            if (nextNewlineStart == SIZE_MAX && splice == SIZE_MAX) break;
            ++locLine_;
            if (splice <= nextNewlineStart) { // a spliced line starts before the next '\n'
                locLineStart_ = locPos_ = splice;
                ++nextSplice_;
            } else {
                locLineStart_ = locPos_ = nextNewlineStart;
            }
        }
        locPos_ = i;
        return {file_, locLine_, static_cast<uint32_t>(i - locLineStart_ + 1)};
    }

    // Consumes one token starting at p_ (which is not whitespace) and returns its kind.
    TokenKind lexOne() {
        int c = at(p_);
        if (isIdentStart(c)) {
            const size_t n = text_.size();
            const char* s = text_.data();
            size_t p = p_ + 1;
            while (p < n && kIdentChar[static_cast<unsigned char>(s[p])]) ++p;
            p_ = p;
            return TokenKind::Identifier;
        }
        if (isDigit(c) || (c == '.' && isDigit(at(p_ + 1)))) return lexNumber();
        if (c == '"') return lexString();
        if (TokenKind k = lexPunctuator(c); k != TokenKind::Unknown) return k;
        ++p_;
        if (c >= 0xC0) {
            // A UTF-8 lead byte: take its continuation bytes with it.
            int more = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : 1;
            while (more-- > 0 && at(p_) >= 0x80 && at(p_) <= 0xBF) ++p_;
        }
        return TokenKind::Unknown;
    }

    // A punctuator starting with c (maximal munch), consumed; Unknown (nothing consumed) if c
    // starts none. A switch on the first character: scanning the whole punctuator table per
    // token was most of the lexer's time.
    TokenKind lexPunctuator(int c) {
        auto take = [&](size_t length, TokenKind k) {
            p_ += length;
            return k;
        };
        const int c1 = at(p_ + 1);
        switch (c) {
        case '(':
            return take(1, TokenKind::LParen);
        case ')':
            return take(1, TokenKind::RParen);
        case '[':
            return take(1, TokenKind::LBracket);
        case ']':
            return take(1, TokenKind::RBracket);
        case '{':
            return take(1, TokenKind::LBrace);
        case '}':
            return take(1, TokenKind::RBrace);
        case ';':
            return take(1, TokenKind::Semicolon);
        case ',':
            return take(1, TokenKind::Comma);
        case '?':
            return take(1, TokenKind::Question);
        case '.':
            return take(1, TokenKind::Dot);
        case '~':
            return take(1, TokenKind::Tilde);
        case ':':
            return c1 == ':' ? take(2, TokenKind::ColonColon) : take(1, TokenKind::Colon);
        case '#':
            return c1 == '#' ? take(2, TokenKind::HashHash) : take(1, TokenKind::Hash);
        case '+':
            return c1 == '+'   ? take(2, TokenKind::PlusPlus)
                   : c1 == '=' ? take(2, TokenKind::PlusEqual)
                               : take(1, TokenKind::Plus);
        case '-':
            return c1 == '-'   ? take(2, TokenKind::MinusMinus)
                   : c1 == '=' ? take(2, TokenKind::MinusEqual)
                               : take(1, TokenKind::Minus);
        case '&':
            return c1 == '&'   ? take(2, TokenKind::AmpAmp)
                   : c1 == '=' ? take(2, TokenKind::AmpEqual)
                               : take(1, TokenKind::Amp);
        case '|':
            return c1 == '|'   ? take(2, TokenKind::PipePipe)
                   : c1 == '=' ? take(2, TokenKind::PipeEqual)
                               : take(1, TokenKind::Pipe);
        case '*':
            return c1 == '=' ? take(2, TokenKind::StarEqual) : take(1, TokenKind::Star);
        case '/':
            return c1 == '=' ? take(2, TokenKind::SlashEqual) : take(1, TokenKind::Slash);
        case '%':
            return c1 == '=' ? take(2, TokenKind::PercentEqual) : take(1, TokenKind::Percent);
        case '^':
            return c1 == '=' ? take(2, TokenKind::CaretEqual) : take(1, TokenKind::Caret);
        case '!':
            return c1 == '=' ? take(2, TokenKind::BangEqual) : take(1, TokenKind::Bang);
        case '=':
            return c1 == '=' ? take(2, TokenKind::EqualEqual) : take(1, TokenKind::Equal);
        case '<':
            if (c1 == '<')
                return at(p_ + 2) == '=' ? take(3, TokenKind::LessLessEqual)
                                         : take(2, TokenKind::LessLess);
            return c1 == '=' ? take(2, TokenKind::LessEqual) : take(1, TokenKind::Less);
        case '>':
            if (c1 == '>')
                return at(p_ + 2) == '=' ? take(3, TokenKind::GreaterGreaterEqual)
                                         : take(2, TokenKind::GreaterGreater);
            return c1 == '=' ? take(2, TokenKind::GreaterEqual) : take(1, TokenKind::Greater);
        default:
            return TokenKind::Unknown;
        }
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
        while (p_ < text_.size()) {
            int c = at(p_);
            if (c == '"') {
                ++p_;
                closed = true;
                break;
            }
            if (c == '\n') break;
            if (c == '\\' && p_ + 1 < text_.size() && at(p_ + 1) != '\n') {
                p_ += 2;
                continue;
            }
            ++p_;
        }
        if (!closed && diags_) diags_->error("C0101", start, "unterminated string literal");
        return TokenKind::StringLiteral;
    }

    std::shared_ptr<const LogicalSource> src_;
    std::string_view text_;
    uint32_t file_;
    DiagnosticEngine* diags_;
    size_t p_ = 0;
    bool atStart_ = true, space_ = false;
    // locAt's cursor: a position it has located, its line and where that line starts.
    // nextNewline_: the first '\n' at or after locPos_ (text size if none), so a long line
    // is searched once, not once per token.
    static constexpr size_t kUnknown = SIZE_MAX;
    size_t locPos_ = 0, locLineStart_ = 0, nextSplice_ = 0, nextNewline_ = kUnknown;
    uint32_t locLine_ = 1;
};

} // namespace detail

namespace detail {

std::shared_ptr<const LogicalSource> makeLogicalSource(std::string_view text, bool isFile) {
    constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
    if (isFile && text.substr(0, kUtf8Bom.size()) == kUtf8Bom) text.remove_prefix(kUtf8Bom.size());
    return std::make_shared<const LogicalSource>(makeLogical(text));
}

TokenStream::TokenStream(std::shared_ptr<const LogicalSource> src, uint32_t file,
                         DiagnosticEngine* diags)
    : lexer_(std::make_unique<Lexer>(std::move(src), file, diags)) {}
TokenStream::~TokenStream() = default;
TokenStream::TokenStream(TokenStream&&) noexcept = default;
TokenStream& TokenStream::operator=(TokenStream&&) noexcept = default;

Token TokenStream::next() {
    Token t;
    lexer_->next(t);
    return t;
}

void TokenStream::next(Token& into) {
    lexer_->next(into);
}

std::vector<Token> lexText(std::string_view text, uint32_t file, DiagnosticEngine* diags) {
    TokenStream stream(makeLogicalSource(text, false), file, diags);
    std::vector<Token> toks;
    do toks.push_back(stream.next());
    while (toks.back().kind != TokenKind::EndOfFile);
    return toks;
}

} // namespace detail

std::vector<Token> lexFile(const SourceManager& sm, uint32_t file, DiagnosticEngine& diags) {
    detail::TokenStream stream(detail::makeLogicalSource(sm.text(file), true), file, &diags);
    std::vector<Token> toks;
    do toks.push_back(stream.next());
    while (toks.back().kind != TokenKind::EndOfFile);
    return toks;
}

} // namespace cgc
