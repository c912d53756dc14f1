// Sema, expressions: typing of names, members and swizzles, indexing, operators, assignments,
// constructors and casts. Conversions and overload resolution for calls are in
// sema_overloads.cpp.
#include "sema_impl.h"

#include <algorithm>

namespace cgc {

using namespace ast;
using ir::ScalarKind;

namespace {

// Lanes of a vector swizzle (`xyzw`, `rgba` or `stpq`, not mixed); empty if invalid.
std::vector<int> parseSwizzle(const std::string& s, int size) {
    static const std::string xyzw = "xyzw", rgba = "rgba", stpq = "stpq";
    if (s.empty() || s.size() > 4) return {};
    const std::string& set = xyzw.find(s[0]) != std::string::npos   ? xyzw
                             : stpq.find(s[0]) != std::string::npos ? stpq
                                                                    : rgba;
    std::vector<int> lanes;
    for (char c : s) {
        size_t i = set.find(c);
        if (i == std::string::npos || static_cast<int>(i) >= size) return {};
        lanes.push_back(static_cast<int>(i));
    }
    return lanes;
}

// Matrix swizzles: `._m00_m12` (zero-based) or `._11_23` (one-based); row*4+col.
std::vector<int> parseMatrixSwizzle(const std::string& s, int rows, int cols) {
    std::vector<int> out;
    size_t i = 0;
    while (i < s.size()) {
        if (s[i] != '_') return {};
        ++i;
        int base = 1;
        if (i < s.size() && s[i] == 'm') {
            base = 0;
            ++i;
        }
        if (i + 2 > s.size() || !isdigit(s[i]) || !isdigit(s[i + 1])) return {};
        int r = s[i] - '0' - base, c = s[i + 1] - '0' - base;
        if (r < 0 || c < 0 || r >= rows || c >= cols) return {};
        out.push_back(r * 4 + c);
        i += 2;
    }
    if (out.empty() || out.size() > 4) return {};
    return out;
}

bool hasRepeats(const std::vector<int>& v) {
    for (size_t i = 0; i < v.size(); ++i)
        for (size_t j = i + 1; j < v.size(); ++j)
            if (v[i] == v[j]) return true;
    return false;
}

} // namespace
// ---------------------------------------------------------------- expressions

const ir::Type* Checker::checkExpr(Expr*& e) {
    if (!e) return nullptr;
    if (e->type) return e->type; // already checked (e.g. re-entered through convertTo)
    if (exprDepth_ >= kMaxExprDepth) {
        if (!exprDepthReported_)
            diags_.error("C0503", e->loc,
                         "expression nested too deeply (limit " + std::to_string(kMaxExprDepth) +
                             ")");
        exprDepthReported_ = true;
        return nullptr;
    }
    ++exprDepth_;
    const ir::Type* t = checkExprInner(e);
    --exprDepth_;
    if (e->kind != ExprKind::ImplicitConversion) e->type = t;
    return t;
}

const ir::Type* Checker::checkExprInner(Expr*& e) {
    switch (e->kind) {
    case ExprKind::IntLiteral: // `7u` is unsigned int; `7`, `7i`, `7l` are (c)int
        return static_cast<IntLiteralExpr*>(e)->isUnsigned ? types_.scalar(ScalarKind::UInt)
                                                           : types_.intType();
    case ExprKind::FloatLiteral:
        switch (static_cast<FloatLiteralExpr*>(e)->suffix) {
        case 'h':
            return types_.scalar(ScalarKind::Half);
        case 'x':
            return types_.scalar(ScalarKind::Fixed);
        default:
            return types_.floatType();
        }
    case ExprKind::BoolLiteral:
        return types_.boolType();
    case ExprKind::Name:
        return checkName(static_cast<NameExpr*>(e));
    case ExprKind::Member:
        return checkMember(static_cast<MemberExpr*>(e));
    case ExprKind::Index:
        return checkIndex(static_cast<IndexExpr*>(e));
    case ExprKind::Call:
        return checkCallOrAlias(e);
    case ExprKind::Construct:
        return checkConstructOrConversion(e);
    case ExprKind::Cast:
        return checkCastOrStructCast(e);
    case ExprKind::Unary:
        return checkUnary(static_cast<UnaryExpr*>(e));
    case ExprKind::Binary:
        return checkBinary(static_cast<BinaryExpr*>(e));
    case ExprKind::Assign:
        return checkAssign(static_cast<AssignExpr*>(e));
    case ExprKind::Conditional:
        return checkConditional(static_cast<ConditionalExpr*>(e));
    case ExprKind::Comma: {
        auto* c = static_cast<CommaExpr*>(e);
        checkExpr(c->lhs);
        return checkExpr(c->rhs);
    }
    case ExprKind::InitList:
        diags_.error("C1020", e->loc, "brace list is only allowed in an initializer");
        return nullptr;
    case ExprKind::ImplicitConversion:
        return e->type;
    }
    return nullptr;
}

const ir::Type* Checker::checkName(NameExpr* e) {
    Symbol* s = lookup(e->name);
    if (!s || !s->var) {
        if (s && !s->functions.empty())
            diags_.error("C1008", e->loc, "function \"" + e->name + "\" used as a variable");
        else {
            diags_.error("C1008", e->loc, "undefined variable \"" + e->name + "\"");
            noteSimilarVariable(e->name, e->loc);
        }
        return nullptr;
    }
    e->decl = s->var;
    e->isLValue = true;
    if (s->var->scope == VarDecl::Scope::Global && currentFunction_)
        globalUses_[currentFunction_].insert(s->var);
    else if (s->var->scope == VarDecl::Scope::Global && currentGlobal_)
        initGlobalUses_[currentGlobal_].insert(s->var);
    return s->var->type;
}

const ir::Type* Checker::checkMember(MemberExpr* e) {
    const ir::Type* bt = checkExpr(e->base);
    if (!bt) return nullptr;
    auto notStruct = [&]() {
        diags_.error("C1010", e->memberLoc.valid() ? e->memberLoc : e->loc,
                     "expression left of .\"" + e->member + "\" is not a struct or array");
        return nullptr;
    };
    if (bt->isStruct()) {
        int idx = bt->memberIndex(e->member);
        if (idx < 0) {
            SourceLoc at = e->memberLoc.valid() ? e->memberLoc : e->loc;
            diags_.error("C1018", at,
                         "\"" + e->member + "\" is not a member of struct \"" + bt->structName() +
                             "\"");
            noteSimilarMember(bt, e->member, at);
            return nullptr;
        }
        e->memberKind = MemberKind::StructField;
        e->fieldIndex = idx;
        e->isLValue = e->base->isLValue;
        return bt->members()[idx].type;
    }
    if (bt->isArray()) {
        if (e->member != "length") return notStruct();
        e->memberKind = MemberKind::ArrayLength;
        return types_.intType();
    }
    if (bt->isScalar() || bt->isVector()) {
        std::vector<int> lanes = parseSwizzle(e->member, bt->isScalar() ? 1 : bt->vectorSize());
        if (lanes.empty()) {
            diags_.error("C1061", e->memberLoc.valid() ? e->memberLoc : e->loc,
                         "invalid swizzle \"" + e->member + "\" on \"" + typeName(bt) + "\"");
            return nullptr;
        }
        e->memberKind = MemberKind::Swizzle;
        e->components = lanes;
        e->isLValue = e->base->isLValue && !hasRepeats(lanes);
        return types_.vector(bt->scalarKind(), static_cast<int>(lanes.size()));
    }
    if (bt->isMatrix()) {
        std::vector<int> elems = parseMatrixSwizzle(e->member, bt->rows(), bt->cols());
        if (elems.empty()) {
            diags_.error("C1061", e->memberLoc.valid() ? e->memberLoc : e->loc,
                         "invalid matrix swizzle \"" + e->member + "\" on \"" + typeName(bt) +
                             "\"");
            return nullptr;
        }
        e->memberKind = MemberKind::MatrixSwizzle;
        e->components = elems;
        e->isLValue = e->base->isLValue && !hasRepeats(elems);
        return types_.vector(bt->scalarKind(), static_cast<int>(elems.size()));
    }
    return notStruct();
}

const ir::Type* Checker::checkIndex(IndexExpr* e) {
    const ir::Type* bt = checkExpr(e->base);
    const ir::Type* it = checkExpr(e->index);
    if (!bt || !it) return nullptr;
    if (!it->isScalar() || it->scalarKind() == ScalarKind::Bool) {
        diags_.error("C1062", e->index->loc, "array index must be an integer scalar");
        return nullptr;
    }
    if (it->scalarKind() != ScalarKind::Int)
        convertTo(e->index, types_.intType(), "C1062", "array index");
    recordUnsizedUniformIndex(e);
    if (auto v = evalConstInt(e->index)) {
        int limit = bt->isArray()    ? bt->arrayLength()
                    : bt->isVector() ? bt->vectorSize()
                    : bt->isMatrix() ? bt->rows()
                                     : 0;
        if (limit > 0 && (*v < 0 || *v >= limit))
            diags_.error("C1063", e->index->loc,
                         "index " + std::to_string(*v) + " out of range for \"" + typeName(bt) +
                             "\"");
    }
    e->isLValue = e->base->isLValue;
    if (bt->isArray()) return bt->element();
    if (bt->isVector()) return types_.scalar(bt->scalarKind());
    if (bt->isMatrix()) return types_.vector(bt->scalarKind(), bt->cols());
    diags_.error("C1062", e->loc,
                 "subscripted value \"" + typeName(bt) + "\" is not an array, vector or matrix");
    return nullptr;
}

// Root variable of an lvalue path like `a.b[2].xy`.
static NameExpr* lvalueRoot(Expr* e) {
    while (true) {
        if (e->kind == ExprKind::Member)
            e = static_cast<MemberExpr*>(e)->base;
        else if (e->kind == ExprKind::Index)
            e = static_cast<IndexExpr*>(e)->base;
        else
            break;
    }
    return e->kind == ExprKind::Name ? static_cast<NameExpr*>(e) : nullptr;
}

void Checker::requireLValue(Expr* target, SourceLoc loc) {
    if (!target->type) return;
    NameExpr* root = lvalueRoot(target);
    if (!root || !target->isLValue || !root->decl) {
        diags_.error("C1011", loc, "invalid assignment target: not an lvalue");
        return;
    }
    VarDecl* v = root->decl;
    if (v->quals.isConst) {
        diags_.error("C1026", loc, "assignment to const variable");
        return;
    }
    if (v->scope == VarDecl::Scope::Global && !v->quals.isStatic) {
        // Spec: "uniform variables may be read and written just like non-uniform variables";
        // a written uniform gets a private copy initialised from it (lowering). Samplers
        // cannot be copied: only `g = s;` in the entry is resolved (recordSamplerGlobalAssign).
        const ir::Type* t = v->type;
        while (t && t->isArray()) t = t->element();
        bool holdsSampler = t && t->isSampler();
        if (t && t->isStruct())
            for (const auto& m : t->members()) holdsSampler = holdsSampler || m.type->isSampler();
        if (holdsSampler) {
            diags_.error("C1028", loc,
                         "assignment to uniform sampler variable \"" + v->name +
                             "\": a sampler cannot be copied; cgc resolves a global sampler only "
                             "from one assignment \"" +
                             v->name +
                             " = s;\" of a uniform sampler "
                             "s at the top level of the entry function");
            return;
        }
    }
    if (v->scope == VarDecl::Scope::StructMember) {
        diags_.error("C3006", loc,
                     "assignment to struct member \"" + v->name +
                         "\" inside a member function is not supported");
        return;
    }
    assigned_.insert(v);
}

const ir::Type* Checker::checkUnary(UnaryExpr* e) {
    const ir::Type* t = checkExpr(e->operand);
    if (!t) return nullptr;
    switch (e->op) {
    case UnaryOp::Plus:
    case UnaryOp::Minus:
        if (!t->isNumeric() || t->scalarKind() == ScalarKind::Bool) break;
        return t;
    case UnaryOp::Not: {
        if (!t->isNumeric() || t->isMatrix()) break;
        const ir::Type* bt = types_.boolLike(t);
        convertTo(e->operand, bt, "C1020", "operand of \"!\"");
        return bt;
    }
    case UnaryOp::BitNot:
        if (!t->isIntegral()) {
            diags_.error("C1021", e->loc, "operands to \"~\" must be integral");
            return nullptr;
        }
        return t;
    case UnaryOp::PreInc:
    case UnaryOp::PreDec:
    case UnaryOp::PostInc:
    case UnaryOp::PostDec:
        if (!t->isNumeric() || t->scalarKind() == ScalarKind::Bool) break;
        requireLValue(e->operand, e->loc);
        return t;
    }
    diags_.error("C1020", e->loc,
                 std::string("invalid operand of type \"") + typeName(t) + "\" to \"" +
                     unaryOpSpelling(e->op) + "\"" +
                     (t->scalarKind() == ScalarKind::Bool && e->op != UnaryOp::Not
                          ? ": Cg has no arithmetic on bool; cast with (float) (or (int)) first"
                          : ""));
    return nullptr;
}

const ir::Type* Checker::checkBinary(BinaryExpr* e) {
    const ir::Type* lt = checkExpr(e->lhs);
    const ir::Type* rt = checkExpr(e->rhs);
    if (!lt || !rt) return nullptr;
    SourceLoc loc = e->opLoc.valid() ? e->opLoc : e->loc;
    const char* spelling = binaryOpSpelling(e->op);
    auto invalid = [&]() {
        diags_.error("C1020", loc,
                     std::string("invalid operands of types \"") + typeName(lt) + "\" and \"" +
                         typeName(rt) + "\" to \"" + spelling + "\"");
        return nullptr;
    };
    if (!lt->isNumeric() || !rt->isNumeric()) return invalid();
    switch (e->op) {
    case BinaryOp::Mod:
    case BinaryOp::Shl:
    case BinaryOp::Shr:
    case BinaryOp::BitAnd:
    case BinaryOp::BitOr:
    case BinaryOp::BitXor: {
        bool bitwise =
            e->op == BinaryOp::BitAnd || e->op == BinaryOp::BitOr || e->op == BinaryOp::BitXor;
        auto ok = [&](const ir::Type* t) { return t->isIntegral() || (bitwise && t->isBoolean()); };
        if (!ok(lt) || !ok(rt)) {
            const char* name = e->op == BinaryOp::Shl   ? "shl"
                               : e->op == BinaryOp::Shr ? "shr"
                                                        : spelling;
            diags_.error("C1021", loc,
                         std::string("operands to \"") + name + "\" must be integral");
            return nullptr;
        }
        break;
    }
    default:
        break;
    }
    bool logical = e->op == BinaryOp::LogicalAnd || e->op == BinaryOp::LogicalOr;
    ScalarKind k = logical ? ScalarKind::Bool : commonKind(e->lhs, e->rhs);
    if (!logical && k == ScalarKind::Bool &&
        !(e->op == BinaryOp::Equal || e->op == BinaryOp::NotEqual || e->op == BinaryOp::BitAnd ||
          e->op == BinaryOp::BitOr || e->op == BinaryOp::BitXor)) {
        diags_.error("C1020", loc,
                     std::string("invalid operands of types \"") + typeName(lt) + "\" and \"" +
                         typeName(rt) + "\" to \"" + spelling +
                         "\": Cg has no arithmetic on bool; cast with (float) (or (int)) first");
        return nullptr;
    }
    const ir::Type* shape = binaryShape(lt, rt, k);
    if (!shape && (e->op == BinaryOp::Add || e->op == BinaryOp::Sub || e->op == BinaryOp::Mul ||
                   e->op == BinaryOp::Div))
        shape = truncatedShape(lt, rt, k); // constructors.cpp: NVIDIA's cgc truncated
    if (!shape) return invalid();
    convertTo(e->lhs, shape, "C1020", "operand");
    convertTo(e->rhs, shape, "C1020", "operand");
    switch (e->op) {
    case BinaryOp::Less:
    case BinaryOp::Greater:
    case BinaryOp::LessEqual:
    case BinaryOp::GreaterEqual:
    case BinaryOp::Equal:
    case BinaryOp::NotEqual:
        return types_.boolLike(shape);
    default:
        return shape;
    }
}

const ir::Type* Checker::checkAssign(AssignExpr* e) {
    const ir::Type* tt = checkExpr(e->target);
    SourceLoc loc = e->opLoc.valid() ? e->opLoc : e->loc;
    if (!tt) {
        checkExpr(e->value);
        return nullptr;
    }
    if (recordSamplerGlobalAssign(e)) {
        checkExpr(e->value);
        return tt;
    }
    requireLValue(e->target, loc);
    if (e->op == AssignOp::None) {
        convertTo(e->value, tt, "C1020", "assignment");
        if (e->target->kind == ExprKind::Name && isInterfaceType(tt)) {
            VarDecl* d = static_cast<NameExpr*>(e->target)->decl;
            if (d && d->scope == VarDecl::Scope::Local) bindInterfaceLocal(d, e->value, loc);
        }
        return tt;
    }
    const ir::Type* vt = checkExpr(e->value);
    if (!vt) return nullptr;
    bool integral = e->op == AssignOp::Mod || e->op == AssignOp::Shl || e->op == AssignOp::Shr ||
                    e->op == AssignOp::BitAnd || e->op == AssignOp::BitOr ||
                    e->op == AssignOp::BitXor;
    if (integral && (!tt->isIntegral() || !vt->isIntegral())) {
        diags_.error("C1021", loc,
                     std::string("operands to \"") + assignOpSpelling(e->op) +
                         "\" must be integral");
        return nullptr;
    }
    if (!tt->isNumeric() || !vt->isNumeric() || !binaryShape(tt, vt, tt->scalarKind())) {
        diags_.error("C1020", loc,
                     "invalid operands of types \"" + typeName(tt) + "\" and \"" + typeName(vt) +
                         "\" to \"" + assignOpSpelling(e->op) + "\"");
        return nullptr;
    }
    // `v *= s` smears s; `s *= v` would narrow, which Cg warns about.
    const ir::Type* shape = binaryShape(tt, vt, tt->scalarKind());
    convertTo(e->value, shape, "C1020", "assignment");
    return tt;
}

const ir::Type* Checker::checkConditional(ConditionalExpr* e) {
    const ir::Type* ct = checkExpr(e->cond);
    const ir::Type* at = checkExpr(e->thenExpr);
    const ir::Type* bt = checkExpr(e->elseExpr);
    if (!ct || !at || !bt) return nullptr;
    if (at == bt && !at->isNumeric()) {
        if (ct != types_.boolType()) convertTo(e->cond, types_.boolType(), "C1020", "condition");
        return at;
    }
    const ir::Type* shape = binaryShape(at, bt, commonKind(e->thenExpr, e->elseExpr));
    if (shape && !ct->isScalar()) shape = binaryShape(shape, ct, shape->scalarKind());
    if (!shape || !ct->isNumeric() || ct->isMatrix()) {
        diags_.error("C1020", e->loc, "incompatible operands to \"?:\"");
        return nullptr;
    }
    convertTo(e->cond, ct->isScalar() ? types_.boolType() : types_.boolLike(shape), "C1020",
              "condition");
    convertTo(e->thenExpr, shape, "C1020", "\"?:\"");
    convertTo(e->elseExpr, shape, "C1020", "\"?:\"");
    return shape;
}

const ir::Type* Checker::checkConstruct(ConstructExpr* e) {
    const ir::Type* t = resolveType(e->typeSpec);
    bool ok = true;
    int total = 0;
    for (Expr*& a : e->args) {
        const ir::Type* at = checkExpr(a);
        if (!at) {
            ok = false;
            continue;
        }
        if (!at->isNumeric()) {
            diags_.error("C1020", a->loc,
                         "invalid argument of type \"" + typeName(at) + "\" to constructor");
            ok = false;
            continue;
        }
        total += at->componentCount();
    }
    if (!t || !ok) return t;
    if (!t->isNumeric()) {
        diags_.error("C1020", e->loc, "type \"" + typeName(t) + "\" has no constructor");
        return nullptr;
    }
    bool smear = e->args.size() == 1 && e->args[0]->type->isScalar();
    if (!smear && total != t->componentCount()) {
        diags_.error("C1115", e->loc,
                     "constructor \"" + typeName(t) + "\" needs " +
                         std::to_string(t->componentCount()) + " components, got " +
                         std::to_string(total));
        return t;
    }
    for (Expr*& a : e->args)
        convertTo(a, types_.withScalarKind(a->type, t->scalarKind()), "C1020", "constructor");
    return t;
}

const ir::Type* Checker::checkCast(CastExpr* e) {
    const ir::Type* t = resolveType(e->typeSpec);
    const ir::Type* from = checkExpr(e->operand);
    if (!t || !from) return t;
    if (from == t) return t;
    bool ok = false;
    if (from->isNumeric() && t->isNumeric()) {
        ok = conversionRank(from, t, true) != ConversionRank::None ||
             from->componentCount() == t->componentCount();
    }
    if (!ok) {
        diags_.error("C1056", e->loc,
                     "cannot cast from \"" + typeName(from) + "\" to \"" + typeName(t) + "\"");
        return nullptr;
    }
    return t;
}

} // namespace cgc
