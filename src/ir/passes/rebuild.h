// Rebuilding functions: the one way a pass changes existing code.
//
// Design: ir::Module gives passes no way to edit an instruction's operands or a block's
// list (handles stay simple, see ir.h), so a pass that must change how some value is
// used rebuilds every function: ModuleRebuilder creates a fresh function per old one
// (same name, signature, parameter names), copies each instruction with ir::Builder
// through a value map, and finally removes the old functions and moves the entry point
// to the copy. Function order is kept. A pass customises the copy through hooks:
//   - `instruction` sees each old instruction before the default copy; it may emit
//     replacement code through builder() and record the result with map(), and returns
//     true when it handled the instruction (false: copied as is);
//   - `functionStart` runs at the start of each new body, `functionEnd` at its end when
//     the body does not already end with a terminator;
//   - `signature` (optional) may change a copy's return type and append parameters;
//   - `retype` (optional) gives the type the copy uses for each old type: parameter and
//     return types, the result types of copied instructions, and undefs used as operands
//     (a pass that changes a type everywhere, e.g. FlattenArrays).
// Values that are not mapped (constants, undefs, globals) are used as they are;
// map(old, new) also redirects globals (e.g. to a replacement variable).
//
// Old instructions stay in the module's arena (no dangling pointers), but are no longer
// reachable from any function. Use counts of values used by both old and new code (e.g.
// constants, globals) count both; code that needs exact counts computes its own.
#pragma once

#include "base/pointer_set.h"
#include "ir/ir.h"

#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace cgc::ir::passes {

// Old module-scope variable -> the variable that replaced it (reported by passes that
// replace globals, so that a caller can keep its own handles meaningful).
using GlobalReplacements = std::map<const Instruction*, Instruction*>;

// Rewrites types structurally for a pass that changes one kind of type everywhere: `leaf` gives
// the replacement of a type the pass handles itself (it may call the rewriter back for parts),
// or nullptr; then pointers, arrays and structs are rebuilt around rewritten parts (a struct
// whose members change is recreated under its name and added to the module) and any other
// type stays. Results are cached, so equal old types get one new type.
class TypeRewriter {
public:
    using Leaf = std::function<const Type*(const Type*, TypeRewriter&)>;
    TypeRewriter(Module& m, Leaf leaf) : m_(m), leaf_(std::move(leaf)) {}
    const Type* operator()(const Type* t);
    bool changes(const Type* t) { return (*this)(t) != t; }
    // Whether any global, function signature or value of the module has a type this changes
    // (a pass with nothing to rewrite leaves the module alone).
    bool changesModule();

private:
    bool changesBlock(const Block* b);

    Module& m_;
    Leaf leaf_;
    PointerMap<Type, const Type*> cache_;
    const Type* lastAsked_ = nullptr;
    const Type* lastAnswer_ = nullptr;
};

class ModuleRebuilder {
public:
    explicit ModuleRebuilder(Module& m) : m_(m), b_(m) {}

    std::function<bool(Instruction* old, ModuleRebuilder& r)> instruction;
    std::function<void(Function* oldF, ModuleRebuilder& r)> functionStart;
    std::function<void(Function* oldF, ModuleRebuilder& r)> functionEnd;
    std::function<const Type*(const Type*)> retype;
    // Optional: changes the copy's signature (after `retype`); the old parameters keep
    // mapping to the first new ones, so a hook may only append parameters.
    std::function<void(Function* oldF, const Type*& returnType,
                       std::vector<std::pair<const Type*, ParamDirection>>& params,
                       std::vector<std::string>& names)>
        signature;
    // Optional: whether the copy of `oldF` leaves out parameter i (an `in` parameter the body
    // never reads, EliminateDeadCode); every call to the copy then leaves out argument i.
    std::function<bool(Function* oldF, size_t i)> dropParameter;

    // Rebuilds every function of the module; call once.
    void run();

    Module& module() { return m_; }
    Builder& builder() { return b_; }
    // The function being copied (old handle) and its copy.
    Function* oldFunction() const { return oldF_; }
    Function* newFunction() const { return newF_; }
    // The copy of an old function (null for one that is not being copied).
    Function* copyOf(const Function* old) const {
        auto it = functions_.find(old);
        return it == functions_.end() ? nullptr : it->second;
    }

    void map(const Value* old, Value* now) { values_[old] = now; }
    // The copy of `old`, or `old` itself when it was never mapped (an undef of a type that
    // `retype` changes: an undef of the new type).
    Value* lookup(Value* old) const;
    // `retype` applied to t (t itself without a retype hook).
    const Type* newType(const Type* t) const { return retype && t ? retype(t) : t; }
    // The default copy of one instruction (operands looked up, result mapped).
    void copyInstruction(Instruction* old);
    // Copies `from` into the builder's current insert block (through `instruction`) and leaves
    // the builder there: a block's instructions inlined where the pass is emitting.
    void copyBlockHere(Block* from);

private:
    void copyBlock(Block* from, Block* to);

    Module& m_;
    Builder b_;
    std::unordered_map<const Value*, Value*> values_;
    std::unordered_map<const Function*, Function*> functions_;
    std::unordered_map<const Function*, std::vector<bool>> droppedParams_;
    Function* oldF_ = nullptr;
    Function* newF_ = nullptr;
};

} // namespace cgc::ir::passes
