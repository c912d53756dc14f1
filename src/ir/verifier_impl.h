// The Verifier class and the type helpers its checks share, for the verifier's files:
// verifier.cpp (module, functions, blocks, operands, the per-instruction dispatch) and one file
// per instruction family (verifier_memory.cpp, verifier_values.cpp, verifier_calls_control.cpp).
// A private header, so the rules are split by family while the walk's state is declared once.
#pragma once

#include "verifier.h"

#include "printer.h"

#include "base/pointer_set.h"
#include <map>
#include <string>

#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace cgc::ir::verifier_detail {

// A type described without interning one (the module is const): either an existing
// type or a numeric shape (scalar, vector, matrix row) reached by indexing.
struct Shape {
    const Type* exact = nullptr;
    Type::Kind kind = Type::Kind::Void;
    ScalarKind scalar = ScalarKind::Float;
    int size = 0; // vector size

    static Shape of(const Type* t) { return Shape{t}; }
    static Shape numeric(ScalarKind k, int size) {
        Shape s;
        s.kind = size <= 1 ? Type::Kind::Scalar : Type::Kind::Vector;
        s.scalar = k;
        s.size = size;
        return s;
    }
    Type::Kind typeKind() const { return exact ? exact->kind() : kind; }
    bool matches(const Type* t) const {
        if (exact) return t == exact;
        if (!t || t->kind() != kind || t->scalarKind() != scalar) return false;
        return kind == Type::Kind::Scalar || t->vectorSize() == size;
    }
    std::string str() const {
        if (exact) return exact->str();
        std::string s = scalarKindName(scalar);
        return kind == Type::Kind::Scalar ? s : s + std::to_string(size);
    }
};

// Generic dimension letters bound while matching one builtin signature.
using DimBindings = std::map<char, int>;

// A constant index for a message: its exact value, whatever the double holds (no cast).
std::string indexText(double c);

bool isReadOnly(AddressSpace s);

bool isBoolScalar(const Type* t);

bool isIntScalar(const Type* t);

// Scalar or vector component count; 0 for anything else.
int laneCount(const Type* t);

bool sameShape(const Type* a, const Type* b);

bool isConstant(const Value* v);

const Instruction* asInstruction(const Value* v);

std::string patternStr(const TypePattern& p);

SamplerDim samplerDimOf(const std::string& s);

bool matchDim(char d, int n, DimBindings& b);

bool matchPattern(const TypePattern& p, const Type* t, DimBindings& b);

enum class LoopPart { None, Init, Cond, Body, Continuing };

class Verifier {
public:
    explicit Verifier(const Module& m) : m_(m) {}

    std::vector<std::string> run();

private:
    const Module& m_;
    std::vector<std::string> errors_;
    PointerSet<Instruction> globals_;
    PointerSet<Function> functions_;

    // Per-function state.
    const Function* fn_ = nullptr;
    PointerMap<Instruction, size_t> order_; // pre-order position
    PointerSet<Value> visible_;
    std::vector<std::vector<const Value*>> scopes_;
    PointerSet<Block> walkedBlocks_;
    PointerSet<Instruction> walkedInsts_;
    std::unordered_map<const Function*, std::vector<const Function*>> calls_;

    // ------------------------------------------------------------ messages

    [[gnu::cold]] void error(const Instruction& i, const std::string& msg);
    [[gnu::cold]] void functionError(const Function& f, const std::string& msg);

    bool expectOperands(const Instruction& i, size_t n);

    // ------------------------------------------------------------ module level

    void checkGlobals();

    void checkGlobal(const Instruction& g);

    void checkBuiltinVar(const Instruction& g, AddressSpace space);

    void checkEntryPoint();

    void checkRecursion();

    // ------------------------------------------------------------ functions

    void checkFunction(const Function& f);

    void number(const Block* b, PointerSet<Block>& seen);

    static bool hasOwnBreak(const Block* b, PointerSet<Block>& seen);

    // `seen` guards against blocks nested in themselves (reported by the walk).
    static bool alwaysExits(const Block* b, PointerSet<Block>& seen);

    // ------------------------------------------------------------ blocks

    void pushScope() { scopes_.emplace_back(); }
    void popScope();

    // Walks `b`, owned by `owner` (null: the body). With ownScope, the block's values
    // stop being visible after it; without, the caller pops them (Loop init/cond).
    void walkBlock(const Block* b, const Instruction* owner, LoopPart part, bool ownScope);

    // ------------------------------------------------------------ operands

    // Reports unusable or invisible operands; false if a type check must not look at them
    // (null operand or type).
    bool checkOperands(const Instruction& i);

    // False if the operand has no value at all (an instruction without a result); an
    // operand that is merely out of scope still has a type to check.
    bool checkVisible(const Instruction& user, const Value* v, size_t operandIndex);

    // ------------------------------------------------------------ instructions

    void checkInstruction(const Instruction& i, LoopPart part);

    void checkLocalVar(const Instruction& i);

    void checkLoad(const Instruction& i);

    // Checks a store target; false if it is not a pointer.
    bool checkStoreTarget(const Instruction& i, const Type* p);

    void checkStore(const Instruction& i);

    void checkStoreSwizzle(const Instruction& i);

    // Lanes in range (and distinct, for stores); count 1-4.
    void checkLanes(const Instruction& i, int size, const Type* of, bool distinct);

    void checkAccess(const Instruction& i);

    void checkSwizzle(const Instruction& i);

    void checkConstruct(const Instruction& i);

    void checkConvert(const Instruction& i);

    void checkSplat(const Instruction& i);

    void checkUnary(const Instruction& i);

    void checkBinary(const Instruction& i);

    void checkSelect(const Instruction& i);

    void checkCall(const Instruction& i);

    void checkBuiltin(const Instruction& i);

    void checkControl(const Instruction& i, LoopPart part, bool usable);

    void checkTerminator(const Instruction& i, LoopPart part, bool usable);
};

} // namespace cgc::ir::verifier_detail
