// Recursive-descent parser for Cg (User's Manual, Appendix A), in the style of chibicc:
// one function per grammar rule, each preceded by the rule it implements.
//
// Design notes (why, not what):
// - Words. The lexer yields Identifier for every word, so the parser classifies them:
//   keywords (if, struct, uniform, ...), built-in type words (isBuiltinTypeName), user type
//   names (struct/interface/typedef names, tracked in a scope stack so `S x;` and `(S)x`
//   parse, and a variable of the same name shadows a type as in C), reserved words Cg does
//   not implement (C0502), and plain identifiers.
// - Declarations versus expressions are told apart by at most three tokens of lookahead:
//   a statement starting with a qualifier, `struct`, `typedef` or a type name not followed
//   by `(` is a declaration; `float4(...)` is a constructor; `( type )` or `( type [` opens
//   a cast. There is no backtracking, so parsing is linear in the number of tokens.
// - Errors. A syntax error is reported at the offending token (never consumed) and then
//   thrown as ParseError, unwinding to the nearest recovery point: the statement loop of a
//   block, the member loop of a struct, or the top-level loop. recover() skips from there to
//   a `;` or past a balanced `{...}` group at the nesting level where the failed construct
//   began (so an error inside a parameter list skips the whole function), or stops before a
//   `}` that closes the enclosing block, or before a line-initial word that starts a new
//   declaration or statement. Each recovery consumes at least one token, at most one error
//   is reported per token, and parsing stops at the diagnostics' error limit, so any token
//   sequence terminates with a bounded number of errors.
// - Depth. Every recursive rule (statement, assignment expression, prefix operator or cast,
//   conditional, brace list, struct) holds a DepthGuard; past ParserOptions::maxNestingDepth
//   it reports C0503 and unwinds, so 100000 nested parentheses cannot overflow the stack.
// - Locations. Nodes carry the user location (Token::userLoc()) of their first token;
//   declarations (VarDecl, FunctionDecl, StructDecl, TypedefDecl) carry their name's.
//   Diagnostics carry the spelling location plus the macro expansion site, which the
//   printer turns into "at the use, in expansion of a macro defined here".
// - Shape. A struct declared alone (`struct S {...};`) is a TopLevel::Struct / DeclStmt::
//   structDecl; a struct written in a declaration with declarators (`struct S {...} v;`) is
//   reachable only through each declarator's TypeSpec::structDef (all share one node).
//   `typedef float A, B;` at file scope gives one TopLevel per name.
//
// - Whole files. Syntax of other stages and profiles (profile names and primitive modifiers
//   before a function, AttribArray<T>, emitVertex(x : SEM), precise, undeclared type names,
//   CgFX compiled-program variables) is in parse_stage_syntax.inc, with its design note.
// - Files. The Parser class is declared in parser_impl.h; its rules are split by grammar area
//   into parser_declarations.cpp, parser_statements.cpp, parser_expressions.cpp and
//   parser_state_syntax.cpp (OpenGL state, CgFX). This file keeps the word classes, error
//   recovery and the entry points.
//
// Diagnostics: C0000 syntax error, C0501 type name expected, C0502 reserved or unsupported
// construct (switch, C++ words, CgFX syntax, profile names before anything but a function,
// string literals), C0503 nesting too deep.
#include "parser_impl.h"

#include <algorithm>

namespace cgc {

using namespace ast;

namespace parser_detail {

// Words with a meaning in the grammar; never identifiers.
bool isKeyword(std::string_view w) {
    static constexpr WordSet<25> words(
        "if else for while do return break continue discard struct interface typedef uniform "
        "static const extern varying inline in out inout packed true false register");
    return words.count(w) != 0;
}

// Words that may begin a declaration (besides type names).
bool isDeclKeyword(std::string_view w) {
    static constexpr WordSet<13> words("struct interface typedef uniform static const extern "
                                       "varying inline in out inout packed");
    return words.count(w) != 0;
}

bool isStmtKeyword(std::string_view w) {
    static constexpr WordSet<8> words("if for while do return break continue discard");
    return words.count(w) != 0;
}

// Reserved words Cg does not implement: the unsupported statements, the C++ words of the
// spec's reserved-word list, and CgFX's effect-file syntax.
Reserved reservedKind(std::string_view w) {
    static constexpr WordSet<36> unsupported(
        "switch case default goto auto catch class const_cast delete dynamic_cast enum "
        "explicit friend mutable namespace new operator private protected public "
        "reinterpret_cast signed sizeof static_cast template this throw try typeid "
        "typename union using virtual volatile row_major column_major");
    static constexpr WordSet<11> cgfx(
        "technique pass compile sampler_state asm asm_fragment pixelshader vertexshader "
        "pixelfragment vertexfragment stateblock_state");
    if (unsupported.count(w)) return Reserved::Unsupported;
    if (cgfx.count(w)) return Reserved::CgFX;
    return Reserved::No;
}

std::optional<AssignOp> assignOpFor(TokenKind k) {
    switch (k) {
    case TokenKind::Equal:
        return AssignOp::None;
    case TokenKind::StarEqual:
        return AssignOp::Mul;
    case TokenKind::SlashEqual:
        return AssignOp::Div;
    case TokenKind::PercentEqual:
        return AssignOp::Mod;
    case TokenKind::PlusEqual:
        return AssignOp::Add;
    case TokenKind::MinusEqual:
        return AssignOp::Sub;
    case TokenKind::LessLessEqual:
        return AssignOp::Shl;
    case TokenKind::GreaterGreaterEqual:
        return AssignOp::Shr;
    case TokenKind::AmpEqual:
        return AssignOp::BitAnd;
    case TokenKind::CaretEqual:
        return AssignOp::BitXor;
    case TokenKind::PipeEqual:
        return AssignOp::BitOr;
    default:
        return std::nullopt;
    }
}

// C's binary precedence, loosest (1) to tightest (10).
BinaryInfo binaryInfo(TokenKind k) {
    switch (k) {
    case TokenKind::PipePipe:
        return {1, BinaryOp::LogicalOr};
    case TokenKind::AmpAmp:
        return {2, BinaryOp::LogicalAnd};
    case TokenKind::Pipe:
        return {3, BinaryOp::BitOr};
    case TokenKind::Caret:
        return {4, BinaryOp::BitXor};
    case TokenKind::Amp:
        return {5, BinaryOp::BitAnd};
    case TokenKind::EqualEqual:
        return {6, BinaryOp::Equal};
    case TokenKind::BangEqual:
        return {6, BinaryOp::NotEqual};
    case TokenKind::Less:
        return {7, BinaryOp::Less};
    case TokenKind::Greater:
        return {7, BinaryOp::Greater};
    case TokenKind::LessEqual:
        return {7, BinaryOp::LessEqual};
    case TokenKind::GreaterEqual:
        return {7, BinaryOp::GreaterEqual};
    case TokenKind::LessLess:
        return {8, BinaryOp::Shl};
    case TokenKind::GreaterGreater:
        return {8, BinaryOp::Shr};
    case TokenKind::Plus:
        return {9, BinaryOp::Add};
    case TokenKind::Minus:
        return {9, BinaryOp::Sub};
    case TokenKind::Star:
        return {10, BinaryOp::Mul};
    case TokenKind::Slash:
        return {10, BinaryOp::Div};
    case TokenKind::Percent:
        return {10, BinaryOp::Mod};
    default:
        return {};
    }
}

// Skips from an error to where parsing can resume (see the design note). `start` and
// `startOpen` are the token index and bracket depth where the failed construct began.
void Parser::recover(size_t start, int startOpen) {
    int depth = open_ > startOpen ? open_ - startOpen : 0;
    // Past the depth limit, a line-initial word would only start the same deep nest again.
    bool atLineStarts = !tooDeep_;
    tooDeep_ = false;
    while (!at(TokenKind::EndOfFile)) {
        const Token& t = peek();
        if (depth == 0) {
            if (t.is(TokenKind::Semicolon)) {
                next();
                break;
            }
            if (t.is(TokenKind::RBrace)) break;
            if (atLineStarts && pos_ > start && t.atLineStart && t.is(TokenKind::Identifier) &&
                (isTypeName(t) || isDeclKeyword(t.text) || isStmtKeyword(t.text)))
                break;
        }
        next();
        if (t.is(TokenKind::LParen) || t.is(TokenKind::LBracket) || t.is(TokenKind::LBrace)) {
            ++depth;
        } else if (t.is(TokenKind::RParen) || t.is(TokenKind::RBracket) ||
                   t.is(TokenKind::RBrace)) {
            if (depth > 0 && --depth == 0 && t.is(TokenKind::RBrace)) break;
        }
    }
    if (pos_ == start) next();
}

// translation-unit := external-declaration* EOF
std::unique_ptr<TranslationUnit> Parser::run() {
    tu_ = std::make_unique<TranslationUnit>();
    scopes_.push(); // the standard library's predefined types
    for (const char* name : {"fragout", "fragout_float", "vf20", "vf30"})
        scopes_.declare(name, true);
    scopes_.push(); // file scope
    while (!at(TokenKind::EndOfFile) && !stopped()) {
        size_t start = pos_;
        int startOpen = open_;
        try {
            if (opts_.effects && atWord("technique"))
                parseTechnique();
            else if (!(opts_.effects && (skipEffectDeclaration() || parseCompiledProgramVar())))
                parseExternalDeclaration();
        } catch (const ParseError&) {
            recover(start, startOpen);
        }
    }
    tu_->decls.insert(tu_->decls.begin(), std::make_move_iterator(predefined_.begin()),
                      std::make_move_iterator(predefined_.end()));
    return std::move(tu_);
}

TopLevel topLevel(TopLevel::Kind kind) {
    TopLevel t{kind, {}, nullptr, nullptr, nullptr};
    return t;
}

#include "parse_stage_syntax.inc"

} // namespace parser_detail

using parser_detail::Parser;

// Cg's other integer type words (Cg_language.txt, Types): `short`, `char` and `long` are
// two's complement integers no larger / at least as large as int, `unsigned` (alone or before
// one of them) an ordinal of that size; every profile cgc targets has 32-bit integers only, so
// they are int and uint. `unsigned int4` is uint4 (the reference pages' spelling of integer
// texture results). The words are folded into one type-word token before parsing: the
// grammar then has a single spelling per type. Null when there is nothing to fold.
std::unique_ptr<std::vector<Token>> foldIntegerTypeWords(const std::vector<Token>& tokens) {
    auto isSizeWord = [](const Token& t) {
        return t.isIdent("short") || t.isIdent("char") || t.isIdent("long");
    };
    // Asked of every token of every compile, and almost never true: the first byte decides.
    auto mayFold = [&](const Token& t) {
        if (t.kind != TokenKind::Identifier || t.text.empty()) return false;
        switch (t.text[0]) {
        case 's':
        case 'c':
        case 'l':
            return isSizeWord(t);
        case 'u':
            return t.isIdent("unsigned");
        default:
            return false;
        }
    };
    bool any = std::any_of(tokens.begin(), tokens.end(), mayFold);
    if (!any) return nullptr;
    auto folded = std::make_unique<std::vector<Token>>();
    folded->reserve(tokens.size());
    for (size_t i = 0; i < tokens.size(); ++i) {
        Token t = tokens[i];
        if (t.isIdent("unsigned")) {
            std::string suffix;
            if (i + 1 < tokens.size() && tokens[i + 1].is(TokenKind::Identifier)) {
                const Token& n = tokens[i + 1];
                std::string_view w = n.text;
                bool intWord = w.starts_with("int") && isBuiltinTypeName(w);
                if (intWord || isSizeWord(n)) {
                    if (intWord) suffix = w.substr(3);
                    ++i;
                }
            }
            t.text = "uint" + suffix;
        } else if (isSizeWord(t)) {
            t.text = "int";
        }
        folded->push_back(std::move(t));
    }
    return folded;
}

std::unique_ptr<TranslationUnit> parse(const std::vector<Token>& tokens, DiagnosticEngine& diags,
                                       const ParserOptions& options) {
    std::unique_ptr<std::vector<Token>> folded = foldIntegerTypeWords(tokens);
    return Parser(folded ? *folded : tokens, diags, options).run();
}

// Scalars bool int uint float half fixed double, each also with a vector (N) or matrix (RxC)
// suffix, 1 to 4; void; the sampler types; string. CgFX's `texture` type is not a type word here:
// real shaders use `texture` as a sampler name, which GLSL output must rename instead.
bool isBuiltinTypeName(std::string_view word) {
    // By the first letter: the parser asks about most identifiers, and most start with a
    // letter no type word starts with.
    if (word.empty()) return false;
    switch (word[0]) {
    case 'v':
        return word == "void";
    case 's': {
        static constexpr std::string_view samplers[] = {
            "sampler",     "sampler1D",      "sampler2D",        "sampler3D",  "samplerCUBE",
            "samplerRECT", "sampler1DARRAY", "sampler2DARRAY",   "string",     "samplerCUBEARRAY",
            "samplerBUF",  "sampler2DMS",    "sampler2DMSARRAY", "samplerRBUF"};
        for (std::string_view w : samplers)
            if (word == w) return true;
        return false;
    }
    case 'i':
    case 'u':
        // The integer samplers of gp4fp.txt: isampler2D, usamplerBUF ... (not plain `sampler`).
        if ((word.starts_with("isampler") || word.starts_with("usampler")) && word.size() > 8)
            return isBuiltinTypeName(word.substr(1));
        break;
    case 'b':
    case 'f':
    case 'h':
    case 'd':
        break;
    default:
        return false;
    }
    // The scalar word the first letter allows (two for f), then an optional shape.
    auto shaped = [](std::string_view w, std::string_view scalar) {
        if (!w.starts_with(scalar)) return false;
        auto dim = [](char c) { return c >= '1' && c <= '4'; };
        std::string_view rest = w.substr(scalar.size());
        return rest.empty() || (rest.size() == 1 && dim(rest[0])) ||
               (rest.size() == 3 && dim(rest[0]) && rest[1] == 'x' && dim(rest[2]));
    };
    switch (word[0]) {
    case 'b':
        return shaped(word, "bool");
    case 'i':
        return shaped(word, "int");
    case 'u':
        return shaped(word, "uint");
    case 'f':
        return shaped(word, "float") || shaped(word, "fixed");
    case 'h':
        return shaped(word, "half");
    default:
        return shaped(word, "double");
    }
}

} // namespace cgc
