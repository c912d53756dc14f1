// Sampler1DAs2D (see sampler1d_as_2d.h).
#include "sampler1d_as_2d.h"
#include "verify_before_pass.h"

#include <vector>

namespace cgc::ir::passes {

namespace {

class Rewriter {
public:
    Rewriter(Module& m, bool arrays)
        : m_(m), T_(m.types()),
          types_(m, [this, arrays](const Type* t, TypeRewriter&) -> const Type* {
              if (t->isSampler() && t->samplerDim() == SamplerDim::Dim1D)
                  return T_.samplerWithDim(t, SamplerDim::Dim2D);
              if (arrays && t->isSampler() && t->samplerDim() == SamplerDim::Dim1DArray)
                  return T_.samplerWithDim(t, SamplerDim::Dim2DArray);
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

    // A 1D texel offset `off` as the 2D one (off, 0) (texel rows do not move).
    Value* offset2D(Value* off) {
        const Type* i2 = T_.vector(ScalarKind::Int, 2);
        if (off->valueKind() == Value::Kind::Constant)
            return m_.constant(i2, {static_cast<Constant*>(off)->components()[0], 0});
        return b().construct(i2, {off, m_.constant(T_.scalar(ScalarKind::Int), {0})});
    }
    // The 2D call replacing inst: the overload of fn that compares (or not) and has explicit
    // derivatives (or not), `args` after the sampler, then the offset if inst had one.
    bool emit(Instruction* inst, ModuleRebuilder& r, Value* sampler, Value* offset, BuiltinFn fn,
              bool compares, bool gradient, std::vector<Value*> args) {
        args.insert(args.begin(), sampler);
        int overload = findTextureOverload(fn, compares, gradient, offset != nullptr);
        if (overload < 0) return false; // no such 2D form (with an offset): left as it was
        if (offset) args.push_back(offset2D(offset));
        r.map(inst, b().builtin(fn, overload, r.newType(inst->type()), args));
        return true;
    }
    // The one overload of a size query.
    static int sizeOverload(BuiltinFn fn) { return findTextureOverload(fn, false, false); }

    bool visit(Instruction* inst, ModuleRebuilder& r) {
        if (inst->op() != Op::Builtin) return false;
        std::vector<Value*> a;
        for (Value* op : inst->operands()) a.push_back(r.lookup(op));
        // The 1D (array) builtins below take a sampler1D (sampler1DARRAY), now a sampler2D
        // (sampler2DArray).
        if (a.empty() || !a[0]->type()->isSampler()) return false;
        SamplerDim dim = a[0]->type()->samplerDim();
        if (dim != SamplerDim::Dim2DArray && dim != SamplerDim::Dim2D) return false;
        // A texel-offset overload is handled as its twin without the offset, which is put back
        // (as (off, 0)) on the 2D call.
        Value* offset = nullptr;
        int offsetAt = texelOffsetOperand(inst->builtin(), inst->overload());
        if (offsetAt >= 0 && offsetAt < static_cast<int>(a.size())) {
            offset = a[size_t(offsetAt)];
            a.erase(a.begin() + offsetAt);
        }
        const TextureForm* f = textureForm(inst->builtin(), inst->overload());
        if (!f) return false;
        if (dim == SamplerDim::Dim2DArray) return visitArray(inst, r, a, *f, offset);
        const Type* rt = r.newType(inst->type());
        Value* s = a[0];
        Value* t = a.size() > 1 ? a[1] : nullptr;
        // The 2D form of the same shape (compare, derivatives) as the 1D call.
        auto call = [&](BuiltinFn fn, std::vector<Value*> args) {
            return emit(inst, r, s, offset, fn, f->compares(), f->gradient(), std::move(args));
        };
        auto at = [&](int lane_) { return lane(t, lane_); };
        switch (inst->builtin()) {
        case BuiltinFn::Tex1D: {
            // (s, x) (s, (x, compare)), each also with dx, dy: (x, 0.5[, compare])
            Value* x = at(f->position[0]);
            Value* c = f->compares() ? vec({x, constLike(x, 0.5), at(f->depthRefLane)})
                                     : vec({x, constLike(x, 0.5)});
            if (f->gradient())
                return call(BuiltinFn::Tex2D,
                            {c, deriv(a[size_t(f->ddx)]), deriv(a[size_t(f->ddy)])});
            return call(BuiltinFn::Tex2D, {c});
        }
        case BuiltinFn::Tex1DProj: {
            // (s, (x, q)) (s, (x, compare, q)): (x, 0.5 q[, compare], q)
            Value* x = at(f->position[0]);
            Value* q = at(f->divisorLane);
            Value* v = b().binary(BinaryOp::Mul, q->type(), constLike(q, 0.5), q);
            if (f->compares())
                return call(BuiltinFn::Tex2DProj, {vec({x, v, at(f->depthRefLane), q})});
            return call(BuiltinFn::Tex2DProj, {vec({x, v, q})});
        }
        case BuiltinFn::Tex1DLod:
        case BuiltinFn::Tex1DBias: {
            // (x, _, _, level or bias) -> (x, 0.5, _, level or bias)
            Value* x = at(f->position[0]);
            BuiltinFn fn =
                inst->builtin() == BuiltinFn::Tex1DLod ? BuiltinFn::Tex2DLod : BuiltinFn::Tex2DBias;
            int extra = f->explicitLevel() ? f->levelLane : f->biasLane;
            return call(fn, {vec({x, constLike(x, 0.5), lane(t, 2), at(extra)})});
        }
        case BuiltinFn::Tex1DCmpLod:
        case BuiltinFn::Tex1DCmpBias: {
            // (x, compare, _, level or bias) -> (x, 0.5, compare, level or bias)
            Value* x = at(f->position[0]);
            BuiltinFn fn = inst->builtin() == BuiltinFn::Tex1DCmpLod ? BuiltinFn::Tex2DCmpLod
                                                                     : BuiltinFn::Tex2DCmpBias;
            int extra = f->explicitLevel() ? f->levelLane : f->biasLane;
            return call(fn, {vec({x, constLike(x, 0.5), at(f->depthRefLane), at(extra)})});
        }
        case BuiltinFn::Tex1DFetch: {
            Value* x = at(f->position[0]);
            return call(BuiltinFn::Tex2DFetch,
                        {vec({x, constLike(x, 0), lane(t, 2), at(f->levelLane)})});
        }
        case BuiltinFn::Tex1DSize: {
            // The 1D form's .y and .z are 0; the 2D query's .y would be the height, 1.
            Value* size =
                b().builtin(BuiltinFn::Tex2DSize, sizeOverload(BuiltinFn::Tex2DSize), rt, {s, t});
            Value* w = lane(size, 0);
            r.map(inst, vec({w, constLike(w, 0), constLike(w, 0)}));
            return true;
        }
        default:
            return false;
        }
    }

    Value* div(Value* num, Value* den) { return b().binary(BinaryOp::Div, num->type(), num, den); }

    // 1D array lookups (layer after x, then the compare value) as 2D array ones at
    // (x, 0.5, layer).
    bool visitArray(Instruction* inst, ModuleRebuilder& r, const std::vector<Value*>& a,
                    const TextureForm& f, Value* offset) {
        const Type* rt = r.newType(inst->type());
        Value* t = a.size() > 1 ? a[1] : nullptr;
        auto call = [&](BuiltinFn fn, bool compares, std::vector<Value*> args) {
            return emit(inst, r, a[0], offset, fn, compares, f.gradient(), std::move(args));
        };
        auto at = [&](int lane_) { return lane(t, lane_); };
        switch (inst->builtin()) {
        case BuiltinFn::Tex1DArray: {
            // (s, (x, layer)) (s, (x, layer, compare)), each also with dx, dy
            Value* x = at(f.position[0]);
            std::vector<Value*> c{x, constLike(x, 0.5), at(f.layerLane)};
            if (f.compares()) c.push_back(at(f.depthRefLane));
            if (f.gradient())
                return call(BuiltinFn::Tex2DArray, f.compares(),
                            {vec(c), deriv(a[size_t(f.ddx)]), deriv(a[size_t(f.ddy)])});
            return call(BuiltinFn::Tex2DArray, f.compares(), {vec(c)});
        }
        case BuiltinFn::Tex1DArrayProj: {
            // (s, (x, layer, q)): the 2D array projective form; (s, (x, layer, compare, q)):
            // 2D arrays have no projective compare, so x and the compare are divided here.
            Value* x = at(f.position[0]);
            Value* q = at(f.divisorLane);
            if (f.compares())
                return call(BuiltinFn::Tex2DArray, true,
                            {vec({div(x, q), constLike(x, 0.5), at(f.layerLane),
                                  div(at(f.depthRefLane), q)})});
            Value* v = b().binary(BinaryOp::Mul, q->type(), constLike(q, 0.5), q);
            return call(BuiltinFn::Tex2DArrayProj, false, {vec({x, v, at(f.layerLane), q})});
        }
        case BuiltinFn::Tex1DArrayLod:
        case BuiltinFn::Tex1DArrayBias: {
            Value* x = at(f.position[0]);
            BuiltinFn fn = inst->builtin() == BuiltinFn::Tex1DArrayLod ? BuiltinFn::Tex2DArrayLod
                                                                       : BuiltinFn::Tex2DArrayBias;
            int extra = f.explicitLevel() ? f.levelLane : f.biasLane;
            return call(fn, false, {vec({x, constLike(x, 0.5), at(f.layerLane), at(extra)})});
        }
        case BuiltinFn::Tex1DArrayFetch: {
            Value* x = at(f.position[0]);
            return call(BuiltinFn::Tex2DArrayFetch, false,
                        {vec({x, constLike(x, 0), at(f.layerLane), at(f.levelLane)})});
        }
        case BuiltinFn::Tex1DArraySize: {
            // (width, layers, 0) from the 2D array's (width, 1, layers).
            Value* size = b().builtin(BuiltinFn::Tex2DArraySize,
                                      sizeOverload(BuiltinFn::Tex2DArraySize), rt, {a[0], t});
            Value* w = lane(size, 0);
            r.map(inst, vec({w, lane(size, 2), constLike(w, 0)}));
            return true;
        }
        default:
            // tex1DARRAYcmpbias / cmplod: no 2D array form on GLSL ES 3.00 (the GLSL check
            // refuses them).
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
    verifyBeforePass(m, "Sampler1DAs2D");
    return Rewriter(m, config.arrays).run(config);
}

} // namespace cgc::ir::passes
