// Private to the preprocessor: the #if constant-expression evaluator.
//
// Design notes (why, not what):
// - Values are (bits, unsigned?) pairs in 64 bits, as C99 6.10.1 says (intmax_t and
//   uintmax_t). Arithmetic is done on the unsigned bits so that signed overflow wraps
//   instead of being undefined behaviour in the compiler itself; INT64_MIN / -1 and
//   out-of-range shifts get explicit answers rather than a trap.
// - Operands that C does not evaluate (the right of a short-circuited && / ||, the unused
//   arm of ?:) are still parsed but report no division by zero.
// - Recursion depth (one level per parenthesis, unary operator or chained ?:) is bounded
//   so that `((((...` or `- - - -...` cannot overflow the stack; the bound is far above
//   anything a real shader writes.
// - Header-only so preprocessor.cpp stays within its size budget; include it from one
//   translation unit only.
#pragma once

#include "token.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace cgc::detail {

struct PPValue {
    uint64_t bits = 0;
    bool isUnsigned = false;
};

class PPExprEvaluator {
public:
    static constexpr int kMaxDepth = 256;

    // `defined` must already be resolved: the caller has to do it while expanding, because
    // its operand must not be macro-expanded.
    PPExprEvaluator(const std::vector<Token>& toks, SourceLoc directiveLoc, DiagnosticEngine& diags)
        : toks_(toks), dirLoc_(directiveLoc), diags_(diags) {}

    // The value, or nullopt after reporting one C0105 error.
    std::optional<PPValue> run() {
        if (toks_.empty()) {
            fail(nullptr, "#if with no expression");
            return std::nullopt;
        }
        PPValue v = comma();
        if (!failed_ && pos_ < toks_.size())
            fail(&toks_[pos_], "missing binary operator before \"" + toks_[pos_].text + "\"");
        if (failed_) return std::nullopt;
        return v;
    }

private:
    struct DepthGuard {
        PPExprEvaluator& e;
        explicit DepthGuard(PPExprEvaluator& ev) : e(ev) {
            if (++e.depth_ > kMaxDepth) e.fail(e.peek(), "#if expression is nested too deeply");
        }
        ~DepthGuard() { --e.depth_; }
    };

    const Token* peek() const { return pos_ < toks_.size() ? &toks_[pos_] : nullptr; }
    bool peekIs(TokenKind k) const { return pos_ < toks_.size() && toks_[pos_].kind == k; }

    [[gnu::cold]] void fail(const Token* at, const std::string& msg) {
        if (failed_) return;
        failed_ = true;
        if (at)
            diags_.report(Severity::Error, "C0105", at->loc, msg, at->expansion);
        else
            diags_.report(Severity::Error, "C0105", dirLoc_, msg);
    }

    static PPValue sval(int64_t v) { return {static_cast<uint64_t>(v), false}; }
    static int64_t s(const PPValue& v) { return static_cast<int64_t>(v.bits); }

    PPValue comma() {
        PPValue v = cond();
        while (!failed_ && peekIs(TokenKind::Comma)) {
            ++pos_;
            v = cond();
        }
        return v;
    }

    PPValue cond() {
        if (failed_) return {};
        PPValue c = binary(1);
        if (failed_ || !peekIs(TokenKind::Question)) return c;
        ++pos_;
        bool saved = evaluating_;
        evaluating_ = saved && c.bits != 0;
        PPValue a = comma();
        if (!failed_ && !peekIs(TokenKind::Colon)) fail(peek(), "expected \":\" in #if expression");
        if (failed_) return {};
        ++pos_;
        evaluating_ = saved && c.bits == 0;
        DepthGuard g(*this); // `a ? b : c ? d : ...` recurses here
        PPValue b = cond();
        evaluating_ = saved;
        bool u = a.isUnsigned || b.isUnsigned;
        return {c.bits != 0 ? a.bits : b.bits, u};
    }

    static int precedence(TokenKind k) {
        switch (k) {
        case TokenKind::PipePipe:
            return 1;
        case TokenKind::AmpAmp:
            return 2;
        case TokenKind::Pipe:
            return 3;
        case TokenKind::Caret:
            return 4;
        case TokenKind::Amp:
            return 5;
        case TokenKind::EqualEqual:
        case TokenKind::BangEqual:
            return 6;
        case TokenKind::Less:
        case TokenKind::Greater:
        case TokenKind::LessEqual:
        case TokenKind::GreaterEqual:
            return 7;
        case TokenKind::LessLess:
        case TokenKind::GreaterGreater:
            return 8;
        case TokenKind::Plus:
        case TokenKind::Minus:
            return 9;
        case TokenKind::Star:
        case TokenKind::Slash:
        case TokenKind::Percent:
            return 10;
        default:
            return 0;
        }
    }

    PPValue binary(int minPrec) {
        PPValue lhs = unary();
        while (!failed_ && pos_ < toks_.size()) {
            const Token& opTok = toks_[pos_];
            int prec = precedence(opTok.kind);
            if (prec == 0 || prec < minPrec) break;
            ++pos_;
            if (opTok.kind == TokenKind::AmpAmp || opTok.kind == TokenKind::PipePipe) {
                bool isAnd = opTok.kind == TokenKind::AmpAmp;
                bool saved = evaluating_;
                if (isAnd ? lhs.bits == 0 : lhs.bits != 0) evaluating_ = false;
                PPValue rhs = binary(prec + 1);
                evaluating_ = saved;
                bool r =
                    isAnd ? (lhs.bits != 0 && rhs.bits != 0) : (lhs.bits != 0 || rhs.bits != 0);
                lhs = sval(r ? 1 : 0);
                continue;
            }
            PPValue rhs = binary(prec + 1);
            if (failed_) break;
            lhs = apply(opTok, lhs, rhs);
        }
        return lhs;
    }

    PPValue shift(PPValue a, PPValue b, bool left) {
        // Negative counts shift the other way; counts of 64 or more shift everything out.
        uint64_t count;
        if (!b.isUnsigned && s(b) < 0) {
            left = !left;
            count = s(b) == INT64_MIN ? 64 : static_cast<uint64_t>(-s(b));
        } else {
            count = b.bits;
        }
        if (count >= 64) {
            if (left || a.isUnsigned || s(a) >= 0) return {0, a.isUnsigned};
            return {~uint64_t{0}, false};
        }
        if (left) return {a.bits << count, a.isUnsigned};
        if (a.isUnsigned) return {a.bits >> count, true};
        return sval(s(a) >> count);
    }

    PPValue apply(const Token& op, PPValue a, PPValue b) {
        bool u = a.isUnsigned || b.isUnsigned;
        switch (op.kind) {
        case TokenKind::Plus:
            return {a.bits + b.bits, u};
        case TokenKind::Minus:
            return {a.bits - b.bits, u};
        case TokenKind::Star:
            return {a.bits * b.bits, u};
        case TokenKind::Slash:
        case TokenKind::Percent: {
            bool div = op.kind == TokenKind::Slash;
            if (b.bits == 0) {
                if (evaluating_)
                    fail(&op, div ? "division by zero in #if" : "modulo by zero in #if");
                return {0, u};
            }
            if (u) return {div ? a.bits / b.bits : a.bits % b.bits, true};
            if (s(b) == -1) return div ? PPValue{0 - a.bits, false} : sval(0);
            return sval(div ? s(a) / s(b) : s(a) % s(b));
        }
        case TokenKind::LessLess:
            return shift(a, b, true);
        case TokenKind::GreaterGreater:
            return shift(a, b, false);
        case TokenKind::Less:
            return sval(u ? a.bits < b.bits : s(a) < s(b));
        case TokenKind::Greater:
            return sval(u ? a.bits > b.bits : s(a) > s(b));
        case TokenKind::LessEqual:
            return sval(u ? a.bits <= b.bits : s(a) <= s(b));
        case TokenKind::GreaterEqual:
            return sval(u ? a.bits >= b.bits : s(a) >= s(b));
        case TokenKind::EqualEqual:
            return sval(a.bits == b.bits);
        case TokenKind::BangEqual:
            return sval(a.bits != b.bits);
        case TokenKind::Amp:
            return {a.bits & b.bits, u};
        case TokenKind::Pipe:
            return {a.bits | b.bits, u};
        case TokenKind::Caret:
            return {a.bits ^ b.bits, u};
        default:
            return a;
        }
    }

    PPValue unary() {
        DepthGuard g(*this);
        if (failed_) return {};
        if (pos_ >= toks_.size()) {
            fail(nullptr, "#if expression ends unexpectedly");
            return {};
        }
        const Token& t = toks_[pos_];
        switch (t.kind) {
        case TokenKind::Plus:
            ++pos_;
            return unary();
        case TokenKind::Minus: {
            ++pos_;
            PPValue v = unary();
            return {0 - v.bits, v.isUnsigned};
        }
        case TokenKind::Tilde: {
            ++pos_;
            PPValue v = unary();
            return {~v.bits, v.isUnsigned};
        }
        case TokenKind::Bang: {
            ++pos_;
            PPValue v = unary();
            return sval(v.bits == 0 ? 1 : 0);
        }
        default:
            return primary();
        }
    }

    PPValue primary() {
        const Token& t = toks_[pos_];
        switch (t.kind) {
        case TokenKind::IntLiteral:
            ++pos_;
            return intValue(t);
        case TokenKind::Identifier:
            ++pos_;
            return sval(0); // C99 6.10.1p4: identifiers are 0
        case TokenKind::LParen: {
            ++pos_;
            PPValue v = comma();
            if (!failed_ && !peekIs(TokenKind::RParen))
                fail(peek() ? peek() : &t, "missing \")\" in #if expression");
            if (!failed_) ++pos_;
            return v;
        }
        case TokenKind::FloatLiteral:
            fail(&t, "floating-point constant \"" + t.text + "\" in #if expression");
            return {};
        case TokenKind::StringLiteral:
            fail(&t, "string literal " + t.text + " in #if expression");
            return {};
        default:
            fail(&t, "invalid token \"" + t.text + "\" in #if expression");
            return {};
        }
    }

    PPValue intValue(const Token& t) {
        std::string_view s = t.text;
        bool u = false;
        // Suffixes as the lexer takes them: [u] then a size letter (i l s t), either case.
        while (!s.empty() && std::strchr("uUiIlLsStT", s.back()) != nullptr) {
            if (s.back() == 'u' || s.back() == 'U') u = true;
            s.remove_suffix(1);
        }
        unsigned base = 10;
        if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
            base = 16;
            s.remove_prefix(2);
        } else if (s.size() > 1 && s[0] == '0') {
            base = 8;
            s.remove_prefix(1);
        }
        uint64_t v = 0;
        for (char c : s) {
            unsigned d = c >= '0' && c <= '9'   ? unsigned(c - '0')
                         : c >= 'a' && c <= 'f' ? unsigned(c - 'a' + 10)
                         : c >= 'A' && c <= 'F' ? unsigned(c - 'A' + 10)
                                                : 99;
            if (d >= base) {
                fail(&t, "invalid digit in integer constant \"" + t.text + "\"");
                return {};
            }
            if (v > (UINT64_MAX - d) / base) {
                fail(&t, "integer constant \"" + t.text + "\" is too large");
                return {};
            }
            v = v * base + d;
        }
        // A constant that does not fit intmax_t is unsigned (GCC does the same for decimal).
        if (v > static_cast<uint64_t>(INT64_MAX)) u = true;
        return {v, u};
    }

    const std::vector<Token>& toks_;
    SourceLoc dirLoc_;
    DiagnosticEngine& diags_;
    size_t pos_ = 0;
    int depth_ = 0;
    bool failed_ = false;
    bool evaluating_ = true;
};

} // namespace cgc::detail
