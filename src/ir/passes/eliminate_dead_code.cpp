// EliminateDeadCode (design note in eliminate_dead_code.h).
#include "eliminate_dead_code.h"

#include "rebuild.h"
#include "verify_before_pass.h"

#include <functional>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace cgc::ir::passes {

namespace {

Instruction* asInstruction(Value* v) {
    return v && v->valueKind() == Value::Kind::Instruction ? static_cast<Instruction*>(v) : nullptr;
}

// The variable (or parameter) a pointer points into.
Value* rootOf(Value* p) {
    while (Instruction* i = asInstruction(p)) {
        if (i->op() != Op::Access) break;
        p = i->operand(0);
    }
    return p;
}

// Storage only the program itself can read: its writes matter only if something reads it.
bool isPrivateStorage(const Value* root) {
    auto* v = root->valueKind() == Value::Kind::Instruction ? static_cast<const Instruction*>(root)
                                                            : nullptr;
    return v && v->op() == Op::Var &&
           (v->space() == AddressSpace::Function || v->space() == AddressSpace::Private);
}

void forEachInstruction(Block* b, const std::function<void(Instruction*)>& f) {
    for (Instruction* i : b->instructions()) {
        f(i);
        for (Block* child : i->blocks()) forEachInstruction(child, f);
    }
}

std::vector<Function*> reachableFunctions(Module& m) {
    std::vector<Function*> order;
    std::unordered_set<Function*> seen;
    std::vector<Function*> work;
    if (m.entryPoint()) work.push_back(m.entryPoint());
    while (!work.empty()) {
        Function* f = work.back();
        work.pop_back();
        if (!seen.insert(f).second) continue;
        order.push_back(f);
        forEachInstruction(f->body(), [&](Instruction* i) {
            if (i->op() == Op::Call && i->callee()) work.push_back(i->callee());
        });
    }
    return order;
}

bool hasEffect(const Instruction* i) {
    switch (i->op()) {
    case Op::If:
    case Op::Loop:
    case Op::Break:
    case Op::Continue:
    case Op::Return:
    case Op::Discard:
    case Op::Call:
    case Op::EmitVertex: // a geometry program's output is its emitted vertices
    case Op::EndPrimitive:
        return true;
    case Op::Builtin:
        if (!i->hasResult()) return true;
        for (const Value* v : i->operands())
            if (v->type() && v->type()->isPointer()) return true;
        return false;
    case Op::Store:
    case Op::StoreSwizzle:
        return !isPrivateStorage(rootOf(i->operand(0)));
    default:
        return false;
    }
}

// Which instructions of the reachable functions can affect an output.
class Liveness {
public:
    explicit Liveness(const std::vector<Function*>& functions) {
        for (Function* f : functions)
            forEachInstruction(f->body(), [&](Instruction* i) {
                all_.push_back(i);
                if (i->op() == Op::Store || i->op() == Op::StoreSwizzle)
                    writers_[rootOf(i->operand(0))].push_back(i);
            });
        // An `if` whose blocks end up holding nothing live is not a root; excluding one can
        // empty an enclosing one, so repeat until no more are found.
        for (;;) {
            mark();
            bool more = false;
            for (Instruction* i : all_)
                if (i->op() == Op::If && !excludedIfs_.count(i) && !holdsLive(i)) {
                    excludedIfs_.insert(i);
                    more = true;
                }
            if (!more) break;
        }
    }
    bool live(const Instruction* i) const { return live_.count(i) != 0; }
    bool used(const Value* v) const { return usedValues_.count(v) != 0; }
    bool anyDead() const {
        for (const Instruction* i : all_)
            if (!live(i)) return true;
        return false;
    }

private:
    void mark() {
        live_.clear();
        read_.clear();
        usedValues_.clear();
        work_.clear();
        for (Instruction* i : all_)
            if (hasEffect(i) && !excludedIfs_.count(i)) markLive(i);
        while (!work_.empty()) {
            Instruction* i = work_.back();
            work_.pop_back();
            bool store = i->op() == Op::Store || i->op() == Op::StoreSwizzle;
            for (size_t k = 0; k < i->operands().size(); ++k) {
                Value* v = i->operand(k);
                use(v);
                // A pointer handed to anything but a store's destination (or a further
                // access) may be read through.
                if (v->type() && v->type()->isPointer() && !(store && k == 0) &&
                    i->op() != Op::Access)
                    markRead(rootOf(v));
            }
            if (i->op() == Op::Loop && i->loopCondition()) use(i->loopCondition());
        }
    }
    void use(Value* v) {
        usedValues_.insert(v);
        if (Instruction* i = asInstruction(v)) markLive(i);
    }
    void markLive(Instruction* i) {
        if (live_.insert(i).second) work_.push_back(i);
    }
    void markRead(Value* root) {
        if (!read_.insert(root).second) return;
        if (auto it = writers_.find(root); it != writers_.end())
            for (Instruction* w : it->second) markLive(w);
    }
    bool holdsLive(const Instruction* i) const {
        for (const Block* b : i->blocks())
            for (const Instruction* inner : b->instructions())
                if (live(inner)) return true;
        return false;
    }

    std::vector<Instruction*> all_;
    std::unordered_map<Value*, std::vector<Instruction*>> writers_;
    std::unordered_set<const Instruction*> excludedIfs_;
    std::unordered_set<const Instruction*> live_;
    std::unordered_set<const Value*> read_;
    std::unordered_set<const Value*> usedValues_;
    std::vector<Instruction*> work_;
};

// Uniforms, samplers, stage inputs and statics no function uses any more.
bool removeUnusedGlobals(Module& m) {
    std::unordered_set<const Value*> used;
    for (Function* f : m.functions())
        forEachInstruction(f->body(), [&](Instruction* i) {
            for (Value* v : i->operands()) used.insert(v);
        });
    std::vector<Instruction*> unused;
    for (Instruction* g : m.globals())
        if (g->space() != AddressSpace::Output && !used.count(g)) unused.push_back(g);
    for (Instruction* g : unused) m.removeGlobal(g);
    return !unused.empty();
}

} // namespace

bool EliminateDeadCode(Module& m) {
    verifyBeforePass(m, "EliminateDeadCode");
    bool changed = false;
    std::vector<Function*> reachable = reachableFunctions(m);
    std::unordered_set<Function*> reach(reachable.begin(), reachable.end());
    for (Function* f : std::vector<Function*>(m.functions()))
        if (!reach.count(f)) {
            m.removeFunction(f);
            changed = true;
        }

    Liveness liveness(reachable);
    std::set<std::pair<const Function*, size_t>> dropped;
    for (Function* f : reachable) {
        if (f == m.entryPoint()) continue;
        for (size_t i = 0; i < f->params().size(); ++i)
            if (f->paramDirection(i) == ParamDirection::In && !liveness.used(f->params()[i]))
                dropped.insert({f, i});
    }
    if (liveness.anyDead() || !dropped.empty()) {
        ModuleRebuilder r(m);
        r.instruction = [&](Instruction* old, ModuleRebuilder& rb) {
            return rb.builder().blockTerminated() || !liveness.live(old);
        };
        r.dropParameter = [&](Function* f, size_t i) { return dropped.count({f, i}) != 0; };
        r.run();
        changed = true;
    }
    return removeUnusedGlobals(m) || changed;
}

} // namespace cgc::ir::passes
