// Sampler1DAs2D (see sampler1d_as_2d.h).
#include "sampler1d_as_2d.h"

#include <vector>

namespace cgc::ir::passes {

namespace {

class Rewriter {
public:
    explicit Rewriter(Module& m)
        : m_(m), T_(m.types()), types_(m, [this](const Type* t, TypeRewriter&) -> const Type* {
              if (t->isSampler() && t->samplerDim() == SamplerDim::Dim1D)
                  return T_.sampler(SamplerDim::Dim2D, t->isShadowSampler());
              return nullptr;
          }) {}

    bool run(const Sampler1DAs2DConfig& config) {
        if (!types_.changesModule()) return false;
        for (Instruction* g : std::vector<Instruction*>(m_.globals())) {
            const Type* now = types_(g->type());
            if (now == g->type()) continue;
            if (config.cgTypes) (*config.cgTypes)[g] = g->type()->element();
            m_.retypeSampler(g, now);
        }
        ModuleRebuilder rb(m_);
        b_ = &rb.builder();
        rb.retype = [this](const Type* t) { return types_(t); };
        rb.instruction = [this](Instruction* inst, ModuleRebuilder& r) { return visit(inst, r); };
        rb.run();
        return true;
    }

private:
    Builder& b() { return *b_; }

    Value* lane(Value* v, int i) { return v->type()->isScalar() ? v : b().swizzle(v, {i}); }
    // A constant of v's scalar kind.
    Value* constLike(Value* v, double x) {
        return m_.constant(T_.scalar(v->type()->scalarKind()), {x});
    }
    Value* vec(std::vector<Value*> parts) {
        return b().construct(T_.vector(parts[0]->type()->scalarKind(), int(parts.size())), parts);
    }
    // (d, 0): a 1D derivative as a 2D one.
    Value* deriv(Value* d) { return vec({d, constLike(d, 0)}); }

    bool visit(Instruction* inst, ModuleRebuilder& r) {
        if (inst->op() != Op::Builtin) return false;
        std::vector<Value*> a;
        for (Value* op : inst->operands()) a.push_back(r.lookup(op));
        // The 1D builtins below take a sampler1D, now a sampler2D.
        if (a.empty() || !a[0]->type()->isSampler() ||
            a[0]->type()->samplerDim() != SamplerDim::Dim2D)
            return false;
        int ov = inst->overload();
        const Type* rt = r.newType(inst->type());
        Value* s = a[0];
        Value* t = a.size() > 1 ? a[1] : nullptr;
        auto call = [&](BuiltinFn fn, int overload, std::vector<Value*> args) {
            args.insert(args.begin(), s);
            r.map(inst, b().builtin(fn, overload, rt, args));
            return true;
        };
        switch (inst->builtin()) {
        case BuiltinFn::Tex1D: {
            // (s, x) (s, (x, compare)) (s, x, dx, dy) (s, (x, compare), dx, dy)
            bool cmp = ov == 1 || ov == 3;
            Value* x = lane(t, 0);
            Value* c = cmp ? vec({x, constLike(x, 0.5), lane(t, 1)}) : vec({x, constLike(x, 0.5)});
            if (ov >= 2) return call(BuiltinFn::Tex2D, ov, {c, deriv(a[2]), deriv(a[3])});
            return call(BuiltinFn::Tex2D, ov, {c});
        }
        case BuiltinFn::Tex1DProj: {
            // (s, (x, q)) (s, (x, compare, q))
            Value* x = lane(t, 0);
            Value* q = lane(t, ov == 1 ? 2 : 1);
            Value* v = b().binary(BinaryOp::Mul, q->type(), constLike(q, 0.5), q);
            if (ov == 1) return call(BuiltinFn::Tex2DProj, 1, {vec({x, v, lane(t, 1), q})});
            return call(BuiltinFn::Tex2DProj, 0, {vec({x, v, q})});
        }
        case BuiltinFn::Tex1DLod:
        case BuiltinFn::Tex1DBias: {
            Value* x = lane(t, 0);
            BuiltinFn fn =
                inst->builtin() == BuiltinFn::Tex1DLod ? BuiltinFn::Tex2DLod : BuiltinFn::Tex2DBias;
            return call(fn, 0, {vec({x, constLike(x, 0.5), lane(t, 2), lane(t, 3)})});
        }
        case BuiltinFn::Tex1DCmpLod:
        case BuiltinFn::Tex1DCmpBias: {
            Value* x = lane(t, 0);
            BuiltinFn fn = inst->builtin() == BuiltinFn::Tex1DCmpLod ? BuiltinFn::Tex2DCmpLod
                                                                     : BuiltinFn::Tex2DCmpBias;
            return call(fn, 0, {vec({x, constLike(x, 0.5), lane(t, 1), lane(t, 3)})});
        }
        case BuiltinFn::Tex1DFetch: {
            Value* x = lane(t, 0);
            return call(BuiltinFn::Tex2DFetch, 0,
                        {vec({x, constLike(x, 0), lane(t, 2), lane(t, 3)})});
        }
        case BuiltinFn::Tex1DSize: {
            // The 1D form's .y and .z are 0; the 2D query's .y would be the height, 1.
            Value* size = b().builtin(BuiltinFn::Tex2DSize, 0, rt, {s, t});
            Value* w = lane(size, 0);
            r.map(inst, vec({w, constLike(w, 0), constLike(w, 0)}));
            return true;
        }
        default:
            return false;
        }
    }

    Module& m_;
    TypeTable& T_;
    TypeRewriter types_;
    Builder* b_ = nullptr;
};

} // namespace

bool Sampler1DAs2D(Module& m, const Sampler1DAs2DConfig& config) {
    return Rewriter(m).run(config);
}

} // namespace cgc::ir::passes
