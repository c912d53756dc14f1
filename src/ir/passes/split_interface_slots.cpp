// SplitInterfaceSlots (see split_interface_slots.h).
#include "split_interface_slots.h"
#include "verify_before_pass.h"

#include <algorithm>
#include <cctype>
#include <unordered_map>
#include <vector>

namespace cgc::ir::passes {

namespace {

struct Slot {
    std::vector<int> path; // indices from the variable to the slot
    const Type* type = nullptr;
};

void collectSlots(TypeTable& T, const Type* t, std::vector<int>& path, std::vector<Slot>& out) {
    if (t->isScalar() || t->isVector()) {
        out.push_back({path, t});
    } else if (t->isMatrix()) {
        const Type* row = T.vector(t->scalarKind(), t->cols());
        for (int r = 0; r < t->rows(); ++r) {
            path.push_back(r);
            out.push_back({path, row});
            path.pop_back();
        }
    } else if (t->isArray()) {
        for (int i = 0; i < t->arrayLength(); ++i) {
            path.push_back(i);
            collectSlots(T, t->element(), path, out);
            path.pop_back();
        }
    }
}

struct Plan {
    Instruction* oldVar = nullptr;
    Instruction* shadow = nullptr;
    std::vector<Slot> slots;
    std::vector<Instruction*> vars;
};

Value* slotPointer(Builder& b, Value* base, const Slot& s) {
    if (s.path.empty()) return base;
    std::vector<Value*> idx;
    for (int i : s.path) idx.push_back(b.constInt(i));
    return b.access(base, idx, s.type);
}

} // namespace

int interfaceSlotCount(const Type* t) {
    if (t->isScalar() || t->isVector()) return 1;
    if (t->isMatrix()) return t->rows();
    if (t->isArray()) // capped: no target has that many slots
        return static_cast<int>(
            std::min<long long>(1 << 20, static_cast<long long>(std::max(0, t->arrayLength())) *
                                             interfaceSlotCount(t->element())));
    return 0;
}

std::string offsetSemantic(const std::string& s, int offset) {
    size_t i = s.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1]))) --i;
    if (i == s.size() || i == 0 || s.size() - i > 3) return "";
    return s.substr(0, i) + std::to_string(std::stoi(s.substr(i)) + offset);
}

bool SplitInterfaceSlots(Module& m, const SplitInterfaceConfig& config) {
    verifyBeforePass(m, "SplitInterfaceSlots");
    Function* entry = m.entryPoint();
    if (!entry) return false;
    std::vector<Plan> plans;
    for (Instruction* g : m.globals()) {
        const Type* pt = g->type();
        if (!pt->isPointer()) continue;
        AddressSpace space = pt->addressSpace();
        if (space != AddressSpace::Input && space != AddressSpace::Output) continue;
        const InterfaceInfo& info = g->interface();
        const Type* t = pt->element();
        if (info.builtin != BuiltinVar::None || (!t->isMatrix() && !t->isArray())) continue;
        if (interfaceSlotCount(t) < 2 || offsetSemantic(info.semantic, 0).empty()) continue;
        if (config.select && !config.select(g)) continue;
        Plan p;
        p.oldVar = g;
        std::vector<int> path;
        collectSlots(m.types(), t, path, p.slots);
        if (static_cast<int>(p.slots.size()) != interfaceSlotCount(t)) continue;
        plans.push_back(std::move(p));
    }
    if (plans.empty()) return false;

    for (Plan& p : plans) {
        Instruction* g = p.oldVar;
        AddressSpace space = g->type()->addressSpace();
        for (size_t i = 0; i < p.slots.size(); ++i) {
            Instruction* v = m.addGlobal(g->name() + "_" + std::to_string(i), p.slots[i].type,
                                         space, nullptr, g->loc());
            InterfaceInfo info = g->interface();
            info.semantic = offsetSemantic(info.semantic, static_cast<int>(i));
            if (info.location >= 0) info.location += static_cast<int>(i);
            m.interfaceOf(v) = info;
            p.vars.push_back(v);
        }
        p.shadow = m.addGlobal(g->name(), g->type()->element(), AddressSpace::Private);
    }

    ModuleRebuilder rb(m);
    for (Plan& p : plans) rb.map(p.oldVar, p.shadow);
    auto copyOut = [&](ModuleRebuilder& r) {
        Builder& b = r.builder();
        for (Plan& p : plans) {
            if (p.oldVar->type()->addressSpace() != AddressSpace::Output) continue;
            for (size_t i = 0; i < p.slots.size(); ++i)
                b.store(p.vars[i], b.load(slotPointer(b, p.shadow, p.slots[i])));
        }
    };
    rb.functionStart = [&](Function* oldF, ModuleRebuilder& r) {
        if (oldF != entry) return;
        Builder& b = r.builder();
        for (Plan& p : plans) {
            if (p.oldVar->type()->addressSpace() != AddressSpace::Input) continue;
            for (size_t i = 0; i < p.slots.size(); ++i) {
                // (Sequenced: argument evaluation order would otherwise decide the IR order.)
                Value* value = b.load(p.vars[i]);
                b.store(slotPointer(b, p.shadow, p.slots[i]), value);
            }
        }
    };
    rb.functionEnd = [&](Function* oldF, ModuleRebuilder& r) {
        if (oldF == entry) copyOut(r);
    };
    rb.instruction = [&](Instruction* inst, ModuleRebuilder& r) {
        if (inst->op() == Op::Return && r.oldFunction() == entry) copyOut(r);
        return false; // everything else is copied as is (the old variable maps to its shadow)
    };
    rb.run();

    for (Plan& p : plans) {
        m.removeGlobal(p.oldVar);
        if (config.replaced) (*config.replaced)[p.oldVar] = p.vars.front();
    }
    return true;
}

} // namespace cgc::ir::passes
