// Parser tests: the tree's shape (through a compact S-expression dump), node locations,
// every diagnostic code with its position, error recovery, the nesting limit, robustness
// on arbitrary token sequences, and the book corpus.
#include "frontend/lexer.h"
#include "frontend/parser.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace cgc;
using namespace cgc::ast;

namespace {

// ---------------------------------------------------------------- AST dump

std::string dump(const Expr* e);
std::string dump(const Stmt* s);

std::string join(const std::vector<Expr*>& es) {
    std::string out;
    for (const Expr* e : es) out += " " + dump(e);
    return out;
}

std::string typeName(const TypeSpec& ts);

std::string dims(const std::vector<Expr*>& ds) {
    std::string out;
    for (const Expr* d : ds) out += "[" + (d ? dump(d) : std::string()) + "]";
    return out;
}

std::string dump(const Expr* e) {
    if (!e) return "null";
    switch (e->kind) {
    case ExprKind::IntLiteral:
        return static_cast<const IntLiteralExpr*>(e)->spelling;
    case ExprKind::FloatLiteral:
        return static_cast<const FloatLiteralExpr*>(e)->spelling;
    case ExprKind::BoolLiteral:
        return static_cast<const BoolLiteralExpr*>(e)->value ? "true" : "false";
    case ExprKind::Name:
        return static_cast<const NameExpr*>(e)->name;
    case ExprKind::Member: {
        auto* m = static_cast<const MemberExpr*>(e);
        return "(. " + dump(m->base) + " " + m->member + ")";
    }
    case ExprKind::Index: {
        auto* i = static_cast<const IndexExpr*>(e);
        return "([] " + dump(i->base) + " " + dump(i->index) + ")";
    }
    case ExprKind::Call: {
        auto* c = static_cast<const CallExpr*>(e);
        if (c->object) return "(mcall " + dump(c->object) + " " + c->callee + join(c->args) + ")";
        return "(call " + c->callee + join(c->args) + ")";
    }
    case ExprKind::Construct: {
        auto* c = static_cast<const ConstructExpr*>(e);
        return "(ctor " + c->typeSpec.name + join(c->args) + ")";
    }
    case ExprKind::Cast: {
        auto* c = static_cast<const CastExpr*>(e);
        return "(cast " + c->typeSpec.name + dims(c->arrayDims) + " " + dump(c->operand) + ")";
    }
    case ExprKind::Unary: {
        auto* u = static_cast<const UnaryExpr*>(e);
        std::string op = unaryOpSpelling(u->op);
        if (u->op == UnaryOp::PreInc || u->op == UnaryOp::PreDec) op = "pre" + op;
        if (u->op == UnaryOp::PostInc || u->op == UnaryOp::PostDec) op = "post" + op;
        return "(" + op + " " + dump(u->operand) + ")";
    }
    case ExprKind::Binary: {
        auto* b = static_cast<const BinaryExpr*>(e);
        return std::string("(") + binaryOpSpelling(b->op) + " " + dump(b->lhs) + " " +
               dump(b->rhs) + ")";
    }
    case ExprKind::Assign: {
        auto* a = static_cast<const AssignExpr*>(e);
        return std::string("(") + assignOpSpelling(a->op) + " " + dump(a->target) + " " +
               dump(a->value) + ")";
    }
    case ExprKind::Conditional: {
        auto* c = static_cast<const ConditionalExpr*>(e);
        return "(? " + dump(c->cond) + " " + dump(c->thenExpr) + " " + dump(c->elseExpr) + ")";
    }
    case ExprKind::Comma: {
        auto* c = static_cast<const CommaExpr*>(e);
        return "(, " + dump(c->lhs) + " " + dump(c->rhs) + ")";
    }
    case ExprKind::InitList: {
        auto* l = static_cast<const InitListExpr*>(e);
        std::string out = "{";
        for (size_t i = 0; i < l->elements.size(); ++i)
            out += (i ? " " : "") + dump(l->elements[i]);
        return out + "}";
    }
    case ExprKind::ImplicitConversion:
        return "(implicit)";
    }
    return "?";
}

std::string quals(const Qualifiers& q) {
    std::string out;
    if (q.isUniform) out += "uniform ";
    if (q.isStatic) out += "static ";
    if (q.isConst) out += "const ";
    if (q.isExtern) out += "extern ";
    if (q.isVarying) out += "varying ";
    if (q.isInline) out += "inline ";
    switch (q.direction) {
    case ParamDirection::None:
        break;
    case ParamDirection::In:
        out += "in ";
        break;
    case ParamDirection::Out:
        out += "out ";
        break;
    case ParamDirection::InOut:
        out += "inout ";
        break;
    }
    return out;
}

std::string dumpStruct(const StructDecl* s);

std::string typeName(const TypeSpec& ts) {
    std::string out = ts.isPacked ? "packed " : "";
    return out + (ts.structDef ? dumpStruct(ts.structDef) : ts.name);
}

std::string dumpVar(const VarDecl* v) {
    std::string out =
        "(var " + quals(v->quals) + typeName(v->typeSpec) + " " + v->name + dims(v->arrayDims);
    if (!v->semantic.empty()) out += " :" + v->semantic;
    if (!v->registerBinding.empty()) out += " reg(" + v->registerBinding + ")";
    if (v->init) out += " = " + dump(v->init);
    return out + ")";
}

std::string dumpFunction(const FunctionDecl* f) {
    std::string out = "(func " + quals(f->quals) + typeName(f->returnType) + " " + f->name + " (";
    for (size_t i = 0; i < f->params.size(); ++i) out += (i ? " " : "") + dumpVar(f->params[i]);
    out += ")";
    if (!f->returnSemantic.empty()) out += " :" + f->returnSemantic;
    out += f->body ? " " + dump(f->body) : std::string(" proto");
    return out + ")";
}

std::string dumpStruct(const StructDecl* s) {
    std::string out = std::string(s->isInterface ? "(interface " : "(struct ") + s->name;
    for (const auto& i : s->interfaces) out += " : " + i;
    if (!s->isDefinition) out += " forward";
    for (const VarDecl* v : s->fields) out += " " + dumpVar(v);
    for (const FunctionDecl* f : s->methods) out += " " + dumpFunction(f);
    return out + ")";
}

std::string dumpTypedef(const TypedefDecl* t) {
    return "(typedef " + typeName(t->typeSpec) + " " + t->name + dims(t->arrayDims) + ")";
}

std::string dump(const Stmt* s) {
    if (!s) return "null";
    switch (s->kind) {
    case StmtKind::Block: {
        std::string out = "(block";
        for (const Stmt* c : static_cast<const BlockStmt*>(s)->stmts) out += " " + dump(c);
        return out + ")";
    }
    case StmtKind::Decl: {
        auto* d = static_cast<const DeclStmt*>(s);
        std::string out = "(decl";
        if (d->structDecl) out += " " + dumpStruct(d->structDecl);
        if (d->typedefDecl) out += " " + dumpTypedef(d->typedefDecl);
        for (const VarDecl* v : d->vars) out += " " + dumpVar(v);
        return out + ")";
    }
    case StmtKind::Expr:
        return "(expr " + dump(static_cast<const ExprStmt*>(s)->expr) + ")";
    case StmtKind::If: {
        auto* i = static_cast<const IfStmt*>(s);
        return "(if " + dump(i->cond) + " " + dump(i->thenStmt) +
               (i->elseStmt ? " " + dump(i->elseStmt) : "") + ")";
    }
    case StmtKind::For: {
        auto* f = static_cast<const ForStmt*>(s);
        return "(for " + dump(f->init) + " " + dump(f->cond) + " " + dump(f->step) + " " +
               dump(f->body) + ")";
    }
    case StmtKind::While: {
        auto* w = static_cast<const WhileStmt*>(s);
        return "(while " + dump(w->cond) + " " + dump(w->body) + ")";
    }
    case StmtKind::DoWhile: {
        auto* d = static_cast<const DoWhileStmt*>(s);
        return "(do " + dump(d->body) + " " + dump(d->cond) + ")";
    }
    case StmtKind::Break:
        return "break";
    case StmtKind::Continue:
        return "continue";
    case StmtKind::Return: {
        auto* r = static_cast<const ReturnStmt*>(s);
        return r->value ? "(return " + dump(r->value) + ")" : "(return)";
    }
    case StmtKind::Discard:
        return "discard";
    case StmtKind::Empty:
        return ";";
    }
    return "?";
}

std::string dump(const TranslationUnit& tu) {
    std::string out;
    for (const TopLevel& t : tu.decls) {
        if (!out.empty()) out += "\n";
        switch (t.kind) {
        case TopLevel::Kind::Variables: {
            for (size_t i = 0; i < t.vars.size(); ++i) out += (i ? " " : "") + dumpVar(t.vars[i]);
            break;
        }
        case TopLevel::Kind::Function:
            out += dumpFunction(t.function);
            break;
        case TopLevel::Kind::Struct:
            out += dumpStruct(t.structDecl);
            break;
        case TopLevel::Kind::Typedef:
            out += dumpTypedef(t.typedefDecl);
            break;
        }
    }
    return out;
}

// ---------------------------------------------------------------- helpers

struct Parsed {
    SourceManager sm;
    DiagnosticEngine diags;
    std::vector<Token> tokens;
    std::unique_ptr<TranslationUnit> tu;

    std::string errors() const {
        std::string out;
        for (const Diagnostic& d : diags.all()) {
            if (!out.empty()) out += "\n";
            out += d.code + " " + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) +
                   " " + d.message;
        }
        return out;
    }
};

std::unique_ptr<Parsed> parseText(const std::string& text, ParserOptions opts = {}) {
    auto p = std::make_unique<Parsed>();
    uint32_t file = p->sm.addFile("test.cg", text);
    p->tokens = lexFile(p->sm, file, p->diags);
    p->tu = parse(p->tokens, p->diags, opts);
    return p;
}

// Parses and returns the dump; fails the test on any diagnostic.
std::string ok(const std::string& text) {
    auto p = parseText(text);
    EXPECT_EQ(p->errors(), "") << text;
    return dump(*p->tu);
}

// Dump of one expression, parsed as the initializer of a global.
std::string expr(const std::string& text, const std::string& prelude = "") {
    auto p = parseText(prelude + "\nfloat4 v__ = " + text + ";");
    EXPECT_EQ(p->errors(), "") << text;
    const TopLevel& last = p->tu->decls.back();
    if (last.kind != TopLevel::Kind::Variables || last.vars.empty()) return "<no var>";
    return dump(last.vars[0]->init);
}

// Dump of a function body's statements.
std::string body(const std::string& text, const std::string& prelude = "") {
    auto p = parseText(prelude + "\nvoid f__() {\n" + text + "\n}");
    EXPECT_EQ(p->errors(), "") << text;
    const TopLevel& last = p->tu->decls.back();
    if (last.kind != TopLevel::Kind::Function) return "<no function>";
    std::string out;
    for (const Stmt* s : static_cast<const BlockStmt*>(last.function->body)->stmts)
        out += (out.empty() ? "" : " ") + dump(s);
    return out;
}

// The diagnostics of a program, as "CODE line:col message" lines.
std::string errors(const std::string& text, ParserOptions opts = {}) {
    return parseText(text, opts)->errors();
}

// ---------------------------------------------------------------- expressions

TEST(Parser, BinaryPrecedenceIsC) {
    EXPECT_EQ(expr("a + b * c"), "(+ a (* b c))");
    EXPECT_EQ(expr("a * b + c"), "(+ (* a b) c)");
    EXPECT_EQ(expr("a - b - c"), "(- (- a b) c)");
    EXPECT_EQ(expr("(a + b) * c"), "(* (+ a b) c)");
    EXPECT_EQ(expr("a || b && c | d ^ e & f == g < h << i + j * k"),
              "(|| a (&& b (| c (^ d (& e (== f (< g (<< h (+ i (* j k))))))))))");
    EXPECT_EQ(expr("a * b / c % d"), "(% (/ (* a b) c) d)");
    EXPECT_EQ(expr("a < b == c > d"), "(== (< a b) (> c d))");
    EXPECT_EQ(expr("a <= b != c >= d"), "(!= (<= a b) (>= c d))");
    EXPECT_EQ(expr("a >> 1 << 2"), "(<< (>> a 1) 2)");
    EXPECT_EQ(expr("a && b || c && d"), "(|| (&& a b) (&& c d))");
}

TEST(Parser, AssignmentConditionalComma) {
    EXPECT_EQ(body("a = b = c;"), "(expr (= a (= b c)))");
    EXPECT_EQ(body("a += b -= c;"), "(expr (+= a (-= b c)))");
    EXPECT_EQ(body("a *= 1; a /= 2; a %= 3; a <<= 4; a >>= 5; a &= 6; a |= 7; a ^= 8;"),
              "(expr (*= a 1)) (expr (/= a 2)) (expr (%= a 3)) (expr (<<= a 4)) "
              "(expr (>>= a 5)) (expr (&= a 6)) (expr (|= a 7)) (expr (^= a 8))");
    EXPECT_EQ(expr("a ? b : c ? d : e"), "(? a b (? c d e))");
    EXPECT_EQ(expr("a || b ? c + 1 : d"), "(? (|| a b) (+ c 1) d)");
    EXPECT_EQ(body("x = a ? b = 1, c : d;"), "(expr (= x (? a (, (= b 1) c) d)))");
    EXPECT_EQ(body("a = 1, b = 2, c;"), "(expr (, (, (= a 1) (= b 2)) c))");
    EXPECT_EQ(body("k = (h < float3(0, 0, 0)) ? (i) : (g);"),
              "(expr (= k (? (< h (ctor float3 0 0 0)) i g)))");
}

TEST(Parser, UnaryAndPostfix) {
    EXPECT_EQ(expr("-a.x"), "(- (. a x))");
    EXPECT_EQ(expr("!a++"), "(! (post++ a))");
    EXPECT_EQ(expr("~-+a"), "(~ (- (+ a)))");
    EXPECT_EQ(expr("++a[1]"), "(pre++ ([] a 1))");
    EXPECT_EQ(expr("--a"), "(pre-- a)");
    EXPECT_EQ(expr("a--"), "(post-- a)");
    EXPECT_EQ(expr("- - a"), "(- (- a))");
    EXPECT_EQ(expr("a[i][j + 1]"), "([] ([] a i) (+ j 1))");
    EXPECT_EQ(expr("v.xyz.x"), "(. (. v xyz) x)");
    EXPECT_EQ(expr("m._m00_m11"), "(. m _m00_m11)");
    EXPECT_EQ(expr("a.length"), "(. a length)");
    EXPECT_EQ(expr("f(x)[2]"), "([] (call f x) 2)");
    EXPECT_EQ(expr("(1).xxx"), "(. 1 xxx)");
}

TEST(Parser, CallsConstructorsAndMethods) {
    EXPECT_EQ(expr("f()"), "(call f)");
    EXPECT_EQ(expr("f(a, b + 1)"), "(call f a (+ b 1))");
    EXPECT_EQ(expr("mul(m, float4(p, 1.0)).xyz"), "(. (call mul m (ctor float4 p 1.0)) xyz)");
    EXPECT_EQ(expr("float4(1, 2, 3, 4)"), "(ctor float4 1 2 3 4)");
    EXPECT_EQ(expr("float3x3(1, float2(2, 3), r1, r2)"),
              "(ctor float3x3 1 (ctor float2 2 3) r1 r2)");
    EXPECT_EQ(expr("half2x2(a, b, c, d)"), "(ctor half2x2 a b c d)");
    EXPECT_EQ(expr("bool3(true, false, true)"), "(ctor bool3 true false true)");
    EXPECT_EQ(expr("int4(0, 0, 0, 0).x"), "(. (ctor int4 0 0 0 0) x)");
    EXPECT_EQ(expr("obj.f(a)"), "(mcall obj f a)");
    EXPECT_EQ(expr("lights[i].illuminate(p, n).x"), "(. (mcall ([] lights i) illuminate p n) x)");
    EXPECT_EQ(expr("float2(-pixelOffset, 0)"), "(ctor float2 (- pixelOffset) 0)");
}

TEST(Parser, Casts) {
    EXPECT_EQ(expr("(float3)x"), "(cast float3 x)");
    EXPECT_EQ(expr("(float)x.y"), "(cast float (. x y))");
    EXPECT_EQ(expr("(half)-x * 2"), "(* (cast half (- x)) 2)");
    EXPECT_EQ(expr("(int)(float)x"), "(cast int (cast float x))");
    EXPECT_EQ(expr("(S)x", "struct S { float a; };"), "(cast S x)");
    EXPECT_EQ(expr("(T)x", "typedef float4 T;"), "(cast T x)");
    EXPECT_EQ(expr("(float[2])x"), "(cast float[2] x)");
    // Not casts: a parenthesised name, a constructor in parentheses.
    EXPECT_EQ(expr("(a) + b"), "(+ a b)");
    EXPECT_EQ(expr("(float4(1, 2, 3, 4)).x"), "(. (ctor float4 1 2 3 4) x)");
    // A variable hides a type name of an outer scope.
    EXPECT_EQ(body("float T; y = (T) + 1;", "typedef float T;"),
              "(decl (var float T)) (expr (= y (+ T 1)))");
}

TEST(Parser, Literals) {
    auto p = parseText("float4 v = float4(0x1F, 017, 42u, 0);");
    ASSERT_EQ(p->errors(), "");
    auto* c = static_cast<ConstructExpr*>(p->tu->decls[0].vars[0]->init);
    ASSERT_EQ(c->args.size(), 4u);
    auto lit = [&](int i) { return static_cast<IntLiteralExpr*>(c->args[i]); };
    EXPECT_EQ(lit(0)->value, 31);
    EXPECT_EQ(lit(1)->value, 15);
    EXPECT_EQ(lit(2)->value, 42);
    EXPECT_TRUE(lit(2)->isUnsigned);
    EXPECT_FALSE(lit(0)->isUnsigned);
    EXPECT_EQ(lit(3)->value, 0);

    p = parseText("float4 v = float4(1.5, 2.0f, .5h, 3x); float w = 1e3; float z = 2.;");
    ASSERT_EQ(p->errors(), "");
    c = static_cast<ConstructExpr*>(p->tu->decls[0].vars[0]->init);
    auto fl = [&](int i) { return static_cast<FloatLiteralExpr*>(c->args[i]); };
    EXPECT_EQ(fl(0)->value, 1.5);
    EXPECT_EQ(fl(0)->suffix, 0);
    EXPECT_EQ(fl(1)->value, 2.0);
    EXPECT_EQ(fl(1)->suffix, 'f');
    EXPECT_EQ(fl(2)->value, 0.5);
    EXPECT_EQ(fl(2)->suffix, 'h');
    EXPECT_EQ(fl(3)->value, 3.0);
    EXPECT_EQ(fl(3)->suffix, 'x');
    EXPECT_EQ(fl(3)->spelling, "3x");
    EXPECT_EQ(static_cast<FloatLiteralExpr*>(p->tu->decls[1].vars[0]->init)->value, 1000.0);
    EXPECT_EQ(static_cast<FloatLiteralExpr*>(p->tu->decls[2].vars[0]->init)->value, 2.0);

    EXPECT_EQ(expr("true"), "true");
    auto pb = parseText("bool b = false;");
    EXPECT_FALSE(static_cast<BoolLiteralExpr*>(pb->tu->decls[0].vars[0]->init)->value);
}

// ---------------------------------------------------------------- declarations

TEST(Parser, GlobalVariables) {
    EXPECT_EQ(ok("float a, b[3];"), "(var float a) (var float b[3])");
    EXPECT_EQ(ok("uniform float4x4 m[2][3], u[];"),
              "(var uniform float4x4 m[2][3]) (var uniform float4x4 u[])");
    EXPECT_EQ(ok("static const float k = 2 * 3;"), "(var static const float k = (* 2 3))");
    EXPECT_EQ(ok("extern float e; varying float3 n : NORMAL;"),
              "(var extern float e)\n(var varying float3 n :NORMAL)");
    EXPECT_EQ(ok("uniform float4 c : register(c0);"), "(var uniform float4 c reg(c0))");
    EXPECT_EQ(ok("uniform sampler2D t : TEXUNIT0 : register(s1);"),
              "(var uniform sampler2D t :TEXUNIT0 reg(s1))");
    EXPECT_EQ(ok("float4 arr[2] : C0 = { {1, 2}, {3, 4}, };"),
              "(var float4 arr[2] :C0 = {{1 2} {3 4}})");
    EXPECT_EQ(ok("float A[2][2] = { {a, b}, {c, {d}} };"), "(var float A[2][2] = {{a b} {c {d}}})");
    EXPECT_EQ(ok("in float4 p : POSITION; out float4 o;"),
              "(var in float4 p :POSITION)\n(var out float4 o)");
    EXPECT_EQ(ok("half h; fixed3 f; double d; uint u; int4 i; bool1 b; string s;"),
              "(var half h)\n(var fixed3 f)\n(var double d)\n(var uint u)\n(var int4 i)\n"
              "(var bool1 b)\n(var string s)");
    // `texture` is an ordinary name (shaders call samplers that), not CgFX's type word.
    EXPECT_EQ(ok("uniform sampler2D texture;"), "(var uniform sampler2D texture)");
    EXPECT_EQ(ok("uniform samplerCUBE e; uniform samplerRECT r; uniform sampler3D v;"),
              "(var uniform samplerCUBE e)\n(var uniform samplerRECT r)\n"
              "(var uniform sampler3D v)");
    EXPECT_EQ(ok(";;"), "");
}

TEST(Parser, Structs) {
    EXPECT_EQ(ok("struct V { float4 p : POSITION; float3 c : COLOR0, d; };"),
              "(struct V (var float4 p :POSITION) (var float3 c :COLOR0) (var float3 d))");
    EXPECT_EQ(ok("struct Foo { float value; float twice() { return 2 * value; } };"),
              "(struct Foo (var float value) (func float twice () (block (return (* 2 value)))))");
    EXPECT_EQ(ok("interface Light { float3 illuminate(float3 p); };"),
              "(interface Light (func float3 illuminate ((var float3 p)) proto))");
    EXPECT_EQ(ok("interface I { float f(); }; struct S : I { float f() { return 1; } };"),
              "(interface I (func float f () proto))\n"
              "(struct S : I (func float f () (block (return 1))))");
    EXPECT_EQ(ok("struct S { float a; } s1, s2[2];"),
              "(var (struct S (var float a)) s1) (var (struct S (var float a)) s2[2])");
    EXPECT_EQ(ok("struct S; struct S { float a; }; S x; struct S y;"),
              "(struct S forward)\n(struct S (var float a))\n(var S x)\n(var S y)");
    EXPECT_EQ(ok("struct { float a; } anon;"), "(var (struct  (var float a)) anon)");
    // A struct name is a type name from its own member functions on.
    EXPECT_EQ(ok("struct N { float v; N next() { N n; return n; } };"),
              "(struct N (var float v) (func N next () (block (decl (var N n)) (return n))))");
    auto p = parseText("struct Foo { float value; float twice() { return value; } };");
    const StructDecl* s = p->tu->decls[0].structDecl;
    ASSERT_EQ(s->methods.size(), 1u);
    EXPECT_EQ(s->methods[0]->ownerStruct, s);
    EXPECT_EQ(s->fields[0]->scope, VarDecl::Scope::StructMember);
}

TEST(Parser, Typedefs) {
    EXPECT_EQ(ok("typedef float4 color; color c = color(1, 0, 0, 1);"),
              "(typedef float4 color)\n(var color c = (ctor color 1 0 0 1))");
    EXPECT_EQ(ok("typedef float arr3[3], A; A a;"),
              "(typedef float arr3[3])\n(typedef float A)\n(var A a)");
    EXPECT_EQ(ok("typedef packed float P[4];"), "(typedef packed float P[4])");
    EXPECT_EQ(ok("typedef struct { float x; } P; P p;"),
              "(typedef (struct  (var float x)) P)\n(var P p)");
}

TEST(Parser, Functions) {
    EXPECT_EQ(ok("float f(float);"), "(func float f ((var float )) proto)");
    EXPECT_EQ(ok("void g(void) {}"), "(func void g () (block))");
    EXPECT_EQ(ok("inline float h() { return 1; } static void k() { discard; }"),
              "(func inline float h () (block (return 1)))\n"
              "(func static void k () (block discard))");
    EXPECT_EQ(
        ok("float4 main(float4 p : POSITION, in float2 uv : TEXCOORD0, out float4 o : COLOR,\n"
           "  inout float x, in out float y, const uniform float4x4 mvp, float s = 2.0,\n"
           "  uniform sampler2D t : register(s0), float a[4], float u[]) : COLOR { return p; }"),
        "(func float4 main ((var float4 p :POSITION) (var in float2 uv :TEXCOORD0) "
        "(var out float4 o :COLOR) (var inout float x) (var inout float y) "
        "(var uniform const float4x4 mvp) (var float s = 2.0) (var uniform sampler2D t reg(s0)) "
        "(var float a[4]) (var float u[])) :COLOR (block (return p)))");
    // S is undeclared: a word before a name is a type all the same (sema reports it if the
    // entry reaches f), so a file's unused functions parse whatever they name.
    auto p = parseText("void f(float a, S b);");
    EXPECT_EQ(p->errors(), "");
    EXPECT_EQ(p->tu->decls[0].function->params[1]->typeSpec.name, "S");
    p = parseText("float4 main() : COLOR { return 1; }");
    ASSERT_EQ(p->errors(), "");
    const FunctionDecl* f = p->tu->decls[0].function;
    EXPECT_EQ(f->returnSemantic, "COLOR");
    EXPECT_EQ(f->returnSemanticLoc.column, 17u);
    EXPECT_EQ(f->loc.column, 8u);
    EXPECT_EQ(f->params.size(), 0u);
}

// ---------------------------------------------------------------- statements

TEST(Parser, Statements) {
    EXPECT_EQ(body("{ a = 1; } ;"), "(block (expr (= a 1))) ;");
    EXPECT_EQ(body("if (a) b = 1; else if (c) b = 2; else { b = 3; }"),
              "(if a (expr (= b 1)) (if c (expr (= b 2)) (block (expr (= b 3)))))");
    EXPECT_EQ(body("if (a) if (b) x; else y;"), "(if a (if b (expr x) (expr y)))");
    EXPECT_EQ(body("for (int i = 0; i < 3; i++) x += i;"),
              "(for (decl (var int i = 0)) (< i 3) (post++ i) (expr (+= x i)))");
    EXPECT_EQ(body("for (i = 0, j = 1; ; ) break;"),
              "(for (expr (, (= i 0) (= j 1))) null null break)");
    EXPECT_EQ(body("for (;;) continue;"), "(for null null null continue)");
    EXPECT_EQ(body("while (t < 1) { t += d; if (t > 0.5) break; }"),
              "(while (< t 1) (block (expr (+= t d)) (if (> t 0.5) break)))");
    EXPECT_EQ(body("do x--; while (x > 0);"), "(do (expr (post-- x)) (> x 0))");
    EXPECT_EQ(body("return; discard;"), "(return) discard");
    EXPECT_EQ(body("const float k = 1; static float s; float a, b[2] = {1, 2};"),
              "(decl (var const float k = 1)) (decl (var static float s)) "
              "(decl (var float a) (var float b[2] = {1 2}))");
    EXPECT_EQ(body("struct L { float3 c; }; L l; l.c = 0;"),
              "(decl (struct L (var float3 c))) (decl (var L l)) (expr (= (. l c) 0))");
    EXPECT_EQ(body("typedef float2 P; P p;"), "(decl (typedef float2 P)) (decl (var P p))");
    EXPECT_EQ(body("float4(1, 2, 3, 4);"), "(expr (ctor float4 1 2 3 4))");
    EXPECT_EQ(body("A = { {1, 2}, {3, 4} };"), "(expr (= A {{1 2} {3 4}}))");
    // The for-init declaration is scoped to the loop; the outer T is a type again.
    EXPECT_EQ(body("for (float T = 0; T < 1; T++) ; T t;", "typedef float T;"),
              "(for (decl (var float T = 0)) (< T 1) (post++ T) ;) (decl (var T t))");
    auto p = parseText("void f() { int x; }");
    auto* blk = static_cast<BlockStmt*>(p->tu->decls[0].function->body);
    EXPECT_EQ(static_cast<DeclStmt*>(blk->stmts[0])->vars[0]->scope, VarDecl::Scope::Local);
    EXPECT_EQ(blk->endLoc.column, 19u);
}

// ---------------------------------------------------------------- locations

TEST(Parser, NodeLocations) {
    auto p = parseText("float4 v =\n  (a + b) * c.xy;\nvoid f() {\n  x = y; }");
    ASSERT_EQ(p->errors(), "");
    const VarDecl* v = p->tu->decls[0].vars[0];
    EXPECT_EQ(v->loc.line, 1u);
    EXPECT_EQ(v->loc.column, 8u); // the name
    EXPECT_EQ(v->typeSpec.loc.column, 1u);
    auto* mul = static_cast<BinaryExpr*>(v->init);
    EXPECT_EQ(mul->loc.line, 2u);
    EXPECT_EQ(mul->loc.column, 3u); // the "(" that starts it
    EXPECT_EQ(mul->opLoc.column, 11u);
    auto* add = static_cast<BinaryExpr*>(mul->lhs);
    EXPECT_EQ(add->loc.column, 4u);
    EXPECT_EQ(add->opLoc.column, 6u);
    auto* member = static_cast<MemberExpr*>(mul->rhs);
    EXPECT_EQ(member->loc.column, 13u);
    EXPECT_EQ(member->memberLoc.column, 15u);
    const FunctionDecl* f = p->tu->decls[1].function;
    auto* stmt = static_cast<ExprStmt*>(static_cast<BlockStmt*>(f->body)->stmts[0]);
    EXPECT_EQ(stmt->loc.line, 4u);
    EXPECT_EQ(stmt->loc.column, 3u);
    auto* assign = static_cast<AssignExpr*>(stmt->expr);
    EXPECT_EQ(assign->opLoc.column, 5u);

    p = parseText("float s : TEXCOORD3;");
    EXPECT_EQ(p->tu->decls[0].vars[0]->semanticLoc.column, 11u);
}

// Tokens from a macro expansion: nodes point at the use, diagnostics keep both places.
TEST(Parser, MacroExpansionLocations) {
    std::vector<Token> toks;
    auto tok = [&](TokenKind k, const char* text, uint32_t col) {
        Token t;
        t.kind = k;
        t.text = text;
        t.loc = {1, 1, col};     // in the macro body, line 1
        t.expansion = {1, 7, 5}; // used on line 7
        toks.push_back(t);
    };
    tok(TokenKind::Identifier, "float", 1);
    tok(TokenKind::Identifier, "x", 7);
    tok(TokenKind::Equal, "=", 9);
    tok(TokenKind::Identifier, "a", 11);
    tok(TokenKind::Plus, "+", 13);
    tok(TokenKind::Semicolon, ";", 15);
    tok(TokenKind::EndOfFile, "", 16);
    DiagnosticEngine diags;
    auto tu = parse(toks, diags);
    ASSERT_EQ(diags.all().size(), 1u);
    const Diagnostic& d = diags.all()[0];
    EXPECT_EQ(d.code, "C0000");
    EXPECT_EQ(d.loc.line, 1u);
    EXPECT_EQ(d.loc.column, 15u);
    EXPECT_EQ(d.expansionLoc.line, 7u);
    EXPECT_EQ(d.message, "syntax error, unexpected ';' at token \";\"");

    toks.erase(toks.begin() + 4); // drop the "+"
    DiagnosticEngine diags2;
    tu = parse(toks, diags2);
    ASSERT_FALSE(diags2.hasErrors());
    const VarDecl* v = tu->decls[0].vars[0];
    EXPECT_EQ(v->loc.line, 7u);
    EXPECT_EQ(v->init->loc.line, 7u);
    EXPECT_EQ(v->init->loc.column, 5u);
}

// ---------------------------------------------------------------- diagnostics

TEST(Parser, SyntaxErrorMessages) {
    EXPECT_EQ(errors("float4 f(float a) { return a +; }"),
              "C0000 1:31 syntax error, unexpected ';' at token \";\"");
    EXPECT_EQ(errors("float x = (1;"), "C0000 1:13 syntax error, unexpected ';' at token \";\"");
    EXPECT_EQ(errors("void f() { a = b c; }"),
              "C0000 1:18 syntax error, unexpected identifier at token \"c\"");
    EXPECT_EQ(errors("void f() { a = b 1; }"),
              "C0000 1:18 syntax error, unexpected integer constant at token \"1\"");
    EXPECT_EQ(errors("void f() { a = b 1.5; }"),
              "C0000 1:18 syntax error, unexpected floating point constant at token \"1.5\"");
    EXPECT_EQ(errors("void f() { a = b float4(1); }"),
              "C0000 1:18 syntax error, unexpected type name at token \"float4\"");
    EXPECT_EQ(errors("void f() { a = b if; }"),
              "C0000 1:18 syntax error, unexpected 'if' at token \"if\"");
    EXPECT_EQ(errors("void f() { a = { 1 }; b = {1} + 1; }"),
              "C0000 1:31 syntax error, unexpected '+' at token \"+\"");
    EXPECT_EQ(errors("void f() { x = @; }"),
              "C0000 1:16 syntax error, illegal character at token \"@\"");
    EXPECT_EQ(errors("void f() { x = 123abc; }"),
              "C0000 1:16 syntax error, invalid numeric constant at token \"123abc\"");
    EXPECT_EQ(errors("float f() { return 1;"),
              "C0000 1:22 syntax error, unexpected $end at token \"<EOF>\"");
    EXPECT_EQ(errors("void f() { else x; }"),
              "C0000 1:12 syntax error, unexpected 'else' at token \"else\"");
    EXPECT_EQ(errors("float4 v : register(0);"),
              "C0000 1:21 syntax error, unexpected integer constant at token \"0\"");
    EXPECT_EQ(errors("float a = S::x;"),
              "C0000 1:12 syntax error, unexpected '::' at token \"::\"");
}

TEST(Parser, TypeNameExpected) {
    EXPECT_EQ(errors("void f(uniform x) {}"), "C0501 1:16 type name expected at token \"x\"");
    EXPECT_EQ(errors("void f(float4 a, 3) {}"), "C0501 1:18 type name expected at token \"3\"");
    EXPECT_EQ(errors("uniform ;"), "C0501 1:9 type name expected at token \";\"");
    EXPECT_EQ(errors("struct S { 3 x; };"), "C0501 1:12 type name expected at token \"3\"");
    EXPECT_EQ(errors("void f() { const x = 1; }"), "C0501 1:18 type name expected at token \"x\"");
    // A function with its return type left out (the book, section 8.1).
    EXPECT_EQ(errors("main_v(float4 p : POSITION)\n{\n}\nfloat4 ok;"),
              "C0000 1:7 syntax error, unexpected '(' at token \"(\"\n"
              "C0501 1:7 type name expected at token \"(\"");
}

TEST(Parser, ReservedAndUnsupported) {
    EXPECT_EQ(errors("void f() { switch (x) { case 0: y = 1; break; default: y = 2; } x = 1; }"),
              "C0502 1:12 \"switch\" is reserved and not supported");
    EXPECT_EQ(errors("void f() { goto l; }"), "C0502 1:12 \"goto\" is reserved and not supported");
    EXPECT_EQ(errors("void f() { case 1: x; }"),
              "C0502 1:12 \"case\" is reserved and not supported");
    EXPECT_EQ(errors("class C { };"), "C0502 1:1 \"class\" is reserved and not supported");
    EXPECT_EQ(errors("void f() { x = new S; }"),
              "C0502 1:16 \"new\" is reserved and not supported");
    EXPECT_EQ(errors("signed int u;"), "C0502 1:1 \"signed\" is reserved and not supported");
    EXPECT_EQ(errors("float this;"), "C0502 1:7 \"this\" is reserved and not supported");
    EXPECT_EQ(errors("template<T> float f();"),
              "C0502 1:1 \"template\" is reserved and not supported");
    EXPECT_EQ(errors("technique T { pass P { VertexProgram = compile vp40 main(); } }\nfloat ok;"),
              "C0502 1:1 \"technique\" is CgFX syntax, which is not supported here");
    EXPECT_EQ(errors("sampler2D s = sampler_state { MinFilter = Linear; };\nfloat ok;"),
              "C0502 1:15 \"sampler_state\" is CgFX syntax, which is not supported here");
    EXPECT_EQ(errors("float4x4 m : WORLD < string UIName = \"World\"; >;"),
              "C0502 1:20 CgFX annotations are not supported here");
    EXPECT_EQ(errors("vs_2_0 float4 v;"),
              "C0502 1:1 profile name \"vs_2_0\" is only allowed before a function declaration");
    EXPECT_EQ(errors("string s = \"abc\";"),
              "C0502 1:12 string literals are not supported in expressions");
    EXPECT_EQ(errors("row_major float4x4 m;"),
              "C0502 1:1 \"row_major\" is reserved and not supported");
}

TEST(Parser, RecoveryReportsSeveralErrors) {
    EXPECT_EQ(errors("void f() {\n  a = ;\n  b = c d;\n  e = 1;\n}\nfloat g(x) {}\n"),
              "C0000 2:7 syntax error, unexpected ';' at token \";\"\n"
              "C0000 3:9 syntax error, unexpected identifier at token \"d\"\n"
              "C0501 6:9 type name expected at token \"x\"");
    // A missing ';' before a line that starts a new declaration loses nothing after it.
    auto p = parseText("float a\nfloat b;\nstruct S { float x float y; float z; };\nfloat c;");
    EXPECT_EQ(p->errors(), "C0000 1:8 syntax error, expected ';' at the end of the line (before "
                           "\"float\")\n"
                           "C0000 3:20 syntax error, unexpected type name at token \"float\"");
    // The member list keeps the declarators parsed before the error.
    EXPECT_EQ(dump(*p->tu), "(var float b)\n(struct S (var float x) (var float z))\n(var float c)");
    // An error inside a parameter list skips the whole function, body included.
    p = parseText("void f(float a b) { x = ; }\nfloat after;");
    EXPECT_EQ(p->errors(), "C0000 1:16 syntax error, unexpected identifier at token \"b\"");
    EXPECT_EQ(dump(*p->tu), "(var float after)");
    // Stray closers at file scope.
    EXPECT_EQ(errors("} ) float ok;"), "C0501 1:1 type name expected at token \"}\"\n"
                                       "C0501 1:3 type name expected at token \")\"");
}

// The book's listing 11 prints the entry as "void main_ f(".
TEST(Parser, BookListingWithSpaceInName) {
    auto p = parseText("\n\n\n\nvoid main_ f(float4 position : TEXCOORD0,\n"
                       "            out float4 color : COLOR)\n{\n  color = position;\n}\n");
    EXPECT_EQ(p->errors(), "C0000 5:12 syntax error, unexpected identifier at token \"f\"");
}

TEST(Parser, ErrorLimitStopsParsing) {
    std::string text;
    for (int i = 0; i < 500; ++i) text += "@;";
    auto p = parseText(text);
    EXPECT_EQ(p->diags.errorCount(), 100);
    EXPECT_EQ(p->diags.all().back().code, "C9999");
}

// ---------------------------------------------------------------- nesting limit

// Tokens of `prefix (open x n) mid (close x n) suffix`, each piece lexed once and repeated
// (lexing a 100000-token line is the slow part otherwise).
struct DeepTokens {
    SourceManager sm;
    std::vector<Token> tokens;
    DeepTokens(const std::string& prefix, const std::string& open, const std::string& mid,
               const std::string& close, const std::string& suffix, int n) {
        DiagnosticEngine d;
        auto piece = [&](const std::string& text) {
            std::vector<Token> t = lexFile(sm, sm.addFile("deep.cg", text), d);
            t.pop_back(); // EndOfFile
            return t;
        };
        auto append = [&](const std::vector<Token>& t, int times) {
            for (int i = 0; i < times; ++i) tokens.insert(tokens.end(), t.begin(), t.end());
        };
        append(piece(prefix), 1);
        append(piece(open), n);
        append(piece(mid), 1);
        append(piece(close), n);
        std::vector<Token> last = lexFile(sm, sm.addFile("deep.cg", suffix), d);
        append(last, 1);
    }
};

TEST(Parser, NestingLimit) {
    const int n = 100000;
    // 100000 nested parentheses, balanced: one error, and parsing continues after it.
    {
        DeepTokens deep("float x = ", "(", "1", ")", ";\nfloat ok;", n);
        DiagnosticEngine d;
        auto tu = parse(deep.tokens, d);
        ASSERT_EQ(d.errorCount(), 1);
        EXPECT_EQ(d.all()[0].code, "C0503");
        EXPECT_EQ(d.all()[0].message, "nesting too deep");
        EXPECT_EQ(dump(*tu), "(var float ok)");
    }
    // Blocks, if-chains, unary operators, casts, conditionals, assignments, brace lists,
    // structs, calls, indexing, and parentheses never closed; 5000 levels each (any number
    // past the limit takes the same path).
    struct Case {
        const char *prefix, *open, *mid, *close, *suffix;
    };
    for (const Case& c :
         {Case{"void f() ", "{", "", "}", ""}, Case{"void f() { ", "if (a) ", "x;", "", "}"},
          Case{"float x = ", "- ", "1", "", ";"}, Case{"float x = ", "(float)", "1", "", ";"},
          Case{"float x = ", "a ? b : ", "c", "", ";"}, Case{"void f() { ", "a = ", "1", "", "; }"},
          Case{"float x[1] = ", "{", "1", "}", ";"},
          Case{"", "struct S { ", "float a;", " } s; ", ";"},
          Case{"float x = ", "f(", "1", ")", ";"}, Case{"float x = ", "a[", "1", "]", ";"},
          Case{"void f() { x = ", "(", "", "", ""}, Case{"float x = ", "(", "", "", ""}}) {
        DeepTokens deep(c.prefix, c.open, c.mid, c.close, c.suffix, 5000);
        DiagnosticEngine d;
        parse(deep.tokens, d);
        int tooDeep = 0;
        for (const Diagnostic& diag : d.all()) tooDeep += diag.code == "C0503";
        EXPECT_EQ(tooDeep, 1) << c.prefix << c.open;
        EXPECT_LE(d.errorCount(), 2) << c.prefix << c.open;
    }
    // The limit is an option; a shallow program is unaffected.
    ParserOptions opts;
    opts.maxNestingDepth = 8;
    EXPECT_EQ(errors("float x = ((((1))));", opts), "");
    EXPECT_EQ(errors("float x = ((((((((((1))))))))));", opts), "C0503 1:19 nesting too deep");
}

// ---------------------------------------------------------------- robustness

// Every prefix of a valid program, and random token soup, parses without hanging or crashing.
TEST(Parser, ArbitraryTokenSequences) {
    const std::string program =
        "struct V { float4 p : POSITION; float f() { return p.x; } };\n"
        "typedef float3 C; uniform sampler2D t : register(s0);\n"
        "float4 main(in V v, out float4 o : COLOR, uniform float k = 1) : COLOR {\n"
        "  float a[2] = { 1, { 2 } }; for (int i = 0; i < 2; i++) { if (a[i] > 0) break; }\n"
        "  do { o = (float4)v.f() * -k ? 1 : 2; } while (false); return o;\n"
        "}\n";
    SourceManager sm;
    DiagnosticEngine lexDiags;
    uint32_t file = sm.addFile("p.cg", program);
    std::vector<Token> all = lexFile(sm, file, lexDiags);
    ASSERT_FALSE(lexDiags.hasErrors());
    {
        DiagnosticEngine d;
        parse(all, d);
        EXPECT_FALSE(d.hasErrors());
    }
    for (size_t n = 0; n + 1 < all.size(); ++n) {
        std::vector<Token> prefix(all.begin(), all.begin() + static_cast<long>(n));
        DiagnosticEngine d;
        parse(prefix, d); // no EndOfFile token at all
        prefix.push_back(all.back());
        DiagnosticEngine d2;
        parse(prefix, d2);
        // Cut inside the function: always an error, the last one at the end of file.
        if (n > 60 && n + 2 < all.size()) {
            ASSERT_TRUE(d2.hasErrors()) << n;
            const std::string& last = d2.all().back().message;
            EXPECT_TRUE(last.find("$end") != std::string::npos ||
                        last.find("(before the end of the file)") != std::string::npos)
                << n << ": " << last;
        }
    }
    std::mt19937 rng(12345);
    std::vector<Token> pool(all.begin(), all.end() - 1);
    Token unknown;
    unknown.kind = TokenKind::Unknown;
    unknown.text = "$";
    pool.push_back(unknown);
    for (int round = 0; round < 300; ++round) {
        std::vector<Token> soup;
        size_t len = rng() % 400;
        for (size_t i = 0; i < len; ++i) soup.push_back(pool[rng() % pool.size()]);
        soup.push_back(all.back());
        DiagnosticEngine d;
        parse(soup, d);
    }
    DiagnosticEngine d;
    auto tu = parse({}, d);
    EXPECT_TRUE(tu->decls.empty());
    EXPECT_FALSE(d.hasErrors());
}

TEST(Parser, IsBuiltinTypeName) {
    for (const char* w : {"void",        "bool",           "int",
                          "uint",        "float",          "half",
                          "fixed",       "double",         "float4",
                          "float4x3",    "half2x2",        "bool3",
                          "int4",        "fixed1x1",       "uint2",
                          "double4x4",   "sampler",        "sampler1D",
                          "sampler2D",   "sampler3D",      "samplerCUBE",
                          "samplerRECT", "sampler1DARRAY", "sampler2DARRAY",
                          "string",      "isampler2D",     "usamplerBUF",
                          "isamplerRBUF"})
        EXPECT_TRUE(isBuiltinTypeName(w)) << w;
    for (const char* w :
         {"float5",   "float0",     "float4x5",  "float4x",         "float44",  "void4",
          "vec4",     "interface",  "inout",     "sampler2DShadow", "texture",  "Float4",
          "floatx4",  "",           "cint",      "cfloat",          "int4x4x4", "isampler",
          "usampler", "isampler5D", "fsampler2D"})
        EXPECT_FALSE(isBuiltinTypeName(w)) << w;
}

// ---------------------------------------------------------------- the book corpus

std::filesystem::path sourceDir() {
    if (const char* env = std::getenv("CGC_SOURCE_DIR")) return env;
#ifdef CGC_SOURCE_DIR
    return CGC_SOURCE_DIR;
#else
    return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
#endif
}

// Files whose manifest names a C0xxx error must report it first, at that line; every other
// file (valid, or wrong only for sema) must parse without a diagnostic.
TEST(Parser, BookCorpus) {
    std::filesystem::path dir = sourceDir() / "tests" / "cg_corpus" / "book";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no corpus at " << dir;
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".cg") continue;
        ++files;
        std::ifstream in(entry.path(), std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        std::vector<std::pair<std::string, uint32_t>> parseErrors;
        std::filesystem::path manifest = entry.path();
        manifest.replace_extension(".manifest");
        std::ifstream mf(manifest);
        for (std::string line; std::getline(mf, line);) {
            std::istringstream ls(line);
            std::string key, stage, entryName, code;
            uint32_t lineNo = 0;
            // C0501 is also sema's (an undeclared word before a name parses as a type).
            if (ls >> key >> stage >> entryName >> code >> lineNo && key == "error:" &&
                code.rfind("C0", 0) == 0 && code != "C0501")
                parseErrors.push_back({code, lineNo});
        }
        auto p = parseText(text.str());
        SCOPED_TRACE(entry.path().filename().string());
        if (!parseErrors.empty() && !p->diags.hasErrors()) {
            ADD_FAILURE() << "expected " << parseErrors[0].first;
            continue;
        }
        if (parseErrors.empty()) {
            EXPECT_EQ(p->errors(), "");
            continue;
        }
        {
            EXPECT_EQ(p->diags.all()[0].code, parseErrors[0].first);
            EXPECT_EQ(p->diags.all()[0].loc.line, parseErrors[0].second) << p->errors();
        }
    }
    if (files == 0) GTEST_SKIP() << "corpus is empty";
}

} // namespace
