// Statements: blocks, local declarations, if / for / while / do / return and discard. Split
// from parser.cpp by grammar area; the Parser class is in parser_impl.h, the parser's design
// note (recovery points, depth guards) at the top of parser.cpp.
#include "parser_impl.h"

namespace cgc::parser_detail {

// ---------------------------------------------------------------- statements

// statement := compound-statement | ';' | declaration | expression ';'
//     | if-statement | for-statement | while-statement | do-statement | return-statement
//     | 'break' ';' | 'continue' ';' | 'discard' ';'
Stmt* Parser::parseStatement() {
    DepthGuard guard(*this);
    const Token& t = peek();
    SourceLoc loc = t.userLoc();
    if (t.is(TokenKind::LBrace)) return parseCompound(true);
    if (t.is(TokenKind::Semicolon)) {
        next();
        return make<SimpleStmt>(loc, StmtKind::Empty);
    }
    if (t.is(TokenKind::Identifier)) {
        checkReserved(t);
        const std::string& w = t.text;
        if (w == "if") return parseIf();
        if (w == "for") return parseFor();
        if (w == "while") return parseWhile();
        if (w == "do") return parseDo();
        if (w == "return") return parseReturn();
        std::optional<StmtKind> simple;
        if (w == "break") simple = StmtKind::Break;
        if (w == "continue") simple = StmtKind::Continue;
        if (w == "discard" && !peek(1).is(TokenKind::Semicolon)) return parseDiscard();
        if (w == "discard") simple = StmtKind::Discard;
        if (simple) {
            next();
            expect(TokenKind::Semicolon);
            return make<SimpleStmt>(loc, *simple);
        }
        if (isDeclarationStart()) return parseDeclaration();
    }
    ExprStmt* s = make<ExprStmt>(loc);
    s->expr = parseExpression();
    expect(TokenKind::Semicolon);
    return s;
}

// compound-statement := '{' statement* '}'
BlockStmt* Parser::parseCompound(bool newScope) {
    BlockStmt* b = make<BlockStmt>(peek().userLoc());
    expect(TokenKind::LBrace);
    {
        ScopeGuard scope(newScope ? this : nullptr);
        while (!at(TokenKind::RBrace) && !at(TokenKind::EndOfFile) && !stopped()) {
            size_t start = pos_;
            int startOpen = open_;
            try {
                b->stmts.push_back(parseStatement());
            } catch (const ParseError&) {
                recover(start, startOpen);
            }
        }
    }
    b->endLoc = peek().userLoc();
    expect(TokenKind::RBrace);
    return b;
}

// declaration := typedef-declaration
//     | decl-specifiers type-specifier ';'                          -- local struct
//     | decl-specifiers type-specifier init-declarator-list ';'
DeclStmt* Parser::parseDeclaration() {
    DeclStmt* d = make<DeclStmt>(peek().userLoc());
    if (atWord("typedef")) {
        d->typedefDecl = parseTypedef(false).front();
        return d;
    }
    Qualifiers q;
    bool packed = false;
    parseDeclSpecifiers(q, packed);
    TypeSpec ts = parseTypeSpecifier();
    ts.isPacked = packed;
    if (ts.structDef && !at(TokenKind::Semicolon)) checkSemicolonAfterStruct();
    if (ts.structDef && accept(TokenKind::Semicolon)) {
        d->structDecl = ts.structDef;
        return d;
    }
    parseInitDeclarators(q, ts, VarDecl::Scope::Local, d->vars);
    expect(TokenKind::Semicolon);
    return d;
}

// if-statement := 'if' '(' expression ')' statement ['else' statement]
Stmt* Parser::parseIf() {
    IfStmt* s = make<IfStmt>(next().userLoc());
    expect(TokenKind::LParen);
    s->cond = parseExpression();
    expect(TokenKind::RParen);
    s->thenStmt = parseStatement();
    if (acceptWord("else")) s->elseStmt = parseStatement();
    return s;
}

// for-statement := 'for' '(' (declaration | [expression] ';') [expression] ';' [expression] ')'
//                  statement
Stmt* Parser::parseFor() {
    ForStmt* s = make<ForStmt>(next().userLoc());
    ScopeGuard scope(this);
    expect(TokenKind::LParen);
    if (isDeclarationStart()) {
        s->init = parseDeclaration();
    } else if (!accept(TokenKind::Semicolon)) {
        ExprStmt* init = make<ExprStmt>(peek().userLoc());
        init->expr = parseExpression();
        expect(TokenKind::Semicolon);
        s->init = init;
    }
    if (!at(TokenKind::Semicolon)) s->cond = parseExpression();
    expect(TokenKind::Semicolon);
    if (!at(TokenKind::RParen)) s->step = parseExpression();
    expect(TokenKind::RParen);
    s->body = parseStatement();
    return s;
}

// while-statement := 'while' '(' expression ')' statement
Stmt* Parser::parseWhile() {
    WhileStmt* s = make<WhileStmt>(next().userLoc());
    expect(TokenKind::LParen);
    s->cond = parseExpression();
    expect(TokenKind::RParen);
    s->body = parseStatement();
    return s;
}

// do-statement := 'do' statement 'while' '(' expression ')' ';'
Stmt* Parser::parseDo() {
    DoWhileStmt* s = make<DoWhileStmt>(next().userLoc());
    s->body = parseStatement();
    if (!atWord("while")) unexpected(peek());
    next();
    expect(TokenKind::LParen);
    s->cond = parseExpression();
    expect(TokenKind::RParen);
    expect(TokenKind::Semicolon);
    return s;
}

// return-statement := 'return' [expression] ';'
Stmt* Parser::parseReturn() {
    ReturnStmt* s = make<ReturnStmt>(next().userLoc());
    if (!at(TokenKind::Semicolon)) s->value = parseExpression();
    expect(TokenKind::Semicolon);
    return s;
}

// discard-statement := 'discard' [expression] ';'
// `discard expr;` (NVIDIA's cgc) discards where any component of expr is true: it is
// `if (any(expr)) discard;`, with the library's any() whatever the program declares.
Stmt* Parser::parseDiscard() {
    const Token& word = next(); // discard
    SourceLoc loc = word.userLoc();
    IfStmt* s = make<IfStmt>(loc);
    CallExpr* any = make<CallExpr>(peek().userLoc());
    any->callee = "any";
    any->calleeLoc = loc;
    any->libraryOnly = true;
    any->args.push_back(parseExpression());
    expect(TokenKind::Semicolon);
    s->cond = any;
    s->thenStmt = make<SimpleStmt>(loc, StmtKind::Discard);
    return s;
}

} // namespace cgc::parser_detail
