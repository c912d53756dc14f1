// ReturnThroughOutParam (see return_through_out_param.h).
#include "return_through_out_param.h"
#include "verify_before_pass.h"

#include <unordered_set>

namespace cgc::ir::passes {

bool holdsArray(const Type* t) {
    return typeHolds(t, [](const Type* x) { return x->isArray(); });
}

bool ReturnThroughOutParam(Module& m, const ReturnThroughOutParamConfig& config) {
    verifyBeforePass(m, "ReturnThroughOutParam");
    std::unordered_set<const Function*> rewritten;
    for (const Function* f : m.functions()) {
        const Type* rt = f->returnType();
        if (f == m.entryPoint() || rt->isVoid()) continue;
        if (config.rewrite ? config.rewrite(rt) : holdsArray(rt)) rewritten.insert(f);
    }
    if (rewritten.empty()) return false;

    ModuleRebuilder rb(m);
    rb.signature = [&](Function* oldF, const Type*& ret,
                       std::vector<std::pair<const Type*, ParamDirection>>& params,
                       std::vector<std::string>& names) {
        if (!rewritten.count(oldF)) return;
        params.emplace_back(m.types().pointer(ret, AddressSpace::Function), ParamDirection::Out);
        names.push_back("result");
        ret = m.types().voidType();
    };
    rb.instruction = [&](Instruction* inst, ModuleRebuilder& r) {
        Builder& b = r.builder();
        if (inst->op() == Op::Return && rewritten.count(r.oldFunction()) &&
            !inst->operands().empty()) {
            b.store(r.newFunction()->params().back(), r.lookup(inst->operand(0)));
            b.ret();
            return true;
        }
        if (inst->op() == Op::Call && inst->callee() && rewritten.count(inst->callee())) {
            Function* callee = r.copyOf(inst->callee());
            Instruction* result =
                b.var(inst->callee()->name() + "_result", inst->callee()->returnType());
            std::vector<Value*> args;
            for (Value* v : inst->operands()) args.push_back(r.lookup(v));
            args.push_back(result);
            b.call(callee, args);
            r.map(inst, b.load(result));
            return true;
        }
        return false;
    };
    rb.run();
    return true;
}

} // namespace cgc::ir::passes
