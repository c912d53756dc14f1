// FunctionPrinter: statements, expressions, inlining and loops (see printer.h); the value
// expressions (operators, constructors, conversions) are in printer_expressions.cpp.
//
// Operator mapping (Cg meaning kept):
//   - arithmetic is componentwise as in Cg; a Splat operand of + - * / % & | ^ << >>
//     prints as its scalar (`v * 0.5`); matrix * matrix (Cg's componentwise `*`) is
//     matrixCompMult; float % is cg_fmod (sign of x); int % is `%` at 1.30+ / ES 3.00,
//     else cg_imod (a - b * (a / b));
//   - comparisons of vectors are lessThan / greaterThan / equal / ...; && and || on bool
//     vectors are cg_and / cg_or (componentwise); ! on a bool vector is not();
//   - Select with a bool condition is `c ? a : b`; with a bool vector, mix(b, a, c) for
//     float vectors at 1.30+ / ES 3.00 (any type at 4.50), else cg_select; an array
//     Select at 1.10 / ES 1.00 (no array-valued ?:) is one `c ? a[i] : b[i]` per element;
//   - `x = x op y` prints `x op= y`, and `i = i + 1` on an int `i++`;
//   - a Store right after the uninitialised declaration of its variable becomes the
//     initializer (`vec3 N = ...;`);
//   - a swizzle of a swizzle folds (`v.xyz.xy` -> `v.xy`), and a vector constructor
//     of components of one vector is a swizzle (`vec3(m[0].y, m[0].z, m[0].w)` ->
//     `m[0].yzw`, Cg's matrix swizzles); conversions of constants are constants;
//   - arrays before 1.20 / ES 3.00 (no array constructors or assignment) are written
//     element by element, structs holding an array member by member.
#include "printer.h"

#include "builtins.h"
#include "ir/constant_fold.h"

#include <algorithm>
#include <cmath>

namespace cgc::glsl {

using namespace cgc::ir;

namespace {

const Instruction* asInst(const Value* v) {
    return v && v->valueKind() == Value::Kind::Instruction ? static_cast<const Instruction*>(v)
                                                           : nullptr;
}

bool contains(const std::vector<const Value*>& v, const Value* x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

const char* kLane = "xyzw";

bool isIntScalar(const Type* t) {
    return t->isScalar() &&
           (t->scalarKind() == ScalarKind::Int || t->scalarKind() == ScalarKind::UInt);
}

std::string stripSemicolon(std::string s) {
    if (!s.empty() && s.back() == ';') s.pop_back();
    return s;
}

} // namespace

FunctionPrinter::FunctionPrinter(EmitContext& ctx, const Function& f)
    : ctx_(ctx), f_(f), names_(&ctx.names) {}

// ------------------------------------------------------------------ analysis

void FunctionPrinter::noteUse(const Value* v, const Block* at, const Instruction* user,
                              size_t index) {
    if (!v) return;
    Use& u = uses_[v];
    ++u.count;
    u.user = user;
    u.operandIndex = index;
    if (const Instruction* i = asInst(v); i && i->parent() != at) u.sameBlock = false;
}

void FunctionPrinter::analyze(const Block* b) {
    for (const Instruction* inst : b->instructions()) {
        for (size_t i = 0; i < inst->operands().size(); ++i) noteUse(inst->operand(i), b, inst, i);
        if (inst->op() == Op::Loop && inst->loopCondition() && inst->blocks().size() > 1)
            noteUse(inst->loopCondition(), inst->block(1), inst, 0);
        for (const Block* child : inst->blocks()) analyze(child);
    }
}

// ------------------------------------------------------------------ function

std::string FunctionPrinter::print() {
    // Room for a small function's values up front: growing the tables from empty rehashed
    // them a handful of times per function.
    uses_.reserve(32);
    analyze(f_.body());
    std::string sig;
    if (f_.isEntryPoint()) {
        sig = "void main()";
    } else {
        const Type* rt = f_.returnType();
        sig = ctx_.precisionQualifier(rt) + ctx_.typeName(rt) + " " + ctx_.functionName[&f_] + "(";
        for (size_t i = 0; i < f_.params().size(); ++i) {
            const Param* p = f_.params()[i];
            std::string name = names_.claim(p->name(), "p" + std::to_string(i));
            locals_[p] = name;
            ParamDirection d = f_.paramDirection(i);
            if (i) sig += ", ";
            if (d == ParamDirection::Out) sig += "out ";
            if (d == ParamDirection::InOut) sig += "inout ";
            sig += ctx_.declare(p->type(), name);
        }
        sig += ")";
    }
    std::vector<Stmt> body = block(f_.body());
    if (f_.returnType()->isVoid() && !body.empty() && body.back().kind == Stmt::Kind::Jump &&
        body.back().lines.size() == 1 && body.back().lines[0] == "return;")
        body.pop_back();
    if (!f_.isEntryPoint() && !f_.returnType()->isVoid() && !returnsValue_) {
        // GLSL wants a `return value;` in a function that has a result, even one whose every
        // path discards (glslang: "function does not return a value"); Cg does too (C1110),
        // but folding can remove them all: an unrolled loop's copy that always discards drops
        // the return after the loop. Never reached.
        const std::string name = names_.claim("unreached");
        Stmt s;
        s.kind = Stmt::Kind::Jump;
        s.lines.push_back(ctx_.declare(f_.returnType(), name) + ";");
        s.lines.push_back("return " + name + ";");
        body.push_back(std::move(s));
    }
    std::string out = sig + " {\n";
    for (const std::string& l : indent(body)) out += l + "\n";
    out += "}\n";
    return out;
}

std::vector<std::string> FunctionPrinter::indent(const std::vector<Stmt>& stmts) {
    std::vector<std::string> lines;
    for (const Stmt& s : stmts)
        for (const std::string& l : s.lines) lines.push_back(l.empty() ? l : "    " + l);
    return lines;
}

std::vector<Stmt> FunctionPrinter::block(const Block* b) {
    std::vector<Stmt> stmts;
    std::vector<Stmt>* saved = out_;
    out_ = &stmts;
    for (const Instruction* inst : b->instructions()) visit(inst);
    out_ = saved;
    return stmts;
}

void FunctionPrinter::emit(Stmt s) {
    out_->push_back(std::move(s));
}

void FunctionPrinter::statement(const std::string& text) {
    Stmt s;
    s.kind = Stmt::Kind::Simple;
    s.lines.push_back(text + ";");
    emit(std::move(s));
}

// ------------------------------------------------------------------ values

std::string FunctionPrinter::tempName(const Value* v) {
    if (v && !v->name().empty()) return names_.claim(v->name(), "t");
    for (;;) {
        std::string n = "_t" + std::to_string(++tempCounter_);
        if (!names_.contains(n)) return names_.claim(n, "t");
    }
}

Expr FunctionPrinter::materialize(const Value* v, const Expr& e, const Type* t) {
    std::string name = tempName(v);
    Stmt s;
    s.kind = Stmt::Kind::Decl;
    if (copiedPiecewise(t)) {
        s.lines.push_back(ctx_.declare(t, name) + ";");
        emit(std::move(s));
        if (e.elements)
            assignElements(name, e);
        else
            copyArray(name, e.text, t);
    } else {
        s.lines.push_back(ctx_.declare(t, name) + " = " + e.text + ";");
        emit(std::move(s));
    }
    return Expr(name, kPostfix, true);
}

bool FunctionPrinter::hasSideEffects(const Expr& e) {
    return e.call || !e.writes.empty();
}

Expr FunctionPrinter::evaluated(const Expr& e, const Type* t) {
    if (e.cheap && e.reads.empty() && !hasSideEffects(e)) return e;
    return materialize(nullptr, e, t);
}

Expr FunctionPrinter::cheap(const Expr& e, const Type* t) {
    if (e.cheap) return e;
    return materialize(nullptr, e, t);
}

void FunctionPrinter::define(const Instruction* inst, Expr&& e) {
    const Use* found = uses_.find(inst);
    Use u = found ? *found : Use{};
    if (u.count == 0) {
        if (e.call || !e.writes.empty()) statement(e.text);
        return;
    }
    if (e.elements) { // element-wise array constructor: only a Var or Store can take it
        bool direct = u.count == 1 && u.sameBlock && u.user &&
                      ((u.user->op() == Op::Var && u.operandIndex == 0) ||
                       (u.user->op() == Op::Store && u.operandIndex == 1));
        if (direct)
            pending_.push_back({inst, std::make_unique<Expr>(std::move(e)), u.count});
        else
            values_[inst] = materialize(inst, e, inst->type());
        return;
    }
    bool immutable = e.cheap && e.reads.empty() && !e.call && e.writes.empty();
    if (immutable || (u.sameBlock && (u.count == 1 || e.cheap)))
        pending_.push_back({inst, std::make_unique<Expr>(std::move(e)), u.count});
    else
        values_[inst] = materialize(inst, e, inst->type());
}

Expr FunctionPrinter::peekValue(const Value* v) {
    switch (v->valueKind()) {
    case Value::Kind::Constant:
        return ctx_.constant(static_cast<const Constant*>(v));
    case Value::Kind::Undef: {
        std::string z = ctx_.zeroValue(v->type());
        if (!z.empty()) return Expr(z, kPostfix, true);
        if (auto known = values_.find(v); known != values_.end()) return known->second;
        std::string name = tempName(nullptr);
        Stmt s;
        s.kind = Stmt::Kind::Decl;
        s.lines.push_back(ctx_.declare(v->type(), name) + ";");
        emit(std::move(s));
        return values_[v] = Expr(name, kPostfix, true);
    }
    case Value::Kind::Param: {
        Expr e(locals_[v], kPostfix, true);
        if (v->type()->isPointer()) e.reads.push_back(v);
        return e;
    }
    case Value::Kind::Instruction:
        break;
    }
    if (auto known = values_.find(v); known != values_.end()) return known->second;
    for (Pending& p : pending_)
        if (p.value == v) return *p.expr;
    const Instruction* inst = asInst(v);
    if (inst && inst->type()->isPointer()) return peekPointer(v);
    return Expr("0 /* missing value */", kPostfix, true);
}

Expr FunctionPrinter::value(const Value* v) {
    if (v->valueKind() != Value::Kind::Instruction) return peekValue(v);
    if (auto known = values_.find(v); known != values_.end()) return known->second;
    for (size_t i = 0; i < pending_.size(); ++i) {
        if (pending_[i].value != v) continue;
        if (--pending_[i].remaining > 0) return *pending_[i].expr;
        // Its last use: moved out once, not copied (a named local returned beside other
        // returns is moved a second time).
        std::unique_ptr<Expr> last = std::move(pending_[i].expr);
        pending_.erase(pending_.begin() + static_cast<long>(i));
        return std::move(*last);
    }
    if (v->type()->isPointer()) return pointer(v);
    return peekValue(v);
}

// ------------------------------------------------------------------ pointers

const Value* FunctionPrinter::rootOf(const Value* p) const {
    while (const Instruction* i = asInst(p)) {
        if (i->op() != Op::Access) break;
        p = i->operand(0);
    }
    return p;
}

bool FunctionPrinter::isGlobalRoot(const Value* root) const {
    const Instruction* i = asInst(root);
    return i && i->op() == Op::Var && i->parent() == nullptr;
}

bool FunctionPrinter::isMutableRoot(const Value* root) const {
    const Instruction* i = asInst(root);
    if (!i) return true; // pointer params
    if (i->op() != Op::Var) return true;
    if (samplerAlias_.count(root)) return false;
    AddressSpace s = i->type()->addressSpace();
    return s != AddressSpace::Uniform && s != AddressSpace::Input;
}

std::string FunctionPrinter::indexSuffix(const Type* t, const Value* index) {
    const Constant* c =
        index->valueKind() == Value::Kind::Constant ? static_cast<const Constant*>(index) : nullptr;
    int ci = c && !c->components().empty() ? c->intAt(0) : -1;
    if (t->isStruct()) return "." + ctx_.memberName(t, ci < 0 ? 0 : static_cast<size_t>(ci));
    if (t->isVector() && ci >= 0 && ci < 4) return std::string(".") + kLane[ci];
    return "[" + peekValue(index).text + "]";
}

static const Type* indexedType(TypeTable& T, const Type* t, const Value* index) {
    if (t->isStruct()) {
        int i = 0;
        if (index->valueKind() == Value::Kind::Constant) {
            const auto& comps = static_cast<const Constant*>(index)->components();
            i = comps.empty() ? 0 : intValue(comps[0]);
        }
        return i >= 0 && static_cast<size_t>(i) < t->members().size() ? t->members()[i].type : t;
    }
    if (t->isVector()) return T.scalar(t->scalarKind());
    if (t->isMatrix()) return T.vector(t->scalarKind(), t->cols());
    if (t->isArray()) return t->element();
    return t;
}

Expr FunctionPrinter::peekPointer(const Value* p) {
    if (p->valueKind() == Value::Kind::Param) {
        Expr e(locals_[p], kPostfix, true);
        e.reads.push_back(p);
        return e;
    }
    const Instruction* i = asInst(p);
    if (!i) return Expr("0 /* bad pointer */", kPostfix, true);
    if (i->op() == Op::Var) {
        if (auto alias = samplerAlias_.find(p); alias != samplerAlias_.end()) return alias->second;
        Expr e;
        e.cheap = true;
        if (i->parent() == nullptr) {
            auto g = ctx_.globalName.find(i);
            e.text = g != ctx_.globalName.end() ? g->second : legalIdentifier(i->name(), "g");
        } else {
            e.text = locals_[p];
        }
        if (isMutableRoot(p)) e.reads.push_back(p);
        return e;
    }
    if (i->op() == Op::Access) {
        Expr base = peekPointer(i->operand(0));
        Expr e = base;
        e.text = operand(base, kPostfix);
        const Type* t = i->operand(0)->type()->element();
        // gl_in[i].gl_Position: a geometry input built-in is a member of each vertex.
        auto perVertex = ctx_.perVertexMember.find(asInst(i->operand(0)));
        for (size_t k = 1; k < i->operands().size(); ++k) {
            const Value* idx = i->operand(k);
            Expr ie = peekValue(idx);
            e.text += indexSuffix(t, idx);
            if (k == 1 && perVertex != ctx_.perVertexMember.end()) e.text += perVertex->second;
            if (idx->valueKind() != Value::Kind::Constant) {
                e.absorb(ie);
                e.cheap = e.cheap && ie.cheap;
            }
            t = indexedType(ctx_.module.types(), t, idx);
        }
        e.prec = kPostfix;
        return e;
    }
    return Expr("0 /* bad pointer */", kPostfix, true);
}

void FunctionPrinter::releasePointer(const Value* p) {
    const Instruction* i = asInst(p);
    if (!i || i->op() != Op::Access) return;
    int* remaining = pointerUses_.findMutable(p);
    if (!remaining || --*remaining > 0) return;
    releasePointer(i->operand(0));
    for (size_t k = 1; k < i->operands().size(); ++k) value(i->operand(k));
}

Expr FunctionPrinter::pointer(const Value* p) {
    Expr e = peekPointer(p);
    releasePointer(p);
    return e;
}

// ------------------------------------------------------------------ flushing

void FunctionPrinter::flushIf(const std::function<bool(const Expr&)>& pred) {
    std::vector<Pending> keep;
    std::vector<Pending> all;
    all.swap(pending_);
    for (Pending& p : all) {
        if (pred(*p.expr))
            values_[p.value] = materialize(p.value, *p.expr, p.value->type());
        else
            keep.push_back(std::move(p));
    }
    // Anything that became pending while materialising (nothing should) goes last.
    keep.insert(keep.end(), std::make_move_iterator(pending_.begin()),
                std::make_move_iterator(pending_.end()));
    pending_.swap(keep);
}

void FunctionPrinter::flushAll() {
    flushIf([](const Expr& e) { return e.readsMemory() || e.call || !e.writes.empty(); });
}

void FunctionPrinter::flushFor(const std::vector<const Value*>& writes, bool call) {
    flushIf([&](const Expr& e) {
        if (e.call || !e.writes.empty()) return true;
        for (const Value* r : e.reads)
            if (contains(writes, r) || (call && isGlobalRoot(r))) return true;
        return false;
    });
}

// ------------------------------------------------------------------ statements

void FunctionPrinter::visit(const Instruction* inst) {
    switch (inst->op()) {
    case Op::Var:
        visitVar(inst);
        break;
    case Op::Load:
        visitLoad(inst);
        break;
    case Op::Store:
        visitStore(inst);
        break;
    case Op::StoreSwizzle:
        visitStoreSwizzle(inst);
        break;
    case Op::Access:
        if (inst->type()->isPointer()) {
            int n = uses_.count(inst) ? uses_[inst].count : 0;
            pointerUses_[inst] = n;
            if (n == 0) {
                pointerUses_[inst] = 1;
                releasePointer(inst);
            }
        } else {
            define(inst, accessExpr(inst));
        }
        break;
    case Op::Swizzle:
        define(inst, swizzleExpr(inst));
        break;
    case Op::Construct:
        define(inst, constructExpr(inst));
        break;
    case Op::Convert:
        define(inst, convertExpr(inst));
        break;
    case Op::Splat:
        define(inst, splatExpr(inst));
        break;
    case Op::Unary:
        define(inst, unaryExpr(inst));
        break;
    case Op::Binary:
        define(inst, binaryExprOf(inst));
        break;
    case Op::Select:
        define(inst, selectExpr(inst));
        break;
    case Op::Call:
        visitCall(inst);
        break;
    case Op::Builtin:
        visitBuiltin(inst);
        break;
    case Op::If:
        visitIf(inst);
        break;
    case Op::Loop:
        visitLoop(inst);
        break;
    case Op::Break: {
        Stmt s;
        s.kind = Stmt::Kind::Jump;
        s.lines.push_back("break;");
        emit(std::move(s));
        break;
    }
    case Op::Continue:
        visitContinue();
        break;
    case Op::Return: {
        Stmt s;
        s.kind = Stmt::Kind::Jump;
        if (inst->operands().empty() || f_.isEntryPoint()) {
            if (!inst->operands().empty()) value(inst->operand(0));
            s.lines.push_back("return;");
        } else {
            s.lines.push_back("return " + value(inst->operand(0)).text + ";");
            returnsValue_ = true;
        }
        emit(std::move(s));
        break;
    }
    case Op::Discard: {
        Stmt s;
        s.kind = Stmt::Kind::Jump;
        s.lines.push_back("discard;");
        emit(std::move(s));
        break;
    }
    case Op::EmitVertex:
    case Op::EndPrimitive:
        flushAll(); // the vertex is what the outputs hold now
        statement(inst->op() == Op::EmitVertex ? "EmitVertex()" : "EndPrimitive()");
        break;
    }
}

void FunctionPrinter::visitVar(const Instruction* inst) {
    const Type* t = inst->type()->element();
    // `T x = param;` copying an in-parameter used nowhere else: GLSL in-parameters are
    // writable copies already, so the local is the parameter.
    // Not inside a loop: there the copy is made again on every iteration.
    bool inLoop = false;
    for (const Block* b = inst->parent(); b && b->parentInstruction();
         b = b->parentInstruction()->parent())
        inLoop = inLoop || b->parentInstruction()->op() == Op::Loop;
    if (!inLoop && !inst->operands().empty() &&
        inst->operand(0)->valueKind() == Value::Kind::Param && inst->operand(0)->type() == t &&
        uses_[inst->operand(0)].count == 1 &&
        static_cast<const Param*>(inst->operand(0))->function() == &f_) {
        std::string paramName = locals_[inst->operand(0)]; // a copy: inserting may move slots
        locals_[inst] = std::move(paramName);
        return;
    }
    std::string name = names_.claim(inst->name(), "v");
    locals_[inst] = name;
    if (t->isSampler()) { // GLSL has no sampler variables: the local names its value
        samplerAlias_[inst] =
            inst->operands().empty() ? Expr(name, kPostfix, true) : value(inst->operand(0));
        return;
    }
    Stmt s;
    s.kind = Stmt::Kind::Decl;
    std::string head = ctx_.declare(t, name);
    if (!inst->operands().empty()) {
        Expr init = value(inst->operand(0));
        if (copiedPiecewise(t)) {
            s.lines.push_back(head + ";");
            emit(std::move(s));
            if (init.elements)
                assignElements(name, init);
            else
                copyArray(name, cheap(init, t).text, t);
            return;
        }
        s.lines.push_back(head + " = " + init.text + ";");
        s.declHasInit = true;
    } else {
        s.lines.push_back(head + ";");
        s.declVar = inst;
        s.declHead = head;
    }
    emit(std::move(s));
}

void FunctionPrinter::visitLoad(const Instruction* inst) {
    const Value* ptr = inst->operand(0);
    const Value* root = rootOf(ptr);
    bool global = isGlobalRoot(root) && isMutableRoot(root);
    flushIf([&](const Expr& e) { return (e.call && global) || contains(e.writes, root); });
    Expr e = pointer(ptr);
    e.lvalue = e.text;
    define(inst, std::move(e));
}

bool FunctionPrinter::copiedPiecewise(const Type* t) const {
    // typeHolds visits each distinct type once (a struct built by doubling is not walked
    // per path); this is asked for every value printed.
    return !ctx_.target.arrayAssignment() &&
           typeHolds(t, [](const Type* x) { return x->isArray(); });
}

void FunctionPrinter::copyArray(const std::string& dst, const std::string& src, const Type* t) {
    if (t->isStruct()) { // a struct holding an array: member by member
        for (size_t i = 0; i < t->members().size(); ++i) {
            const std::string& name = ctx_.memberName(t, i);
            const Type* mt = t->members()[i].type;
            if (copiedPiecewise(mt))
                copyArray(dst + "." + name, src + "." + name, mt);
            else
                statement(dst + "." + name + " = " + src + "." + name);
        }
        return;
    }
    for (int i = 0; i < t->arrayLength(); ++i) {
        std::string d = dst + "[" + std::to_string(i) + "]";
        std::string s = src + "[" + std::to_string(i) + "]";
        if (copiedPiecewise(t->element()))
            copyArray(d, s, t->element());
        else
            statement(d + " = " + s);
    }
}

void FunctionPrinter::assignElements(const std::string& dst, const Expr& e) {
    for (size_t i = 0; i < e.elements->size(); ++i)
        statement(dst + "[" + std::to_string(i) + "] = " + (*e.elements)[i].text);
}

void FunctionPrinter::visitStore(const Instruction* inst) {
    const Value* ptr = inst->operand(0);
    const Value* root = rootOf(ptr);
    const Type* t = ptr->type()->element();
    if (t->isSampler()) {
        if (const Instruction* r = asInst(root); r && r->parent() && ptr == root) {
            samplerAlias_[root] = value(inst->operand(1));
            return;
        }
    }
    Expr p = pointer(ptr);
    Expr v = value(inst->operand(1));
    bool global = isGlobalRoot(root);
    flushIf([&](const Expr& e) {
        return contains(e.reads, root) || contains(e.writes, root) || (e.call && global);
    });
    if (copiedPiecewise(t)) {
        if (v.elements)
            assignElements(p.text, v);
        else
            copyArray(p.text, cheap(v, t).text, t);
        return;
    }
    if (v.compound && v.compound->lhs == p.text) {
        const Expr::Compound& c = *v.compound;
        if ((c.op == "+" || c.op == "-") && c.rhs == "1" && isIntScalar(t))
            statement(p.text + c.op + c.op);
        else
            statement(p.text + " " + c.op + "= " + c.rhs);
        return;
    }
    if (ptr == root && !out_->empty() && out_->back().declVar == ptr && !out_->back().declHasInit) {
        Stmt& d = out_->back();
        d.lines = {d.declHead + " = " + v.text + ";"};
        d.declHasInit = true;
        d.declVar = nullptr;
        return;
    }
    statement(p.text + " = " + v.text);
}

void FunctionPrinter::visitStoreSwizzle(const Instruction* inst) {
    const Value* ptr = inst->operand(0);
    const Value* root = rootOf(ptr);
    const Type* t = ptr->type()->element();
    Expr p = pointer(ptr);
    Expr v = value(inst->operand(1));
    bool global = isGlobalRoot(root);
    flushIf([&](const Expr& e) {
        return contains(e.reads, root) || contains(e.writes, root) || (e.call && global);
    });
    std::string target = p.text;
    if (t->isVector()) {
        target = operand(p, kPostfix) + ".";
        for (int c : inst->components()) target += kLane[c & 3];
    }
    if (v.compound && v.compound->lhs == target) {
        statement(target + " " + v.compound->op + "= " + v.compound->rhs);
        return;
    }
    statement(target + " = " + v.text);
}

void FunctionPrinter::visitCall(const Instruction* inst) {
    const Function* callee = inst->callee();
    std::vector<Expr> args;
    std::vector<const Value*> writes;
    for (size_t i = 0; i < inst->operands().size(); ++i) {
        bool out = callee && i < callee->params().size() &&
                   callee->paramDirection(i) != ParamDirection::In;
        if (out) {
            writes.push_back(rootOf(inst->operand(i)));
            args.push_back(pointer(inst->operand(i)));
        } else {
            args.push_back(value(inst->operand(i)));
        }
    }
    // A call that writes module-scope variables (or discards) keeps its place among
    // other side effects; a pure one only must not pass stores to what it reads.
    EmitContext::Effects none;
    const EmitContext::Effects& fx = callee ? ctx_.effectsOf(callee) : none;
    bool impure = !callee || fx.impure;
    flushFor(writes, impure);
    std::string name = callee ? ctx_.functionName[callee] : "missing_function";
    Expr e = callExpr(name, args);
    e.call = impure;
    e.writes = writes;
    e.reads.insert(e.reads.end(), fx.globalReads.begin(), fx.globalReads.end());
    if (inst->type()->isVoid() || !uses_.count(inst) || uses_[inst].count == 0)
        statement(e.text);
    else
        define(inst, std::move(e));
}

void FunctionPrinter::visitBuiltin(const Instruction* inst) {
    std::optional<Expr> e = lowerBuiltin(*this, *inst);
    if (e && inst->hasResult()) define(inst, std::move(*e));
}

void FunctionPrinter::visitIf(const Instruction* inst) {
    Expr c = value(inst->operand(0));
    flushAll();
    std::vector<Stmt> thenS = block(inst->block(0));
    std::vector<Stmt> elseS = block(inst->block(1));
    if (thenS.empty() && elseS.empty()) return;
    Stmt s;
    s.kind = Stmt::Kind::If;
    if (thenS.empty()) {
        s.lines.push_back("if (!" + operand(c, kUnary) + ") {");
        for (auto& l : indent(elseS)) s.lines.push_back(l);
        s.lines.push_back("}");
        emit(std::move(s));
        return;
    }
    s.lines.push_back("if (" + c.text + ") {");
    for (auto& l : indent(thenS)) s.lines.push_back(l);
    if (elseS.empty()) {
        s.lines.push_back("}");
    } else if (elseS.size() == 1 && elseS[0].kind == Stmt::Kind::If) {
        const auto& nested = elseS[0].lines;
        s.lines.push_back("} else " + nested[0]);
        for (size_t i = 1; i < nested.size(); ++i) s.lines.push_back(nested[i]);
    } else {
        s.lines.push_back("} else {");
        for (auto& l : indent(elseS)) s.lines.push_back(l);
        s.lines.push_back("}");
    }
    emit(std::move(s));
}

void FunctionPrinter::visitLoop(const Instruction* inst) {
    flushAll();
    if (inst->blocks().size() < 4) return;
    std::vector<Stmt> initS = block(inst->block(0));
    std::vector<Stmt> condS = block(inst->block(1));
    std::optional<Expr> cond;
    if (inst->loopCondition()) cond = value(inst->loopCondition());
    std::vector<Stmt> contS = block(inst->block(3));

    bool initOk = initS.empty() ||
                  (initS.size() == 1 && initS[0].lines.size() == 1 &&
                   (initS[0].kind == Stmt::Kind::Decl || initS[0].kind == Stmt::Kind::Simple));
    bool contOk = std::all_of(contS.begin(), contS.end(), [](const Stmt& s) {
        return s.kind == Stmt::Kind::Simple && s.lines.size() == 1;
    });
    bool forForm = initOk && condS.empty() && contOk;

    loops_.push_back({forForm, contS});
    std::vector<Stmt> bodyS = block(inst->block(2));
    loops_.pop_back();

    Stmt s;
    s.kind = Stmt::Kind::Loop;
    if (forForm && initS.empty() && contS.empty()) {
        s.lines.push_back("while (" + (cond ? cond->text : std::string("true")) + ") {");
        for (auto& l : indent(bodyS)) s.lines.push_back(l);
        s.lines.push_back("}");
        emit(std::move(s));
        return;
    }
    if (forForm) {
        std::string head = "for (";
        head += initS.empty() ? "" : stripSemicolon(initS[0].lines[0]);
        head += ";";
        if (cond) head += " " + cond->text;
        head += ";";
        for (size_t i = 0; i < contS.size(); ++i)
            head += (i ? ", " : " ") + stripSemicolon(contS[i].lines[0]);
        head += ") {";
        s.lines.push_back(head);
        for (auto& l : indent(bodyS)) s.lines.push_back(l);
        s.lines.push_back("}");
        emit(std::move(s));
        return;
    }
    std::vector<std::string> loop;
    loop.push_back("while (true) {");
    for (auto& l : indent(condS)) loop.push_back(l);
    if (cond) loop.push_back("    if (!" + operand(*cond, kUnary) + ") break;");
    for (auto& l : indent(bodyS)) loop.push_back(l);
    bool endsWithJump = !bodyS.empty() && bodyS.back().kind == Stmt::Kind::Jump;
    if (!endsWithJump)
        for (auto& l : indent(contS)) loop.push_back(l);
    loop.push_back("}");
    if (initS.empty()) {
        s.lines = std::move(loop);
    } else {
        s.lines.push_back("{");
        for (auto& l : indent(initS)) s.lines.push_back(l);
        for (auto& l : loop) s.lines.push_back("    " + l);
        s.lines.push_back("}");
    }
    emit(std::move(s));
}

void FunctionPrinter::visitContinue() {
    Stmt s;
    s.kind = Stmt::Kind::Jump;
    if (!loops_.empty() && !loops_.back().forForm)
        for (const Stmt& c : loops_.back().continuing)
            for (const std::string& l : c.lines) s.lines.push_back(l);
    s.lines.push_back("continue;");
    emit(std::move(s));
}

// ------------------------------------------------------------------ expressions

Expr FunctionPrinter::accessExpr(const Instruction* inst) {
    Expr base = value(inst->operand(0));
    // A constant component of a swizzle: `v.xyz.z` -> `v.z`.
    if (base.swizzle && inst->operands().size() == 2 &&
        inst->operand(1)->valueKind() == Value::Kind::Constant) {
        const auto& comps = static_cast<const Constant*>(inst->operand(1))->components();
        int lane = comps.empty() ? 0 : intValue(comps[0]);
        const Expr::Swizzle& sw = *base.swizzle;
        auto k = lane < 0 ? sw.lanes.size() : static_cast<size_t>(lane);
        if (k < sw.lanes.size()) {
            Expr e = base;
            e.text = sw.source + "." + kLane[sw.lanes[k] & 3];
            e.swizzle = std::make_shared<const Expr::Swizzle>(
                Expr::Swizzle{sw.source, {sw.lanes[k]}, sw.sourceSize});
            e.lvalue.clear();
            e.compound.reset();
            return e;
        }
    }
    const Type* baseType = inst->operand(0)->type();
    if (baseType->isVector() && inst->operands().size() == 2 &&
        inst->operand(1)->valueKind() == Value::Kind::Constant) {
        const auto& comps = static_cast<const Constant*>(inst->operand(1))->components();
        int k = comps.empty() ? 0 : intValue(comps[0]);
        if (k >= 0 && k < baseType->vectorSize()) {
            Expr e = swizzled(base, {k}, baseType->vectorSize());
            e.lvalue.clear();
            return e;
        }
    }
    Expr e = base;
    e.swizzle.reset();
    e.lvalue.clear();
    e.scalarForm.reset();
    e.compound.reset();
    e.text = operand(base, kPostfix);
    const Type* t = inst->operand(0)->type();
    for (size_t k = 1; k < inst->operands().size(); ++k) {
        const Value* idx = inst->operand(k);
        e.text += indexSuffix(t, idx);
        Expr ie = value(idx);
        if (idx->valueKind() != Value::Kind::Constant) {
            e.absorb(ie);
            e.cheap = e.cheap && ie.cheap;
        }
        t = indexedType(ctx_.module.types(), t, idx);
    }
    e.prec = kPostfix;
    return e;
}

} // namespace cgc::glsl
