// Sema, types: type specifiers to IR types (built-in words, structs, interfaces and their
// implementations), integer constant expressions and array dimensions. Split from sema.cpp
// because every declaration needs these and none of them depends on a scope's contents beyond
// a lookup; the Checker class is in sema_impl.h.
#include "sema_impl.h"

#include "ir/constant_fold.h"
#include "ir/semantics.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <limits>
#include <tuple>

namespace cgc {

using namespace ast;

namespace {

std::optional<ir::ScalarKind> scalarWord(std::string_view w) {
    if (w == "float" || w == "double") return ir::ScalarKind::Float;
    if (w == "half") return ir::ScalarKind::Half;
    if (w == "fixed") return ir::ScalarKind::Fixed;
    if (w == "int") return ir::ScalarKind::Int;
    if (w == "uint") return ir::ScalarKind::UInt;
    if (w == "bool") return ir::ScalarKind::Bool;
    return std::nullopt;
}

// float, float3, half4x4, bool2 ...; null if `name` is not such a word.
const ir::Type* builtinNumericType(ir::TypeTable& types, const std::string& name) {
    size_t i = 0;
    while (i < name.size() && std::isalpha(static_cast<unsigned char>(name[i]))) ++i;
    auto kind = scalarWord(std::string_view(name).substr(0, i));
    if (!kind) return nullptr;
    std::string_view rest = std::string_view(name).substr(i);
    auto digit = [](char c) { return c >= '1' && c <= '4'; };
    if (rest.empty()) return types.scalar(*kind);
    if (rest.size() == 1 && digit(rest[0])) return types.vector(*kind, rest[0] - '0');
    if (rest.size() == 3 && digit(rest[0]) && rest[1] == 'x' && digit(rest[2]))
        return types.matrix(*kind, rest[0] - '0', rest[2] - '0');
    return nullptr;
}

// sampler, sampler2D ...; isampler2D / usampler2D ... (gp4fp.txt: lookups return int / unsigned
// int vectors).
const ir::Type* samplerType(ir::TypeTable& types, const std::string& name) {
    if (name == "sampler") return types.sampler(ir::SamplerDim::Generic);
    std::string_view word = name;
    ir::ScalarKind texel = ir::ScalarKind::Float;
    if (word.starts_with("isampler") || word.starts_with("usampler")) {
        texel = word[0] == 'i' ? ir::ScalarKind::Int : ir::ScalarKind::UInt;
        word.remove_prefix(1);
    }
    if (!word.starts_with("sampler")) return nullptr;
    word.remove_prefix(7);
    // NV_explicit_multisample's renderbuffer sampler reads a multisample 2D texture.
    ir::SamplerDim d =
        word == "RBUF" ? ir::SamplerDim::Dim2DMS : ir::samplerDimFromName(std::string(word));
    return d == ir::SamplerDim::Generic ? nullptr : types.sampler(d, false, texel);
}

} // namespace

// ---------------------------------------------------------------- types

const ir::Type* Checker::resolveType(TypeSpec& spec) {
    if (spec.resolved) return spec.resolved;
    if (!spec.templateArgs.empty()) return spec.resolved = resolveTemplateType(spec);
    if (spec.structDef) return spec.resolved = resolveStruct(spec.structDef);
    if (spec.name == "void") return spec.resolved = types_.voidType();
    if (spec.name == "string") return spec.resolved = types_.stringType();
    if (auto t = builtinNumericType(types_, spec.name)) return spec.resolved = t;
    if (auto t = samplerType(types_, spec.name)) return spec.resolved = t;
    if (Symbol* s = lookup(spec.name); s && s->type) return spec.resolved = s->type;
    diags_.error("C0501", spec.loc, "type name expected at token \"" + spec.name + "\"");
    noteSimilarType(spec.name, spec.loc);
    return nullptr;
}

const ir::Type* Checker::resolveStruct(StructDecl* s) {
    if (auto it = structTypes_.find(s); it != structTypes_.end()) return it->second;
    ir::Type* t = types_.createStruct(s->name);
    structOwner_[s] = diagOwner_;
    structTypes_[s] = t;
    structDecls_[t] = s;
    s->type = t;
    if (!s->name.empty()) {
        Symbol& sym = scopes_.back()[s->name];
        if (sym.type && sym.type != t) {
            diags_.error("C1014", s->loc,
                         "redefinition of struct \"" + s->name +
                             "\" (a struct is defined once per scope: rename one, or guard a "
                             "header included twice with #pragma once or #ifndef)");
            if (auto prev = structDecls_.find(sym.type); prev != structDecls_.end())
                diags_.note(prev->second->loc, "\"" + s->name + "\" is first defined here");
        }
        sym.type = t;
    }
    limits_.checkIdentifier(s->name, s->loc);
    limits_.beginStruct(t);
    std::vector<ir::StructMember> members;
    std::vector<SourceLoc> memberLocs;
    for (VarDecl* f : s->fields) {
        limits_.checkIdentifier(f->name, f->loc);
        const ir::Type* ft = resolveType(f->typeSpec);
        if (!ft) continue;
        ft = applyArrayDims(ft, f->arrayDims, f->loc, false, f->typeSpec.isPacked);
        if (limits_.holdsIncomplete(ft, f->loc, f->name, s->name)) continue;
        f->type = ft;
        const ir::Type* element = ft;
        while (element->isArray()) element = element->element();
        if (isInterfaceType(element))
            diags_.error("C1072", f->loc,
                         "member \"" + f->name + "\" of \"" + s->name + "\" has interface type \"" +
                             typeName(element) +
                             "\": cgc resolves calls through interfaces at compile time, from "
                             "locals and parameters only, and a struct member cannot say which "
                             "implementation it holds (use a parameter or local of the interface "
                             "type, or a member of the implementing struct's type)");
        if (std::any_of(members.begin(), members.end(),
                        [&](const ir::StructMember& m) { return m.name == f->name; }))
            diags_.error("C1014", f->loc, "redefinition of member \"" + f->name + "\"");
        members.push_back(
            {f->name, ft, f->semantic.empty() ? "" : canonicalSemanticWithModifier(f->semantic)});
        memberLocs.push_back(f->loc);
    }
    types_.setStructMembers(t, std::move(members));
    limits_.endStruct(t);
    limits_.checkStruct(t, memberLocs, s->loc);
    structs_.push_back(s);
    for (FunctionDecl* m : s->methods) {
        DiagOwnerScope owner(*this, m);
        declareFunctionSignature(m);
        if (m->body) functions_.push_back(m);
    }
    if (s->isInterface && !s->fields.empty())
        diags_.error("C1070", s->fields.front()->loc,
                     "interface \"" + s->name + "\" may only declare member functions");
    if (s->isInterface)
        for (FunctionDecl* m : s->methods)
            if (m->body)
                diags_.error("C1070", m->loc,
                             "interface member function \"" + m->name + "\" may not have a body");
    if (s->interfaces.size() > 1)
        diags_.error("C1070", s->loc, "struct \"" + s->name + "\" may inherit one interface only");
    if (!s->interfaces.empty()) {
        Symbol* sym = lookup(s->interfaces.front());
        auto decl = sym && sym->type ? structDecls_.find(sym->type) : structDecls_.end();
        if (decl == structDecls_.end() || !decl->second->isInterface)
            diags_.error("C1070", s->loc, "\"" + s->interfaces.front() + "\" is not an interface");
        else
            s->implements = decl->second;
        checkImplementation(s);
    }
    return t;
}

bool Checker::isInterfaceType(const ir::Type* t) const {
    auto it = t ? structDecls_.find(t) : structDecls_.end();
    return it != structDecls_.end() && it->second->isInterface;
}

bool Checker::implementsInterface(const ir::Type* s, const ir::Type* i) const {
    auto it = s ? structDecls_.find(s) : structDecls_.end();
    return it != structDecls_.end() && it->second->implements && it->second->implements->type == i;
}

void Checker::checkImplementation(StructDecl* s) {
    if (!s->implements) return;
    for (FunctionDecl* im : s->implements->methods) {
        bool found = false;
        for (FunctionDecl* m : s->methods) {
            if (m->name != im->name || m->params.size() != im->params.size() || !m->body) continue;
            bool same = m->resolvedReturn == im->resolvedReturn;
            for (size_t i = 0; same && i < m->params.size(); ++i)
                same = m->params[i]->type == im->params[i]->type &&
                       m->params[i]->quals.direction == im->params[i]->quals.direction;
            found = found || same;
        }
        if (!found)
            diags_.error("C1071", s->loc,
                         "struct \"" + s->name + "\" does not define member function \"" +
                             im->name + "\" of interface \"" + s->implements->name + "\"");
    }
}

// An integer constant expression (array sizes, constant indices): literals, `const` ints,
// + - * / % and integral casts, computed as the target does (ir/constant_fold.h: 32-bit,
// wrapping; an unsigned operand makes the operation unsigned). Division by zero is not a
// constant. The value is the int's (or unsigned int's) exact value.
std::optional<long long> Checker::evalConstInt(Expr* e) {
    auto v = evalIntConstant(e);
    if (!v) return std::nullopt;
    return static_cast<long long>(v->value); // canonical: an exact 32-bit value
}

// A `const` variable's integer value, evaluated once (memoised): `const int c1 = c0 + c0;
// const int c2 = c1 + c1; ...` would otherwise be evaluated 2^n times (a hang at 40 lines).
// While it is evaluated it reads as not constant, so an initializer naming itself ends.
std::optional<Checker::IntConstant> Checker::constantOfVar(const VarDecl* var) {
    if (auto [it, fresh] = constInts_.try_emplace(var); !fresh) return it->second;
    auto v = evalIntConstant(var->init);
    const ir::Type* vt = var->type;
    if (v && vt && vt->isScalar() && ir::isIntegerKind(vt->scalarKind()))
        v = IntConstant{ir::convertComponent(v->value, v->kind, vt->scalarKind()),
                        vt->scalarKind()};
    constInts_[var] = v;
    return v;
}

std::optional<Checker::IntConstant> Checker::evalIntConstant(Expr* x) {
    // Bounded like expressions in sema: a left-associative chain can be arbitrarily deep.
    struct Depth {
        int& d;
        explicit Depth(int& d) : d(++d) {}
        ~Depth() { --d; }
    } depth(constEvalDepth_);
    if (!x || constEvalDepth_ > kMaxExprDepth) return std::nullopt;
    switch (x->kind) {
    case ExprKind::IntLiteral: {
        auto* lit = static_cast<IntLiteralExpr*>(x);
        ir::ScalarKind k = lit->isUnsigned ? ir::ScalarKind::UInt : ir::ScalarKind::Int;
        return IntConstant{ir::canonicalComponent(k, static_cast<double>(lit->value)), k};
    }
    case ExprKind::Name: {
        Symbol* s = lookup(static_cast<NameExpr*>(x)->name);
        if (!s || !s->var || !s->var->quals.isConst || !s->var->init) return std::nullopt;
        return constantOfVar(s->var);
    }
    case ExprKind::ImplicitConversion:
    case ExprKind::Cast: {
        Expr* inner = x->kind == ExprKind::Cast ? static_cast<CastExpr*>(x)->operand
                                                : static_cast<ImplicitConversionExpr*>(x)->operand;
        auto v = evalIntConstant(inner);
        if (!v || !x->type || !x->type->isScalar() || !ir::isIntegerKind(x->type->scalarKind()))
            return std::nullopt;
        ir::ScalarKind k = x->type->scalarKind();
        return IntConstant{ir::convertComponent(v->value, v->kind, k), k};
    }
    case ExprKind::Unary: {
        auto* u = static_cast<UnaryExpr*>(x);
        auto v = evalIntConstant(u->operand);
        if (!v || u->op == UnaryOp::Plus) return v;
        if (u->op != UnaryOp::Minus) return std::nullopt;
        return IntConstant{ir::foldIntegerUnary(ir::UnaryOp::Negate, v->kind, v->value), v->kind};
    }
    case ExprKind::Binary: {
        auto* b = static_cast<BinaryExpr*>(x);
        auto l = evalIntConstant(b->lhs), r = evalIntConstant(b->rhs);
        if (!l || !r) return std::nullopt;
        ir::ScalarKind k = l->kind == ir::ScalarKind::UInt || r->kind == ir::ScalarKind::UInt
                               ? ir::ScalarKind::UInt
                               : ir::ScalarKind::Int;
        ir::BinaryOp op;
        switch (b->op) {
        case BinaryOp::Add:
            op = ir::BinaryOp::Add;
            break;
        case BinaryOp::Sub:
            op = ir::BinaryOp::Sub;
            break;
        case BinaryOp::Mul:
            op = ir::BinaryOp::Mul;
            break;
        case BinaryOp::Div:
            op = ir::BinaryOp::Div;
            break;
        case BinaryOp::Mod:
            op = ir::BinaryOp::Mod;
            break;
        default:
            return std::nullopt;
        }
        auto v = ir::foldIntegerBinary(op, k, ir::convertComponent(l->value, l->kind, k),
                                       ir::convertComponent(r->value, r->kind, k));
        if (!v) return std::nullopt; // by zero: not a constant
        return IntConstant{*v, k};
    }
    default:
        return std::nullopt;
    }
}

// Spec, "Arrays" / "Vector and matrix types": a packed array of 1-4 elements of a numeric
// scalar type is the vector type (`packed float a[4]` is float4), a packed array of 1-4
// vectors the matrix type (`packed float2 m[3]` and `packed float m[3][2]` are float3x2).
// A packed array of unpacked arrays cannot be declared; cgc's profiles support no other
// packed arrays (more than 4 elements, matrices or non-numeric elements). `innerLength`: the
// length of the packed level just inside this one in the same declaration (0: none), so that
// `packed float m[3][1]` is float3x1 although float1 is float.
const ir::Type* Checker::packedArray(const ir::Type* element, int length, int innerLength,
                                     SourceLoc loc) {
    if (element->isArray()) {
        diags_.error("C1064", loc,
                     "packed array of unpacked array type " + element->str() +
                         " is not allowed (declare the inner array packed, e.g. in a typedef)");
    } else if (!element->isScalar() && !element->isVector()) {
        diags_.error("C1064", loc,
                     "packed array of " + element->str() +
                         ": packed arrays are vectors (of scalars) and matrices (of vectors)");
    } else if (length < 1 || length > 4) {
        diags_.error("C1064", loc,
                     "packed array of " + std::to_string(length) +
                         " elements: packed arrays (vectors and matrices) have 1 to 4");
    } else if (element->isScalar() && innerLength == 0) {
        return types_.vector(element->scalarKind(), length);
    } else {
        int cols = element->isScalar() ? 1 : element->vectorSize();
        return types_.matrix(element->scalarKind(), length, cols);
    }
    return types_.array(element, std::max(length, 1));
}

const ir::Type* Checker::applyArrayDims(const ir::Type* base, std::vector<Expr*>& dims,
                                        SourceLoc loc, bool allowUnsized, bool packed) {
    // C order: `float a[2][3]` is an array of 2 arrays of 3, so wrap innermost first.
    const ir::Type* t = base;
    int inner = 0;
    for (auto it = dims.rbegin(); it != dims.rend(); ++it) {
        int length = 0;
        if (*it) {
            auto v = evalConstInt(*it);
            if (!v || *v <= 0) {
                diags_.error("C1060", (*it)->loc,
                             "array dimension must be a positive integer constant");
                length = 1;
            } else if (*v > TypeLimits::kMaxArrayLength) {
                diags_.error("C1060", (*it)->loc,
                             "array dimension " + std::to_string(*v) + " is over the limit of " +
                                 std::to_string(TypeLimits::kMaxArrayLength) + " elements");
                length = 1;
            } else {
                length = static_cast<int>(*v);
            }
        } else if (packed) {
            diags_.error("C1064", loc, "a packed array needs a size (it is a vector or matrix)");
            length = 1;
        } else if (!allowUnsized) {
            diags_.error("C1060", loc, "unsized array is only allowed as a parameter");
            length = 1;
        }
        // Past the rank limit (reported once) the remaining dimensions are dropped, so no
        // type thousands of levels deep is ever built.
        if (!limits_.allowDimension(t, *it ? (*it)->loc : loc)) break;
        if (packed) {
            t = packedArray(t, length, inner, *it ? (*it)->loc : loc);
            if (!t->isScalar() && !t->isVector() && !t->isMatrix()) packed = false; // reported
            inner = length;
        } else {
            t = types_.array(t, length);
        }
    }
    return t;
}

} // namespace cgc
