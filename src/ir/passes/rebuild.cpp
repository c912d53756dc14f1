// ModuleRebuilder: copies every function through a value map (see rebuild.h).
#include "rebuild.h"

#include <algorithm>
#include <vector>

namespace cgc::ir::passes {

bool TypeRewriter::changesBlock(const Block* b) {
    for (const Instruction* inst : b->instructions()) {
        if (inst->type() && changes(inst->type())) return true;
        // An instruction's or parameter's type is asked about where it is defined (every
        // instruction, global and parameter of the module is visited): only constants and
        // undefs are asked about here.
        for (const Value* op : inst->operands())
            if (!op->hasDefinition() && changes(op->type())) return true;
        for (const Block* child : inst->blocks())
            if (changesBlock(child)) return true;
    }
    return false;
}

bool TypeRewriter::changesModule() {
    for (const Instruction* g : m_.globals())
        if (changes(g->type())) return true;
    for (const Function* f : m_.functions()) {
        if (changes(f->returnType())) return true;
        for (const Param* p : f->params())
            if (changes(p->type())) return true;
        if (changesBlock(f->body())) return true;
    }
    return false;
}

const Type* TypeRewriter::operator()(const Type* t) {
    if (!t) return t;
    if (t == lastAsked_) return lastAnswer_; // most instructions repeat their neighbour's type
    if (const Type* const* cached = cache_.find(t)) {
        lastAsked_ = t;
        lastAnswer_ = *cached;
        return *cached;
    }
    TypeTable& T = m_.types();
    const Type* r = leaf_(t, *this);
    if (!r) {
        r = t;
        switch (t->kind()) {
        case Type::Kind::Pointer:
            if (const Type* e = (*this)(t->element()); e != t->element())
                r = T.pointer(e, t->addressSpace());
            break;
        case Type::Kind::Array:
            if (const Type* e = (*this)(t->element()); e != t->element())
                r = T.array(e, t->arrayLength());
            break;
        case Type::Kind::Struct: {
            std::vector<StructMember> members = t->members();
            bool changed = false;
            for (StructMember& mem : members) {
                const Type* n = (*this)(mem.type);
                changed = changed || n != mem.type;
                mem.type = n;
            }
            if (changed) {
                Type* s = T.createStruct(t->structName());
                T.setStructMembers(s, std::move(members));
                m_.addStruct(s);
                r = s;
            }
            break;
        }
        default:
            break;
        }
    }
    cache_[t] = r;
    lastAsked_ = t;
    lastAnswer_ = r;
    return r;
}

Value* ModuleRebuilder::lookup(Value* old) const {
    if (!old) return nullptr;
    auto it = values_.find(old);
    if (it != values_.end()) return it->second;
    if (old->valueKind() == Value::Kind::Undef && newType(old->type()) != old->type())
        return m_.undef(newType(old->type()));
    return old;
}

void ModuleRebuilder::run() {
    std::vector<Function*> olds = m_.functions();
    Function* oldEntry = m_.entryPoint();
    // Shells first, so that calls can refer to functions defined later.
    for (Function* f : olds) {
        std::vector<std::pair<const Type*, ParamDirection>> params;
        std::vector<std::string> names;
        std::vector<bool>& dropped = droppedParams_[f];
        for (size_t i = 0; i < f->params().size(); ++i) {
            dropped.push_back(dropParameter && dropParameter(f, i));
            if (dropped.back()) continue;
            params.emplace_back(newType(f->params()[i]->type()), f->paramDirection(i));
            names.push_back(f->params()[i]->name());
        }
        const Type* ret = newType(f->returnType());
        if (signature) signature(f, ret, params, names);
        Function* nf = m_.createFunction(f->name(), ret, params, names);
        if (f->isLibraryHelper()) m_.markLibraryHelper(nf);
        functions_[f] = nf;
        for (size_t i = 0, k = 0; i < f->params().size(); ++i)
            map(f->params()[i], dropped[i] ? static_cast<Value*>(m_.undef(f->params()[i]->type()))
                                           : nf->params()[k++]);
    }
    for (Function* f : olds) {
        oldF_ = f;
        newF_ = functions_[f];
        b_.setInsertBlock(newF_->body());
        if (functionStart) functionStart(f, *this);
        copyBlock(f->body(), newF_->body());
        b_.setInsertBlock(newF_->body());
        if (functionEnd && !newF_->body()->endsWithTerminator()) functionEnd(f, *this);
    }
    oldF_ = newF_ = nullptr;
    for (Function* f : olds) m_.removeFunction(f);
    if (oldEntry) m_.setEntryPoint(functions_[oldEntry]);
}

void ModuleRebuilder::copyBlock(Block* from, Block* to) {
    for (Instruction* inst : from->instructions()) {
        // What follows a jump that a hook left at the end of `to` cannot run (an unrolled
        // loop's copy that always returns or discards, a branch folded into its taken side).
        if (to->endsWithTerminator()) break;
        b_.setInsertBlock(to);
        b_.setLoc(inst->loc());
        if (instruction && instruction(inst, *this)) continue;
        copyInstruction(inst);
    }
}

void ModuleRebuilder::copyBlockHere(Block* from) {
    Block* to = b_.insertBlock();
    copyBlock(from, to);
    b_.setInsertBlock(to);
}

void ModuleRebuilder::copyInstruction(Instruction* old) {
    b_.setLoc(old->loc());
    std::vector<Value*> ops;
    for (Value* v : old->operands()) ops.push_back(lookup(v));
    Value* result = nullptr;
    switch (old->op()) {
    case Op::Var:
        result =
            b_.var(old->name(), newType(old->type()->element()), ops.empty() ? nullptr : ops[0]);
        break;
    case Op::Load:
        result = b_.load(ops.at(0));
        break;
    case Op::Store:
        b_.store(ops.at(0), ops.at(1));
        break;
    case Op::StoreSwizzle:
        b_.storeSwizzle(ops.at(0), old->components(), ops.at(1));
        break;
    case Op::Access: {
        const Type* element = old->type()->isPointer() ? old->type()->element() : old->type();
        std::vector<Value*> indices(ops.begin() + 1, ops.end());
        result = b_.access(ops.at(0), indices, newType(element));
        break;
    }
    case Op::Swizzle:
        result = b_.swizzle(ops.at(0), old->components());
        break;
    case Op::Construct:
        result = b_.construct(newType(old->type()), ops);
        break;
    case Op::Convert:
        result = b_.convert(newType(old->type()), ops.at(0));
        break;
    case Op::Splat:
        result = b_.splat(newType(old->type()), ops.at(0));
        break;
    case Op::Unary:
        result = b_.unary(old->unaryOp(), ops.at(0));
        break;
    case Op::Binary:
        result = b_.binary(old->binaryOp(), newType(old->type()), ops.at(0), ops.at(1));
        break;
    case Op::Select:
        result = b_.select(ops.at(0), ops.at(1), ops.at(2));
        break;
    case Op::Call: {
        auto it = functions_.find(old->callee());
        if (auto d = droppedParams_.find(old->callee()); d != droppedParams_.end()) {
            std::vector<Value*> kept;
            for (size_t i = 0; i < ops.size(); ++i)
                if (i >= d->second.size() || !d->second[i]) kept.push_back(ops[i]);
            ops = std::move(kept);
        }
        result = b_.call(it == functions_.end() ? old->callee() : it->second, ops);
        break;
    }
    case Op::Builtin:
        result = b_.builtin(old->builtin(), old->overload(), newType(old->type()), ops);
        break;
    case Op::If: {
        Instruction* i = b_.ifElse(ops.at(0));
        copyBlock(old->block(0), i->block(0));
        copyBlock(old->block(1), i->block(1));
        result = i;
        break;
    }
    case Op::Loop: {
        Instruction* l = b_.loop();
        for (size_t k = 0; k < 4 && k < old->blocks().size(); ++k) {
            copyBlock(old->block(k), l->block(k));
            if (k == 1 && old->loopCondition())
                b_.setLoopCondition(l, lookup(old->loopCondition()));
        }
        result = l;
        break;
    }
    case Op::Break:
        b_.breakLoop();
        break;
    case Op::Continue:
        b_.continueLoop();
        break;
    case Op::Return:
        b_.ret(ops.empty() ? nullptr : ops[0]);
        break;
    case Op::Discard:
        b_.discard();
        break;
    case Op::EmitVertex:
        b_.emitVertex();
        break;
    case Op::EndPrimitive:
        b_.endPrimitive();
        break;
    }
    if (result) {
        bool fresh = std::find(ops.begin(), ops.end(), result) == ops.end();
        if (fresh && !old->name().empty() && result->name().empty()) result->setName(old->name());
        map(old, result);
    }
}

} // namespace cgc::ir::passes
