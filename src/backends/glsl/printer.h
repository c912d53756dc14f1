// Printing one IR function as GLSL.
//
// Design: one walk over the structured IR in program order. Each value-producing
// instruction becomes an Expr (glsl_emit.h); whether it is printed inline at its use or
// held in a temporary is decided when it is defined:
//   - inline ("pending") when every use is in the same block and it is used once, or it
//     is cheap (a name / literal / constant-index access; e.g. a load of a variable);
//     loads of uniforms, stage inputs and samplers (which nothing writes) are inline
//     everywhere;
//   - otherwise a temporary `vec3 t = ...;` right where it is defined (named after the
//     IR value's name, else `_tN`).
// Pending expressions keep program order of side effects: before a Store to a variable,
// pending expressions that read that variable are written to temporaries first; before
// a Call, pending reads of globals and of the call's out arguments (and pending calls);
// before an If or Loop, every pending read; a Load first materialises pending calls
// that may write what it reads. A call to a function that writes module-scope
// variables or discards (EmitContext::effectsOf) keeps its place among other such calls
// and the loads it may affect; a call to a pure function is an expression like any
// other; builtins with out parameters count as writing their out arguments.
//
// Pointers (Var, pointer Params, Access chains) are printed as lvalues at each use;
// the index values of an Access stay pending until the last use of the access.
//
// Statements come out as Stmt lists per block, so that a Loop can become
// `for (init; cond; step)` when its init is one declaration or assignment, its cond
// block prints as just the condition expression and its continuing block as
// expression statements (`i++`); else `while (true) { cond; if (!c) break; body;
// continuing }` with the continuing code copied before each `continue`; with an empty
// init and continuing it is `while (cond)`. A Cg in-parameter that lowering copies into
// a local (outside loops) is printed as the parameter itself (GLSL in-parameters are
// writable copies); an If whose else block is just another If prints `else if`.
#pragma once

#include "glsl_emit.h"

#include "base/pointer_set.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace cgc::glsl {

class FunctionPrinter {
public:
    FunctionPrinter(EmitContext& ctx, const ir::Function& f);
    // The whole function definition (signature and body), ending with a newline.
    std::string print();

    // --- used by the builtin lowerings (builtins.cpp)
    EmitContext& ctx() { return ctx_; }
    // Consumes one use of a value operand.
    Expr value(const ir::Value* v);
    // Consumes one use of a pointer operand; returns the lvalue.
    Expr pointer(const ir::Value* p);
    // `e` as text that may be repeated: e itself if cheap, else a new temporary.
    Expr cheap(const Expr& e, const ir::Type* t);
    // Whether evaluating e calls an impure function or writes memory.
    static bool hasSideEffects(const Expr& e);
    // e unchanged if it is a cheap, pure expression reading no memory, else a temporary
    // holding its value now (so later side effects cannot change it).
    Expr evaluated(const Expr& e, const ir::Type* t);
    // Emits an expression statement (`s = sin(a);`; the ';' is added).
    void statement(const std::string& text);
    // Emits a finished statement (e.g. `if (x < 0.0) discard;`).
    void emit(Stmt s);
    // Materialises pending expressions that an out-parameter write to `writes` (or a
    // call, when `call`) must not be moved across.
    void flushFor(const std::vector<const ir::Value*>& writes, bool call);

private:
    struct Use {
        int count = 0;
        bool sameBlock = true;
        const ir::Instruction* user = nullptr; // the last user
        size_t operandIndex = 0;
    };
    // The Expr is held out of line: pending_ is erased from the middle and rebuilt by every
    // flush, and an Expr is a few hundred bytes to move.
    struct Pending {
        const ir::Value* value;
        std::unique_ptr<Expr> expr;
        int remaining;
    };
    struct LoopFrame {
        bool forForm = false;
        std::vector<Stmt> continuing;
    };

    void analyze(const ir::Block* b);
    void noteUse(const ir::Value* v, const ir::Block* at, const ir::Instruction* user,
                 size_t index);
    std::vector<Stmt> block(const ir::Block* b);
    void visit(const ir::Instruction* inst);
    void define(const ir::Instruction* inst, Expr&& e);
    Expr materialize(const ir::Value* v, const Expr& e, const ir::Type* t);

    // Instruction kinds.
    void visitVar(const ir::Instruction* inst);
    void visitLoad(const ir::Instruction* inst);
    void visitStore(const ir::Instruction* inst);
    void visitStoreSwizzle(const ir::Instruction* inst);
    void visitCall(const ir::Instruction* inst);
    void visitBuiltin(const ir::Instruction* inst);
    void visitIf(const ir::Instruction* inst);
    void visitLoop(const ir::Instruction* inst);
    void visitContinue();
    Expr accessExpr(const ir::Instruction* inst);
    Expr swizzleExpr(const ir::Instruction* inst);
    Expr constructExpr(const ir::Instruction* inst);
    Expr convertExpr(const ir::Instruction* inst);
    Expr splatExpr(const ir::Instruction* inst);
    Expr unaryExpr(const ir::Instruction* inst);
    Expr binaryExprOf(const ir::Instruction* inst);
    Expr selectExpr(const ir::Instruction* inst);

    // Pointers.
    Expr peekPointer(const ir::Value* p);
    void releasePointer(const ir::Value* p);
    Expr peekValue(const ir::Value* v);
    std::string indexSuffix(const ir::Type* baseType, const ir::Value* index);
    const ir::Value* rootOf(const ir::Value* p) const;
    bool isMutableRoot(const ir::Value* root) const;
    bool isGlobalRoot(const ir::Value* root) const;

    // Flushing of pending expressions.
    void flushIf(const std::function<bool(const Expr&)>& pred);
    void flushAll();

    std::string tempName(const ir::Value* v);
    // Element-wise copy `dst = src` for arrays where GLSL can't assign them.
    // Arrays, and structs holding one, before 1.20 / ES 3.00 (no array assignment there).
    bool copiedPiecewise(const ir::Type* t) const;
    // dst = src element by element (arrays) or member by member (structs holding arrays).
    void copyArray(const std::string& dst, const std::string& src, const ir::Type* t);
    // `dst[i] = e_i;` for an array constructor printed element by element.
    void assignElements(const std::string& dst, const Expr& e);
    std::vector<std::string> indent(const std::vector<Stmt>& stmts);

    EmitContext& ctx_;
    const ir::Function& f_;
    NameSet names_;
    PointerMap<ir::Value, Use> uses_;
    std::unordered_map<const ir::Value*, Expr> values_; // materialised / named values
    std::vector<Pending> pending_;
    PointerMap<ir::Value, int> pointerUses_;
    PointerMap<ir::Value, std::string> locals_;               // Var / Param -> name
    std::unordered_map<const ir::Value*, Expr> samplerAlias_; // sampler-typed local Vars
    std::vector<Stmt>* out_ = nullptr;
    std::vector<LoopFrame> loops_;
    int tempCounter_ = 0;
    bool returnsValue_ = false; // a `return value;` was printed
};

} // namespace cgc::glsl
