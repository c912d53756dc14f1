// Function emission: structured IR control flow to SPIR-V blocks.
//
// Design: a function is emitted into two buffers, `vars` (every OpVariable of Function
// storage: the IR's Var instructions, collected up front, plus temporaries made while
// emitting) and `body`; they are joined after the first OpLabel, as SPIR-V requires.
// Control flow follows the IR regions one to one:
//   If   -> OpSelectionMerge %merge; OpBranchConditional %c %then %else
//   Loop -> init inline; %header: OpLoopMerge %merge %continue; OpBranch %cond
//           %cond: <cond block>; OpBranchConditional %c %body %merge (or OpBranch %body)
//           %body: ...; OpBranch %continue   %continue: <continuing>; OpBranch %header
//   Break/Continue -> OpBranch to the innermost loop's merge / continue target,
//   Return -> OpReturn(Value), Discard -> OpKill.
//   Select of a struct/array before SPIR-V 1.4 (no composite OpSelect) -> the If shape,
//   storing either (already evaluated) side into a Function temporary loaded at the merge.
// After a terminator the rest of the IR block is dead and dropped; a merge block that
// nothing reaches still gets code and a terminator, so every block is well formed. A
// function whose end is reachable returns (an OpUndef for non-void functions).
// Pointers: Function Vars and Params are memory object declarations and are passed to
// calls directly; any other out/inout argument goes through a temporary (copy in for
// inout, copy back after the call). Uniforms are members of the one block variable:
// each use is an OpAccessChain(block, member, indices...).
#include "spirv_internal.h"

namespace cgc::spirv {

using namespace cgc::ir;

uint32_t FunctionEmitter::op(spv::Op o, uint32_t type, std::vector<uint32_t> operands) {
    uint32_t r = w.id();
    operands.insert(operands.begin(), {type, r});
    emitOp(body, o, operands);
    return r;
}

void FunctionEmitter::opVoid(spv::Op o, std::vector<uint32_t> operands) {
    emitOp(body, o, operands);
}

uint32_t FunctionEmitter::ext(GLSLstd450 inst, uint32_t type, std::vector<uint32_t> operands) {
    operands.insert(operands.begin(), {w.glslExt, uint32_t(inst)});
    return op(spv::OpExtInst, type, operands);
}

uint32_t FunctionEmitter::tempVar(uint32_t pointee) {
    uint32_t r = w.id();
    emitOp(vars, spv::OpVariable,
           {w.pointerType(spv::StorageClassFunction, pointee), r, spv::StorageClassFunction});
    return r;
}

uint32_t FunctionEmitter::label() {
    return w.id();
}

void FunctionEmitter::startBlock(uint32_t l) {
    emitOp(body, spv::OpLabel, {l});
    terminated = false;
}

void FunctionEmitter::kill() {
    opVoid(spv::OpKill, {});
    terminated = true;
}

uint32_t FunctionEmitter::value(const Value* v) {
    switch (v->valueKind()) {
    case Value::Kind::Constant:
        return w.constant(static_cast<const Constant*>(v));
    case Value::Kind::Undef:
        return w.undef(v->type());
    default:
        break;
    }
    auto it = ids_.find(v);
    if (it != ids_.end()) return it->second;
    auto g = w.globalIds.find(v);
    if (g != w.globalIds.end()) return g->second;
    return w.undef(v->type()); // not reached for verified modules
}

uint32_t FunctionEmitter::pointer(const Value* v) {
    if (v->valueKind() == Value::Kind::Instruction) {
        auto* inst = static_cast<const Instruction*>(v);
        auto u = w.uniformMember.find(inst);
        if (u != w.uniformMember.end()) {
            // Sequenced: the member index is declared before the pointer type, whatever the
            // compiler's argument evaluation order (so GCC and clang builds emit one module).
            uint32_t member = w.constInt(int32_t(u->second));
            uint32_t type = w.pointerType(spv::StorageClassUniform, w.uniformStorageType(inst));
            return op(spv::OpAccessChain, type, {w.uniformBlock, member});
        }
    }
    return value(v);
}

uint32_t FunctionEmitter::extract(uint32_t type, uint32_t composite, uint32_t index) {
    return op(spv::OpCompositeExtract, type, {composite, index});
}

uint32_t FunctionEmitter::splat(const Type* t, uint32_t scalar) {
    if (t->isScalar()) return scalar;
    return op(spv::OpCompositeConstruct, w.type(t),
              std::vector<uint32_t>(size_t(t->vectorSize()), scalar));
}

uint32_t FunctionEmitter::componentwise(spv::Op o, const Type* t, const std::vector<uint32_t>& ops,
                                        const std::vector<const Type*>& opTypes) {
    if (!t->isMatrix()) return op(o, w.type(t), ops);
    uint32_t colType = w.vectorType(w.floatType(), t->cols());
    std::vector<uint32_t> cols;
    for (int r = 0; r < t->rows(); ++r) {
        std::vector<uint32_t> colOps;
        for (size_t i = 0; i < ops.size(); ++i) {
            const Type* ot = opTypes[i];
            colOps.push_back(ot->isMatrix() ? extract(w.vectorType(w.floatType(), ot->cols()),
                                                      ops[i], uint32_t(r))
                                            : ops[i]);
        }
        cols.push_back(op(o, colType, colOps));
    }
    return op(spv::OpCompositeConstruct, w.type(t), cols);
}

void FunctionEmitter::collectVars(const Block* b) {
    for (const Instruction* i : b->instructions()) {
        if (i->op() == Op::Var) {
            uint32_t r = w.id();
            emitOp(vars, spv::OpVariable, {w.type(i->type()), r, spv::StorageClassFunction});
            w.localName(r, i->name());
            w.relax(r, i->type());
            ids_[i] = r;
        }
        for (const Block* sub : i->blocks()) collectVars(sub);
    }
}

// The last instruction of a loop's continuing block when it is `if (c) break;` (no else).
const Instruction* FunctionEmitter::loopExit(const Block* continuing) {
    const auto& insts = continuing->instructions();
    if (insts.empty()) return nullptr;
    const Instruction* last = insts.back();
    if (last->op() != Op::If || last->blocks().size() != 2) return nullptr;
    const auto& thenI = last->block(0)->instructions();
    if (thenI.size() != 1 || thenI[0]->op() != Op::Break) return nullptr;
    if (!last->block(1)->instructions().empty()) return nullptr;
    return last;
}

void FunctionEmitter::emitBlock(const Block* b) {
    for (const Instruction* i : b->instructions()) {
        if (terminated) return;
        emitInstruction(*i);
    }
}

namespace {
bool isConstantIndex(const Value* v) {
    return v->valueKind() == Value::Kind::Constant;
}
uint32_t constIndex(const Value* v) {
    return static_cast<const Constant*>(v)->bitsAt(0);
}
} // namespace

uint32_t FunctionEmitter::emitAccess(const Instruction& inst) {
    const Value* base = inst.operand(0);
    std::vector<const Value*> idx(inst.operands().begin() + 1, inst.operands().end());
    if (isSamplerArray(base->type()) && base->valueKind() == Value::Kind::Instruction) {
        // An element of a loaded array of samplers (the load itself was not emitted):
        // an access chain into the UniformConstant variable and a load of the element.
        std::vector<uint32_t> ops{pointer(static_cast<const Instruction*>(base)->operand(0))};
        for (const Value* i : idx) ops.push_back(value(i));
        uint32_t elem = w.type(inst.type());
        uint32_t p =
            op(spv::OpAccessChain, w.pointerType(spv::StorageClassUniformConstant, elem), ops);
        return op(spv::OpLoad, elem, {p});
    }
    if (base->type()->isPointer()) {
        // Into a uniform struct with sampler members (SPIR-V member indices skip them; a
        // sampler member is its own variable, ModuleWriter::memberSamplers).
        const Instruction* root = nullptr;
        std::vector<int> path;
        if (auto rt = roots_.find(base); rt != roots_.end()) {
            root = rt->second.first;
            path = rt->second.second;
        } else if (base->valueKind() == Value::Kind::Instruction &&
                   ModuleWriter::hasSamplerMember(base->type()->element())) {
            root = static_cast<const Instruction*>(base);
        }
        std::vector<uint32_t> mapped;
        const Type* cur = base->type()->element();
        for (size_t k = 0; k < idx.size(); ++k) {
            if (cur->isStruct()) {
                int mi = int(constIndex(idx[k]));
                const Type* mt = cur->members().at(size_t(mi)).type;
                path.push_back(mi);
                if (root && isSamplerLike(mt)) {
                    uint32_t var = w.memberSamplers.at({root, path});
                    if (k + 1 == idx.size()) return var;
                    std::vector<uint32_t> ops{var};
                    for (size_t j = k + 1; j < idx.size(); ++j) ops.push_back(value(idx[j]));
                    return op(spv::OpAccessChain, w.type(inst.type()), ops);
                }
                mapped.push_back(w.constInt(w.memberIndex(cur, mi)));
                cur = mt;
            } else {
                path.push_back(-1);
                mapped.push_back(value(idx[k]));
                cur = cur->isArray() ? cur->element() : cur;
            }
        }
        if (root && ModuleWriter::hasSamplerMember(cur)) roots_[&inst] = {root, path};
        std::vector<uint32_t> ops;
        bool flattened = false;
        if (base->valueKind() == Value::Kind::Instruction) {
            auto u = w.uniformMember.find(static_cast<const Instruction*>(base));
            if (u != w.uniformMember.end()) {
                ops = {w.uniformBlock, w.constInt(int32_t(u->second))};
                flattened = true;
            }
        }
        if (!flattened) ops = {pointer(base)};
        ops.insert(ops.end(), mapped.begin(), mapped.end());
        return op(spv::OpAccessChain, w.type(inst.type()), ops);
    }
    bool allConst = true;
    for (const Value* i : idx) allConst = allConst && isConstantIndex(i);
    uint32_t b = value(base);
    if (allConst) {
        std::vector<uint32_t> ops{b};
        for (const Value* i : idx) ops.push_back(constIndex(i));
        return op(spv::OpCompositeExtract, w.type(inst.type()), ops);
    }
    if (base->type()->isVector() && idx.size() == 1)
        return op(spv::OpVectorExtractDynamic, w.type(inst.type()), {b, value(idx[0])});
    uint32_t tmp = tempVar(w.type(base->type()));
    opVoid(spv::OpStore, {tmp, b});
    std::vector<uint32_t> ops{tmp};
    for (const Value* i : idx) ops.push_back(value(i));
    uint32_t p =
        op(spv::OpAccessChain, w.pointerType(spv::StorageClassFunction, w.type(inst.type())), ops);
    return op(spv::OpLoad, w.type(inst.type()), {p});
}

uint32_t FunctionEmitter::emitConvert(const Instruction& inst) {
    const Type* from = inst.operand(0)->type();
    const Type* to = inst.type();
    uint32_t v = value(inst.operand(0));
    ScalarKind fk = from->scalarKind(), tk = to->scalarKind();
    bool ff = isFloatKind(fk), tf = isFloatKind(tk);
    uint32_t t = w.type(to);
    if (ff && tf) return v;
    if (tk == ScalarKind::Bool) {
        if (fk == ScalarKind::Bool) return v;
        return op(ff ? spv::OpFUnordNotEqual : spv::OpINotEqual, t, {v, w.splatConst(from, 0)});
    }
    if (fk == ScalarKind::Bool)
        return op(spv::OpSelect, t, {v, w.splatConst(to, 1), w.splatConst(to, 0)});
    if (ff) return op(tk == ScalarKind::Int ? spv::OpConvertFToS : spv::OpConvertFToU, t, {v});
    if (tf) return op(fk == ScalarKind::Int ? spv::OpConvertSToF : spv::OpConvertUToF, t, {v});
    if (fk == tk) return v;
    return op(spv::OpBitcast, t, {v});
}

uint32_t FunctionEmitter::emitBinary(const Instruction& inst) {
    const Type* ot = inst.operand(0)->type();
    ScalarKind k = ot->scalarKind();
    bool fl = isFloatKind(k), u = k == ScalarKind::UInt, bo = k == ScalarKind::Bool;
    spv::Op o = spv::OpNop;
    switch (inst.binaryOp()) {
    case BinaryOp::Add:
        o = fl ? spv::OpFAdd : spv::OpIAdd;
        break;
    case BinaryOp::Sub:
        o = fl ? spv::OpFSub : spv::OpISub;
        break;
    case BinaryOp::Mul:
        o = fl ? spv::OpFMul : spv::OpIMul;
        break;
    case BinaryOp::Div:
        o = fl ? spv::OpFDiv : u ? spv::OpUDiv : spv::OpSDiv;
        break;
    case BinaryOp::Mod:
        o = fl ? spv::OpFRem : u ? spv::OpUMod : spv::OpSRem;
        break;
    case BinaryOp::Less:
        o = fl ? spv::OpFOrdLessThan : u ? spv::OpULessThan : spv::OpSLessThan;
        break;
    case BinaryOp::LessEqual:
        o = fl ? spv::OpFOrdLessThanEqual : u ? spv::OpULessThanEqual : spv::OpSLessThanEqual;
        break;
    case BinaryOp::Greater:
        o = fl ? spv::OpFOrdGreaterThan : u ? spv::OpUGreaterThan : spv::OpSGreaterThan;
        break;
    case BinaryOp::GreaterEqual:
        o = fl  ? spv::OpFOrdGreaterThanEqual
            : u ? spv::OpUGreaterThanEqual
                : spv::OpSGreaterThanEqual;
        break;
    case BinaryOp::Equal:
        o = fl ? spv::OpFOrdEqual : bo ? spv::OpLogicalEqual : spv::OpIEqual;
        break;
    case BinaryOp::NotEqual:
        o = fl ? spv::OpFUnordNotEqual : bo ? spv::OpLogicalNotEqual : spv::OpINotEqual;
        break;
    case BinaryOp::LogicalAnd:
        o = spv::OpLogicalAnd;
        break;
    case BinaryOp::LogicalOr:
        o = spv::OpLogicalOr;
        break;
    case BinaryOp::BitAnd:
        o = spv::OpBitwiseAnd;
        break;
    case BinaryOp::BitOr:
        o = spv::OpBitwiseOr;
        break;
    case BinaryOp::BitXor:
        o = spv::OpBitwiseXor;
        break;
    case BinaryOp::Shl:
        o = spv::OpShiftLeftLogical;
        break;
    case BinaryOp::Shr:
        o = u ? spv::OpShiftRightLogical : spv::OpShiftRightArithmetic;
        break;
    }
    return componentwise(o, inst.type(), {value(inst.operand(0)), value(inst.operand(1))},
                         {ot, inst.operand(1)->type()});
}

uint32_t FunctionEmitter::emitCall(const Instruction& inst) {
    const Function* callee = inst.callee();
    std::vector<uint32_t> args{w.functionIds.at(callee)};
    struct CopyBack {
        uint32_t dst, tmp, type;
    };
    std::vector<CopyBack> copies;
    for (size_t i = 0; i < inst.operands().size(); ++i) {
        const Value* a = inst.operand(i);
        if (callee->paramDirection(i) == ParamDirection::In) {
            args.push_back(value(a));
            continue;
        }
        bool direct = a->valueKind() == Value::Kind::Param ||
                      (a->valueKind() == Value::Kind::Instruction &&
                       static_cast<const Instruction*>(a)->op() == Op::Var &&
                       a->type()->addressSpace() == AddressSpace::Function && ids_.count(a));
        uint32_t p = pointer(a);
        if (direct) {
            args.push_back(p);
            continue;
        }
        uint32_t pt = w.type(a->type()->element());
        uint32_t tmp = tempVar(pt);
        if (callee->paramDirection(i) == ParamDirection::InOut)
            opVoid(spv::OpStore, {tmp, op(spv::OpLoad, pt, {p})});
        args.push_back(tmp);
        copies.push_back({p, tmp, pt});
    }
    uint32_t r = op(spv::OpFunctionCall, w.type(callee->returnType()), args);
    for (const CopyBack& c : copies)
        opVoid(spv::OpStore, {c.dst, op(spv::OpLoad, c.type, {c.tmp})});
    return r;
}

void FunctionEmitter::emitInstruction(const Instruction& inst) {
    const Type* t = inst.type();
    uint32_t r = 0;
    const uint32_t firstNew = w.nextId; // ids made for this instruction are >= firstNew
    switch (inst.op()) {
    case Op::Var:
        if (!inst.operands().empty())
            opVoid(spv::OpStore, {ids_.at(&inst), value(inst.operand(0))});
        return;
    case Op::Load: {
        const Value* p = inst.operand(0);
        if (p == w.frontFacing) {
            uint32_t b = op(spv::OpLoad, w.boolType(), {w.globalIds.at(p)});
            r = t->isBoolean()
                    ? b
                    : op(spv::OpSelect, w.type(t), {b, w.splatConst(t, 1), w.splatConst(t, -1)});
        } else if (isSamplerArray(t)) {
            return; // only indexed (canGenerate): emitAccess reads the element it names
        } else if (p->valueKind() == Value::Kind::Instruction &&
                   w.boolUniforms.count(static_cast<const Instruction*>(p))) {
            const auto* g = static_cast<const Instruction*>(p);
            uint32_t stored = w.uniformStorageType(g);
            uint32_t bits = op(spv::OpLoad, stored, {pointer(p)});
            uint32_t zero = w.constUInt(0);
            if (t->isVector())
                zero =
                    w.constComposite(stored, std::vector<uint32_t>(size_t(t->vectorSize()), zero));
            r = op(spv::OpINotEqual, w.type(t), {bits, zero});
        } else {
            r = op(spv::OpLoad, w.type(t), {pointer(p)});
        }
        break;
    }
    case Op::Store:
        opVoid(spv::OpStore, {pointer(inst.operand(0)), value(inst.operand(1))});
        return;
    case Op::StoreSwizzle: {
        uint32_t p = pointer(inst.operand(0));
        const Type* vt = inst.operand(0)->type()->element();
        uint32_t vty = w.type(vt);
        uint32_t old = op(spv::OpLoad, vty, {p});
        uint32_t val = value(inst.operand(1));
        const auto& lanes = inst.components();
        uint32_t now;
        if (vt->isScalar()) {
            now = val;
        } else if (!inst.operand(1)->type()->isVector()) {
            now = op(spv::OpCompositeInsert, vty, {val, old, uint32_t(lanes.at(0))});
        } else {
            int n = vt->vectorSize();
            std::vector<uint32_t> ops{old, val};
            for (int i = 0; i < n; ++i) {
                uint32_t c = uint32_t(i);
                for (size_t k = 0; k < lanes.size(); ++k)
                    if (lanes[k] == i) c = uint32_t(n + int(k));
                ops.push_back(c);
            }
            now = op(spv::OpVectorShuffle, vty, ops);
        }
        opVoid(spv::OpStore, {p, now});
        return;
    }
    case Op::Access:
        r = emitAccess(inst);
        break;
    case Op::Swizzle: {
        const Value* s = inst.operand(0);
        uint32_t v = value(s);
        const auto& lanes = inst.components();
        if (!s->type()->isVector()) {
            r = lanes.size() == 1 ? v : splat(t, v);
        } else if (lanes.size() == 1) {
            r = extract(w.type(t), v, uint32_t(lanes[0]));
        } else {
            std::vector<uint32_t> ops{v, v};
            for (int l : lanes) ops.push_back(uint32_t(l));
            r = op(spv::OpVectorShuffle, w.type(t), ops);
        }
        break;
    }
    case Op::Construct: {
        std::vector<uint32_t> parts;
        for (const Value* p : inst.operands()) parts.push_back(value(p));
        if (parts.size() == 1 && inst.operand(0)->type() == t) {
            r = parts[0];
        } else if (t->isMatrix()) {
            bool rows = int(parts.size()) == t->rows();
            for (const Value* p : inst.operands())
                rows = rows && p->type()->isVector() && p->type()->vectorSize() == t->cols();
            if (!rows) {
                std::vector<uint32_t> scalars;
                for (const Value* p : inst.operands()) {
                    uint32_t v = value(p);
                    const Type* pt = p->type();
                    if (pt->isScalar())
                        scalars.push_back(v);
                    else if (pt->isVector())
                        for (int i = 0; i < pt->vectorSize(); ++i)
                            scalars.push_back(extract(w.floatType(), v, uint32_t(i)));
                    else
                        for (int i = 0; i < pt->rows(); ++i)
                            for (int j = 0; j < pt->cols(); ++j)
                                scalars.push_back(op(spv::OpCompositeExtract, w.floatType(),
                                                     {v, uint32_t(i), uint32_t(j)}));
                }
                parts.clear();
                uint32_t colType = w.vectorType(w.floatType(), t->cols());
                for (int i = 0; i < t->rows(); ++i) {
                    std::vector<uint32_t> c(scalars.begin() + i * t->cols(),
                                            scalars.begin() + (i + 1) * t->cols());
                    parts.push_back(op(spv::OpCompositeConstruct, colType, c));
                }
            }
            r = op(spv::OpCompositeConstruct, w.type(t), parts);
        } else {
            r = op(spv::OpCompositeConstruct, w.type(t), parts);
        }
        break;
    }
    case Op::Convert:
        r = emitConvert(inst);
        break;
    case Op::Splat: {
        uint32_t s = value(inst.operand(0));
        if (t->isMatrix()) {
            uint32_t col = op(spv::OpCompositeConstruct, w.vectorType(w.floatType(), t->cols()),
                              std::vector<uint32_t>(size_t(t->cols()), s));
            r = op(spv::OpCompositeConstruct, w.type(t),
                   std::vector<uint32_t>(size_t(t->rows()), col));
        } else {
            r = splat(t, s);
        }
        break;
    }
    case Op::Unary: {
        const Type* ot = inst.operand(0)->type();
        spv::Op o = spv::OpNot;
        if (inst.unaryOp() == UnaryOp::Negate)
            o = isFloatKind(ot->scalarKind()) ? spv::OpFNegate : spv::OpSNegate;
        else if (inst.unaryOp() == UnaryOp::LogicalNot)
            o = spv::OpLogicalNot;
        r = componentwise(o, t, {value(inst.operand(0))}, {ot});
        break;
    }
    case Op::Binary:
        r = emitBinary(inst);
        break;
    case Op::Select: {
        const Type* ct = inst.operand(0)->type();
        uint32_t c = value(inst.operand(0));
        uint32_t a = value(inst.operand(1)), b = value(inst.operand(2));
        if (!t->isNumeric() && w.version < 0x00010400) {
            // OpSelect on structs/arrays needs SPIR-V 1.4: both sides are already
            // evaluated (Cg's ?: evaluates both), so a selection stores one into a
            // temporary that is read after the merge.
            uint32_t tmp = tempVar(w.type(t));
            uint32_t thenL = label(), elseL = label(), merge = label();
            opVoid(spv::OpSelectionMerge, {merge, 0});
            opVoid(spv::OpBranchConditional, {c, thenL, elseL});
            startBlock(thenL);
            opVoid(spv::OpStore, {tmp, a});
            opVoid(spv::OpBranch, {merge});
            startBlock(elseL);
            opVoid(spv::OpStore, {tmp, b});
            opVoid(spv::OpBranch, {merge});
            startBlock(merge);
            r = op(spv::OpLoad, w.type(t), {tmp});
        } else if (t->isMatrix()) {
            uint32_t cc = splat(w.module.types().vector(ScalarKind::Bool, t->cols()), c);
            uint32_t colType = w.vectorType(w.floatType(), t->cols());
            std::vector<uint32_t> cols;
            for (int i = 0; i < t->rows(); ++i)
                cols.push_back(
                    op(spv::OpSelect, colType,
                       {cc, extract(colType, a, uint32_t(i)), extract(colType, b, uint32_t(i))}));
            r = op(spv::OpCompositeConstruct, w.type(t), cols);
        } else {
            if (t->isVector() && ct->isScalar()) c = splat(w.module.types().boolLike(t), c);
            r = op(spv::OpSelect, w.type(t), {c, a, b});
        }
        break;
    }
    case Op::Call:
        r = emitCall(inst);
        break;
    case Op::Builtin:
        r = emitBuiltin(*this, inst);
        break;
    case Op::If: {
        uint32_t c = value(inst.operand(0));
        uint32_t thenL = label(), elseL = label(), merge = label();
        opVoid(spv::OpSelectionMerge, {merge, 0});
        opVoid(spv::OpBranchConditional, {c, thenL, elseL});
        startBlock(thenL);
        emitBlock(inst.block(0));
        if (!terminated) opVoid(spv::OpBranch, {merge});
        startBlock(elseL);
        emitBlock(inst.block(1));
        if (!terminated) opVoid(spv::OpBranch, {merge});
        startBlock(merge);
        return;
    }
    case Op::Loop: {
        emitBlock(inst.block(0));
        if (terminated) return;
        uint32_t header = label(), condL = label(), bodyL = label(), contL = label(),
                 merge = label();
        opVoid(spv::OpBranch, {header});
        startBlock(header);
        opVoid(spv::OpLoopMerge, {merge, contL, 0});
        opVoid(spv::OpBranch, {condL});
        startBlock(condL);
        loops_.push_back({merge, contL});
        emitBlock(inst.block(1));
        if (!terminated) {
            if (inst.loopCondition())
                opVoid(spv::OpBranchConditional, {value(inst.loopCondition()), bodyL, merge});
            else
                opVoid(spv::OpBranch, {bodyL});
        }
        startBlock(bodyL);
        emitBlock(inst.block(2));
        if (!terminated) opVoid(spv::OpBranch, {contL});
        startBlock(contL);
        // A do-while's `if (!cond) break;` ends the continuing block: the back-edge block
        // branches conditionally (a break nested in a selection inside the continue
        // construct is not structured SPIR-V).
        if (const Instruction* exit = loopExit(inst.block(3))) {
            for (const Instruction* i : inst.block(3)->instructions()) {
                if (terminated || i == exit) break;
                emitInstruction(*i);
            }
            if (!terminated)
                opVoid(spv::OpBranchConditional, {value(exit->operand(0)), merge, header});
            terminated = true;
        } else {
            emitBlock(inst.block(3));
            if (!terminated) opVoid(spv::OpBranch, {header});
        }
        loops_.pop_back();
        startBlock(merge);
        return;
    }
    case Op::Break:
        opVoid(spv::OpBranch, {loops_.back().merge});
        terminated = true;
        return;
    case Op::Continue:
        opVoid(spv::OpBranch, {loops_.back().cont});
        terminated = true;
        return;
    case Op::Return:
        if (inst.operands().empty())
            opVoid(spv::OpReturn, {});
        else
            opVoid(spv::OpReturnValue, {value(inst.operand(0))});
        terminated = true;
        return;
    case Op::Discard:
        kill();
        return;
    case Op::EmitVertex:
        opVoid(spv::OpEmitVertex, {});
        return;
    case Op::EndPrimitive:
        opVoid(spv::OpEndPrimitive, {});
        return;
    }
    if (r) {
        ids_[&inst] = r;
        if (!inst.name().empty() && inst.op() != Op::Builtin) w.localName(r, inst.name());
        // Only a fresh value result: not a constant, a reused operand id or a pointer.
        if (r >= firstNew && !t->isPointer()) w.relax(r, t);
    }
}

void FunctionEmitter::emit() {
    uint32_t fid = w.functionIds.at(&f);
    std::vector<uint32_t> paramTypes;
    for (const Param* p : f.params()) paramTypes.push_back(w.type(p->type()));
    uint32_t ret = w.type(f.returnType());
    uint32_t fnType = w.functionType(ret, paramTypes);
    Words head;
    emitOp(head, spv::OpFunction, {ret, fid, 0, fnType});
    w.localName(fid, f.name());
    for (const Param* p : f.params()) {
        uint32_t pid = w.id();
        emitOp(head, spv::OpFunctionParameter, {w.type(p->type()), pid});
        w.localName(pid, p->name());
        w.relax(pid, p->type());
        ids_[p] = pid;
    }
    emitOp(head, spv::OpLabel, {w.id()});
    collectVars(f.body());
    emitBlock(f.body());
    if (!terminated) {
        if (f.returnType()->isVoid())
            opVoid(spv::OpReturn, {});
        else
            opVoid(spv::OpReturnValue, {w.undef(f.returnType())});
    }
    emitOp(body, spv::OpFunctionEnd, {});
    w.functions.insert(w.functions.end(), head.begin(), head.end());
    w.functions.insert(w.functions.end(), vars.begin(), vars.end());
    w.functions.insert(w.functions.end(), body.begin(), body.end());
}

void emitFunction(ModuleWriter& w, const Function& f) {
    FunctionEmitter fe(w, f);
    fe.emit();
}

} // namespace cgc::spirv
