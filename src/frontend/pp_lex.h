// Private lexer entry points shared by the preprocessor (streaming a file, token pasting,
// _Pragma, -E spacing) and lexFile. Not part of the frontend's public interface.
#pragma once

#include "token.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace cgc::detail {

class Lexer;

// A file's text after line splicing and CR LF folding: one byte per character, plus the
// logical offsets where a spliced physical line begins (one entry per backslash-newline).
struct LogicalSource {
    std::string text;
    std::vector<size_t> splices;
};

// `isFile`: a UTF-8 byte order mark at the start is dropped (columns of line 1 then count
// from after it, which is where an editor shows the first character).
std::shared_ptr<const LogicalSource> makeLogicalSource(std::string_view text, bool isFile);

// Tokens of one text, one at a time, so that a file is never held as a token array (a
// token costs ~70 bytes; a file of `;` would cost 70 times its size). Lexer diagnostics
// are reported as the tokens are read.
class TokenStream {
public:
    TokenStream(std::shared_ptr<const LogicalSource> src, uint32_t file, DiagnosticEngine* diags);
    ~TokenStream();
    TokenStream(TokenStream&&) noexcept;
    TokenStream& operator=(TokenStream&&) noexcept;
    // The next token; EndOfFile at the end and after it.
    Token next();
    // The same into an existing token (the preprocessor's current one), saving a move.
    void next(Token& into);

private:
    std::unique_ptr<Lexer> lexer_;
};

// Tokenizes `text` as if it were the contents of file `file` (which may be 0 for text that
// has no file, e.g. the result of a ## paste). Diagnostics go to `diags` unless it is null.
// The result ends with an EndOfFile token.
std::vector<Token> lexText(std::string_view text, uint32_t file, DiagnosticEngine* diags);

} // namespace cgc::detail
