// RetypeInterfaceVars (see retype_interface_vars.h).
#include "retype_interface_vars.h"
#include "verify_before_pass.h"

#include <unordered_map>

namespace cgc::ir::passes {

namespace {

bool isScalarOrVector(const Type* t) {
    return t && (t->isScalar() || t->isVector());
}

int lanes(const Type* t) {
    return t->isScalar() ? 1 : t->vectorSize();
}

Constant* scalarConstant(Module& m, ScalarKind k, double v) {
    return m.constant(m.types().scalar(k), {v});
}

struct Plan {
    Instruction* oldVar = nullptr;
    Instruction* newVar = nullptr;
    Instruction* shadow = nullptr; // Private global of the old type, or null (direct)
    const Type* oldType = nullptr;
    const Type* newType = nullptr;
    bool frontFacing = false;
};

// Marks each planned variable that is used other than by a whole Load or as the
// pointer of a Store: those need a shadow.
void scanUses(const Block* b, std::unordered_map<const Value*, Plan>& plans,
              std::unordered_map<const Value*, bool>& needsShadow) {
    for (const Instruction* inst : b->instructions()) {
        const auto& ops = inst->operands();
        for (size_t i = 0; i < ops.size(); ++i) {
            if (!plans.count(ops[i])) continue;
            bool direct = (inst->op() == Op::Load && i == 0) || (inst->op() == Op::Store && i == 0);
            if (!direct) needsShadow[ops[i]] = true;
        }
        for (const Block* child : inst->blocks()) scanUses(child, plans, needsShadow);
    }
}

} // namespace

Value* convertInterfaceValue(Builder& b, Value* v, const Type* to, bool frontFacing) {
    const Type* from = v->type();
    if (from == to) return v;
    Module& m = b.module();
    TypeTable& T = b.types();
    // FACE: bool builtin <-> Cg float +1 / -1.
    if (frontFacing && from->isScalar() && to->isScalar()) {
        if (from->scalarKind() == ScalarKind::Bool && isFloatKind(to->scalarKind()))
            return b.select(v, scalarConstant(m, to->scalarKind(), 1.0),
                            scalarConstant(m, to->scalarKind(), -1.0));
        if (isFloatKind(from->scalarKind()) && to->scalarKind() == ScalarKind::Bool)
            return b.binary(BinaryOp::Greater, to, v, scalarConstant(m, from->scalarKind(), 0.0));
    }
    // Fewer components first, then the kind, then the padding (in the new kind).
    ScalarKind kind = to->scalarKind();
    int n = lanes(from), want = lanes(to);
    if (n > want) {
        std::vector<int> sw;
        for (int i = 0; i < want; ++i) sw.push_back(i);
        v = b.swizzle(v, sw);
        n = want;
    }
    if (from->scalarKind() != kind) v = b.convert(T.vector(kind, n), v);
    if (n < want) {
        static const double pad[4] = {0, 0, 0, 1};
        std::vector<Value*> parts{v};
        for (int i = n; i < want; ++i) parts.push_back(scalarConstant(m, kind, pad[i]));
        v = b.construct(to, parts);
    }
    return v;
}

bool RetypeInterfaceVars(Module& m, const RetypeInterfaceConfig& config) {
    verifyBeforePass(m, "RetypeInterfaceVars");
    std::unordered_map<const Value*, Plan> plans;
    for (const InterfaceRetype& r : config.vars) {
        if (!r.var || !r.type || !r.var->type()->isPointer()) continue;
        AddressSpace space = r.var->type()->addressSpace();
        if (space != AddressSpace::Input && space != AddressSpace::Output) continue;
        const Type* oldType = r.var->type()->element();
        if (oldType == r.type || !isScalarOrVector(oldType) || !isScalarOrVector(r.type)) continue;
        Plan p;
        p.oldVar = r.var;
        p.oldType = oldType;
        p.newType = r.type;
        p.frontFacing = r.var->interface().builtin == BuiltinVar::FrontFacing;
        plans[r.var] = p;
    }
    if (plans.empty()) return false;

    std::unordered_map<const Value*, bool> needsShadow;
    for (Function* f : m.functions()) scanUses(f->body(), plans, needsShadow);
    Function* entry = m.entryPoint();

    // New globals, in the order of the old ones.
    std::vector<Plan*> ordered;
    for (Instruction* g : std::vector<Instruction*>(m.globals())) {
        auto it = plans.find(g);
        if (it == plans.end()) continue;
        Plan& p = it->second;
        if (needsShadow[g] && !entry) { // nowhere to copy in/out: leave it alone
            plans.erase(it);
            continue;
        }
        p.newVar = m.addGlobal(g->name(), p.newType, g->type()->addressSpace(), nullptr, g->loc());
        m.interfaceOf(p.newVar) = g->interface();
        if (needsShadow[g]) p.shadow = m.addGlobal(g->name(), p.oldType, AddressSpace::Private);
        ordered.push_back(&p);
    }
    if (ordered.empty()) return false;

    ModuleRebuilder rb(m);
    for (Plan* p : ordered)
        if (p->shadow) rb.map(p->oldVar, p->shadow);

    auto copyOut = [&](ModuleRebuilder& r) {
        Builder& b = r.builder();
        for (Plan* p : ordered) {
            if (!p->shadow || p->oldVar->type()->addressSpace() != AddressSpace::Output) continue;
            b.store(p->newVar,
                    convertInterfaceValue(b, b.load(p->shadow), p->newType, p->frontFacing));
        }
    };
    rb.functionStart = [&](Function* oldF, ModuleRebuilder& r) {
        if (oldF != entry) return;
        Builder& b = r.builder();
        for (Plan* p : ordered) {
            if (!p->shadow || p->oldVar->type()->addressSpace() != AddressSpace::Input) continue;
            b.store(p->shadow,
                    convertInterfaceValue(b, b.load(p->newVar), p->oldType, p->frontFacing));
        }
    };
    rb.functionEnd = [&](Function* oldF, ModuleRebuilder& r) {
        if (oldF == entry) copyOut(r);
    };
    rb.instruction = [&](Instruction* inst, ModuleRebuilder& r) {
        Builder& b = r.builder();
        if (inst->op() == Op::Return && r.oldFunction() == entry) {
            copyOut(r);
            return false; // the return itself is copied as usual
        }
        if (inst->op() != Op::Load && inst->op() != Op::Store) return false;
        auto it = plans.find(inst->operand(0));
        if (it == plans.end() || it->second.shadow) return false;
        Plan& p = it->second;
        if (inst->op() == Op::Load) {
            Value* v = b.load(p.newVar);
            r.map(inst, convertInterfaceValue(b, v, p.oldType, p.frontFacing));
        } else {
            Value* v = r.lookup(inst->operand(1));
            b.store(p.newVar, convertInterfaceValue(b, v, p.newType, p.frontFacing));
        }
        return true;
    };
    rb.run();

    for (Plan* p : ordered) {
        m.removeGlobal(p->oldVar);
        if (config.replaced) (*config.replaced)[p->oldVar] = p->newVar;
    }
    return true;
}

} // namespace cgc::ir::passes
