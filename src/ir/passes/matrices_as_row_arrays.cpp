// MatricesAsRowArrays (see matrices_as_row_arrays.h).
#include "matrices_as_row_arrays.h"
#include "verify_before_pass.h"

#include <unordered_map>
#include <vector>

namespace cgc::ir::passes {

bool isRowArrayMatrix(const Type* t) {
    return t && t->isMatrix() && t->rows() != t->cols() && t->rows() >= 2 && t->cols() >= 2 &&
           isFloatKind(t->scalarKind());
}

bool holdsRowArrayMatrix(const Type* t) {
    return typeHolds(t, isRowArrayMatrix);
}

bool isBoolMatrix(const Type* t) {
    return t && t->isMatrix() && t->rows() >= 2 && t->cols() >= 2 &&
           t->scalarKind() == ScalarKind::Bool;
}

bool holdsBoolMatrix(const Type* t) {
    return typeHolds(t, isBoolMatrix);
}

namespace {

class RowArrays {
public:
    RowArrays(Module& m, bool nonSquareFloat)
        : m_(m), T_(m.types()),
          rowTypes_(m, [this, nonSquareFloat](const Type* t, TypeRewriter&) -> const Type* {
              bool replaced = isBoolMatrix(t) || (nonSquareFloat && isRowArrayMatrix(t));
              return replaced ? T_.array(rowType(t), t->rows()) : nullptr;
          }) {}

    // The new form of an old type (t itself when it holds no replaced matrix).
    const Type* rows(const Type* t) { return rowTypes_(t); }
    bool changes(const Type* t) { return rowTypes_.changes(t); }

    bool run(const MatricesAsRowArraysConfig& config) {
        if (!needed()) return false;
        ModuleRebuilder rb(m_);
        b_ = &rb.builder();
        rb.retype = [this](const Type* t) { return rows(t); };
        std::vector<std::pair<Instruction*, Instruction*>> replaced;
        std::vector<std::pair<Instruction*, const Constant*>> initialise;
        for (Instruction* g : std::vector<Instruction*>(m_.globals())) {
            if (!changes(g->type())) continue;
            Value* init = g->operands().empty() ? nullptr : g->operand(0);
            bool keep = init && !changes(init->type());
            Instruction* ng =
                m_.addGlobal(g->name(), rows(g->type()->element()), g->type()->addressSpace(),
                             keep ? init : nullptr, g->loc());
            m_.uniformOf(ng) = g->uniform();
            m_.interfaceOf(ng) = g->interface();
            if (init && !keep && init->valueKind() == Value::Kind::Constant &&
                g->type()->addressSpace() == AddressSpace::Private)
                initialise.emplace_back(ng, static_cast<const Constant*>(init));
            rb.map(g, ng);
            replaced.emplace_back(g, ng);
        }
        Function* entry = m_.entryPoint();
        rb.functionStart = [&](Function* oldF, ModuleRebuilder&) {
            if (oldF != entry) return;
            for (auto [var, c] : initialise) b().store(var, constant(c));
        };
        rb.instruction = [this](Instruction* inst, ModuleRebuilder& r) { return visit(inst, r); };
        rb.run();
        for (auto [old, now] : replaced) {
            m_.removeGlobal(old);
            if (config.replaced) (*config.replaced)[old] = now;
        }
        return true;
    }

private:
    bool needed() { return rowTypes_.changesModule(); }

    Builder& b() { return *b_; }

    const Type* rowType(const Type* matrix) {
        return T_.vector(matrix->scalarKind(), matrix->cols());
    }

    // ---- rows
    //
    // A replaced matrix that an instruction of this pass computes (a constructor, a per-row
    // operation, a product, a transpose, a constant) is not built as an array: its rows are
    // kept for the old value, per-row code takes them directly, and only another use (a
    // store, a call, a return ...) builds the array there (at the use, so it is dominated
    // by the rows). Everything else (loads of variables, parameters, call results) is a
    // real array value whose rows are accesses.

    const std::vector<Value*>* knownRows(const Value* old) const {
        auto it = rows_.find(old);
        return it == rows_.end() ? nullptr : &it->second;
    }

    // Row i of old matrix value `old` (replaced, or a square GLSL matrix).
    Value* row(Value* old, int i, ModuleRebuilder& r) {
        if (const std::vector<Value*>* rows = knownRows(old)) return rows->at(size_t(i));
        if (old->valueKind() == Value::Kind::Constant) { // a square constant
            const Type* t = old->type();
            const std::vector<double>& c = static_cast<const Constant*>(old)->components();
            std::vector<double> comps;
            for (int j = 0; j < t->cols(); ++j)
                comps.push_back(c.size() == 1 ? c[0] : c.at(size_t(i * t->cols() + j)));
            return m_.constant(rowType(t), std::move(comps));
        }
        Value* v = r.lookup(old);
        const Type* t = v->type();
        return b().access(v, {b().constInt(i)}, t->isArray() ? t->element() : rowType(t));
    }

    // Component j of a new vector value (a constant folds).
    Value* component(Value* v, int j) {
        if (v->valueKind() == Value::Kind::Constant && v->type()->isVector()) {
            const std::vector<double>& c = static_cast<const Constant*>(v)->components();
            return m_.constant(T_.scalar(v->type()->scalarKind()),
                               {c.size() == 1 ? c[0] : c.at(size_t(j))});
        }
        return b().swizzle(v, {j});
    }

    // Constants of replaced types: their row constants.
    void constantRows(const Constant* c) {
        if (rows_.count(c)) return;
        const Type* t = c->type();
        std::vector<Value*> parts;
        const std::vector<double>& comps = c->components();
        for (int i = 0; i < t->rows(); ++i) {
            std::vector<double> r;
            for (int j = 0; j < t->cols(); ++j)
                r.push_back(comps.size() == 1 ? comps[0] : comps.at(size_t(i * t->cols() + j)));
            parts.push_back(m_.constant(rowType(t), std::move(r)));
        }
        rows_[c] = std::move(parts);
    }

    Value* constant(const Constant* c) {
        constantRows(c);
        return b().construct(rows(c->type()), rows_[c]);
    }

    Value* sum(const std::vector<Value*>& terms, const Type* t) {
        Value* acc = terms.at(0);
        for (size_t k = 1; k < terms.size(); ++k) acc = b().binary(BinaryOp::Add, t, acc, terms[k]);
        return acc;
    }

    // Row vector `r` scaled by scalar `s` (a Splat operand prints as the scalar).
    Value* scaled(Value* r, Value* s) {
        return b().binary(BinaryOp::Mul, r->type(), r, b().splat(r->type(), s));
    }

    bool visit(Instruction* inst, ModuleRebuilder& r) {
        for (Value* op : inst->operands())
            if (op->valueKind() == Value::Kind::Constant && changes(op->type()))
                constantRows(static_cast<const Constant*>(op));
        if (handle(inst, r)) return true;
        // Any other use of known rows builds the array here.
        for (Value* op : inst->operands())
            if (const std::vector<Value*>* rows = knownRows(op))
                r.map(op, b().construct(this->rows(op->type()), *rows));
        return false;
    }

    bool handle(Instruction* inst, ModuleRebuilder& r) {
        const Type* t = inst->type();
        bool resultChanges = t && changes(t) && t->isMatrix();
        switch (inst->op()) {
        case Op::Construct:
            if (!resultChanges) return false;
            {
                std::vector<Value*> parts;
                for (Value* op : inst->operands()) parts.push_back(r.lookup(op));
                rows_[inst] = std::move(parts);
            }
            return true;
        case Op::Access: {
            // A constant row index into known rows picks the row.
            const std::vector<Value*>* rows = knownRows(inst->operand(0));
            if (!rows || inst->operand(1)->valueKind() != Value::Kind::Constant) return false;
            int i = static_cast<const Constant*>(inst->operand(1))->intAt(0);
            if (i < 0 || size_t(i) >= rows->size()) return false;
            Value* v = rows->at(size_t(i));
            std::vector<Value*> rest;
            for (size_t k = 2; k < inst->operands().size(); ++k)
                rest.push_back(r.lookup(inst->operand(k)));
            r.map(inst, rest.empty() ? v : b().access(v, rest, t));
            return true;
        }
        case Op::Convert:
        case Op::Splat:
        case Op::Unary:
        case Op::Binary:
        case Op::Select: {
            if (!resultChanges) return false;
            std::vector<Value*> parts;
            const Type* rt = rowType(t);
            for (int i = 0; i < t->rows(); ++i) {
                switch (inst->op()) {
                case Op::Convert:
                    parts.push_back(b().convert(rt, row(inst->operand(0), i, r)));
                    break;
                case Op::Splat:
                    parts.push_back(b().splat(rt, r.lookup(inst->operand(0))));
                    break;
                case Op::Unary:
                    parts.push_back(b().unary(inst->unaryOp(), row(inst->operand(0), i, r)));
                    break;
                // The rows are made in a fixed order (the last operand's first, as the
                // snapshots have it), not in the unspecified order of function arguments, so
                // GCC and clang builds emit the same module.
                case Op::Binary: {
                    Value* right = row(inst->operand(1), i, r);
                    Value* left = row(inst->operand(0), i, r);
                    parts.push_back(b().binary(inst->binaryOp(), rt, left, right));
                    break;
                }
                default: {
                    Value* no = row(inst->operand(2), i, r);
                    Value* yes = row(inst->operand(1), i, r);
                    parts.push_back(b().select(r.lookup(inst->operand(0)), yes, no));
                    break;
                }
                }
            }
            rows_[inst] = std::move(parts);
            return true;
        }
        case Op::Builtin:
            return builtin(inst, r);
        default:
            return false;
        }
    }

    bool builtin(Instruction* inst, ModuleRebuilder& r) {
        bool involved = changes(inst->type());
        for (Value* op : inst->operands()) involved = involved || changes(op->type());
        if (!involved) return false;
        const Type* t = inst->type();
        if (inst->builtin() == BuiltinFn::Transpose) {
            Value* m = inst->operand(0);
            const Type* from = m->type();
            std::vector<Value*> parts;
            for (int j = 0; j < from->cols(); ++j) {
                std::vector<Value*> comps;
                for (int i = 0; i < from->rows(); ++i) comps.push_back(component(row(m, i, r), j));
                parts.push_back(b().construct(rowType(t), comps));
            }
            rows_[inst] = std::move(parts);
            return true;
        }
        if (inst->builtin() != BuiltinFn::Mul) return false;
        Value* a = inst->operand(0);
        Value* m = inst->operand(1);
        const Type* ta = a->type();
        const Type* tb = m->type();
        ScalarKind k = t->scalarKind();
        if (ta->isMatrix() && !tb->isMatrix()) { // mul(M, v): dot of each row with v
            std::vector<Value*> comps;
            Value* v = r.lookup(m);
            for (int i = 0; i < ta->rows(); ++i)
                comps.push_back(b().builtin(BuiltinFn::Dot, 0, T_.scalar(k), {row(a, i, r), v}));
            r.map(inst, b().construct(t, comps));
            return true;
        }
        if (!ta->isMatrix()) { // mul(v, M): rows scaled by v's components
            std::vector<Value*> terms;
            Value* v = r.lookup(a);
            for (int i = 0; i < tb->rows(); ++i) {
                // (Sequenced: argument evaluation order would otherwise decide the IR order.)
                Value* vi = component(v, i);
                terms.push_back(scaled(row(m, i, r), vi));
            }
            r.map(inst, sum(terms, t));
            return true;
        }
        // mul(A, B): row i of the product is A[i] times B, a sum of B's rows.
        std::vector<Value*> parts;
        const Type* rt = T_.vector(k, tb->cols());
        for (int i = 0; i < ta->rows(); ++i) {
            std::vector<Value*> terms;
            Value* ai = row(a, i, r);
            for (int j = 0; j < ta->cols(); ++j) {
                Value* aij = component(ai, j);
                terms.push_back(scaled(row(m, j, r), aij));
            }
            parts.push_back(sum(terms, rt));
        }
        if (changes(t))
            rows_[inst] = std::move(parts);
        else
            r.map(inst, b().construct(t, parts)); // a square product: a GLSL matrix
        return true;
    }

    Module& m_;
    TypeTable& T_;
    Builder* b_ = nullptr;
    TypeRewriter rowTypes_;
    // Old values of replaced types whose rows this pass computed (see "rows").
    std::unordered_map<const Value*, std::vector<Value*>> rows_;
};

} // namespace

bool MatricesAsRowArrays(Module& m, const MatricesAsRowArraysConfig& config) {
    verifyBeforePass(m, "MatricesAsRowArrays");
    return RowArrays(m, config.nonSquareFloat).run(config);
}

} // namespace cgc::ir::passes
