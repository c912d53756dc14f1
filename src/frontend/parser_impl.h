// The Parser class, shared by the parser's files (parser.cpp: words, recovery, entry points;
// parser_declarations.cpp, parser_statements.cpp, parser_expressions.cpp, parser_state_syntax.cpp:
// one grammar area each). A private header, so the grammar is split by area while the class and
// its token helpers stay declared in one place; parser.cpp's design note covers the whole parser.
#pragma once

#include "parser.h"

#include "glsl_spellings.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace cgc {
namespace parser_detail {

using namespace ast;

struct ParseError {}; // thrown after the error is reported; caught at a recovery point

// A fixed set of words, built by the compiler: the parser asks about almost every identifier
// token, and almost none is in the set, so the first byte and the length (a bit each) answer
// for most words, and the few words that share an initial are compared. Built at compile time
// from a space-separated list (`constexpr WordSet<N> s("a b c")`, at most N words), so a cold
// process neither runs code nor touches writable pages to build one.
template <size_t Capacity> class WordSet {
public:
    consteval explicit WordSet(std::string_view list) {
        while (!list.empty()) {
            size_t end = list.find(' ');
            add(list.substr(0, end));
            if (end == std::string_view::npos) break;
            list.remove_prefix(end + 1);
        }
        size_t i = 0;
        for (size_t c = 0; c <= kInitials; ++c) {
            while (i < size_ && static_cast<unsigned char>(words_[i][0]) < c) ++i;
            start_[c] = static_cast<uint16_t>(i);
        }
    }
    constexpr size_t count(std::string_view w) const {
        if (w.empty() || !(lengths_ & lengthBit(w.size())) ||
            static_cast<unsigned char>(w[0]) >= kInitials)
            return 0;
        const auto c = static_cast<unsigned char>(w[0]);
        for (size_t i = start_[c]; i < start_[c + 1]; ++i)
            if (words_[i] == w) return 1;
        return 0;
    }

private:
    static constexpr size_t kInitials = 128; // the words are ASCII
    static constexpr uint64_t lengthBit(size_t n) { return uint64_t{1} << (n < 63 ? n : 63); }
    // Keeps words_[0, size_) ordered by initial (an insertion sort; duplicates and empty
    // words dropped). More than Capacity words, or a non-ASCII initial, fail to compile.
    consteval void add(std::string_view w) {
        if (w.empty()) return;
        if (static_cast<unsigned char>(w[0]) >= kInitials) throw "WordSet: a non-ASCII word";
        for (size_t i = 0; i < size_; ++i)
            if (words_[i] == w) return;
        if (size_ == Capacity) throw "WordSet: more words than its capacity";
        size_t at = size_++;
        for (; at > 0 && words_[at - 1][0] > w[0]; --at) words_[at] = words_[at - 1];
        words_[at] = w;
        lengths_ |= lengthBit(w.size());
    }
    std::array<std::string_view, Capacity> words_{}; // [0, size_), by initial
    size_t size_ = 0;
    std::array<uint16_t, kInitials + 1> start_{}; // words_[start_[c], start_[c + 1]): initial c
    uint64_t lengths_ = 0;
};

// Words with a meaning in the grammar; never identifiers.
bool isKeyword(std::string_view w);
// Words that may begin a declaration (besides type names).
bool isDeclKeyword(std::string_view w);
bool isStmtKeyword(std::string_view w);

enum class Reserved { No, Unsupported, CgFX };

// Reserved words Cg does not implement (parser.cpp).
Reserved reservedKind(std::string_view w);

std::optional<AssignOp> assignOpFor(TokenKind k);

struct BinaryInfo {
    int prec = 0; // 0: not a binary operator
    BinaryOp op = BinaryOp::Add;
};

// C's binary precedence, loosest (1) to tightest (10).
BinaryInfo binaryInfo(TokenKind k);

TopLevel topLevel(TopLevel::Kind kind);

class Parser {
public:
    Parser(const std::vector<Token>& tokens, DiagnosticEngine& diags, const ParserOptions& opts)
        : toks_(tokens), diags_(diags), opts_(opts) {
        if (!toks_.empty() && toks_.back().is(TokenKind::EndOfFile)) {
            eof_ = toks_.back();
        } else {
            eof_.kind = TokenKind::EndOfFile;
            if (!toks_.empty()) {
                eof_.loc = toks_.back().loc;
                eof_.expansion = toks_.back().expansion;
            }
        }
    }

    std::unique_ptr<TranslationUnit> run();

private:
    // ------------------------------------------------------------ tokens
    const Token& peek(size_t k = 0) const {
        size_t i = pos_ + k;
        return i < toks_.size() ? toks_[i] : eof_;
    }
    bool at(TokenKind k) const { return peek().is(k); }
    bool atWord(const char* w) const { return peek().isIdent(w); }
    const Token& next() {
        const Token& t = peek();
        if (t.is(TokenKind::EndOfFile)) return t;
        ++pos_;
        if (t.is(TokenKind::LParen) || t.is(TokenKind::LBracket) || t.is(TokenKind::LBrace))
            ++open_;
        else if ((t.is(TokenKind::RParen) || t.is(TokenKind::RBracket) ||
                  t.is(TokenKind::RBrace)) &&
                 open_ > 0)
            --open_;
        return t;
    }
    bool accept(TokenKind k) {
        if (!at(k)) return false;
        next();
        return true;
    }
    bool acceptWord(const char* w) {
        if (!atWord(w)) return false;
        next();
        return true;
    }
    const Token& expect(TokenKind k) {
        if (!at(k)) {
            if (k == TokenKind::Semicolon) missingSemicolonAtLineEnd();
            unexpected(peek());
        }
        return next();
    }
    // `struct S { ... }` then a declaration (or the end of the file) on a later line: the `;`
    // after the `}` is missing, not a declarator.
    void checkSemicolonAfterStruct() {
        const Token& t = peek();
        if (t.is(TokenKind::EndOfFile) ||
            (t.is(TokenKind::Identifier) && (isTypeName(t) || isKeyword(t.text))))
            missingSemicolonAtLineEnd();
    }
    // A `;` missing at the end of a line is reported there, after the line's last token,
    // not at the first token of the next line (which is where the parser notices it).
    void missingSemicolonAtLineEnd() {
        if (pos_ == 0 || pos_ > toks_.size()) return;
        const Token& prev = toks_[pos_ - 1];
        const Token& cur = peek();
        if (prev.expansion.valid() || !prev.loc.valid() || cur.is(TokenKind::Unknown)) return;
        bool laterLine = cur.is(TokenKind::EndOfFile) || cur.expansion.valid() ||
                         cur.loc.file != prev.loc.file || cur.loc.line > prev.loc.line;
        if (!laterLine) return;
        size_t i = indexOf(cur);
        if (i == lastErrorAt_) return;
        lastErrorAt_ = i;
        SourceLoc end = prev.loc;
        end.column += static_cast<uint32_t>(prev.text.size());
        diags_.report(Severity::Error, "C0000", end,
                      "syntax error, expected ';' at the end of the line (before " +
                          (cur.is(TokenKind::EndOfFile) ? std::string("the end of the file")
                                                        : "\"" + cur.text + "\"") +
                          ")");
        throw ParseError{};
    }
    bool stopped() const { return diags_.reachedErrorLimit(); }

    // ------------------------------------------------------------ diagnostics
    size_t indexOf(const Token& t) const {
        if (&t == &eof_) return toks_.size(); // the synthetic end of file
        return static_cast<size_t>(&t - toks_.data());
    }
    // Reports unless an error was already reported at this token.
    [[gnu::cold]] void report(const Token& t, const char* code, const std::string& msg) {
        size_t i = indexOf(t);
        if (i == lastErrorAt_) return;
        lastErrorAt_ = i;
        diags_.report(Severity::Error, code, t.loc, msg, t.expansion);
    }
    [[noreturn]] void fail(const Token& t, const char* code, const std::string& msg) {
        report(t, code, msg);
        throw ParseError{};
    }
    static std::string tokenText(const Token& t) {
        return t.is(TokenKind::EndOfFile) ? "<EOF>" : t.text;
    }
    // How an unexpected token is named: by kind for names and constants, quoted otherwise.
    std::string describe(const Token& t) const {
        switch (t.kind) {
        case TokenKind::EndOfFile:
            return "$end";
        case TokenKind::IntLiteral:
            return "integer constant";
        case TokenKind::FloatLiteral:
            return "floating point constant";
        case TokenKind::StringLiteral:
            return "string constant";
        case TokenKind::Identifier:
            if (isTypeName(t)) return "type name";
            if (isKeyword(t.text) || reservedKind(t.text) != Reserved::No)
                return "'" + t.text + "'";
            return "identifier";
        default:
            return "'" + t.text + "'";
        }
    }
    std::string unexpectedMessage(const Token& t) const {
        if (t.is(TokenKind::Unknown)) {
            bool number = !t.text.empty() && t.text[0] >= '0' && t.text[0] <= '9';
            return std::string("syntax error, ") +
                   (number ? "invalid numeric constant" : "illegal character") + " at token \"" +
                   t.text + "\"";
        }
        return "syntax error, unexpected " + describe(t) + " at token \"" + tokenText(t) + "\"";
    }
    [[noreturn]] void unexpected(const Token& t) {
        checkReserved(t);
        fail(t, "C0000", unexpectedMessage(t));
    }
    // A declaration needs a type here and `t` is not one.
    [[noreturn]] void typeExpected(const Token& t) {
        checkReserved(t);
        if (t.is(TokenKind::EndOfFile) || t.is(TokenKind::Unknown)) unexpected(t);
        fail(t, "C0501", "type name expected at token \"" + t.text + "\"");
    }
    // Reserved words Cg does not implement are reported as such wherever they appear.
    void checkReserved(const Token& t) {
        if (!t.is(TokenKind::Identifier)) return;
        switch (reservedKind(t.text)) {
        case Reserved::No:
            return;
        case Reserved::Unsupported:
            fail(t, "C0502", "\"" + t.text + "\" is reserved and not supported");
        case Reserved::CgFX:
            fail(t, "C0502", "\"" + t.text + "\" is CgFX syntax, which is not supported here");
        }
    }
    void recover(size_t start, int startOpen);

    // ------------------------------------------------------------ scopes and words
    // Each scope maps a name to whether it names a type (struct, interface, typedef) or
    // something else (variable, parameter, function) that hides an outer type name.
    // One map from a name to its declarations, innermost last, and per open scope the
    // names it declared (popped with it): a question about a name is one hash lookup however
    // many scopes are open (a lookup per open scope ran for each identifier looked at).
    class Scopes {
    public:
        struct Declaration {
            size_t depth; // 0: the predefined names
            bool isType;
        };
        void push() { declared_.emplace_back(); }
        void pop() {
            for (Entry* e : declared_.back()) e->second.pop_back();
            declared_.pop_back();
        }
        void declare(const std::string& name, bool isType) {
            Entry& e = *names_.try_emplace(name).first;
            size_t depth = declared_.size() - 1;
            if (!e.second.empty() && e.second.back().depth == depth) {
                e.second.back().isType = isType;
                return;
            }
            e.second.push_back({depth, isType});
            declared_.back().push_back(&e);
        }
        // The innermost declaration of the name; null if none is open.
        const Declaration* innermost(const std::string& name) const {
            auto it = names_.find(name);
            return it == names_.end() || it->second.empty() ? nullptr : &it->second.back();
        }

    private:
        using Entry = std::pair<const std::string, std::vector<Declaration>>;
        std::unordered_map<std::string, std::vector<Declaration>> names_; // nodes never move
        std::vector<std::vector<Entry*>> declared_;
    };
    struct ScopeGuard {
        Parser* p;
        explicit ScopeGuard(Parser* parser) : p(parser) {
            if (p) p->scopes_.push();
        }
        ~ScopeGuard() {
            if (p) p->scopes_.pop();
        }
        ScopeGuard(const ScopeGuard&) = delete;
        ScopeGuard& operator=(const ScopeGuard&) = delete;
    };
    void declare(const std::string& name, bool isType) {
        if (!name.empty()) scopes_.declare(name, isType);
    }
    bool isUserType(const std::string& name) const {
        const Scopes::Declaration* d = scopes_.innermost(name);
        return d && d->isType;
    }
    bool isDeclaredName(const std::string& name) const { return scopes_.innermost(name); }
    bool isTypeName(const Token& t) const {
        if (!t.is(TokenKind::Identifier)) return false;
        if (isBuiltinTypeName(t.text)) return !(t.text == "sampler" && isHiddenType(t.text));
        // isUserType || isGlslTypeWord, with one lookup of the name.
        if (const Scopes::Declaration* d = scopes_.innermost(t.text)) return d->isType;
        return cgTypeForGlslType(t.text).has_value();
    }
    // ------------------------------------------------------------ compat syntax
    // (docs/compatibility.md; the GLSL spellings' table is glsl_spellings.h)
    // A name declared as something other than a type in the innermost scope that knows it
    // (`float sampler = 1;` hides the type word `sampler`).
    bool isHiddenType(const std::string& name) const {
        const Scopes::Declaration* d = scopes_.innermost(name);
        return d && !d->isType;
    }
    // `vec4`, `mat3` ... where the program declares nothing of that name.
    bool isGlslTypeWord(const std::string& word) const {
        return !isDeclaredName(word) && cgTypeForGlslType(word).has_value();
    }
    // The Cg type word for a type-name token (warning C7504 for a GLSL spelling).
    std::string typeWord(const Token& t);
    Expr* parseArrayConstructor();
    Stmt* parseDiscard();
    void parseInterpolationModifier(std::string& semantic);
    bool isTypeStart(const Token& t) const {
        return isTypeName(t) || t.isIdent("struct") || t.isIdent("interface");
    }
    // An identifier that may name a new variable, function, struct or typedef.
    bool isNameToken(const Token& t) const {
        return t.is(TokenKind::Identifier) && !isKeyword(t.text) &&
               (!isBuiltinTypeName(t.text) || t.text == "sampler") &&
               reservedKind(t.text) == Reserved::No;
    }
    const Token& expectName() {
        const Token& t = peek();
        if (!isNameToken(t)) unexpected(t);
        return next();
    }
    // A struct, interface or typedef name: not `sampler`, which stays the type word where no
    // variable or function hides it.
    const Token& expectTypeName() {
        if (peek().text == "sampler") unexpected(peek());
        return expectName();
    }
    bool isDeclarationStart() const {
        const Token& t = peek();
        if (!t.is(TokenKind::Identifier)) return false;
        if (isDeclKeyword(t.text) || atPreciseSpecifier() || atAttribArray()) return true;
        if (atUndeclaredTypeUse()) return true; // `vertout OUT;` (parse_stage_syntax.inc)
        return isTypeName(t) && !peek(1).is(TokenKind::LParen);
    }

    // Counts one level of nesting for as long as it lives.
    struct DepthGuard {
        Parser& p;
        explicit DepthGuard(Parser& parser) : p(parser) {
            if (p.depth_ >= p.opts_.maxNestingDepth) {
                p.tooDeep_ = true;
                p.fail(p.peek(), "C0503", "nesting too deep");
            }
            ++p.depth_;
        }
        ~DepthGuard() { --p.depth_; }
        DepthGuard(const DepthGuard&) = delete;
        DepthGuard& operator=(const DepthGuard&) = delete;
    };

    template <typename T, typename... Args> T* make(SourceLoc loc, Args&&... args) {
        return tu_->context.make<T>(loc, std::forward<Args>(args)...);
    }

    // ------------------------------------------------------------ grammar
    void parseExternalDeclaration();
    std::vector<TypedefDecl*> parseTypedef(bool allowList);
    void parseDeclSpecifiers(Qualifiers& q, bool& packed);
    TypeSpec parseTypeSpecifier();
    void parseStructDefinition(TypeSpec& ts, const std::string& name, SourceLoc nameLoc,
                               bool isInterface);
    void parseConstantBuffer(const Qualifiers& q);
    void parseStructSpecifier(TypeSpec& ts);
    void parseStructMember(StructDecl* s);
    FunctionDecl* parseFunctionRest(const Qualifiers& q, const TypeSpec& ret, StructDecl* owner);
    void parseParameterList(std::vector<VarDecl*>& params);
    VarDecl* parseParameter();
    void parseInitDeclarators(const Qualifiers& q, const TypeSpec& ts, VarDecl::Scope scope,
                              std::vector<VarDecl*>& out);
    VarDecl* parseInitDeclarator(const Qualifiers& q, const TypeSpec& ts, VarDecl::Scope scope);
    void parseDeclaratorTail(VarDecl* v);
    void parseArraySuffixes(std::vector<Expr*>& dims);
    void parseBinding(VarDecl* v);
    void parseRegister(VarDecl* v);
    void parseStateBinding(VarDecl* v);
    std::vector<Annotation> parseAnnotations();
    Expr* parseInitializer();
    // CgFX (ParserOptions::effects)
    void parseTechnique();
    void parseStateBlock(std::vector<StateAssignment>& out);
    StateAssignment parseStateAssignment();
    void skipBalancedUntilSemicolon();
    bool skipEffectDeclaration();
    // Standard-library names usable without a declaration
    bool isPredefinedUse(const std::string& name) const;
    void usePredefinedStruct(const std::string& name, SourceLoc loc);
    Expr* parseGlstate(const Token& first);
    Expr* parseBraceInitializer();

    Stmt* parseStatement();
    BlockStmt* parseCompound(bool newScope);
    DeclStmt* parseDeclaration();
    Stmt* parseIf();
    Stmt* parseFor();
    Stmt* parseWhile();
    Stmt* parseDo();
    Stmt* parseReturn();

    Expr* parseExpression();
    Expr* parseAssignment();
    Expr* parseConditional();
    Expr* parseBinary(int minPrec);
    Expr* parseUnary();
    Expr* parsePostfix();
    Expr* parsePrimary();
    void parseArguments(std::vector<Expr*>& args,
                        std::vector<CallExpr::ArgSemantic>* semantics = nullptr);
    // Whole-file syntax (parse_stage_syntax.inc)
    struct DeclPrefixes {
        std::vector<FunctionDecl::Prefix> profiles, modifiers;
        bool empty() const { return profiles.empty() && modifiers.empty(); }
    };
    size_t identifierRun() const;
    bool atUndeclaredTypeUse() const;
    bool atAttribArray() const;
    bool atPreciseSpecifier() const;
    DeclPrefixes parseDeclPrefixes();
    void rejectDeclPrefixes(const DeclPrefixes& prefixes);
    void parseAttribArray(TypeSpec& ts);
    void parseArgumentSemantic(std::vector<CallExpr::ArgSemantic>& semantics, size_t argIndex);
    void parseCompileValue(StateAssignment& st);
    bool parseCompiledProgramVar();
    std::string programReference(size_t begin, size_t end) const;
    void usePredefinedConnector(StructDecl* s, SourceLoc loc);
    Expr* makeIntLiteral(const Token& t);
    bool afterMinus(const Token& t) {
        size_t i = indexOf(t);
        return i > 0 && i < toks_.size() && toks_[i - 1].is(TokenKind::Minus);
    }
    Expr* makeFloatLiteral(const Token& t);

    const std::vector<Token>& toks_;
    Token eof_;
    DiagnosticEngine& diags_;
    ParserOptions opts_;
    std::unique_ptr<TranslationUnit> tu_;
    Scopes scopes_;                    // depth 0: the predefined names
    std::vector<TopLevel> predefined_; // synthesized declarations, placed before the file's
    std::unordered_map<std::string, VarDecl*> glstateVars_;
    std::unordered_set<std::string> predefinedStructs_;
    std::unordered_set<size_t> checkedIntLiterals_; // reported once, even when re-parsed
    size_t pos_ = 0;
    int open_ = 0;         // brackets of any kind currently open
    int depth_ = 0;        // DepthGuard levels
    bool tooDeep_ = false; // the error being recovered from is C0503
    size_t lastErrorAt_ = SIZE_MAX;
};

} // namespace parser_detail
} // namespace cgc
