// FoldConstantBranches (design note in fold_constant_branches.h).
#include "fold_constant_branches.h"

#include "ir/constant_fold.h"
#include "rebuild.h"
#include "verify_before_pass.h"

#include <optional>
#include <vector>

namespace cgc::ir::passes {

namespace {

const Constant* asConstant(const Value* v) {
    return v && v->valueKind() == Value::Kind::Constant ? static_cast<const Constant*>(v) : nullptr;
}

// The truth of a constant condition whose lanes all agree; nullopt otherwise.
std::optional<bool> constantCondition(const Value* cond) {
    const Constant* c = asConstant(cond);
    if (!c || c->components().empty()) return std::nullopt;
    bool first = c->components()[0] != 0;
    for (double d : c->components())
        if ((d != 0) != first) return std::nullopt;
    return first;
}

// The folded value of a scalar operator whose (mapped) operands are all constants.
std::optional<double> foldedScalar(const Instruction* old, const ModuleRebuilder& r) {
    if (!isFoldableScalarOp(old)) return std::nullopt;
    std::vector<double> operands;
    for (Value* v : old->operands()) {
        const Constant* c = asConstant(r.lookup(v));
        if (!c || c->components().size() != 1) return std::nullopt;
        operands.push_back(c->components()[0]);
    }
    return foldScalarOp(old, operands);
}

bool anythingToFold(Block* b) {
    for (Instruction* i : b->instructions()) {
        if ((i->op() == Op::If || i->op() == Op::Select) && constantCondition(i->operand(0)))
            return true;
        if (isFoldableScalarOp(i)) {
            bool allConstant = true;
            for (Value* v : i->operands()) allConstant = allConstant && asConstant(v);
            if (allConstant) return true;
        }
        for (Block* child : i->blocks())
            if (anythingToFold(child)) return true;
    }
    return false;
}

} // namespace

bool FoldConstantBranches(Module& m) {
    verifyBeforePass(m, "FoldConstantBranches");
    bool any = false;
    for (Function* f : m.functions()) any = any || anythingToFold(f->body());
    if (!any) return false;
    ModuleRebuilder r(m);
    r.instruction = [&](Instruction* old, ModuleRebuilder& rb) {
        if (rb.builder().blockTerminated()) return true; // unreachable
        switch (old->op()) {
        case Op::If:
            if (auto taken = constantCondition(rb.lookup(old->operand(0)))) {
                rb.copyBlockHere(old->block(*taken ? 0 : 1));
                return true;
            }
            return false;
        case Op::Select:
            if (auto taken = constantCondition(rb.lookup(old->operand(0)))) {
                rb.map(old, rb.lookup(old->operand(*taken ? 1 : 2)));
                return true;
            }
            return false;
        default:
            if (auto v = foldedScalar(old, rb)) {
                rb.map(old, m.constant(old->type(), {*v}));
                return true;
            }
            return false;
        }
    };
    r.run();
    return true;
}

} // namespace cgc::ir::passes
