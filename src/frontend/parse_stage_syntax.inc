// Whole-file syntax: what a Cg file may hold for profiles other than the one being compiled.
// Included by parser.cpp inside namespace parser_detail (these are Parser members; the class
// is declared in parser_impl.h so that its members read in one place).
//
// Design notes (why, not what):
// - Cg_language, "Profiles": profile restrictions apply only to the function being compiled and
//   what it reaches, and "the core Cg language specification is sufficiently complete to allow
//   all of these functions to be parsed". So a file holding a geometry or tessellation program
//   next to the vertex and fragment ones must parse whole: `AttribArray<T>` parameters,
//   primitive modifiers and profile names before a function, `emitVertex(p : POSITION)`. The
//   parser keeps each in the AST (TypeSpec::templateArgs, FunctionDecl::profiles /
//   primitiveModifiers, CallExpr::argSemantics) and decides nothing about them: whether a
//   construct is allowed is sema's question, asked only of the code the entry reaches.
// - Words before a declaration. A profile name may be any identifier (`vp40`, `glslf`, a
//   wildcard such as `vs`, or a profile cgc does not know), so words are classified by
//   position: in a run of identifiers ending at `(`, `;`, `=` ..., the last is the declarator,
//   the one before it the type, and every word before those a prefix. A word followed by a
//   type name or a specifier is a prefix as well (`TRIANGLE void f()`, `vp40 inline float
//   f()`). The primitive modifiers of the gp4gp,
//   gp5tcp and gp5tep profile pages are recognised by name; every other prefix is a profile.
//   A typedef of a profile's name makes it a type, so it is no longer a prefix (the spec).
// - Undeclared type names. `vertout main_v2(appin IN)` in a function the entry never calls
//   must still parse. Two identifiers in a row can only be a type and a declarator (no Cg
//   expression has that shape), so where a type is expected an unknown word followed by a
//   name is taken as a type; sema reports it (C0501) if the entry reaches it.
// - `precise` is a word of gp5-era code, not of Cg's reserved words; it stays an ordinary
//   identifier (GLSL-reserved names are valid Cg names) and is a specifier only before a type.

// gp4gp (input and output primitives), gp5tcp / gp5tep (patch size, domain, spacing, order).
bool isPrimitiveModifier(std::string_view w) {
    static constexpr WordSet<17> words(
        "POINT LINE LINE_ADJ TRIANGLE TRIANGLE_ADJ POINT_OUT LINE_OUT TRIANGLE_OUT "
        "TRIANGLES QUADS ISOLINES POINT_MODE ORDER_CW ORDER_CCW SPACE_EQUAL "
        "SPACE_FRACTIONAL_EVEN SPACE_FRACTIONAL_ODD");
    if (words.count(w)) return true;
    if (!w.starts_with("PATCH_") || w.size() > 8 || w.size() < 7) return false;
    int n = 0;
    for (char c : w.substr(6)) {
        if (c < '0' || c > '9') return false;
        n = n * 10 + (c - '0');
    }
    return n >= 1 && n <= 32;
}

// The number of tokens from the current one that are identifiers other than keywords
// (type names included): `gp5tcp PATCH_16 void f (` is 4.
size_t Parser::identifierRun() const {
    size_t k = 0;
    while (peek(k).is(TokenKind::Identifier) && !isKeyword(peek(k).text) &&
           reservedKind(peek(k).text) == Reserved::No)
        ++k;
    return k;
}

// An undeclared word used where a type is expected: followed by a name (`vertout OUT`).
bool Parser::atUndeclaredTypeUse() const {
    return isNameToken(peek()) && !isTypeName(peek()) && isNameToken(peek(1));
}

bool Parser::atAttribArray() const {
    return atWord("AttribArray") && peek(1).is(TokenKind::Less) && !isDeclaredName("AttribArray");
}

// `precise` as a specifier: before a type or another specifier only.
bool Parser::atPreciseSpecifier() const {
    if (!atWord("precise") || isDeclaredName("precise")) return false;
    const Token& t = peek(1);
    return isTypeStart(t) || (t.is(TokenKind::Identifier) && isDeclKeyword(t.text)) ||
           (isNameToken(t) && isNameToken(peek(2)));
}

// decl-prefix := (profile-name | primitive-modifier)*        -- before a function's type
Parser::DeclPrefixes Parser::parseDeclPrefixes() {
    DeclPrefixes out;
    size_t run = identifierRun(); // counted once: linear in a long run of words
    while (isNameToken(peek()) && !isTypeName(peek()) && !atAttribArray() &&
           (isTypeStart(peek(1)) || run >= 3 || isDeclKeyword(peek(1).text) ||
            (peek(1).isIdent("AttribArray") && peek(2).is(TokenKind::Less)))) {
        --run;
        const Token& w = next();
        FunctionDecl::Prefix p{w.text, w.userLoc()};
        (isPrimitiveModifier(w.text) ? out.modifiers : out.profiles).push_back(std::move(p));
    }
    return out;
}

// Profile names and primitive modifiers belong to functions; before anything else they are
// not Cg.
void Parser::rejectDeclPrefixes(const DeclPrefixes& prefixes) {
    const FunctionDecl::Prefix* first = nullptr;
    for (const auto* list : {&prefixes.profiles, &prefixes.modifiers})
        for (const FunctionDecl::Prefix& p : *list)
            if (!first || p.loc.line < first->loc.line ||
                (p.loc.line == first->loc.line && p.loc.column < first->loc.column))
                first = &p;
    if (!first) return;
    bool modifier = isPrimitiveModifier(first->word);
    diags_.report(Severity::Error, "C0502", first->loc,
                  std::string(modifier ? "primitive modifier" : "profile name") + " \"" +
                      first->word + "\" is only allowed before a function declaration");
}

// type-specifier += 'AttribArray' '<' type-specifier '>'
void Parser::parseAttribArray(TypeSpec& ts) {
    DepthGuard guard(*this);
    ts.name = next().text; // AttribArray
    expect(TokenKind::Less);
    if (!isTypeStart(peek()) && !atUndeclaredTypeUse() && !atAttribArray()) typeExpected(peek());
    ts.templateArgs.push_back(parseTypeSpecifier());
    expect(TokenKind::Greater);
}

// argument-semantic := ':' identifier      -- emitVertex(position : POSITION, ...)
void Parser::parseArgumentSemantic(std::vector<CallExpr::ArgSemantic>& semantics, size_t argIndex) {
    next(); // :
    const Token& sem = peek();
    if (!sem.is(TokenKind::Identifier) || isKeyword(sem.text)) unexpected(sem);
    semantics.resize(argIndex + 1);
    semantics[argIndex] = {sem.text, sem.userLoc()};
    next();
    // emitVertex(c : COLOR0.FLAT): Cg 3.1's FLAT / NOPERSPECTIVE / CENTROID on gp4 outputs.
    parseInterpolationModifier(semantics[argIndex].name);
}

// compile-value := 'compile' identifier identifier call-arguments
void Parser::parseCompileValue(StateAssignment& st) {
    next(); // compile
    const Token& profile = peek();
    if (!profile.is(TokenKind::Identifier)) unexpected(profile);
    st.compileProfile = profile.text;
    next();
    const Token& entry = peek();
    if (!isNameToken(entry)) unexpected(entry);
    st.compileEntry = entry.text;
    st.compileEntryLoc = entry.userLoc();
    next();
    parseArguments(st.compileArgs);
}

// compiled-program := program-kind identifier ['[' [integer-constant] ']'] '='
//                     ( compile-value | '{' compile-value (',' compile-value)* [','] '}' ) ';'
// program-kind := 'vertexshader' | 'pixelshader' | 'geometryshader'
// Returns false (consuming nothing) when the tokens are not one.
bool Parser::parseCompiledProgramVar() {
    bool kind = atWord("vertexshader") || atWord("pixelshader") ||
                (atWord("geometryshader") && !isDeclaredName("geometryshader"));
    if (!kind || !isNameToken(peek(1))) return false;
    CompiledProgramVar var;
    var.kind = next().text;
    const Token& name = next();
    var.name = name.text;
    var.loc = name.userLoc();
    declare(var.name, false);
    if (accept(TokenKind::LBracket)) {
        var.isArray = true;
        if (!accept(TokenKind::RBracket)) {
            if (!at(TokenKind::IntLiteral)) unexpected(peek());
            next();
            expect(TokenKind::RBracket);
        }
    }
    expect(TokenKind::Equal);
    auto one = [&] {
        if (!atWord("compile")) unexpected(peek());
        StateAssignment st;
        st.loc = peek().userLoc();
        st.state = var.name;
        parseCompileValue(st);
        var.programs.push_back(std::move(st));
    };
    if (accept(TokenKind::LBrace)) {
        DepthGuard guard(*this);
        while (!at(TokenKind::RBrace)) {
            one();
            if (!accept(TokenKind::Comma)) break;
        }
        expect(TokenKind::RBrace);
    } else {
        one();
    }
    expect(TokenKind::Semicolon);
    tu_->compiledPrograms.push_back(std::move(var));
    return true;
}

// A state value that names a compiled-program variable: `Torus[i]`, `(Torus[i])`, `vs`.
std::string Parser::programReference(size_t begin, size_t end) const {
    while (begin < end && toks_[begin].is(TokenKind::LParen)) ++begin;
    if (begin >= end || !toks_[begin].is(TokenKind::Identifier)) return {};
    for (const CompiledProgramVar& v : tu_->compiledPrograms)
        if (v.name == toks_[begin].text) return v.name;
    return {};
}

// The vertex-to-fragment connectors of the fp20 and fp30 profiles (NVIDIA's predefined
// `vf20` and `vf30` structs): the position, both colours, the profile's texture coordinate
// sets and the fog coordinate, each named by its short semantic.
void Parser::usePredefinedConnector(StructDecl* s, SourceLoc loc) {
    auto field = [&](const char* type, std::string fieldName, std::string semantic) {
        VarDecl* f = make<VarDecl>(loc);
        f->scope = VarDecl::Scope::StructMember;
        f->typeSpec.loc = loc;
        f->typeSpec.name = type;
        f->name = std::move(fieldName);
        f->semantic = std::move(semantic);
        f->semanticLoc = loc;
        s->fields.push_back(f);
    };
    field("float4", "HPOS", "POSITION");
    field("float4", "COL0", "COLOR0");
    field("float4", "COL1", "COLOR1");
    int texcoords = s->name == "vf20" ? 4 : 8;
    for (int i = 0; i < texcoords; ++i)
        field("float4", "TEX" + std::to_string(i), "TEXCOORD" + std::to_string(i));
    field("float", "FOGC", "FOG");
}
