// IR verifier.
//
// Design: one walk over the module that collects every violation (it never stops at the
// first) and never crashes on broken IR: counts are checked before operands are read,
// null operands/types stop the type checks of that instruction, a block or instruction
// reached twice is reported and not walked again. Messages read
//
//   function 'main_v': `%2:float4 = builtin mul#7 %1, %position`: overload index 7 ...
//   global `%x = var in float4`: stage input/output variable has neither ...
//   function 'f': non-void function can reach the end of its body without a return
//   module: no entry point
//
// with the instruction quoted in the printer's text form (printer.cpp).
//
// Rules
// -----
// Module: an entry point exists, is in the function list, returns void and takes no
//   parameters; no function calls itself through a cycle of calls (Cg, GLSL forbid it).
// Globals: each is a Var without parent block, of pointer type, in Private, Uniform,
//   Input or Output space; Input/Output vars have a semantic or a builtin; a builtin is on
//   a var of the right direction and stage (position, point_size: vertex out; frag_coord,
//   front_facing: fragment in; frag_depth: fragment out); no two inputs (or two outputs)
//   share a location; an initializer is a Constant/Undef of the pointee type.
// Functions: params belong to the function with the right index; out/inout params are
//   pointers, in params are not; the body block has no parent instruction. A void
//   function may fall off its end (implicit return). A non-void function must not:
//   a block "always exits" if its last instruction is Return or Discard, an If whose
//   two blocks always exit, or a Loop with no condition (or the constant `true`) and no
//   Break of its own in body/continuing. The body must always exit.
// Structure: every instruction's parent is the block holding it, every block's
//   function is the function and its parent instruction the If/Loop owning it; nothing is
//   reachable twice; a terminator (break, continue, return, discard) is only the last
//   instruction of a block.
// Operands: non-null; visible at the use. Visible are constants, undefs, the module's
//   globals, the function's params, and instructions defined earlier in the same block or
//   in an enclosing block. In a Loop, values of `init` are also visible in cond, body and
//   continuing, values of `cond` in body and continuing (cond runs before each body and
//   continuing), values of `body` are NOT visible in `continuing` (a `continue` may skip
//   them). An operand must be an instruction that has a result.
// Per op:
//   Var (local): Function space; at most one operand, the initializer, of the pointee type.
//   Load: pointer operand; result type = pointee.
//   Store: pointer, value of the pointee type; not into Uniform or Input space.
//   StoreSwizzle: pointer to a vector (or scalar: lane 0), not read-only; value scalar or
//     vector of the same scalar kind; lanes distinct, < size, as many as value components.
//   Access: a base and >= 1 index; every index an int/uint scalar; struct indices constants
//     in range; constant array/vector/matrix indices in range (array of unknown length:
//     any); result: the element type, or a pointer to it in the base's space.
//   Swizzle: scalar or vector source; 1-4 lanes, each < source size (scalar: only 0);
//     result = vector of the source kind with that many lanes (1 lane: the scalar).
//   Construct: vector: scalar/vector parts of the result's kind whose components sum to
//     the size; matrix: `rows` row vectors of `cols`, or rows*cols scalars, of its kind;
//     struct: one operand per member, of the member's type; array: `length` elements of
//     the element type. Nothing else is constructed.
//   Convert: numeric to numeric of the same shape. Splat: scalar to a vector or matrix of
//     the same scalar kind.
//   Unary: result = operand type; `neg` of non-bool numerics, `not` of bools, `bitnot` of
//     ints.
//   Binary: operands of one numeric type; comparisons give bool of that shape; and/or need
//     bool operands; arithmetic no bools; bit ops and shifts int/uint; result = operand
//     type otherwise.
//   Select: cond bool scalar, or bool vector of the operands' vector size; a, b, result
//     one type.
//   Call: callee in the module; one argument per param: in params take a value of the
//     param type, out/inout params a pointer (not into Uniform/Input) to the param's
//     pointee; result type = callee's return type.
//   Builtin: valid id; overload index within builtinInfo(fn).overloads; arguments match
//     that signature's patterns in count, base (f: float/half/fixed, i: int/uint, b: bool,
//     samplers by dimension) and shape (generic letters bound consistently; N = 1 is the
//     scalar); `o` params take a pointer, not read-only, to such a type; result matches.
//     Float precisions need not agree (the promoted kind is the lowering's business).
//     Fragment-only builtins (ddx, clip, ...) not in vertex programs.
//   If: one bool scalar operand, two blocks.
//   Loop: no operands, four blocks (init, cond, body, continuing); the loop condition, if
//     set, is a bool scalar defined directly in the cond block (or a constant).
//   Break: inside a loop's body or continuing (nested Ifs allowed; not in init or cond).
//   Continue: inside a loop's body only. Return: a value of the function's return type,
//     none in a void function. Discard: fragment programs only.
//
// Files: the class is declared in verifier_impl.h; the instruction families' rules are in
// verifier_memory.cpp, verifier_values.cpp and verifier_calls_control.cpp.
#include "verifier_impl.h"

#include <charconv>

namespace cgc::ir {

namespace verifier_detail {

// A constant index for a message: its exact value, whatever the double holds (no cast).
std::string indexText(double c) {
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, c).ptr);
}

bool isReadOnly(AddressSpace s) {
    return s == AddressSpace::Uniform || s == AddressSpace::Input;
}

bool isBoolScalar(const Type* t) {
    return t && t->isScalar() && t->scalarKind() == ScalarKind::Bool;
}

bool isIntScalar(const Type* t) {
    return t && t->isScalar() &&
           (t->scalarKind() == ScalarKind::Int || t->scalarKind() == ScalarKind::UInt);
}

// Scalar or vector component count; 0 for anything else.
int laneCount(const Type* t) {
    if (t->isScalar()) return 1;
    if (t->isVector()) return t->vectorSize();
    return 0;
}

bool sameShape(const Type* a, const Type* b) {
    if (a->kind() != b->kind()) return false;
    switch (a->kind()) {
    case Type::Kind::Scalar:
        return true;
    case Type::Kind::Vector:
        return a->vectorSize() == b->vectorSize();
    case Type::Kind::Matrix:
        return a->rows() == b->rows() && a->cols() == b->cols();
    default:
        return false;
    }
}

bool isConstant(const Value* v) {
    return v && v->valueKind() == Value::Kind::Constant;
}

const Instruction* asInstruction(const Value* v) {
    return v && v->valueKind() == Value::Kind::Instruction ? static_cast<const Instruction*>(v)
                                                           : nullptr;
}

std::string patternStr(const TypePattern& p) {
    std::string s = p.isOut ? "o" : "";
    switch (p.base) {
    case TypePattern::Base::Float:
        s += p.texel ? 't' : p.floatKind ? p.floatKind : 'f';
        break;
    case TypePattern::Base::Int:
        s += "i";
        break;
    case TypePattern::Base::UInt:
        s += "u";
        break;
    case TypePattern::Base::Bool:
        s += "b";
        break;
    case TypePattern::Base::Void:
        return s + "v";
    case TypePattern::Base::Sampler:
        return s + "s" + p.sampler;
    }
    if (p.dims >= 1) s += p.dim[0];
    if (p.dims == 2) s += std::string("x") + p.dim[1];
    return s;
}

SamplerDim samplerDimOf(const std::string& s) {
    return samplerDimFromName(s);
}

bool matchDim(char d, int n, DimBindings& b) {
    if (d >= '0' && d <= '9') return n == d - '0';
    auto [it, inserted] = b.emplace(d, n);
    return inserted || it->second == n;
}

bool matchPattern(const TypePattern& p, const Type* t, DimBindings& b) {
    switch (p.base) {
    case TypePattern::Base::Void:
        return t->isVoid();
    case TypePattern::Base::Sampler:
        return t->isSampler() && t->samplerDim() == samplerDimOf(p.sampler);
    case TypePattern::Base::Float:
        if (!t->isNumeric() || !isFloatKind(t->scalarKind())) return false;
        break;
    case TypePattern::Base::Int:
        if (!t->isNumeric() ||
            (t->scalarKind() != ScalarKind::Int && t->scalarKind() != ScalarKind::UInt))
            return false;
        break;
    case TypePattern::Base::UInt:
        if (!t->isNumeric() || t->scalarKind() != ScalarKind::UInt) return false;
        break;
    case TypePattern::Base::Bool:
        if (!t->isNumeric() || t->scalarKind() != ScalarKind::Bool) return false;
        break;
    }
    switch (p.dims) {
    case 0:
        return t->isScalar();
    case 1:
        if (t->isMatrix()) return false;
        return matchDim(p.dim[0], laneCount(t), b);
    default:
        return t->isMatrix() && matchDim(p.dim[0], t->rows(), b) &&
               matchDim(p.dim[1], t->cols(), b);
    }
}

std::vector<std::string> Verifier::run() {
    checkGlobals();
    for (const Function* f : m_.functions()) {
        if (!f) {
            errors_.push_back("module: null function in the function list");
            continue;
        }
        functions_.insert(f);
    }
    for (const Function* f : m_.functions())
        if (f) checkFunction(*f);
    checkEntryPoint();
    checkRecursion();
    return std::move(errors_);
}

void Verifier::error(const Instruction& i, const std::string& msg) {
    std::string text = printInstruction(&m_, fn_, i);
    if (fn_)
        errors_.push_back("function '" + fn_->name() + "': `" + text + "`: " + msg);
    else
        errors_.push_back("global `" + text + "`: " + msg);
}

void Verifier::functionError(const Function& f, const std::string& msg) {
    errors_.push_back("function '" + f.name() + "': " + msg);
}

bool Verifier::expectOperands(const Instruction& i, size_t n) {
    if (i.operands().size() == n) return true;
    error(i, std::string(opName(i.op())) + " expects " + std::to_string(n) + " operand(s), got " +
                 std::to_string(i.operands().size()));
    return false;
}

void Verifier::checkGlobals() {
    std::map<int, const Instruction*> inputLocations, outputLocations;
    for (const Instruction* g : m_.globals()) {
        if (!g) {
            errors_.push_back("module: null global");
            continue;
        }
        if (!globals_.insert(g)) {
            error(*g, "global appears more than once in the module");
            continue;
        }
        checkGlobal(*g);
        const Type* t = g->type();
        if (!t || !t->isPointer() || g->interface().location < 0) continue;
        auto* locations = t->addressSpace() == AddressSpace::Input    ? &inputLocations
                          : t->addressSpace() == AddressSpace::Output ? &outputLocations
                                                                      : nullptr;
        if (!locations) continue;
        auto [it, inserted] = locations->emplace(g->interface().location, g);
        if (!inserted)
            error(*g, "location " + std::to_string(g->interface().location) +
                          " is already used by another stage " +
                          addressSpaceName(t->addressSpace()) + " variable");
    }
}

void Verifier::checkGlobal(const Instruction& g) {
    if (g.op() != Op::Var) {
        error(g, "global is not a var");
        return;
    }
    if (g.parent()) error(g, "global var has a parent block");
    const Type* t = g.type();
    if (!t || !t->isPointer()) {
        error(g, "var result type " + typeName(t) + " is not a pointer");
        return;
    }
    AddressSpace space = t->addressSpace();
    if (space == AddressSpace::Function) error(g, "global variable in the function address space");
    const InterfaceInfo& io = g.interface();
    bool stageIO = space == AddressSpace::Input || space == AddressSpace::Output;
    if (stageIO && io.semantic.empty() && io.builtin == BuiltinVar::None && io.userName.empty())
        error(g, "stage input/output variable has neither a semantic nor a builtin");
    if (io.builtin != BuiltinVar::None) checkBuiltinVar(g, space);
    if (g.operands().size() > 1) {
        error(g, "var has more than one initializer");
    } else if (g.operands().size() == 1) {
        const Value* init = g.operands()[0];
        if (!init) {
            error(g, "initializer is null");
        } else if (init->valueKind() != Value::Kind::Constant &&
                   init->valueKind() != Value::Kind::Undef) {
            error(g, "global initializer must be a constant");
        } else if (init->type() != t->element()) {
            error(g, "initializer type " + typeName(init->type()) +
                         " does not match variable type " + typeName(t->element()));
        }
    }
}

void Verifier::checkBuiltinVar(const Instruction& g, AddressSpace space) {
    Stage stage = Stage::Vertex;
    AddressSpace want = AddressSpace::Output;
    const char* name = "";
    switch (g.interface().builtin) {
    case BuiltinVar::None:
        return;
    case BuiltinVar::Position:
        name = "position";
        break;
    case BuiltinVar::PointSize:
        name = "point_size";
        break;
    case BuiltinVar::FragCoord:
        name = "frag_coord", stage = Stage::Fragment, want = AddressSpace::Input;
        break;
    case BuiltinVar::FrontFacing:
        name = "front_facing", stage = Stage::Fragment, want = AddressSpace::Input;
        break;
    case BuiltinVar::FragDepth:
        name = "frag_depth", stage = Stage::Fragment;
        break;
    case BuiltinVar::ClipDistance:
        name = "clip_distance";
        break;
    case BuiltinVar::PrimitiveId:
        // geometry input (gl_PrimitiveIDIn) or output (gl_PrimitiveID)
        if (m_.stage() != Stage::Geometry)
            error(g, "builtin primitive_id must be a geometry input or output variable");
        return;
    case BuiltinVar::Layer:
        name = "layer", stage = Stage::Geometry;
        break;
    case BuiltinVar::ViewportIndex:
        name = "viewport_index", stage = Stage::Geometry;
        break;
    case BuiltinVar::InvocationId:
        name = "invocation_id", stage = Stage::TessControl, want = AddressSpace::Input;
        break;
    case BuiltinVar::TessCoord:
        name = "tess_coord", stage = Stage::TessEval, want = AddressSpace::Input;
        break;
    case BuiltinVar::TessLevelOuter:
    case BuiltinVar::TessLevelInner:
        // control output, evaluation input
        if (!isTessellationStage(m_.stage()) ||
            (space == AddressSpace::Output) != (m_.stage() == Stage::TessControl))
            error(g, "builtin tess_level must be a tessellation control output or evaluation "
                     "input variable");
        return;
    }
    // Tessellation programs read position / point size per control point and write them.
    if (isTessellationStage(m_.stage()) && (g.interface().builtin == BuiltinVar::Position ||
                                            g.interface().builtin == BuiltinVar::PointSize))
        return;
    // Geometry programs read position / point size per vertex and write them.
    if (m_.stage() == Stage::Geometry && (g.interface().builtin == BuiltinVar::Position ||
                                          g.interface().builtin == BuiltinVar::PointSize))
        return;
    // Clip distances are written by the last stage before rasterisation, whichever it is.
    if (g.interface().builtin == BuiltinVar::ClipDistance && space == AddressSpace::Output &&
        (m_.stage() == Stage::Geometry || m_.stage() == Stage::TessEval))
        return;
    if (space != want || m_.stage() != stage)
        error(g, std::string("builtin ") + name + " must be a " +
                     (stage == Stage::Vertex        ? "vertex"
                      : stage == Stage::Geometry    ? "geometry"
                      : stage == Stage::TessControl ? "tessellation control"
                      : stage == Stage::TessEval    ? "tessellation evaluation"
                                                    : "fragment") +
                     " " + addressSpaceName(want) + " variable");
}

void Verifier::checkEntryPoint() {
    const Function* e = m_.entryPoint();
    if (!e) {
        errors_.push_back("module: no entry point");
        return;
    }
    if (!functions_.count(e))
        errors_.push_back("module: entry point '" + e->name() +
                          "' is not in the module's function list");
    if (!e->returnType() || !e->returnType()->isVoid())
        functionError(*e, "entry point must return void, not " + typeName(e->returnType()));
    if (!e->params().empty()) functionError(*e, "entry point must have no parameters");
}

void Verifier::checkRecursion() {
    // Depth-first search over the call graph; a call to a function on the stack is a
    // cycle. Functions in module order, callees in call order: deterministic.
    std::unordered_map<const Function*, int> state; // 1 on stack, 2 done
    std::vector<const Function*> stack;
    auto visit = [&](auto& self, const Function* f) -> void {
        state[f] = 1;
        stack.push_back(f);
        for (const Function* callee : calls_[f]) {
            if (state[callee] == 1) {
                std::string cycle;
                bool on = false;
                for (const Function* s : stack) {
                    on = on || s == callee;
                    if (on) cycle += s->name() + " -> ";
                }
                errors_.push_back("module: recursive call cycle " + cycle + callee->name());
            } else if (state[callee] == 0) {
                self(self, callee);
            }
        }
        stack.pop_back();
        state[f] = 2;
    };
    for (const Function* f : m_.functions())
        if (f && state[f] == 0) visit(visit, f);
}

void Verifier::checkFunction(const Function& f) {
    fn_ = &f;
    order_.clear();
    visible_.clear();
    scopes_.clear();
    walkedBlocks_.clear();
    walkedInsts_.clear();

    for (size_t k = 0; k < f.params().size(); ++k) {
        const Param* p = f.params()[k];
        std::string which = "parameter " + std::to_string(k);
        if (!p) {
            functionError(f, which + " is null");
            continue;
        }
        if (p->function() != &f) functionError(f, which + " belongs to another function");
        if (p->index() != static_cast<int>(k))
            functionError(f, which + " has index " + std::to_string(p->index()));
        if (!p->type()) {
            functionError(f, which + " has no type");
            continue;
        }
        bool byPointer = f.paramDirection(k) != ParamDirection::In;
        if (byPointer && !p->type()->isPointer())
            functionError(f, which + " is out/inout but its type " + typeName(p->type()) +
                                 " is not a pointer");
        if (!byPointer && p->type()->isPointer())
            functionError(f, which + " is an in parameter of pointer type " + typeName(p->type()));
        visible_.insert(p);
    }
    if (!f.returnType()) functionError(f, "function has no return type");

    const Block* body = f.body();
    if (!body) {
        functionError(f, "function has no body");
        fn_ = nullptr;
        return;
    }
    {
        PointerSet<Block> seen;
        number(body, seen);
    }
    // The walk inserts every instruction into both sets: room for them up front saves the
    // rehashes (they were a tenth of verifying a small shader).
    visible_.reserve(visible_.size() + order_.size());
    walkedInsts_.reserve(walkedInsts_.size() + order_.size());
    if (body->parentInstruction()) functionError(f, "body block has a parent instruction");
    walkBlock(body, nullptr, LoopPart::None, true);

    PointerSet<Block> exitSeen;
    if (f.returnType() && !f.returnType()->isVoid() && !alwaysExits(body, exitSeen))
        functionError(f, "non-void function can reach the end of its body without a return");
    fn_ = nullptr;
}

void Verifier::number(const Block* b, PointerSet<Block>& seen) {
    if (!b || !seen.insert(b)) return;
    for (const Instruction* i : b->instructions()) {
        if (!i) continue;
        order_.emplace(i, order_.size());
        for (const Block* nested : i->blocks()) number(nested, seen);
    }
}

bool Verifier::hasOwnBreak(const Block* b, PointerSet<Block>& seen) {
    if (!b || !seen.insert(b)) return false;
    for (const Instruction* i : b->instructions()) {
        if (!i) continue;
        if (i->op() == Op::Break) return true;
        if (i->op() == Op::If)
            for (const Block* nested : i->blocks())
                if (hasOwnBreak(nested, seen)) return true;
    }
    return false;
}

// `seen` guards against blocks nested in themselves (reported by the walk).
bool Verifier::alwaysExits(const Block* b, PointerSet<Block>& seen) {
    if (!b || b->instructions().empty() || !seen.insert(b)) return false;
    const Instruction* last = b->instructions().back();
    if (!last) return false;
    switch (last->op()) {
    case Op::Return:
    case Op::Discard:
        return true;
    case Op::If:
        return last->blocks().size() == 2 && alwaysExits(last->blocks()[0], seen) &&
               alwaysExits(last->blocks()[1], seen);
    case Op::Loop: {
        if (last->blocks().size() != 4) return false;
        const Value* c = last->loopCondition();
        bool forever = !c;
        if (isConstant(c) && isBoolScalar(c->type())) {
            const auto& comps = static_cast<const Constant*>(c)->components();
            forever = !comps.empty() && comps[0] != 0;
        }
        PointerSet<Block> searched;
        return forever && !hasOwnBreak(last->blocks()[2], searched) &&
               !hasOwnBreak(last->blocks()[3], searched);
    }
    default:
        return false;
    }
}

void Verifier::popScope() {
    for (const Value* v : scopes_.back()) visible_.erase(v);
    scopes_.pop_back();
}

// Walks `b`, owned by `owner` (null: the body). With ownScope, the block's values
// stop being visible after it; without, the caller pops them (Loop init/cond).
void Verifier::walkBlock(const Block* b, const Instruction* owner, LoopPart part, bool ownScope) {
    if (!b) {
        if (owner) error(*owner, "null block");
        return;
    }
    if (!walkedBlocks_.insert(b)) {
        if (owner) error(*owner, "block is reachable more than once");
        return;
    }
    if (owner && b->parentInstruction() != owner)
        error(*owner, "block's parent instruction is not the instruction owning it");
    if (b->function() != fn_) {
        if (owner)
            error(*owner, "block belongs to another function");
        else
            functionError(*fn_, "body block belongs to another function");
    }
    if (ownScope) pushScope();
    const auto& insts = b->instructions();
    for (size_t k = 0; k < insts.size(); ++k) {
        const Instruction* i = insts[k];
        if (!i) {
            functionError(*fn_, "null instruction in a block");
            continue;
        }
        if (!walkedInsts_.insert(i)) {
            error(*i, "instruction appears more than once");
            continue;
        }
        if (i->parent() != b) error(*i, "instruction's parent is not the block containing it");
        if (isTerminator(i->op()) && k + 1 != insts.size())
            error(*i, "terminator is not at the end of its block");
        checkInstruction(*i, part);
        visible_.insert(i);
        scopes_.back().push_back(i);
    }
    if (ownScope) popScope();
}

// Reports unusable or invisible operands; false if a type check must not look at them
// (null operand or type).
bool Verifier::checkOperands(const Instruction& i) {
    bool usable = true;
    for (size_t k = 0; k < i.operands().size(); ++k) {
        const Value* v = i.operands()[k];
        // Built only for a message: this loop runs for every operand of every instruction.
        auto which = [k] { return "operand " + std::to_string(k); };
        if (!v) {
            error(i, which() + " is null");
            usable = false;
            continue;
        }
        if (!v->type()) {
            error(i, which() + " has no type");
            usable = false;
        }
        if (!checkVisible(i, v, k)) usable = false;
    }
    return usable;
}

// False if the operand has no value at all (an instruction without a result); an
// operand that is merely out of scope still has a type to check.
bool Verifier::checkVisible(const Instruction& user, const Value* v, size_t operandIndex) {
    auto which = [operandIndex] { return "operand " + std::to_string(operandIndex); };
    switch (v->valueKind()) {
    case Value::Kind::Constant:
    case Value::Kind::Undef:
        return true;
    case Value::Kind::Param:
        if (static_cast<const Param*>(v)->function() != fn_ || !visible_.count(v))
            error(user, which() + " is a parameter of another function");
        return true;
    case Value::Kind::Instruction:
        break;
    }
    const auto* def = static_cast<const Instruction*>(v);
    if (!def->hasResult()) {
        error(user, which() + " is an instruction without a result");
        return false;
    }
    if (visible_.count(def) || globals_.count(def)) return true;
    if (def->op() == Op::Var && !def->parent()) {
        error(user, which() + " refers to a global that is not in the module");
        return true;
    }
    const size_t *d = order_.find(def), *u = order_.find(&user);
    if (!d || !u)
        error(user, which() + " is not defined in this function");
    else if (*d >= *u)
        error(user, which() + " is used before its definition");
    else
        error(user, which() + " is defined in a block that does not enclose this use");
    return true;
}

void Verifier::checkInstruction(const Instruction& i, LoopPart part) {
    bool usable = checkOperands(i);
    if (!i.type()) {
        error(i, "instruction has no type");
        usable = false;
    }
    if (i.op() == Op::If || i.op() == Op::Loop) {
        checkControl(i, part, usable);
        return;
    }
    if (!i.blocks().empty()) error(i, std::string(opName(i.op())) + " must not own blocks");
    if (isTerminator(i.op())) {
        checkTerminator(i, part, usable);
        return;
    }
    if (!usable) return;
    switch (i.op()) {
    case Op::Var:
        checkLocalVar(i);
        break;
    case Op::Load:
        checkLoad(i);
        break;
    case Op::Store:
        checkStore(i);
        break;
    case Op::StoreSwizzle:
        checkStoreSwizzle(i);
        break;
    case Op::Access:
        checkAccess(i);
        break;
    case Op::Swizzle:
        checkSwizzle(i);
        break;
    case Op::Construct:
        checkConstruct(i);
        break;
    case Op::Convert:
        checkConvert(i);
        break;
    case Op::Splat:
        checkSplat(i);
        break;
    case Op::Unary:
        checkUnary(i);
        break;
    case Op::Binary:
        checkBinary(i);
        break;
    case Op::Select:
        checkSelect(i);
        break;
    case Op::Call:
        checkCall(i);
        break;
    case Op::Builtin:
        checkBuiltin(i);
        break;
    default:
        break; // control flow: above
    }
}

} // namespace verifier_detail

std::vector<std::string> verifyModule(const Module& m) {
    return verifier_detail::Verifier(m).run();
}

} // namespace cgc::ir
