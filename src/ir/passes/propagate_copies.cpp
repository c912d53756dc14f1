// PropagateCopies (design note in propagate_copies.h).
#include "propagate_copies.h"

#include "rebuild.h"
#include "verify_before_pass.h"

#include <unordered_map>
#include <vector>

namespace cgc::ir::passes {

namespace {

Instruction* asInstruction(Value* v) {
    return v && v->valueKind() == Value::Kind::Instruction ? static_cast<Instruction*>(v) : nullptr;
}

struct Candidate {
    Instruction* definition = nullptr; // the Var (initializer) or the one Store
    int stores = 0;
    bool disqualified = false;
};

// Lowering's own temporaries (copies of `out` / `inout` arguments).
bool isCompilerTemporary(const std::string& name) {
    return name == "tmp" || name.rfind("tmp.", 0) == 0;
}

bool isCopy(Value* v) {
    if (v->valueKind() == Value::Kind::Constant) return true;
    if (v->valueKind() == Value::Kind::Param) return !v->type()->isPointer();
    Instruction* i = asInstruction(v);
    return i && i->op() == Op::Load;
}

class Analysis {
public:
    explicit Analysis(Function* f) { scan(f->body()); }

    // The value to use for `load`, or null to keep it.
    Value* replacement(Instruction* load) const {
        auto it = replaced_.find(load);
        return it == replaced_.end() ? nullptr : it->second;
    }
    bool empty() const { return replaced_.empty(); }
    void decide(Block* body) {
        for (auto& [var, c] : candidates_) {
            if (c.disqualified || c.stores > 1) continue;
            if (var->operands().empty() && c.stores == 0) continue; // never written
            if (!var->operands().empty() && c.stores != 0) continue;
            Value* value =
                c.definition->op() == Op::Var ? c.definition->operand(0) : c.definition->operand(1);
            if (!isCopy(value) && !isCompilerTemporary(var->name())) continue;
            chosen_[c.definition] = {var, value};
        }
        if (!chosen_.empty()) walk(body, {});
    }

private:
    void scan(Block* b) {
        for (Instruction* i : b->instructions()) {
            if (i->op() == Op::Var && i->space() == AddressSpace::Function &&
                i->type()->element()->isNumeric()) {
                Candidate& c = candidates_[i];
                c.definition = i;
            }
            for (size_t k = 0; k < i->operands().size(); ++k) {
                Instruction* var = asInstruction(i->operand(k));
                auto it = var ? candidates_.find(var) : candidates_.end();
                if (it == candidates_.end()) continue;
                if (i->op() == Op::Load) continue;
                if (i->op() == Op::Store && k == 0) {
                    ++it->second.stores;
                    it->second.definition = i;
                    continue;
                }
                it->second.disqualified = true; // partial store, access, call argument ...
            }
            for (Block* child : i->blocks()) scan(child);
        }
    }
    // `reaching`: the definitions whose value holds here (straight-line after them).
    void walk(Block* b, std::unordered_map<Instruction*, Value*> reaching) {
        for (Instruction* i : b->instructions()) {
            if (i->op() == Op::Load)
                if (Instruction* var = asInstruction(i->operand(0)))
                    if (auto it = reaching.find(var); it != reaching.end())
                        replaced_[i] = it->second;
            for (Block* child : i->blocks()) walk(child, reaching);
            if (auto it = chosen_.find(i); it != chosen_.end())
                reaching[it->second.first] = it->second.second;
        }
    }

    std::unordered_map<Instruction*, Candidate> candidates_;
    std::unordered_map<Instruction*, std::pair<Instruction*, Value*>> chosen_;
    std::unordered_map<Instruction*, Value*> replaced_;
};

} // namespace

bool PropagateCopies(Module& m) {
    verifyBeforePass(m, "PropagateCopies");
    std::vector<Analysis> analyses;
    bool any = false;
    for (Function* f : m.functions()) {
        analyses.emplace_back(f);
        analyses.back().decide(f->body());
        any = any || !analyses.back().empty();
    }
    if (!any) return false;
    std::unordered_map<Instruction*, Value*> replaced;
    ModuleRebuilder r(m);
    r.instruction = [&](Instruction* old, ModuleRebuilder& rb) {
        if (old->op() != Op::Load) return false;
        for (const Analysis& a : analyses)
            if (Value* v = a.replacement(old)) {
                Value* now = rb.lookup(v);
                // Where the printer must keep the value in a temporary, it is the local's.
                if (now->valueKind() == Value::Kind::Instruction && now->name().empty())
                    now->setName(asInstruction(old->operand(0))->name());
                rb.map(old, now);
                return true;
            }
        return false;
    };
    r.run();
    return true;
}

} // namespace cgc::ir::passes
