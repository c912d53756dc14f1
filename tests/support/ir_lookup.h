// Named globals, functions and instructions of a lowered module, for the pass tests that check
// more than the printed text (a pass's reports and replacement maps hold Instruction handles).
#pragma once

#include "ir/ir.h"

#include <string>
#include <vector>

namespace cgc::test {

// The global called `name` (the first, if a pass left an old one behind), or null.
inline ir::Instruction* globalNamed(const ir::Module& m, const std::string& name) {
    for (ir::Instruction* g : m.globals())
        if (g->name() == name) return g;
    return nullptr;
}

inline ir::Function* functionNamed(const ir::Module& m, const std::string& name) {
    for (ir::Function* f : m.functions())
        if (f->name() == name) return f;
    return nullptr;
}

// Every instruction of `f` with operation `op`, nested blocks included, in program order.
inline std::vector<ir::Instruction*> instructionsOf(const ir::Function& f, ir::Op op) {
    std::vector<ir::Instruction*> found;
    auto walk = [&](auto& self, const ir::Block* b) -> void {
        for (ir::Instruction* i : b->instructions()) {
            if (i->op() == op) found.push_back(i);
            for (const ir::Block* inner : i->blocks()) self(self, inner);
        }
    };
    walk(walk, f.body());
    return found;
}

// The local variable of `f` called `name`, or null.
inline ir::Instruction* localNamed(const ir::Function& f, const std::string& name) {
    for (ir::Instruction* v : instructionsOf(f, ir::Op::Var))
        if (v->name() == name) return v;
    return nullptr;
}

} // namespace cgc::test
