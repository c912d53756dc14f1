// ShadowSamplers (see shadow_samplers.h).
#include "shadow_samplers.h"
#include "verify_before_pass.h"

#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace cgc::ir::passes {

// From the call's TextureForm (builtins.def roles): a compare value makes it a compare
// lookup (one read only on a depth sampler, tex2Dproj(s, float4): Either); a texel offset
// changes nothing.
SamplerUse builtinSamplerUse(BuiltinFn fn, int overload) {
    const TextureForm* f = textureForm(fn, overload);
    if (!f) return SamplerUse::None;
    if (f->sizeQuery) return SamplerUse::Size;
    if (f->compares()) return f->depthRefIfShadow ? SamplerUse::Either : SamplerUse::Compare;
    return SamplerUse::Plain;
}

namespace {

bool carriesSampler(const Type* t) {
    return t && (t->isSampler() || (t->isPointer() && t->element()->isSampler()));
}

// Union-find over the values (and, for sampler-returning functions, the functions) that
// carry one sampler.
class Groups {
public:
    explicit Groups(const Module& m) {
        for (const Instruction* g : m.globals())
            if (carriesSampler(g->type())) node(g);
        // Only code reachable from the entry point is generated (and judged).
        std::vector<const Function*> todo;
        if (m.entryPoint())
            todo.push_back(m.entryPoint());
        else
            todo.assign(m.functions().begin(), m.functions().end());
        while (!todo.empty()) {
            const Function* f = todo.back();
            todo.pop_back();
            if (!reached_.insert(f).second) continue;
            for (const Param* p : f->params())
                if (carriesSampler(p->type())) node(p);
            block(f, f->body());
            for (const Function* callee : callees_) todo.push_back(callee);
            callees_.clear();
        }
    }

    struct Info {
        SamplerGroupReport report;
        std::vector<const Value*> values;
    };

    // Every group, keyed by its representative.
    std::unordered_map<const void*, Info> collect() {
        std::unordered_map<const void*, Info> out;
        for (const void* n : order_) {
            Info& g = out[find(n)];
            auto it = values_.find(n);
            if (it != values_.end()) g.values.push_back(it->second);
        }
        for (const auto& [n, inst, kind] : uses_) {
            Info& g = out[find(n)];
            g.report.lookups.push_back(inst);
            if (kind == SamplerUse::Compare && !g.report.compare) g.report.compare = inst;
            if (kind == SamplerUse::Plain && !g.report.plain) g.report.plain = inst;
        }
        for (const void* n : aggregates_) out[find(n)].report.aggregate = true;
        for (auto& [rep, g] : out)
            for (const Value* v : g.values)
                if (g.report.name.empty() && !v->name().empty() &&
                    (v->valueKind() == Value::Kind::Param ||
                     (v->valueKind() == Value::Kind::Instruction &&
                      static_cast<const Instruction*>(v)->op() == Op::Var)))
                    g.report.name = v->name();
        return out;
    }
    // Groups in the order of their first lookup.
    std::vector<const void*> lookupOrder() const { return lookupOrder_; }
    const void* find(const void* n) {
        while (parent_.at(n) != n) n = parent_[n] = parent_.at(parent_.at(n));
        return n;
    }

private:
    void node(const void* n, const Value* v = nullptr) {
        if (parent_.emplace(n, n).second) order_.push_back(n);
        if (v) values_[n] = v;
    }
    void node(const Value* v) { node(static_cast<const void*>(v), v); }
    void unite(const void* a, const void* b) {
        a = find(a), b = find(b);
        if (a != b) parent_[a] = b;
    }

    void block(const Function* f, const Block* b) {
        for (const Instruction* inst : b->instructions()) {
            instruction(f, inst);
            for (const Block* child : inst->blocks()) block(f, child);
        }
    }

    void instruction(const Function* f, const Instruction* inst) {
        if (carriesSampler(inst->type())) {
            node(inst);
            if (inst->op() == Op::Access) {
                aggregates_.push_back(inst);
            } else if (inst->op() == Op::Call && inst->callee()) {
                // A sampler-returning function: its return type is not retyped.
                node(static_cast<const void*>(inst->callee()));
                unite(inst, inst->callee());
                aggregates_.push_back(inst);
            } else {
                for (const Value* op : inst->operands())
                    if (carriesSampler(op->type())) {
                        node(op);
                        unite(inst, op);
                    }
            }
        }
        switch (inst->op()) {
        case Op::Store:
            if (carriesSampler(inst->operand(0)->type())) {
                node(inst->operand(0));
                node(inst->operand(1));
                unite(inst->operand(0), inst->operand(1));
            }
            break;
        case Op::Call:
            if (inst->callee()) callees_.push_back(inst->callee());
            if (const Function* callee = inst->callee())
                for (size_t i = 0; i < inst->operands().size() && i < callee->params().size(); ++i)
                    if (carriesSampler(inst->operand(i)->type())) {
                        node(inst->operand(i));
                        node(callee->params()[i]);
                        unite(inst->operand(i), callee->params()[i]);
                    }
            break;
        case Op::Return:
            if (!inst->operands().empty() && carriesSampler(inst->operand(0)->type())) {
                node(inst->operand(0));
                node(static_cast<const void*>(f));
                unite(inst->operand(0), f);
            }
            break;
        case Op::Builtin: {
            SamplerUse use = builtinSamplerUse(inst->builtin(), inst->overload());
            if (use == SamplerUse::None || inst->operands().empty() ||
                !carriesSampler(inst->operand(0)->type()))
                break;
            node(inst->operand(0));
            uses_.push_back({inst->operand(0), inst, use});
            lookupOrder_.push_back(inst->operand(0));
            break;
        }
        default:
            break;
        }
    }

    std::unordered_set<const Function*> reached_;
    std::vector<const Function*> callees_;
    std::unordered_map<const void*, const void*> parent_;
    std::unordered_map<const void*, const Value*> values_;
    std::vector<const void*> order_;
    std::vector<std::tuple<const void*, const Instruction*, SamplerUse>> uses_; // in order
    std::vector<const void*> aggregates_;
    std::vector<const void*> lookupOrder_;
};

} // namespace

std::vector<SamplerGroupReport> analyzeShadowSamplers(const Module& m) {
    Groups groups(m);
    auto all = groups.collect();
    std::vector<SamplerGroupReport> out;
    std::vector<const void*> done;
    for (const void* n : groups.lookupOrder()) {
        const void* rep = groups.find(n);
        bool seen = false;
        for (const void* d : done) seen = seen || d == rep;
        if (seen) continue;
        done.push_back(rep);
        const SamplerGroupReport& r = all[rep].report;
        if (r.compare) out.push_back(r);
    }
    return out;
}

bool ShadowSamplers(Module& m) {
    verifyBeforePass(m, "ShadowSamplers");
    Groups groups(m);
    bool changed = false;
    TypeTable& T = m.types();
    for (auto& [rep, g] : groups.collect()) {
        if (!g.report.compare || g.report.plain || g.report.aggregate) continue;
        for (const Value* cv : g.values) {
            auto* v = const_cast<Value*>(cv);
            const Type* t = v->type();
            if (t->isSampler()) {
                m.retypeSampler(v, T.sampler(t->samplerDim(), true));
            } else {
                m.retypeSampler(
                    v, T.pointer(T.sampler(t->element()->samplerDim(), true), t->addressSpace()));
            }
            changed = true;
        }
    }
    return changed;
}

} // namespace cgc::ir::passes
