// InlineSamplerArrayCalls (see inline_sampler_array_calls.h).
#include "inline_sampler_array_calls.h"
#include "verify_before_pass.h"

#include "unroll_loops.h"

#include <algorithm>
#include <functional>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace cgc::ir::passes {

namespace {

const Instruction* asInst(const Value* v) {
    return v && v->valueKind() == Value::Kind::Instruction ? static_cast<const Instruction*>(v)
                                                           : nullptr;
}

bool holdsSampler(const Type* t) {
    return typeHolds(t, [](const Type* x) { return x->isSampler(); });
}

// An array or struct holding samplers (the values that are indexed rather than loaded whole).
bool samplerAggregate(const Type* t) {
    if (t && t->isPointer()) t = t->element();
    return t && (t->isArray() || t->isStruct()) && holdsSampler(t);
}

// The variable, parameter or global an access / load chain starts from.
const Value* rootOf(const Value* v) {
    while (const Instruction* i = asInst(v)) {
        if (i->op() != Op::Access && i->op() != Op::Load) break;
        v = i->operand(0);
    }
    return v;
}

// The parameter of f that v is (part of), or null.
const Param* ownParam(const Value* v, const Function* f) {
    const Value* r = rootOf(v);
    if (r->valueKind() != Value::Kind::Param) return nullptr;
    const Param* p = static_cast<const Param*>(r);
    return p->function() == f ? p : nullptr;
}

const Function* functionOf(const Instruction* i) {
    return i->parent() ? i->parent()->function() : nullptr;
}

template <typename F> void forEachInstruction(const Block* b, F&& f) {
    for (const Instruction* i : b->instructions()) {
        f(i);
        for (const Block* c : i->blocks()) forEachInstruction(c, f);
    }
}

bool holdsReturn(const Block* b) {
    bool found = false;
    forEachInstruction(b, [&](const Instruction* i) { found = found || i->op() == Op::Return; });
    return found;
}

bool loopHoldsReturn(const Instruction* loop) {
    for (const Block* b : loop->blocks())
        if (holdsReturn(b)) return true;
    return false;
}

// Returns of a callee: whether one is inside a loop, and whether the only one is the body's
// last instruction (or there is none).
struct Returns {
    bool inLoop = false;
    bool lastOnly = true;
};

void scanReturns(const Block* b, bool top, int loops, Returns& r) {
    const auto& insts = b->instructions();
    for (size_t k = 0; k < insts.size(); ++k) {
        const Instruction* i = insts[k];
        if (i->op() == Op::Return) {
            if (loops > 0) r.inLoop = true;
            if (!top || k + 1 != insts.size()) r.lastOnly = false;
        }
        for (const Block* c : i->blocks())
            scanReturns(c, false, loops + (i->op() == Op::Loop ? 1 : 0), r);
    }
}

// The candidates (see the header), or an empty set when the chain is too deep or recursive.
std::set<const Function*> candidates(const Module& m, const InlineSamplerArrayCallsConfig& c) {
    std::set<const Function*> set;
    std::unordered_set<const Function*> excluded{m.entryPoint()}; // nothing calls it
    auto add = [&](const Function* f) {
        if (f && !excluded.count(f)) set.insert(f);
    };
    for (const DynamicSamplerIndex& d : analyzeDynamicSamplerIndices(m, samplerIndexUnrolling())) {
        const Function* f = functionOf(d.access);
        if (ownParam(d.access->operand(0), f)) add(f);
    }
    if (c.everySamplerAggregate)
        for (const Function* f : m.functions())
            for (const Param* p : f->params())
                if (samplerAggregate(p->type())) add(f);
    if (c.everyArrayOutParameter)
        for (const Function* f : m.functions())
            for (const Param* p : f->params())
                if (p->type()->isPointer() && p->type()->element()->isArray()) add(f);
    // Callers passing their own sampler-holding parameters to a candidate.
    for (bool changed = true; changed;) {
        changed = false;
        for (const Function* f : m.functions()) {
            if (set.count(f) || excluded.count(f)) continue;
            bool passes = false;
            forEachInstruction(f->body(), [&](const Instruction* i) {
                if (i->op() != Op::Call || !set.count(i->callee())) return;
                for (const Value* a : i->operands())
                    if (holdsSampler(a->type()) && ownParam(a, f)) passes = true;
            });
            if (passes) {
                set.insert(f);
                changed = true;
            }
        }
    }
    // The depth of inlining each candidate needs (calls to candidates nested in it).
    std::unordered_map<const Function*, int> depth;
    std::unordered_set<const Function*> visiting;
    bool tooDeep = false;
    // And the instructions each candidate becomes once everything in it is inlined (memoised:
    // helpers that each call the one before twice double it per level, 2^16 copies at the
    // depth limit).
    std::unordered_map<const Function*, uint64_t> size;
    auto saturatingAdd = [](uint64_t a, uint64_t b) {
        return std::min<uint64_t>(a + b, 1ull << 40);
    };
    std::function<int(const Function*)> depthOf = [&](const Function* f) -> int {
        if (auto it = depth.find(f); it != depth.end()) return it->second;
        if (visiting.count(f)) {
            tooDeep = true; // recursion
            return c.maxDepth + 1;
        }
        visiting.insert(f);
        int d = 1;
        uint64_t n = 0;
        forEachInstruction(f->body(), [&](const Instruction* i) {
            ++n;
            if (i->op() == Op::Call && set.count(i->callee()) && !tooDeep) {
                d = std::max(d, 1 + depthOf(i->callee()));
                n = saturatingAdd(n, size[i->callee()]);
            }
        });
        visiting.erase(f);
        if (d > c.maxDepth || n > uint64_t(c.maxInstructions)) tooDeep = true;
        size[f] = n;
        return depth[f] = d;
    };
    for (const Function* f : set) depthOf(f);
    // What the functions that stay (the entry, callers of candidates) grow to.
    for (const Function* f : m.functions()) {
        if (set.count(f) || tooDeep) continue;
        uint64_t n = 0;
        forEachInstruction(f->body(), [&](const Instruction* i) {
            ++n;
            if (i->op() == Op::Call && set.count(i->callee()))
                n = saturatingAdd(n, size[i->callee()]);
        });
        if (n > uint64_t(c.maxInstructions)) tooDeep = true;
    }
    if (tooDeep) set.clear();
    return set;
}

class Inliner {
public:
    Inliner(Module& m, const std::set<const Function*>& inlined) : m_(m), inlined_(inlined) {
        // Loads of sampler-holding arguments of inlined calls: indexed in place instead.
        for (const Function* f : m.functions())
            forEachInstruction(f->body(), [&](const Instruction* i) {
                if (i->op() != Op::Call || !inlined_.count(i->callee())) return;
                for (size_t k = 0; k < i->operands().size(); ++k) {
                    const Instruction* a = asInst(i->operand(k));
                    if (i->callee()->paramDirection(k) == ParamDirection::In && a &&
                        a->op() == Op::Load && samplerAggregate(a->type()))
                        deferred_.insert(a);
                }
            });
    }

    bool hook(Instruction* old, ModuleRebuilder& r) {
        Builder& b = r.builder();
        // A candidate's own copy is removed afterwards: a plain copy, which must not see the
        // values of the calls it was inlined into.
        if (frames_.empty() && inlined_.count(r.oldFunction())) return false;
        if (deferred_.count(old)) {
            storage_[old] = r.lookup(old->operand(0));
            return true;
        }
        if (!frames_.empty()) {
            size_t top = frames_.size() - 1; // (inlining inside may grow frames_)
            if (old->op() == Op::Return) {
                ret(old, frames_[top], r);
                return true;
            }
            if (old->op() == Op::Loop) {
                Block* at = b.insertBlock(); // (copying the loop moves into its blocks)
                ++frames_[top].loops;
                r.copyInstruction(old);
                --frames_[top].loops;
                b.setInsertBlock(at);
                if (loopHoldsReturn(old)) {
                    Instruction* check = b.ifElse(b.load(frames_[top].returned));
                    b.setInsertBlock(check->block(0));
                    b.breakLoop();
                    b.setInsertBlock(at);
                }
                return true;
            }
        }
        if (old->op() == Op::Access && storage_.count(old->operand(0))) {
            std::vector<Value*> indices;
            for (size_t k = 1; k < old->operands().size(); ++k)
                indices.push_back(r.lookup(old->operand(k)));
            Value* ptr = b.access(storage_[old->operand(0)], indices, old->type());
            if (samplerAggregate(old->type())) {
                storage_[old] = ptr;
            } else {
                Value* v = b.load(ptr);
                if (!old->name().empty()) v->setName(old->name());
                r.map(old, v);
            }
            return true;
        }
        if (old->op() == Op::Call && inlined_.count(old->callee()) && !onStack(old->callee())) {
            inlineCall(old, r);
            return true;
        }
        // Any other use of a value left in its storage loads it whole, right here.
        for (Value* v : old->operands())
            if (auto it = storage_.find(v); it != storage_.end()) r.map(v, b.load(it->second));
        return false;
    }

private:
    struct Frame {
        const Function* callee = nullptr;
        Instruction* result = nullptr;   // <f>_result, when the body runs in a loop
        Instruction* returned = nullptr; // <f>_returned, when a return is in a callee loop
        bool wrapped = false;
        int loops = 0;           // callee loops around the instruction being copied
        Value* direct = nullptr; // the returned value, when not wrapped
    };

    bool onStack(const Function* f) const {
        for (const Frame& fr : frames_)
            if (fr.callee == f) return true;
        return false;
    }

    void ret(Instruction* old, Frame& f, ModuleRebuilder& r) {
        Builder& b = r.builder();
        Value* v = old->operands().empty() ? nullptr : r.lookup(old->operand(0));
        if (!f.wrapped) {
            f.direct = v;
            return;
        }
        if (v && f.result) b.store(f.result, v);
        if (f.loops > 0) b.store(f.returned, b.constBool(true));
        b.breakLoop();
    }

    void inlineCall(Instruction* call, ModuleRebuilder& r) {
        Builder& b = r.builder();
        Function* callee = call->callee();
        SourceLoc loc = call->loc();
        b.setLoc(loc);
        // Pointer arguments sharing a variable go through copies.
        bool alias = false;
        std::set<const Value*> roots;
        for (size_t k = 0; k < call->operands().size(); ++k)
            if (callee->paramDirection(k) != ParamDirection::In &&
                !roots.insert(rootOf(r.lookup(call->operand(k)))).second)
                alias = true;
        std::vector<std::pair<Value*, Instruction*>> writeBacks; // argument, copy
        for (size_t k = 0; k < call->operands().size(); ++k) {
            Param* p = callee->params()[k];
            Value* arg = call->operand(k);
            ParamDirection dir = callee->paramDirection(k);
            if (auto it = storage_.find(arg); it != storage_.end() && dir == ParamDirection::In) {
                storage_[p] = it->second;
                continue;
            }
            Value* now = r.lookup(arg);
            if (dir != ParamDirection::In && alias) {
                Instruction* copy = b.var(p->name(), p->type()->element(),
                                          dir == ParamDirection::InOut ? b.load(now) : nullptr);
                writeBacks.push_back({now, copy});
                now = copy;
            }
            r.map(p, now);
        }
        Returns rs;
        scanReturns(callee->body(), true, 0, rs);
        const auto& top = callee->body()->instructions();
        if (!top.empty() && top.back()->op() != Op::Return)
            rs.lastOnly = false; // ends in discard: code after the call must not follow it
        Frame f;
        f.callee = callee;
        f.wrapped = !rs.lastOnly;
        const Type* rt = callee->returnType();
        bool value = rt && !rt->isVoid();
        if (f.wrapped && value) f.result = b.var(callee->name() + "_result", rt);
        if (rs.inLoop)
            f.returned =
                b.var(callee->name() + "_returned", m_.types().boolType(), b.constBool(false));
        Block* after = b.insertBlock();
        if (f.wrapped) {
            Instruction* once = b.loop();
            b.setInsertBlock(once->block(2));
        }
        frames_.push_back(f);
        r.copyBlockHere(callee->body());
        f = frames_.back();
        frames_.pop_back();
        if (f.wrapped && !b.blockTerminated()) b.breakLoop();
        b.setInsertBlock(after);
        b.setLoc(loc);
        for (const auto& [arg, copy] : writeBacks) b.store(arg, b.load(copy));
        if (value) {
            Value* result = f.wrapped ? b.load(f.result) : f.direct;
            if (!result) result = m_.undef(rt); // fell off the end: undefined in Cg too
            r.map(call, result);
        }
        // The parameters map to the callee's own copy again (its standalone copy is removed,
        // but must not see this call's values).
        Function* own = r.copyOf(callee);
        for (size_t k = 0; k < callee->params().size(); ++k) {
            storage_.erase(callee->params()[k]);
            if (own) r.map(callee->params()[k], own->params()[k]);
        }
    }

    Module& m_;
    const std::set<const Function*>& inlined_;
    std::unordered_set<const Instruction*> deferred_;
    std::unordered_map<const Value*, Value*> storage_; // old value -> pointer to it
    std::vector<Frame> frames_;
};

} // namespace

bool InlineSamplerArrayCalls(Module& m, const InlineSamplerArrayCallsConfig& config) {
    verifyBeforePass(m, "InlineSamplerArrayCalls");
    std::set<const Function*> inlined = candidates(m, config);
    if (inlined.empty()) return false;
    Inliner in(m, inlined);
    ModuleRebuilder rb(m);
    rb.instruction = [&](Instruction* old, ModuleRebuilder& r) { return in.hook(old, r); };
    rb.run();
    for (const Function* f : inlined)
        if (Function* copy = rb.copyOf(f)) m.removeFunction(copy);
    return true;
}

} // namespace cgc::ir::passes
