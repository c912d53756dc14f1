// Cg standard library calls -> GLSL.std.450 / core SPIR-V (keyed by BuiltinFn).
//
// Cg meanings (shared/cg-docs/reference, as the GLSL backend's builtins.cpp):
//   fmod -> OpFRem (sign of x, = x - y * trunc(x / y))   frac -> Fract (x - floor x)
//   mod (GLSL's, C7503) -> OpFMod (sign of y, = x - y * floor(x / y))
//   lerp -> FMix (scalar weight splatted)    saturate -> FClamp(x, 0, 1)
//   round -> RoundEven    rsqrt -> InverseSqrt    frexp -> FrexpStruct, exponent as float
//   modf(x, i) -> i = Trunc(x); x - i
//   sincos, lit, smoothstep (Cg's, valid for a > b), log10, ldexp, isfinite, floatToIntBits,
//   inverse and pack/unpack_2ushort, 4byte, 4ubyte: raise's BuiltinPolyfill pass
//   (ir/passes/builtin_polyfill.h) made them calls of cg_* helper functions
//   all/any on float/int: compare with 0 first
//   dot: OpDot (float vectors), multiply-add chain (int, scalars)
//   mul(M, v) -> OpVectorTimesMatrix(v, m); mul(v, M) -> OpMatrixTimesVector(m, v);
//   mul(A, B) -> OpMatrixTimesMatrix(b, a) (Cg RxC matrix = R columns of C-vectors)
//   determinant/transpose -> Determinant/OpTranspose (transpose of Cg = transpose here)
//   textures: tex* -> OpImageSample{,Proj}ImplicitLod (ExplicitLod Lod 0 in vertex
//   programs); shadow-compare overloads (their sampler's image has Depth = 1, see
//   ir/passes/shadow_samplers.h) -> OpImageSample{,Proj}Dref{Implicit,Explicit}Lod with the
//   compare value as Dref (tex1D: s.y, tex2D: s.z, texCUBE: s.w, tex1Dproj: s.y, q in s.z,
//   tex2Dproj on a shadow sampler: s.z, q in s.w; tex*cmpbias/cmplod: Bias/Lod s.w), the
//   float result smeared to float4;
//   tex2Dproj(s, float4) moves q into the third component; texCUBEproj divides by w;
//   tex*lod -> ExplicitLod Lod t.w; tex*bias -> Bias t.w; tex*(s, t, dx, dy) -> Grad
//   tex*fetch -> OpImage + OpImageFetch (Lod t.w); tex*size -> OpImageQuerySizeLod padded
//   to int3 with zeros (capability ImageQuery)
//   ddx/ddy/fwidth -> OpDPdx/OpDPdy/OpFwidth; clip(x) -> if (any(x < 0)) OpKill;
//   debug -> nothing. bitCount, bitfield*, findLSB/MSB -> OpBitCount, OpBitField{S,U}Extract,
//   OpBitFieldInsert, OpBitReverse, FindILsb/FindSMsb/FindUMsb; floatToRawIntBits and
//   intBitsToFloat -> OpBitcast; pack_2half/unpack_2half -> PackHalf2x16/UnpackHalf2x16 +
//   OpBitcast.
//   RECT samplers: 2D images read with normalised coordinates, texel
//   coordinates (and explicit derivatives) divided by OpImageQuerySizeLod(image, 0);
//   texRECTproj: Proj lookups of (xy / size, q); texRECTlod/bias: plain lookups (one level);
//   texRECTfetch: OpImageFetch of the texel, Lod 0; texRECTsize: the level-0 size (docs/spirv.md).
//   Lanes and arguments are read from the call's ir::TextureForm (builtins.def roles).
//   Texel-offset overloads: the form without the offset, its lookup with the ConstOffset image
//   operand (last, after Bias / Lod / Grad); RECT offsets unchanged (ConstOffset counts texels).
#include "spirv_internal.h"

namespace cgc::spirv {

using namespace cgc::ir;

namespace {

// Emits one library call: its arguments as ids (arg), their IR types (argType), the result
// type id (resultType), constants of an argument type (splat) and instructions (op, which
// adds a texel-offset overload's ConstOffset operand to the lookup).
struct BuiltinCallEmitter {
    FunctionEmitter& fe;
    const Instruction& inst;
    ModuleWriter& w;
    BuiltinCallEmitter(FunctionEmitter& fe, const Instruction& inst)
        : fe(fe), inst(inst), w(fe.w), offset(texelOffsetOperand(inst.builtin(), inst.overload())) {
    }
    // A texture call's roles (builtins.def); a texel offset becomes ConstOffset (see op()).
    const TextureForm& form() const { return *textureForm(inst.builtin(), inst.overload()); }
    // Lane indices of the coordinate argument as SPIR-V literals.
    static std::vector<uint32_t> laneList(const std::vector<int>& l) {
        return std::vector<uint32_t>(l.begin(), l.end());
    }
    std::vector<uint32_t> position() const { return laneList(form().position); }
    // The position, then the projective divisor.
    std::vector<uint32_t> projPosition() const {
        std::vector<uint32_t> l = position();
        l.push_back(uint32_t(form().divisorLane));
        return l;
    }
    int offset; // operand index of a texel offset, or -1
    const Type* argType(size_t i) const { return inst.operand(i)->type(); }
    uint32_t arg(size_t i) { return fe.value(inst.operand(i)); }
    uint32_t resultType() { return w.type(inst.type()); }
    bool isInt(size_t i) const { return !isFloatKind(argType(i)->scalarKind()); }
    uint32_t ext(GLSLstd450 e, uint32_t type, std::vector<uint32_t> ops) {
        return fe.ext(e, type, std::move(ops));
    }
    uint32_t extOnAllArgs(GLSLstd450 e) {
        std::vector<uint32_t> ops;
        for (size_t i = 0; i < inst.operands().size(); ++i) ops.push_back(arg(i));
        return ext(e, resultType(), ops);
    }
    uint32_t splat(const Type* t, double v) { return w.splatConst(t, v); }
    uint32_t op(spv::Op o, uint32_t t, std::vector<uint32_t> ops) {
        if (offset >= 0) addConstOffset(o, ops);
        return fe.op(o, t, std::move(ops));
    }
    // The texel offset as the ConstOffset image operand of the lookup: after the sampled
    // image, the coordinate (and Dref), in the mask's bit order, so after a Bias, Lod or Grad.
    void addConstOffset(spv::Op o, std::vector<uint32_t>& ops) {
        size_t fixed = 0;
        switch (o) {
        case spv::OpImageSampleImplicitLod:
        case spv::OpImageSampleExplicitLod:
        case spv::OpImageSampleProjImplicitLod:
        case spv::OpImageSampleProjExplicitLod:
        case spv::OpImageFetch:
            fixed = 2;
            break;
        case spv::OpImageSampleDrefImplicitLod:
        case spv::OpImageSampleDrefExplicitLod:
        case spv::OpImageSampleProjDrefImplicitLod:
        case spv::OpImageSampleProjDrefExplicitLod:
            fixed = 3;
            break;
        default:
            return;
        }
        uint32_t id = fe.value(inst.operand(size_t(offset)));
        if (ops.size() > fixed)
            ops[fixed] |= spv::ImageOperandsConstOffsetMask;
        else
            ops.push_back(spv::ImageOperandsConstOffsetMask);
        ops.push_back(id);
        offset = -1; // one lookup per call
    }
    // Lanes of a vector argument as a new vector (or scalar for one lane).
    uint32_t lanes(uint32_t v, std::vector<uint32_t> l) {
        if (l.size() == 1) return op(spv::OpCompositeExtract, w.floatType(), {v, l[0]});
        std::vector<uint32_t> ops{v, v};
        ops.insert(ops.end(), l.begin(), l.end());
        return op(spv::OpVectorShuffle, w.vectorType(w.floatType(), int(l.size())), ops);
    }
    uint32_t toBool(size_t i) {
        const Type* t = argType(i);
        if (t->isBoolean()) return arg(i);
        return op(isInt(i) ? spv::OpINotEqual : spv::OpFUnordNotEqual,
                  w.type(w.module.types().boolLike(t)), {arg(i), splat(t, 0)});
    }
    // No implicit level of detail outside fragment programs (vertex and geometry: level 0).
    bool vertex() const { return w.model != spv::ExecutionModelFragment; }
    // Lanes of an integer vector (one lane: an int scalar).
    uint32_t intLanes(uint32_t v, std::vector<uint32_t> l) {
        if (l.size() == 1) return op(spv::OpCompositeExtract, w.intType(), {v, l[0]});
        std::vector<uint32_t> ops{v, v};
        ops.insert(ops.end(), l.begin(), l.end());
        return op(spv::OpVectorShuffle, w.vectorType(w.intType(), int(l.size())), ops);
    }
    // The OpTypeImage of sampler argument 0, read back from its OpTypeSampledImage declaration.
    uint32_t imageType() {
        uint32_t sampled = w.type(argType(0));
        const Words& g = w.globals;
        for (size_t i = 0; i < g.size();) {
            uint32_t count = g[i] >> 16;
            if ((g[i] & 0xffffu) == spv::OpTypeSampledImage && count == 3 && g[i + 1] == sampled)
                return g[i + 2];
            i += count ? count : 1;
        }
        return 0;
    }
    // The image of sampler argument 0 (OpImage; a samplerBUF is an image already).
    uint32_t image() {
        if (argType(0)->samplerDim() == SamplerDim::Buffer) return arg(0);
        return op(spv::OpImage, imageType(), {arg(0)});
    }
    // Lane i of argument 1 divided by lane q (projective array lookups).
    uint32_t divLane(uint32_t t, uint32_t i, uint32_t q) {
        return op(spv::OpFDiv, w.floatType(), {lanes(t, {i}), lanes(t, {q})});
    }
    // OpImageFetch with the Sample operand (2D multisample textures): coordinate arg(1), arg(2).
    uint32_t fetchSample() {
        return op(spv::OpImageFetch, resultType(),
                  {image(), arg(1), spv::ImageOperandsSampleMask, arg(2)});
    }
    // OpImageQuerySize (no level: buffers, multisample), padded to int3 unless not `padded`.
    uint32_t sizeNoLod(int dims, bool padded = true) {
        w.capabilities.insert(spv::CapabilityImageQuery);
        uint32_t it = dims == 1 ? w.intType() : w.vectorType(w.intType(), dims);
        uint32_t q = op(spv::OpImageQuerySize, it, {image()});
        return padded ? pad(q, dims) : q;
    }
    uint32_t pad(uint32_t q, int dims) {
        if (dims == 3) return q;
        uint32_t zero = w.constInt(0);
        if (dims == 1) return op(spv::OpCompositeConstruct, resultType(), {q, zero, zero});
        return op(spv::OpCompositeConstruct, resultType(), {q, zero});
    }
    // tex*fetch(s, int4 t): texel t (its position lanes), level in its lane (t.w).
    uint32_t fetch() {
        uint32_t img = image();
        uint32_t t = arg(1);
        // Sequenced (lanes, then the result type): one module whatever the compiler's
        // argument evaluation order.
        uint32_t coord = intLanes(t, position());
        uint32_t level = intLanes(t, {uint32_t(form().levelLane)});
        uint32_t type = resultType();
        return op(spv::OpImageFetch, type, {img, coord, spv::ImageOperandsLodMask, level});
    }
    // tex*size(s, lod): int3 with the unused dimensions 0.
    uint32_t size(int dims) {
        w.capabilities.insert(spv::CapabilityImageQuery);
        uint32_t img = image();
        uint32_t it = dims == 1 ? w.intType() : w.vectorType(w.intType(), dims);
        uint32_t q = op(spv::OpImageQuerySizeLod, it, {img, arg(1)});
        if (dims == 3) return q;
        uint32_t zero = w.constInt(0);
        if (dims == 1) return op(spv::OpCompositeConstruct, resultType(), {q, zero, zero});
        return op(spv::OpCompositeConstruct, resultType(), {q, zero});
    }
    // The coordinate argument, or some of its lanes (a shadow-compare component dropped).
    uint32_t coord(std::vector<uint32_t> l) { return l.empty() ? arg(1) : lanes(arg(1), l); }
    // tex*(s, t, dx, dy): explicit derivatives.
    uint32_t grad(std::vector<uint32_t> l) {
        return op(spv::OpImageSampleExplicitLod, resultType(),
                  {arg(0), coord(std::move(l)), spv::ImageOperandsGradMask, arg(size_t(form().ddx)),
                   arg(size_t(form().ddy))});
    }
    // tex*lod(s, t) / tex*bias(s, t): the position lanes, level or bias in its lane.
    uint32_t lod() {
        uint32_t t = arg(1);
        return op(spv::OpImageSampleExplicitLod, resultType(),
                  {arg(0), lanes(t, position()), spv::ImageOperandsLodMask,
                   lanes(t, {uint32_t(form().levelLane)})});
    }
    uint32_t bias() {
        uint32_t t = arg(1);
        return op(spv::OpImageSampleImplicitLod, resultType(),
                  {arg(0), lanes(t, position()), spv::ImageOperandsBiasMask,
                   lanes(t, {uint32_t(form().biasLane)})});
    }
    // tex1D/2D/3D/CUBE(s, t[, dx, dy]) and the array forms: a plain or explicit-derivative
    // lookup; a Dref one where it compares (`onShadowOnly`: only on a shadow sampler, the
    // compare value dropped on another).
    uint32_t sampled(bool onShadowOnly) {
        const TextureForm& f = form();
        if (f.compares() && (!onShadowOnly || shadow()))
            return dref(position(), uint32_t(f.depthRefLane), false,
                        f.gradient() ? Extra::Grad : Extra::None);
        if (f.gradient()) return grad(f.compares() ? position() : std::vector<uint32_t>{});
        return sample(f.compares() ? lanes(arg(1), position()) : arg(1), false);
    }
    // Shadow-compare lookups (the sampler's image has Depth = 1): coordinate lanes `l` of
    // argument 1 (one lane: a scalar), the compare value in lane `ref`; the float result is
    // smeared to float4. `extra`: Grad (the ddx, ddy arguments), Lod or Bias (their lanes).
    enum class Extra { None, Grad, Lod, Bias };
    uint32_t dref(std::vector<uint32_t> l, uint32_t ref, bool proj, Extra extra = Extra::None) {
        uint32_t t = arg(1);
        uint32_t coord = lanes(t, std::move(l));
        std::vector<uint32_t> more;
        const TextureForm& f = form();
        if (extra == Extra::Grad)
            more = {spv::ImageOperandsGradMask, arg(size_t(f.ddx)), arg(size_t(f.ddy))};
        if (extra == Extra::Lod)
            more = {spv::ImageOperandsLodMask, lanes(t, {uint32_t(f.levelLane)})};
        if (extra == Extra::Bias)
            more = {spv::ImageOperandsBiasMask, lanes(t, {uint32_t(f.biasLane)})};
        return drefOp(coord, lanes(t, {ref}), proj, more);
    }
    // The Dref lookup itself: image operands `more` (none: implicit level, Lod 0 in vertex
    // programs); Grad and Lod make it an explicit-level lookup.
    uint32_t drefOp(uint32_t coord, uint32_t d, bool proj, std::vector<uint32_t> more) {
        std::vector<uint32_t> ops{arg(0), coord, d};
        bool explicitLod = !more.empty() && more[0] != spv::ImageOperandsBiasMask;
        if (more.empty() && vertex()) {
            more = {spv::ImageOperandsLodMask, w.constFloat(0)};
            explicitLod = true;
        }
        ops.insert(ops.end(), more.begin(), more.end());
        spv::Op o = proj ? (explicitLod ? spv::OpImageSampleProjDrefExplicitLod
                                        : spv::OpImageSampleProjDrefImplicitLod)
                         : (explicitLod ? spv::OpImageSampleDrefExplicitLod
                                        : spv::OpImageSampleDrefImplicitLod);
        uint32_t r = op(o, w.floatType(), ops);
        return op(spv::OpCompositeConstruct, resultType(), {r, r, r, r});
    }
    // RECT textures: a 2D image read with normalised coordinates, the texel coordinates divided
    // by the level-0 size (OpImageQuerySizeLod; docs/spirv.md).
    uint32_t f2() { return w.vectorType(w.floatType(), 2); }
    uint32_t rectSizeInt() {
        w.capabilities.insert(spv::CapabilityImageQuery);
        return op(spv::OpImageQuerySizeLod, w.vectorType(w.intType(), 2), {image(), w.constInt(0)});
    }
    uint32_t rectSize() { return op(spv::OpConvertSToF, f2(), {rectSizeInt()}); }
    uint32_t rectNorm(uint32_t xy) { return op(spv::OpFDiv, f2(), {xy, rectSize()}); }
    // vec3(s.xy / size, s.<q>) for the projective RECT forms.
    uint32_t rectProjCoord(uint32_t q) {
        uint32_t t = arg(1);
        uint32_t xy = rectNorm(lanes(t, {0, 1}));
        return op(spv::OpCompositeConstruct, w.vectorType(w.floatType(), 3), {xy, lanes(t, {q})});
    }
    bool shadow() const { return argType(0)->isShadowSampler(); }
    uint32_t sample(uint32_t coord, bool proj) {
        uint32_t s = arg(0);
        // vec4, ivec4 or uvec4: the image's sampled type (isampler / usampler lookups).
        uint32_t f4 = w.type(w.module.types().vector(argType(0)->texelKind(), 4));
        if (vertex())
            return op(proj ? spv::OpImageSampleProjExplicitLod : spv::OpImageSampleExplicitLod, f4,
                      {s, coord, spv::ImageOperandsLodMask, w.constFloat(0)});
        return op(proj ? spv::OpImageSampleProjImplicitLod : spv::OpImageSampleImplicitLod, f4,
                  {s, coord});
    }
};

uint32_t lower(BuiltinCallEmitter& call) {
    const Instruction& in = call.inst;
    ModuleWriter& w = call.w;
    const Type* t0 = in.operands().empty() ? nullptr : call.argType(0);
    switch (in.builtin()) {
    case BuiltinFn::Abs:
        return call.extOnAllArgs(call.isInt(0) ? GLSLstd450SAbs : GLSLstd450FAbs);
    case BuiltinFn::Acos:
        return call.extOnAllArgs(GLSLstd450Acos);
    case BuiltinFn::Asin:
        return call.extOnAllArgs(GLSLstd450Asin);
    case BuiltinFn::Atan:
        return call.extOnAllArgs(GLSLstd450Atan);
    case BuiltinFn::Atan2:
        return call.extOnAllArgs(GLSLstd450Atan2);
    case BuiltinFn::All:
    case BuiltinFn::Any_: {
        uint32_t v = call.toBool(0);
        if (t0->isScalar()) return v;
        return call.op(in.builtin() == BuiltinFn::All ? spv::OpAll : spv::OpAny, w.boolType(), {v});
    }
    case BuiltinFn::Ceil:
        return call.extOnAllArgs(GLSLstd450Ceil);
    case BuiltinFn::Clamp:
        return call.extOnAllArgs(call.isInt(0) ? GLSLstd450SClamp : GLSLstd450FClamp);
    case BuiltinFn::Cos:
        return call.extOnAllArgs(GLSLstd450Cos);
    case BuiltinFn::Cosh:
        return call.extOnAllArgs(GLSLstd450Cosh);
    case BuiltinFn::Degrees:
        return call.extOnAllArgs(GLSLstd450Degrees);
    case BuiltinFn::Determinant:
        return call.extOnAllArgs(GLSLstd450Determinant);
    case BuiltinFn::Exp:
        return call.extOnAllArgs(GLSLstd450Exp);
    case BuiltinFn::Exp2:
        return call.extOnAllArgs(GLSLstd450Exp2);
    case BuiltinFn::Floor:
        return call.extOnAllArgs(GLSLstd450Floor);
    case BuiltinFn::Fmod:
        return call.op(spv::OpFRem, call.resultType(), {call.arg(0), call.arg(1)});
    case BuiltinFn::Frac:
        return call.extOnAllArgs(GLSLstd450Fract);
    case BuiltinFn::GlslMod: // x - y * floor(x / y): OpFMod takes the sign of y
        return call.op(spv::OpFMod, call.resultType(), {call.arg(0), call.arg(1)});
    case BuiltinFn::Frexp: {
        uint32_t it = w.type(w.module.types().withScalarKind(t0, ScalarKind::Int));
        uint32_t st = w.cachedStruct(call.resultType(), it);
        uint32_t r = call.ext(GLSLstd450FrexpStruct, st, {call.arg(0)});
        uint32_t e = call.op(spv::OpCompositeExtract, it, {r, 1});
        call.fe.opVoid(spv::OpStore, {call.fe.pointer(in.operand(1)),
                                      call.op(spv::OpConvertSToF, call.resultType(), {e})});
        return call.op(spv::OpCompositeExtract, call.resultType(), {r, 0});
    }
    case BuiltinFn::IsInf:
        return call.op(spv::OpIsInf, call.resultType(), {call.arg(0)});
    case BuiltinFn::IsNan:
        return call.op(spv::OpIsNan, call.resultType(), {call.arg(0)});
    case BuiltinFn::Lerp: {
        uint32_t wgt = call.arg(2);
        if (!call.argType(2)->isVector() && in.type()->isVector())
            wgt = call.fe.splat(in.type(), wgt);
        return call.ext(GLSLstd450FMix, call.resultType(), {call.arg(0), call.arg(1), wgt});
    }
    case BuiltinFn::Log:
        return call.extOnAllArgs(GLSLstd450Log);
    case BuiltinFn::Log2:
        return call.extOnAllArgs(GLSLstd450Log2);
    case BuiltinFn::Max:
        return call.extOnAllArgs(call.isInt(0) ? GLSLstd450SMax : GLSLstd450FMax);
    case BuiltinFn::Min:
        return call.extOnAllArgs(call.isInt(0) ? GLSLstd450SMin : GLSLstd450FMin);
    case BuiltinFn::Modf: {
        uint32_t x = call.arg(0);
        uint32_t i = call.ext(GLSLstd450Trunc, call.resultType(), {x});
        call.fe.opVoid(spv::OpStore, {call.fe.pointer(in.operand(1)), i});
        return call.op(spv::OpFSub, call.resultType(), {x, i});
    }
    case BuiltinFn::Mul: {
        uint32_t x = call.arg(0), y = call.arg(1);
        const Type* t1 = call.argType(1);
        if (t0->isMatrix() && t1->isMatrix())
            return call.op(spv::OpMatrixTimesMatrix, call.resultType(), {y, x});
        if (t0->isMatrix()) return call.op(spv::OpVectorTimesMatrix, call.resultType(), {y, x});
        return call.op(spv::OpMatrixTimesVector, call.resultType(), {y, x});
    }
    case BuiltinFn::Pow:
        return call.extOnAllArgs(GLSLstd450Pow);
    case BuiltinFn::Radians:
        return call.extOnAllArgs(GLSLstd450Radians);
    case BuiltinFn::Round:
        return call.extOnAllArgs(GLSLstd450RoundEven);
    case BuiltinFn::Rsqrt:
        return call.extOnAllArgs(GLSLstd450InverseSqrt);
    case BuiltinFn::Saturate:
        return call.ext(GLSLstd450FClamp, call.resultType(),
                        {call.arg(0), call.splat(in.type(), 0), call.splat(in.type(), 1)});
    case BuiltinFn::Sign:
        return call.extOnAllArgs(call.isInt(0) ? GLSLstd450SSign : GLSLstd450FSign);
    case BuiltinFn::Sin:
        return call.extOnAllArgs(GLSLstd450Sin);
    case BuiltinFn::Sinh:
        return call.extOnAllArgs(GLSLstd450Sinh);
    case BuiltinFn::Sqrt:
        return call.extOnAllArgs(GLSLstd450Sqrt);
    case BuiltinFn::Step:
        return call.extOnAllArgs(GLSLstd450Step);
    case BuiltinFn::Tan:
        return call.extOnAllArgs(GLSLstd450Tan);
    case BuiltinFn::Tanh:
        return call.extOnAllArgs(GLSLstd450Tanh);
    case BuiltinFn::Transpose:
        return call.op(spv::OpTranspose, call.resultType(), {call.arg(0)});
    case BuiltinFn::Trunc:
        return call.extOnAllArgs(GLSLstd450Trunc);
    case BuiltinFn::Cross:
        return call.extOnAllArgs(GLSLstd450Cross);
    case BuiltinFn::Distance:
        return call.extOnAllArgs(GLSLstd450Distance);
    case BuiltinFn::Dot: {
        uint32_t x = call.arg(0), y = call.arg(1);
        if (!call.isInt(0) && t0->isVector()) return call.op(spv::OpDot, call.resultType(), {x, y});
        bool fl = !call.isInt(0);
        spv::Op mulOp = fl ? spv::OpFMul : spv::OpIMul, addOp = fl ? spv::OpFAdd : spv::OpIAdd;
        if (!t0->isVector()) return call.op(mulOp, call.resultType(), {x, y});
        uint32_t prod = call.op(mulOp, w.type(t0), {x, y});
        uint32_t sum = call.op(spv::OpCompositeExtract, call.resultType(), {prod, 0});
        for (int i = 1; i < t0->vectorSize(); ++i)
            sum = call.op(
                addOp, call.resultType(),
                {sum, call.op(spv::OpCompositeExtract, call.resultType(), {prod, uint32_t(i)})});
        return sum;
    }
    case BuiltinFn::Faceforward:
        return call.extOnAllArgs(GLSLstd450FaceForward);
    case BuiltinFn::Length:
        return call.extOnAllArgs(GLSLstd450Length);
    case BuiltinFn::Normalize:
        return call.extOnAllArgs(GLSLstd450Normalize);
    case BuiltinFn::Reflect:
        return call.extOnAllArgs(GLSLstd450Reflect);
    case BuiltinFn::Refract:
        return call.extOnAllArgs(GLSLstd450Refract);
    case BuiltinFn::BitCount:
        return call.op(spv::OpBitCount, call.resultType(), {call.arg(0)});
    case BuiltinFn::BitfieldExtract:
        return call.op(call.argType(0)->scalarKind() == ScalarKind::UInt ? spv::OpBitFieldUExtract
                                                                         : spv::OpBitFieldSExtract,
                       call.resultType(), {call.arg(0), call.arg(1), call.arg(2)});
    case BuiltinFn::BitfieldInsert:
        return call.op(spv::OpBitFieldInsert, call.resultType(),
                       {call.arg(0), call.arg(1), call.arg(2), call.arg(3)});
    case BuiltinFn::BitfieldReverse:
        return call.op(spv::OpBitReverse, call.resultType(), {call.arg(0)});
    case BuiltinFn::FindLSB:
        return call.extOnAllArgs(GLSLstd450FindILsb);
    case BuiltinFn::FindMSB:
        return call.extOnAllArgs(call.argType(0)->scalarKind() == ScalarKind::UInt
                                     ? GLSLstd450FindUMsb
                                     : GLSLstd450FindSMsb);
    case BuiltinFn::FloatToRawIntBits:
    case BuiltinFn::IntBitsToFloat:
        return call.op(spv::OpBitcast, call.resultType(), {call.arg(0)});
    case BuiltinFn::Pack2Half:
        return call.op(spv::OpBitcast, call.resultType(),
                       {call.ext(GLSLstd450PackHalf2x16, w.intType(false), {call.arg(0)})});
    case BuiltinFn::Unpack2Half:
        return call.ext(GLSLstd450UnpackHalf2x16, call.resultType(),
                        {call.op(spv::OpBitcast, w.intType(false), {call.arg(0)})});
    case BuiltinFn::Tex1D:
    case BuiltinFn::Tex2D:
        return call.sampled(true);
    case BuiltinFn::Tex1DProj:
        if (call.shadow() && call.form().compares())
            return call.dref(call.projPosition(), uint32_t(call.form().depthRefLane), true);
        return call.sample(call.form().compares() ? call.lanes(call.arg(1), call.projPosition())
                                                  : call.arg(1),
                           true);
    case BuiltinFn::Tex2DProj:
        if (call.shadow() && call.form().compares())
            return call.dref(call.projPosition(), uint32_t(call.form().depthRefLane), true);
        return call.sample(call.form().compares() ? call.lanes(call.arg(1), call.projPosition())
                                                  : call.arg(1),
                           true);
    case BuiltinFn::Tex2DLod:
    case BuiltinFn::Tex1DLod:
        return call.lod();
    case BuiltinFn::Tex2DBias:
    case BuiltinFn::Tex1DBias:
        return call.bias();
    case BuiltinFn::Tex1DCmpBias:
    case BuiltinFn::Tex2DCmpBias:
    case BuiltinFn::Tex1DArrayCmpBias:
        return call.dref(call.position(), uint32_t(call.form().depthRefLane), false,
                         BuiltinCallEmitter::Extra::Bias);
    case BuiltinFn::Tex1DCmpLod:
    case BuiltinFn::Tex2DCmpLod:
    case BuiltinFn::Tex1DArrayCmpLod:
        return call.dref(call.position(), uint32_t(call.form().depthRefLane), false,
                         BuiltinCallEmitter::Extra::Lod);
    case BuiltinFn::Tex1DArray:
    case BuiltinFn::Tex2DArray:
        return call.sampled(false);
    case BuiltinFn::Tex1DArrayProj:
    case BuiltinFn::Tex2DArrayProj: {
        // The coordinates (and the compare value) divided by q, the layer as it is.
        const TextureForm& f = call.form();
        uint32_t t = call.arg(1);
        uint32_t coordType = w.vectorType(w.floatType(), f.coordCount + 1);
        uint32_t q = uint32_t(f.divisorLane);
        std::vector<uint32_t> parts;
        for (int i = 0; i < f.coordCount; ++i)
            parts.push_back(call.divLane(t, uint32_t(f.position[size_t(i)]), q));
        parts.push_back(call.lanes(t, {uint32_t(f.layerLane)}));
        uint32_t coord = call.op(spv::OpCompositeConstruct, coordType, parts);
        if (!f.compares()) return call.sample(coord, false);
        uint32_t d = call.divLane(t, uint32_t(f.depthRefLane), q);
        bool explicitLod = call.vertex();
        std::vector<uint32_t> ops{call.arg(0), coord, d};
        if (explicitLod) ops.insert(ops.end(), {spv::ImageOperandsLodMask, w.constFloat(0)});
        uint32_t r = call.op(explicitLod ? spv::OpImageSampleDrefExplicitLod
                                         : spv::OpImageSampleDrefImplicitLod,
                             w.floatType(), ops);
        return call.op(spv::OpCompositeConstruct, call.resultType(), {r, r, r, r});
    }
    case BuiltinFn::Tex1DArrayLod:
    case BuiltinFn::Tex2DArrayLod:
        return call.lod();
    case BuiltinFn::Tex1DArrayBias:
    case BuiltinFn::Tex2DArrayBias:
        return call.bias();
    case BuiltinFn::Tex1DArrayFetch:
    case BuiltinFn::Tex2DArrayFetch:
        return call.fetch();
    case BuiltinFn::Tex1DArraySize:
        return call.size(2);
    case BuiltinFn::Tex2DArraySize:
    case BuiltinFn::TexCUBEArraySize:
        return call.size(3);
    case BuiltinFn::TexCUBEArray:
        if (call.form().compares())
            return call.drefOp(call.arg(1), call.arg(size_t(call.form().depthRef)), false, {});
        if (call.form().gradient()) return call.grad({});
        return call.sample(call.arg(1), false);
    case BuiltinFn::TexCUBEArrayLod:
        return call.op(spv::OpImageSampleExplicitLod, call.resultType(),
                       {call.arg(0), call.arg(1), spv::ImageOperandsLodMask,
                        call.arg(size_t(call.form().level))});
    case BuiltinFn::TexCUBEArrayBias:
        return call.op(spv::OpImageSampleImplicitLod, call.resultType(),
                       {call.arg(0), call.arg(1), spv::ImageOperandsBiasMask,
                        call.arg(size_t(call.form().bias))});
    case BuiltinFn::TexBUF:
        return call.op(spv::OpImageFetch, call.resultType(), {call.image(), call.arg(1)});
    case BuiltinFn::TexBUFSize:
        return call.sizeNoLod(1);
    case BuiltinFn::Tex2DMSFetch:
    case BuiltinFn::Tex2DMSArrayFetch:
    case BuiltinFn::TexRBUF:
        return call.fetchSample();
    case BuiltinFn::TexRBUFSize:
        return call.sizeNoLod(2, false);
    case BuiltinFn::Tex2DMSSize:
        return call.sizeNoLod(2);
    case BuiltinFn::Tex2DMSArraySize:
        return call.sizeNoLod(3);
    case BuiltinFn::Tex3DLod:
    case BuiltinFn::TexCUBELod:
        return call.lod();
    case BuiltinFn::Tex3DBias:
    case BuiltinFn::TexCUBEBias:
        return call.bias();
    case BuiltinFn::Tex1DFetch:
    case BuiltinFn::Tex2DFetch:
    case BuiltinFn::Tex3DFetch:
        return call.fetch();
    case BuiltinFn::Tex1DSize:
        return call.size(1);
    case BuiltinFn::Tex2DSize:
    case BuiltinFn::TexCUBESize:
        return call.size(2);
    case BuiltinFn::Tex3DSize:
        return call.size(3);
    case BuiltinFn::Tex3D:
    case BuiltinFn::TexCUBE:
        return call.sampled(true);
    case BuiltinFn::Tex3DProj:
        return call.sample(call.arg(1), true);
    case BuiltinFn::TexCUBEProj: {
        uint32_t t = call.arg(1);
        uint32_t f3 = w.vectorType(w.floatType(), 3);
        uint32_t q = call.lanes(t, {3});
        uint32_t xyz = call.lanes(t, {0, 1, 2});
        return call.sample(
            call.op(spv::OpFDiv, f3, {xyz, call.op(spv::OpCompositeConstruct, f3, {q, q, q})}),
            false);
    }
    case BuiltinFn::TexRECT: {
        const TextureForm& f = call.form();
        uint32_t xy = call.rectNorm(call.lanes(call.arg(1), call.position()));
        uint32_t ref = uint32_t(f.depthRefLane);
        if (f.gradient()) {
            uint32_t size = call.rectSize();
            std::vector<uint32_t> grad{
                spv::ImageOperandsGradMask,
                call.op(spv::OpFDiv, call.f2(), {call.arg(size_t(f.ddx)), size}),
                call.op(spv::OpFDiv, call.f2(), {call.arg(size_t(f.ddy)), size})};
            if (call.shadow() && f.compares())
                return call.drefOp(xy, call.lanes(call.arg(1), {ref}), false, grad);
            std::vector<uint32_t> ops{call.arg(0), xy};
            ops.insert(ops.end(), grad.begin(), grad.end());
            return call.op(spv::OpImageSampleExplicitLod, call.resultType(), ops);
        }
        if (call.shadow() && f.compares())
            return call.drefOp(xy, call.lanes(call.arg(1), {ref}), false, {});
        return call.sample(xy, false);
    }
    case BuiltinFn::TexRECTProj: {
        const TextureForm& f = call.form();
        uint32_t q = uint32_t(f.divisorLane);
        if (!f.compares()) return call.sample(call.rectProjCoord(q), true);
        if (call.shadow())
            return call.drefOp(call.rectProjCoord(q),
                               call.lanes(call.arg(1), {uint32_t(f.depthRefLane)}), true, {});
        return call.sample(call.rectProjCoord(q), true);
    }
    case BuiltinFn::TexRECTLod: // one level: a plain lookup, as in GLSL
    case BuiltinFn::TexRECTBias:
        return call.sample(call.rectNorm(call.lanes(call.arg(1), call.position())), false);
    case BuiltinFn::TexRECTFetch: // texel coordinates as they are; no level (as GLSL)
        return call.op(spv::OpImageFetch, call.resultType(),
                       {call.image(), call.intLanes(call.arg(1), call.position()),
                        spv::ImageOperandsLodMask, w.constInt(0)});
    case BuiltinFn::TexRECTSize:
        return call.pad(call.rectSizeInt(), 2);
    case BuiltinFn::Ddx:
        return call.op(spv::OpDPdx, call.resultType(), {call.arg(0)});
    case BuiltinFn::Ddy:
        return call.op(spv::OpDPdy, call.resultType(), {call.arg(0)});
    case BuiltinFn::Fwidth:
        return call.op(spv::OpFwidth, call.resultType(), {call.arg(0)});
    case BuiltinFn::Clip: {
        uint32_t bt = w.type(w.module.types().boolLike(t0));
        uint32_t neg = call.op(spv::OpFOrdLessThan, bt, {call.arg(0), call.splat(t0, 0)});
        if (t0->isVector()) neg = call.op(spv::OpAny, w.boolType(), {neg});
        uint32_t killL = call.fe.label(), merge = call.fe.label();
        call.fe.opVoid(spv::OpSelectionMerge, {merge, 0});
        call.fe.opVoid(spv::OpBranchConditional, {neg, killL, merge});
        call.fe.startBlock(killL);
        call.fe.kill();
        call.fe.startBlock(merge);
        return 0;
    }
    case BuiltinFn::Debug:
        return 0;
    default:
        break;
    }
    return w.undef(in.type());
}

} // namespace

uint32_t emitBuiltin(FunctionEmitter& fe, const Instruction& inst) {
    BuiltinCallEmitter call(fe, inst);
    uint32_t r = lower(call);
    return inst.type()->isVoid() ? 0 : r;
}

bool builtinSupported(const Instruction& inst, Stage stage, std::string& why) {
    const BuiltinInfo& info = builtinInfo(inst.builtin());
    if (info.stages == BuiltinStages::Fragment && stage != Stage::Fragment) {
        why = std::string(info.name) + " is only available in fragment programs";
        return false;
    }
    std::string offset = texelOffsetProblem(inst);
    if (!offset.empty()) {
        why = std::string(info.name) + ": " + offset;
        return false;
    }
    for (const Value* v : inst.operands()) {
        const Type* t = v->type()->isPointer() ? v->type()->element() : v->type();
        if (t->isMatrix() && (t->rows() == 1 || t->cols() == 1)) {
            why = std::string(info.name) + ": matrices with one row or column are not supported";
            return false;
        }
    }
    return true;
}

} // namespace cgc::spirv
