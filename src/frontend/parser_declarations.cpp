// Declarations: external declarations, typedefs, structs, functions and their parameters,
// declarators with their semantics, bindings, registers, annotations and initializers. Split
// from parser.cpp by grammar area; the Parser class is in parser_impl.h, the parser's design
// note at the top of parser.cpp.
#include "parser_impl.h"

#include <cctype>

namespace cgc::parser_detail {

// external-declaration := ';'
//     | typedef-declaration
//     | decl-specifiers [profile-name] type-specifier ';'
//     | decl-specifiers [profile-name] type-specifier identifier function-rest
//     | decl-specifiers [profile-name] type-specifier init-declarator-list ';'
void Parser::parseExternalDeclaration() {
    if (accept(TokenKind::Semicolon)) return;
    if (atWord("typedef")) {
        for (TypedefDecl* td : parseTypedef(true)) {
            TopLevel t = topLevel(TopLevel::Kind::Typedef);
            t.typedefDecl = td;
            tu_->decls.push_back(std::move(t));
        }
        return;
    }
    Qualifiers q;
    bool packed = false;
    parseDeclSpecifiers(q, packed);
    DeclPrefixes prefixes = parseDeclPrefixes(); // `glslf`, `TRIANGLE`, `gp5tcp PATCH_16`
    if (!prefixes.empty()) parseDeclSpecifiers(q, packed);
    if (q.isUniform && prefixes.empty() && isNameToken(peek()) && !isTypeName(peek()) &&
        peek(1).is(TokenKind::LBrace)) {
        parseConstantBuffer(q);
        return;
    }
    if (isNameToken(peek()) && !isTypeName(peek()) && !atUndeclaredTypeUse() && !atAttribArray()) {
        // A word that is not a type, and not followed by a name: the type is missing
        // (`main_v(...)`), reported as cgc does, at the next token.
        const Token& after = peek(1);
        report(after, "C0000", unexpectedMessage(after));
        if (!after.is(TokenKind::EndOfFile) && !after.is(TokenKind::Unknown))
            diags_.report(Severity::Error, "C0501", after.loc,
                          "type name expected at token \"" + after.text + "\"", after.expansion);
        throw ParseError{};
    }
    TypeSpec ts = parseTypeSpecifier();
    ts.isPacked = packed;
    if (ts.structDef && !at(TokenKind::Semicolon)) checkSemicolonAfterStruct();
    if (ts.structDef && accept(TokenKind::Semicolon)) {
        rejectDeclPrefixes(prefixes);
        TopLevel t = topLevel(TopLevel::Kind::Struct);
        t.structDecl = ts.structDef;
        tu_->decls.push_back(std::move(t));
        return;
    }
    if (isNameToken(peek()) && peek(1).is(TokenKind::LParen)) {
        TopLevel t = topLevel(TopLevel::Kind::Function);
        t.function = parseFunctionRest(q, ts, nullptr);
        t.function->profiles = std::move(prefixes.profiles);
        t.function->primitiveModifiers = std::move(prefixes.modifiers);
        tu_->decls.push_back(std::move(t));
        return;
    }
    rejectDeclPrefixes(prefixes);
    TopLevel t = topLevel(TopLevel::Kind::Variables);
    parseInitDeclarators(q, ts, VarDecl::Scope::Global, t.vars);
    expect(TokenKind::Semicolon);
    tu_->decls.push_back(std::move(t));
}

// constant-buffer := 'uniform' identifier '{' struct-member* '}' init-declarator-list ';'
//   (Cg_language "Constant Buffers": `uniform PerFrame { float4x4 vp; } frame : BUFFER[0];`)
// The block is a struct type named by its identifier and each object a uniform of that type, so
// members are read as `frame.vp` and reflected as struct members; the BUFFER[N] binding is
// kept as the object's register binding.
void Parser::parseConstantBuffer(const Qualifiers& q) {
    const Token& name = next();
    TypeSpec ts;
    ts.loc = name.userLoc();
    parseStructDefinition(ts, name.text, name.userLoc(), false);
    TopLevel t = topLevel(TopLevel::Kind::Variables);
    parseInitDeclarators(q, ts, VarDecl::Scope::Global, t.vars);
    expect(TokenKind::Semicolon);
    tu_->decls.push_back(std::move(t));
}

// typedef-declaration := 'typedef' ['packed'] type-specifier typedef-name
//                        (',' typedef-name)* ';'          -- the list at file scope only
// typedef-name := identifier array-suffix*
std::vector<TypedefDecl*> Parser::parseTypedef(bool allowList) {
    next(); // typedef
    bool packed = acceptWord("packed");
    TypeSpec ts = parseTypeSpecifier();
    ts.isPacked = packed;
    std::vector<TypedefDecl*> out;
    do {
        const Token& name = expectTypeName();
        TypedefDecl* td = make<TypedefDecl>(name.userLoc());
        td->typeSpec = ts;
        td->name = name.text;
        parseArraySuffixes(td->arrayDims);
        declare(td->name, true);
        out.push_back(td);
    } while (allowList && accept(TokenKind::Comma));
    expect(TokenKind::Semicolon);
    return out;
}

// decl-specifiers := ( 'uniform' | 'static' | 'const' | 'extern' | 'varying' | 'inline'
//                    | 'in' | 'out' | 'inout' | 'packed' )*
// (`in out` is `inout`; which specifiers a context allows is sema's business.)
void Parser::parseDeclSpecifiers(Qualifiers& q, bool& packed) {
    for (;;) {
        const Token& t = peek();
        checkReserved(t);
        if (!t.is(TokenKind::Identifier)) return;
        const std::string& w = t.text;
        if (w == "uniform") {
            q.isUniform = true;
        } else if (w == "static") {
            q.isStatic = true;
        } else if (w == "const") {
            q.isConst = true;
        } else if (w == "extern") {
            q.isExtern = true;
        } else if (w == "varying") {
            q.isVarying = true;
        } else if (w == "inline") {
            q.isInline = true;
        } else if (w == "packed") {
            packed = true;
        } else if (w == "precise" && atPreciseSpecifier()) {
            q.precise = t.userLoc();
        } else if (w == "in") {
            q.direction = q.direction == ParamDirection::None || q.direction == ParamDirection::In
                              ? ParamDirection::In
                              : ParamDirection::InOut;
        } else if (w == "out") {
            q.direction = q.direction == ParamDirection::None || q.direction == ParamDirection::Out
                              ? ParamDirection::Out
                              : ParamDirection::InOut;
        } else if (w == "inout") {
            q.direction = ParamDirection::InOut;
        } else {
            return;
        }
        next();
    }
}

// type-specifier := builtin-type-word | type-name | struct-specifier
TypeSpec Parser::parseTypeSpecifier() {
    const Token& t = peek();
    TypeSpec ts;
    ts.loc = t.userLoc();
    if (t.isIdent("struct") || t.isIdent("interface")) {
        parseStructSpecifier(ts);
        return ts;
    }
    if (atAttribArray()) {
        parseAttribArray(ts);
        return ts;
    }
    // An undeclared word before a name is a type sema will report if it matters (the design
    // note of parse_stage_syntax.inc).
    if (!isTypeName(t) && !atUndeclaredTypeUse()) typeExpected(t);
    ts.name = isTypeName(t) ? typeWord(t) : t.text;
    next();
    if (isPredefinedUse(ts.name)) usePredefinedStruct(ts.name, ts.loc);
    return ts;
}

// struct-specifier := struct-key identifier                -- a use: `struct S x;`
//     | struct-key identifier ';'                          -- a forward declaration
//     | struct-key [identifier] [':' identifier (',' identifier)*] '{' struct-member* '}'
// struct-key := 'struct' | 'interface'
void Parser::parseStructSpecifier(TypeSpec& ts) {
    DepthGuard guard(*this);
    const Token& key = next();
    bool isInterface = key.text == "interface";
    std::string name;
    SourceLoc nameLoc = key.userLoc();
    if (!at(TokenKind::LBrace) && !at(TokenKind::Colon)) {
        const Token& n = expectTypeName();
        name = n.text;
        nameLoc = n.userLoc();
        if (!at(TokenKind::LBrace) && !at(TokenKind::Colon)) {
            if (at(TokenKind::Semicolon)) {
                StructDecl* s = make<StructDecl>(nameLoc);
                s->name = name;
                s->isInterface = isInterface;
                s->isDefinition = false;
                declare(name, true);
                ts.structDef = s;
            } else {
                ts.name = name;
            }
            return;
        }
    }
    parseStructDefinition(ts, name, nameLoc, isInterface);
}

// The part of a struct-specifier from the optional interface list to the closing brace.
void Parser::parseStructDefinition(TypeSpec& ts, const std::string& name, SourceLoc nameLoc,
                                   bool isInterface) {
    StructDecl* s = make<StructDecl>(nameLoc);
    s->name = name;
    s->isInterface = isInterface;
    declare(name, true); // usable in its own member functions
    if (accept(TokenKind::Colon)) {
        do {
            const Token& i = peek();
            if (!i.is(TokenKind::Identifier) || isKeyword(i.text)) unexpected(i);
            s->interfaces.push_back(i.text);
            next();
        } while (accept(TokenKind::Comma));
    }
    expect(TokenKind::LBrace);
    {
        ScopeGuard scope(this);
        while (!at(TokenKind::RBrace) && !at(TokenKind::EndOfFile) && !stopped()) {
            size_t start = pos_;
            int startOpen = open_;
            try {
                parseStructMember(s);
            } catch (const ParseError&) {
                recover(start, startOpen);
            }
        }
    }
    expect(TokenKind::RBrace);
    ts.structDef = s;
}

// struct-member := ';'
//     | decl-specifiers type-specifier identifier function-rest     -- member function
//     | decl-specifiers type-specifier init-declarator-list ';'     -- fields
void Parser::parseStructMember(StructDecl* s) {
    if (accept(TokenKind::Semicolon)) return;
    Qualifiers q;
    bool packed = false;
    parseDeclSpecifiers(q, packed);
    TypeSpec ts = parseTypeSpecifier();
    ts.isPacked = packed;
    if (isNameToken(peek()) && peek(1).is(TokenKind::LParen)) {
        s->methods.push_back(parseFunctionRest(q, ts, s));
        return;
    }
    parseInitDeclarators(q, ts, VarDecl::Scope::StructMember, s->fields);
    expect(TokenKind::Semicolon);
}

// function-rest := identifier '(' parameter-list ')' [':' identifier]
//                  ( ';' | compound-statement )
FunctionDecl* Parser::parseFunctionRest(const Qualifiers& q, const TypeSpec& ret,
                                        StructDecl* owner) {
    const Token& name = expectName();
    FunctionDecl* f = make<FunctionDecl>(name.userLoc());
    f->quals = q;
    f->returnType = ret;
    f->name = name.text;
    f->ownerStruct = owner;
    declare(f->name, false);
    ScopeGuard scope(this); // parameters and the body share one scope, as in C
    expect(TokenKind::LParen);
    parseParameterList(f->params);
    if (accept(TokenKind::Colon)) {
        const Token& sem = peek();
        if (!sem.is(TokenKind::Identifier) || isKeyword(sem.text)) unexpected(sem);
        f->returnSemantic = sem.text;
        f->returnSemanticLoc = sem.userLoc();
        next();
        parseInterpolationModifier(f->returnSemantic);
    }
    if (accept(TokenKind::Semicolon)) return f;
    if (!at(TokenKind::LBrace)) unexpected(peek());
    f->body = parseCompound(false);
    return f;
}

// parameter-list := ')' | 'void' ')' | parameter (',' parameter)* ')'
void Parser::parseParameterList(std::vector<VarDecl*>& params) {
    if (accept(TokenKind::RParen)) return;
    if (atWord("void") && peek(1).is(TokenKind::RParen)) {
        next();
        next();
        return;
    }
    do {
        params.push_back(parseParameter());
    } while (accept(TokenKind::Comma));
    expect(TokenKind::RParen);
}

// declarator-tail := array-suffix* [binding] [annotation] ['=' initializer]
// (shared by parameters and init-declarators)
void Parser::parseDeclaratorTail(VarDecl* v) {
    parseArraySuffixes(v->arrayDims);
    parseBinding(v);
    v->annotations = parseAnnotations();
    // CgFX: `sampler2D s = sampler_state { MinFilter = Linear; };` (kept for reflection).
    if (opts_.effects && at(TokenKind::Equal) && peek(1).isIdent("sampler_state") &&
        peek(2).is(TokenKind::LBrace)) {
        next();
        SamplerStateBlock block{v->name, next().userLoc(), {}};
        parseStateBlock(block.states);
        tu_->samplerStates.push_back(std::move(block));
    } else if (accept(TokenKind::Equal)) {
        v->init = parseInitializer();
    }
}

// parameter := decl-specifiers type-specifier [identifier array-suffix*] [binding]
//              [annotation] ['=' initializer]
VarDecl* Parser::parseParameter() {
    Qualifiers q;
    bool packed = false;
    parseDeclSpecifiers(q, packed);
    if (!isTypeStart(peek()) && !atUndeclaredTypeUse() && !atAttribArray()) typeExpected(peek());
    TypeSpec ts = parseTypeSpecifier();
    ts.isPacked = packed;
    SourceLoc loc = ts.loc;
    std::string name;
    if (isNameToken(peek())) {
        loc = peek().userLoc();
        name = next().text;
    }
    VarDecl* v = make<VarDecl>(loc);
    v->scope = VarDecl::Scope::Parameter;
    v->quals = q;
    v->typeSpec = ts;
    v->name = name;
    parseDeclaratorTail(v);
    declare(name, false);
    return v;
}

// init-declarator-list := init-declarator (',' init-declarator)*
void Parser::parseInitDeclarators(const Qualifiers& q, const TypeSpec& ts, VarDecl::Scope scope,
                                  std::vector<VarDecl*>& out) {
    do {
        out.push_back(parseInitDeclarator(q, ts, scope));
    } while (accept(TokenKind::Comma));
}

// init-declarator := identifier array-suffix* [binding] [annotation] ['=' initializer]
VarDecl* Parser::parseInitDeclarator(const Qualifiers& q, const TypeSpec& ts,
                                     VarDecl::Scope scope) {
    const Token& name = expectName();
    VarDecl* v = make<VarDecl>(name.userLoc());
    v->scope = scope;
    v->quals = q;
    v->typeSpec = ts;
    v->name = name.text;
    parseDeclaratorTail(v);
    declare(v->name, false);
    return v;
}

// array-suffix := '[' [assignment-expression] ']'          -- `[]`: unsized
void Parser::parseArraySuffixes(std::vector<Expr*>& dims) {
    while (accept(TokenKind::LBracket)) {
        if (accept(TokenKind::RBracket)) {
            dims.push_back(nullptr);
            continue;
        }
        dims.push_back(parseAssignment());
        expect(TokenKind::RBracket);
    }
}

// binding := ':' register-binding
//          | ':' identifier [':' register-binding]
void Parser::parseBinding(VarDecl* v) {
    if (!accept(TokenKind::Colon)) return;
    if (atWord("register")) {
        parseRegister(v);
        return;
    }
    const Token& sem = peek();
    if (!sem.is(TokenKind::Identifier) || isKeyword(sem.text)) unexpected(sem);
    if (sem.text == "state" && peek(1).is(TokenKind::Dot)) {
        parseStateBinding(v);
        return;
    }
    v->semantic = sem.text;
    v->semanticLoc = sem.userLoc();
    next();
    parseInterpolationModifier(v->semantic);
    // Constant-buffer placement (gp4 profiles): `: BUFFER[N]`, `: BUFFER[N][OFFSET]`, kept as
    // written in the semantic.
    if (sem.text == "BUFFER")
        for (int i = 0; i < 2 && at(TokenKind::LBracket); ++i) {
            next();
            const Token& n = peek();
            if (!n.is(TokenKind::IntLiteral)) unexpected(n);
            v->semantic += "[" + n.text + "]";
            next();
            expect(TokenKind::RBracket);
        }
    if (at(TokenKind::Colon) && peek(1).isIdent("register")) {
        next();
        parseRegister(v);
    }
}

// register-binding := 'register' '(' identifier ')'
void Parser::parseRegister(VarDecl* v) {
    next(); // register
    expect(TokenKind::LParen);
    const Token& reg = peek();
    if (!reg.is(TokenKind::Identifier)) unexpected(reg);
    v->registerBinding = reg.text;
    next();
    expect(TokenKind::RParen);
}

// annotation := '<' annotation-entry* '>'            -- CgFX only (else C0502)
// annotation-entry := type-word identifier '=' annotation-value ';'
// annotation-value := string-literal+ | tokens with balanced brackets up to ';'
std::vector<Annotation> Parser::parseAnnotations() {
    std::vector<Annotation> out;
    if (!at(TokenKind::Less)) return out;
    if (!opts_.effects) report(peek(), "C0502", "CgFX annotations are not supported here");
    DepthGuard guard(*this);
    next();
    while (!at(TokenKind::Greater) && !at(TokenKind::EndOfFile)) {
        Annotation a;
        a.loc = peek().userLoc();
        if (!isNameToken(peek()) && !isTypeStart(peek()) && !peek().isIdent("string"))
            unexpected(peek());
        a.type = next().text;
        if (!isNameToken(peek())) unexpected(peek());
        a.name = next().text;
        expect(TokenKind::Equal);
        size_t begin = pos_;
        if (at(TokenKind::StringLiteral)) {
            while (at(TokenKind::StringLiteral)) {
                const std::string& t = next().text; // with its quotes
                a.value += t.size() >= 2 ? t.substr(1, t.size() - 2) : std::string();
            }
        } else {
            skipBalancedUntilSemicolon();
            if (pos_ == begin) unexpected(peek());
            bool numeric = true;
            double sign = 1;
            for (size_t i = begin; i < pos_; ++i) {
                const Token& t = toks_[i];
                a.value += (i > begin ? " " : "") + t.text;
                if (t.is(TokenKind::IntLiteral) || t.is(TokenKind::FloatLiteral)) {
                    a.numbers.push_back(sign * std::strtod(t.text.c_str(), nullptr));
                    sign = 1;
                } else if (t.isIdent("true") || t.isIdent("false")) {
                    a.numbers.push_back(t.isIdent("true") ? 1 : 0);
                } else if (t.is(TokenKind::Minus)) {
                    sign = -sign;
                } else if (t.is(TokenKind::Identifier) && i == begin) {
                    // a constructor: float3(1, 2, 3)
                } else if (!t.is(TokenKind::Plus) && !t.is(TokenKind::Comma) &&
                           !t.is(TokenKind::LBrace) && !t.is(TokenKind::RBrace) &&
                           !t.is(TokenKind::LParen) && !t.is(TokenKind::RParen)) {
                    numeric = false;
                }
            }
            if (!numeric) a.numbers.clear();
        }
        expect(TokenKind::Semicolon);
        out.push_back(std::move(a));
    }
    expect(TokenKind::Greater);
    return out;
}

// initializer := brace-initializer | assignment-expression
Expr* Parser::parseInitializer() {
    return at(TokenKind::LBrace) ? parseBraceInitializer() : parseAssignment();
}

// brace-initializer := '{' [initializer (',' initializer)* [',']] '}'
Expr* Parser::parseBraceInitializer() {
    DepthGuard guard(*this);
    InitListExpr* list = make<InitListExpr>(peek().userLoc());
    expect(TokenKind::LBrace);
    while (!at(TokenKind::RBrace)) {
        list->elements.push_back(parseInitializer());
        if (!accept(TokenKind::Comma)) break;
    }
    expect(TokenKind::RBrace);
    return list;
}

// interpolation-modifier := '.' ('FLAT' | 'NOPERSPECTIVE' | 'CENTROID')   -- after a semantic
// (gp4fp.txt: `float4 c : TEXCOORD2.FLAT`); kept upper-case in the semantic as written, which
// semantics.h's interpolationModifier() reads and canonicalSemantic() drops.
void Parser::parseInterpolationModifier(std::string& semantic) {
    if (!at(TokenKind::Dot)) return;
    next();
    const Token& word = peek();
    if (!word.is(TokenKind::Identifier)) unexpected(word);
    std::string upper;
    for (char c : word.text)
        upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (upper != "FLAT" && upper != "NOPERSPECTIVE" && upper != "CENTROID")
        fail(word, "C1201",
             "unknown interpolation modifier \"" + word.text +
                 "\" (FLAT, NOPERSPECTIVE or CENTROID)");
    semantic += "." + upper;
    next();
}

} // namespace cgc::parser_detail
