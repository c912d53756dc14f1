// Builtin lowerings (see builtins.h). The cg_* helpers they emit are in builtin_helpers.cpp,
// which builtins a target cannot express in builtins_unsupported.cpp. What Cg means
// independent of the target (lit, Cg's smoothstep, log10, ldexp, isfinite, floatToIntBits,
// inverse, fmod, and where GLSL lacks them transpose, determinant, the bit operations and the
// Appendix B pack formulas) is raise's BuiltinPolyfill pass (ir/passes/builtin_polyfill.h,
// switched on per version by polyfillsFor below): those calls arrive as cg_* helper functions.
//
// Decisions, per Cg function (reference: shared/cg-docs/reference/<name>.txt):
//   atan2(y, x)   -> atan(y, x)            rsqrt -> inversesqrt     frac -> fract (x - floor x)
//   lerp(a, b, w) -> mix(a, b, w)          saturate(x) -> clamp(x, 0.0, 1.0)
//   fmod(x, y)    -> cg_fmod (BuiltinPolyfill; sign of x, GLSL mod() uses floor)
//   mod(x, y)     -> mod (GLSL's spelling leaking into Cg, warning C7503: floor's meaning)
//   smoothstep    -> cg_smoothstep (BuiltinPolyfill), defined also for a > b (GLSL's is not)
//   step(a, x)    -> step(a, x): same argument order (1 where x >= a)
//   lit           -> cg_lit (BuiltinPolyfill), lit.txt's reference implementation
//   round         -> roundEven at 1.30+ / ES 3.00 (Cg: nearest-even on profiles with a
//                    native round), floor(x + 0.5) before (Cg: "round-to-nearest up" on
//                    profiles without one)
//   trunc, isnan, isinf, sinh, cosh, tanh, modf: GLSL's at 1.30+ / ES 3.00, else helpers
//                    (cg_trunc, cg_modf, cg_isnan, cg_sinh/cosh/tanh: BuiltinPolyfill;
//                    isinf = abs(x) > FLT_MAX)
//   isfinite, log10, ldexp -> BuiltinPolyfill: abs(x) <= FLT_MAX, log2(x) * 0.30103,
//                    x * exp2(n) (Cg's n is a float; GLSL's ldexp wants an int)
//   frexp(x, e)   -> cg_frexp (exponent as float): frexp + conversion at 4.00+, else
//                    computed from log2 with a correction step; 0 -> (0, 0)
//   sincos(a,s,c) -> s = sin(a); c = cos(a); (BuiltinPolyfill)
//   refract       -> refract (Cg zeroes the result when 1 - eta^2 (1 - cos^2) <= 0,
//                    GLSL when < 0: they differ only at exactly 0)
//   faceforward, reflect, distance, length, normalize, cross, step, pow, exp2, ...: same
//   abs/sign/min/max/clamp on int: GLSL's at 1.30+, else through float (exact below 2^24)
//   dot on int vectors -> cg_dot (GLSL has no integer dot)
//   all/any on float/int -> all(bvecN(x)); on a scalar bool(x)
//   mul(M, v) -> v * m   mul(v, M) -> m * v   mul(A, B) -> b * a   (docs/matrices.md)
//   transpose -> transpose (1.20+ / ES 3.00) else cg_transpose; determinant ->
//                determinant (1.50+ / ES 3.00) else cg_determinant (BuiltinPolyfill)
//   ddx/ddy/fwidth -> dFdx/dFdy/fwidth (+ GL_OES_standard_derivatives on ES 1.00)
//   clip(x)   -> if (any(lessThan(x, vecN(0.0)))) discard;     debug(x) -> nothing
//   bitCount, bitfieldExtract/Insert/Reverse, findLSB, findMSB -> GLSL's at 4.00 / ES 3.10;
//                    BuiltinPolyfill's cg_* helpers at 1.30-3.30 / ES 3.00; before:
//                    C3004 (no bit operations). bitfieldExtract/Insert follow gpu_shader5
//                    (sign-extended int extract, insert masked to its width; the .txt pages'
//                    sketches shift by offset - 1 and leave insert unmasked:
//                    docs/stdlib-accuracy.md)
//   floatToRawIntBits -> floatBitsToInt, intBitsToFloat -> intBitsToFloat, floatToIntBits ->
//                    cg_floatToIntBits (BuiltinPolyfill; NaN -> 0x7fc00000): 3.30 / ES 3.00,
//                    before C3004
//   pack_2half/unpack_2half -> uintBitsToFloat(packHalf2x16(a)) / unpackHalf2x16(
//                floatBitsToUint(a)): 4.20 / ES 3.00; emulated before (glsl_pack_emulation.h)
//   pack_2ushort, pack_4byte, pack_4ubyte, unpack_*: Appendix B's formulas (BuiltinPolyfill)
//                (pack_4byte is biased by 128, not GLSL's two's-complement packSnorm4x8;
//                round = roundEven): 3.30 / ES 3.00; float arithmetic before (C7208)
//   inverse   -> cg_inverse (BuiltinPolyfill): adjugate / determinant (every version; GLSL's
//                inverse is undefined for a singular matrix, Cg's gives inf/NaN)
// Textures (1.30+ / ES 3.00: the overloaded texture*() family; before: texture2D & co); which
// lanes and arguments mean what comes from the call's ir::TextureForm (builtins.def roles):
//   tex1D/2D/3D/CUBE/RECT(s, t)  -> texture(s, t) / texture1D, texture2D, texture3D,
//                                   textureCube, texture2DRect
//   tex*proj(s, t)               -> textureProj(s, t) / texture*Proj(s, t)
//   texCUBEproj(s, t)            -> texture(s, t.xyz / t.w) (GLSL has no cube textureProj)
//   tex2Dlod(s, t)               -> textureLod(s, t.xy, t.w) / texture2DLod (vertex;
//                                   fragment via GL_ARB_shader_texture_lod, ES 1.00 via
//                                   GL_EXT_shader_texture_lod: texture2DLodEXT)
//   tex2Dbias(s, t)              -> texture(s, t.xy, t.w) / texture2D(s, t.xy, t.w)
//   tex2D(s, t, dx, dy)          -> textureGrad / texture2DGradARB (extension above) /
//                                   texture2DGradEXT (ES 1.00 fragment)
//   tex1D/3D/CUBElod, tex*bias   -> the same with texture1D/3D/Cube (Lod) names; texRECTlod /
//                                   texRECTbias: a plain lookup (rectangle textures have one
//                                   level); ES 1.00 fragment tex3Dlod and 3D gradients: C3004
//   tex1D/3D/CUBE/RECT(s, t, dx, dy) -> textureGrad / texture*GradARB / textureCubeGradEXT;
//                                   RECT gradients need GLSL 1.40
//   tex*fetch(s, int4 t)         -> texelFetch(s, t.x[yz], t.w) (RECT: no level)
//   tex*size(s, lod)             -> textureSize(s, lod) padded to ivec3 with zeros; fetch and
//                                   size need 1.30 / ES 3.00 (C3004), RECT ones 1.40
//   shadow-compare overloads (tex1D(s, float2), tex1Dproj(s, float3), tex2D(s, float3),
//   texCUBE(s, float4), texRECT(s, float3), their explicit-derivative forms, tex1D/2Dcmpbias,
//   tex1D/2Dcmplod; tex2Dproj(s, float4) / texRECTproj(s, float4) when the sampler is a
//   shadow sampler): passes/shadow_samplers.h makes the sampler sampler*Shadow, then
//     texture / textureProj / textureGrad / textureLod (1.30+, ES 3.00), shadow1D/2D/2DRect
//     (+Proj, Lod, GradARB) before, shadow2DEXT / shadow2DProjEXT on ES 1.00
//     (GL_EXT_shadow_samplers); 1D coordinates become vec3(x, 0, compare); the result is
//     smeared to vec4 (legacy: .r of the vec4 result). Cube shadows need 1.30 / ES 3.00.
//   texel-offset overloads (a trailing int / int2 / int3, builtins.def `:offset`): lowered as the
//   form without the offset, whose lookup becomes textureOffset / textureProjOffset /
//   textureLodOffset / textureGradOffset / texelFetchOffset with the constant offset (after
//   the coordinate, before a bias, for textureOffset / textureProjOffset; last otherwise);
//   1.30+ / ES 3.00 only (C3004 before: the legacy functions have no offsets)
#include "builtins.h"

#include "builtin_helpers.h"
#include "glsl_pack_emulation.h"

#include <iterator>
#include <map>
#include <optional>

namespace cgc::glsl {

using namespace cgc::ir;

namespace {

// One builtin call being printed: lazy, single consumption of each operand.
class Call {
public:
    Call(FunctionPrinter& fp, const Instruction& inst)
        : fp(fp), inst(inst), ctx(fp.ctx()), t(ctx.target), args_(inst.operands().size()),
          offset_(texelOffsetOperand(inst.builtin(), inst.overload())) {}

    FunctionPrinter& fp;
    const Instruction& inst;
    EmitContext& ctx;
    const Target& t;

    // A texture call's roles (builtins.def); its texel offset is added by fn().
    const TextureForm& form() const { return *textureForm(inst.builtin(), inst.overload()); }
    size_t size() const { return inst.operands().size(); }
    const Type* type(size_t i) const { return inst.operand(i)->type(); }
    const Type* result() const { return inst.type(); }
    bool isInt(size_t i) const {
        const Type* ty = type(i);
        return ty->isNumeric() &&
               (ty->scalarKind() == ScalarKind::Int || ty->scalarKind() == ScalarKind::UInt);
    }
    std::string tn(const Type* ty) { return ctx.typeName(ty); }
    std::string floatTn(const Type* ty) {
        return tn(ctx.module.types().withScalarKind(ty, ScalarKind::Float));
    }

    Expr& arg(size_t i) {
        if (!args_[i]) args_[i] = fp.value(inst.operand(i));
        return *args_[i];
    }
    Expr cheap(size_t i) {
        Expr& a = arg(i);
        if (!a.cheap) a = fp.cheap(a, type(i));
        return a;
    }
    // t.xy-style access of a cheap argument.
    Expr lanes(size_t i, const std::string& sw) { return lanes(i, sw.c_str()); }
    Expr lanes(size_t i, const char* sw) {
        Expr a = cheap(i);
        std::vector<int> l;
        for (const char* p = sw; *p; ++p) l.push_back(*p == 'w' ? 3 : *p - 'x');
        Expr e = swizzled(a, l, laneCount(type(i)));
        e.cheap = true;
        return e;
    }
    Expr out(size_t i) {
        Expr p = fp.pointer(inst.operand(i));
        const Value* root = inst.operand(i);
        while (root->valueKind() == Value::Kind::Instruction &&
               static_cast<const Instruction*>(root)->op() == Op::Access)
            root = static_cast<const Instruction*>(root)->operand(0);
        writes.push_back(root);
        consumed_[i] = true;
        return p;
    }
    // With a texel offset, the lookup itself (texture, textureProj, textureLod, textureGrad,
    // texelFetch) becomes its *Offset form: the offset after the coordinate for texture /
    // textureProj (a bias follows it), last for the others.
    Expr fn(const std::string& name, const std::vector<Expr>& a) {
        if (offset_ < 0 || offsetDone_) return callExpr(name, a);
        bool afterCoord = name == "texture" || name == "textureProj";
        if (!afterCoord && name != "textureLod" && name != "textureGrad" && name != "texelFetch")
            return callExpr(name, a);
        offsetDone_ = true;
        std::vector<Expr> with = a;
        Expr off = arg(size_t(offset_));
        with.insert(afterCoord && with.size() > 2 ? with.begin() + 2 : with.end(), off);
        return callExpr(name + "Offset", with);
    }
    Expr all(const std::string& name) {
        std::vector<Expr> a;
        for (size_t i = 0; i < size(); ++i) a.push_back(arg(i));
        return callExpr(name, a);
    }
    // Integer abs/sign/min/max/clamp through float where GLSL lacks the int overloads.
    Expr viaFloat(const std::string& name) {
        std::vector<Expr> a;
        for (size_t i = 0; i < size(); ++i) a.push_back(fn(floatTn(type(i)), {arg(i)}));
        return fn(tn(result()), {fn(name, a)});
    }
    Expr lit(double v) { return ctx.scalarLiteral(ctx.module.types().floatType(), v); }
    // Statement-producing builtins and builtins with out parameters: pending reads of the
    // written variables are evaluated first.
    Expr withWrites(Expr e) {
        fp.flushFor(writes, false);
        e.writes = writes;
        return e;
    }
    void consumeRest() {
        for (size_t i = 0; i < size(); ++i)
            if (!args_[i] && !consumed_.count(i)) {
                if (inst.operand(i)->type()->isPointer())
                    fp.pointer(inst.operand(i));
                else
                    arg(i);
            }
    }

    std::vector<const Value*> writes;

private:
    std::vector<std::optional<Expr>> args_;
    std::map<size_t, bool> consumed_;
    int offset_ = -1; // operand index of a texel offset
    bool offsetDone_ = false;
};

using R = std::optional<Expr>;
using Lower = R (*)(Call&);

struct Lowering {
    BuiltinFn id;
    Lower lower;
};

// ---------------------------------------------------------------- lowerings

// pack_* / unpack_* through glsl_pack_emulation.h's helpers where the target lacks them.
R emulatedPack(Call& c) {
    std::string helper = requirePackEmulation(c.ctx, c.inst.builtin());
    if (helper.empty()) return std::nullopt;
    return c.fn(helper, {c.arg(0)});
}

// A function raise's BuiltinPolyfill pass replaces on every GLSL target (polyfillsFor): no
// GLSL spelling of its own, so a call left here is a module printed without raise.
R polyfilled(Call& c) {
    return Expr("0 /* " + std::string(builtinName(c.inst.builtin())) + ": not polyfilled */",
                kPostfix, true);
}

// pack_2ushort & co: float-arithmetic helpers before 3.30, BuiltinPolyfill's cg_* after.
R emulatedPackOrPolyfilled(Call& c) {
    if (auto e = emulatedPack(c)) return e;
    return polyfilled(c);
}

R direct(Call& c, const char* name) {
    return c.all(name);
}

R intAware(Call& c, const char* name) {
    if (c.isInt(0) && !c.t.intFunctions()) return c.viaFloat(name);
    return c.all(name);
}

R allAny(Call& c, const char* name) {
    const Type* ty = c.type(0);
    Expr x = c.arg(0);
    if (ty->isScalar()) return ty->scalarKind() == ScalarKind::Bool ? x : c.fn("bool", {x});
    if (ty->scalarKind() != ScalarKind::Bool)
        x = c.fn(c.tn(c.ctx.module.types().boolLike(ty)), {x});
    return c.fn(name, {x});
}

// The float FLT_MAX literal used by isinf.
const char* kFltMax = "3.40282347e+38";

// isinf before GLSL 1.30: abs(x) > FLT_MAX.
R infTest(Call& c) {
    const Type* ty = c.type(0);
    Expr absx = c.fn("abs", {c.arg(0)});
    if (ty->isScalar()) return binaryExpr(absx, ">", Expr(kFltMax, kPostfix, true), kRelational);
    Expr limit(c.floatTn(ty) + "(" + kFltMax + ")", kPostfix, true);
    return c.fn("greaterThan", {absx, limit});
}

std::string textureName(Call& c, const char* legacy, const char* modern = "texture") {
    return c.t.modern() ? modern : legacy;
}

R textureLookup(Call& c, const char* legacy, const char* modern = "texture") {
    return c.fn(textureName(c, legacy, modern), {c.arg(0), c.arg(1)});
}

// Texture dimensions as the legacy function names spell them (the coordinate lanes are the
// call's TextureForm's).
struct TexDim {
    const char* legacy; // "1D", "2D", "3D", "Cube", "2DRect"
};
constexpr TexDim k1D{"1D"}, k2D{"2D"}, k3D{"3D"}, kCube{"Cube"}, kRect{"2DRect"};

// Lanes of the coordinate argument as a swizzle ("x", "xy", ...).
std::string swizzleOf(const std::vector<int>& lanes) {
    std::string s;
    for (int l : lanes) s += "xyzw"[l];
    return s;
}
std::string swizzleOf(int lane) {
    return swizzleOf(std::vector<int>{lane});
}
// The coordinates (then the layer) of the call, and with the projective divisor appended.
std::string positionLanes(Call& c) {
    return swizzleOf(c.form().position);
}
std::string projLanes(Call& c) {
    return positionLanes(c) + swizzleOf(c.form().divisorLane);
}

std::string legacyTexture(const TexDim& d, const char* suffix = "") {
    return std::string("texture") + d.legacy + suffix;
}

// tex*lod(s, t): level of detail in t.w.
R lodLookup(Call& c, const TexDim& d) {
    if (std::string(d.legacy) == "2DRect") // rectangle textures have one level
        return c.fn(textureName(c, legacyTexture(d).c_str()),
                    {c.arg(0), c.lanes(1, positionLanes(c))});
    std::string n = "textureLod";
    if (c.t.legacy()) {
        n = legacyTexture(d, "Lod");
        if (c.t.fragment() && c.t.es) {
            c.ctx.requireExtension("GL_EXT_shader_texture_lod");
            n += "EXT";
        } else if (c.t.fragment()) {
            c.ctx.requireExtension("GL_ARB_shader_texture_lod");
        } else if (!c.t.es) {
            // Core in 1.10/1.20 vertex shaders; glslang still wants the extension.
            c.ctx.enableExtension("GL_ARB_shader_texture_lod");
        }
    }
    return c.fn(
        n, {c.arg(0), c.lanes(1, positionLanes(c)), c.lanes(1, swizzleOf(c.form().levelLane))});
}

// tex*bias(s, t): bias in t.w (fragment programs only).
R biasLookup(Call& c, const TexDim& d) {
    if (std::string(d.legacy) == "2DRect") // no levels, so no bias
        return c.fn(textureName(c, legacyTexture(d).c_str()),
                    {c.arg(0), c.lanes(1, positionLanes(c))});
    return c.fn(textureName(c, legacyTexture(d).c_str()),
                {c.arg(0), c.lanes(1, positionLanes(c)), c.lanes(1, swizzleOf(c.form().biasLane))});
}

// tex*(s, t, dx, dy): explicit derivatives; a compare value (non-shadow sampler) is dropped.
R gradLookup(Call& c, const TexDim& d) {
    std::string n = "textureGrad";
    if (!c.t.gradFns()) {
        if (c.t.es) {
            c.ctx.requireExtension("GL_EXT_shader_texture_lod");
            n = legacyTexture(d, "GradEXT");
        } else {
            c.ctx.requireExtension("GL_ARB_shader_texture_lod");
            n = legacyTexture(d, "GradARB");
        }
    }
    const TextureForm& f = c.form();
    Expr coord = f.compares() ? c.lanes(1, positionLanes(c)) : c.arg(1);
    return c.fn(n, {c.arg(0), coord, c.arg(size_t(f.ddx)), c.arg(size_t(f.ddy))});
}

// tex*fetch(s, int4 t): texel t.xyz (as many lanes as the texture has dimensions) of level t.w.
R fetchLookup(Call& c, const TexDim& d) {
    Expr t = c.cheap(1);
    Expr coord = swizzled(t, c.form().position, 4);
    if (std::string(d.legacy) == "2DRect") return c.fn("texelFetch", {c.arg(0), coord});
    return c.fn("texelFetch", {c.arg(0), coord, swizzled(t, {c.form().levelLane}, 4)});
}

// tex*size(s, lod): int3 (width, height, depth), unused dimensions 0.
R sizeQuery(Call& c, const TexDim& d) {
    std::string dim = d.legacy;
    Expr size = dim == "2DRect" ? c.fn("textureSize", {c.arg(0)})
                                : c.fn("textureSize", {c.arg(0), c.arg(1)});
    if (dim == "3D") return size;
    if (dim == "1D")
        return c.fn("ivec3", {size, Expr("0", kPostfix, true), Expr("0", kPostfix, true)});
    return c.fn("ivec3", {size, Expr("0", kPostfix, true)});
}

// ---------------------------------------------------------------- shadow compare
// A lookup of a depth-compare sampler (passes/shadow_samplers.h retyped it): GLSL's shadow
// functions with the compare value where GLSL wants it (the third component for 1D and 2D,
// the fourth for cube; 1D's second component is unused), the result smeared to float4
// (1.30+ / ES: a float; 1.10/1.20: shadow*() return a vec4 whose contents depend on
// DEPTH_TEXTURE_MODE, so only .r is read; docs/textures.md).
bool isShadow(Call& c) {
    return c.type(0)->isShadowSampler();
}

// Legacy names: shadow1D, shadow2D, shadow2DRect (+ suffix), ES 1.00: shadow2DEXT.
std::string legacyShadow(const TexDim& d, const char* suffix = "") {
    std::string dim = d.legacy;
    return "shadow" + dim + suffix;
}

Expr smearShadow(Call& c, Expr r) {
    if (c.t.legacy() && !c.t.es) r = swizzled(r, {0}, 4);
    return c.fn("vec4", {r});
}

// (x, compare) of a 1D lookup as GLSL's vec3(x, 0, compare) (projective: vec4(x, 0,
// compare, q)).
Expr shadow1DCoord(Call& c) {
    const TextureForm& f = c.form();
    std::vector<Expr> parts{c.lanes(1, positionLanes(c)), c.lit(0.0),
                            c.lanes(1, swizzleOf(f.depthRefLane))};
    if (f.projective()) parts.push_back(c.lanes(1, swizzleOf(f.divisorLane)));
    return c.fn(f.projective() ? "vec4" : "vec3", parts);
}

// texture(s, coord) / shadow*(s, coord) / shadow2DEXT(s, coord), projective or not.
R shadowLookup(Call& c, const TexDim& d, Expr coord, bool proj) {
    std::string n;
    if (c.t.modern())
        n = proj ? "textureProj" : "texture";
    else if (c.t.es)
        n = proj ? "shadow2DProjEXT" : "shadow2DEXT";
    else
        n = legacyShadow(d, proj ? "Proj" : "");
    return smearShadow(c, c.fn(n, {c.arg(0), coord}));
}

// textureGrad / shadow*GradARB.
R shadowGrad(Call& c, const TexDim& d, Expr coord) {
    std::string n = "textureGrad";
    if (!c.t.gradFns()) {
        c.ctx.requireExtension("GL_ARB_shader_texture_lod");
        n = legacyShadow(d, "GradARB");
    }
    const TextureForm& f = c.form();
    return smearShadow(c, c.fn(n, {c.arg(0), coord, c.arg(size_t(f.ddx)), c.arg(size_t(f.ddy))}));
}

// tex*cmplod: textureLod / shadow*Lod (fragment programs: GL_ARB_shader_texture_lod).
R shadowLod(Call& c, const TexDim& d, Expr coord) {
    std::string n = "textureLod";
    if (c.t.legacy()) {
        n = legacyShadow(d, "Lod");
        if (c.t.fragment())
            c.ctx.requireExtension("GL_ARB_shader_texture_lod");
        else
            c.ctx.enableExtension("GL_ARB_shader_texture_lod");
    }
    return smearShadow(c, c.fn(n, {c.arg(0), coord, c.lanes(1, swizzleOf(c.form().levelLane))}));
}

// tex*cmpbias: texture(s, coord, bias) / shadow*(s, coord, bias).
R shadowBias(Call& c, const TexDim& d, Expr coord) {
    std::string n = c.t.modern() ? "texture" : legacyShadow(d);
    return smearShadow(c, c.fn(n, {c.arg(0), coord, c.lanes(1, swizzleOf(c.form().biasLane))}));
}

// The coordinate and compare value of a non-projective 2D / cube / RECT shadow lookup as
// GLSL takes them (one vector, compare last): the argument itself, or its position and
// compare lanes.
Expr shadowCoord(Call& c) {
    const TextureForm& f = c.form();
    if (size_t(f.depthRefLane) + 1 == size_t(laneCount(c.type(1)))) return c.arg(1);
    return c.lanes(1, positionLanes(c) + swizzleOf(f.depthRefLane));
}

// tex1D/2D/3D/CUBE/RECT(s, t[, dx, dy]): a plain or explicit-derivative lookup, a compare
// one on a shadow sampler (a compare value on another one is dropped).
R sampledLookup(Call& c, const TexDim& d, const char* legacy) {
    const TextureForm& f = c.form();
    if (isShadow(c) && f.compares()) {
        Expr coord = f.dim == SamplerDim::Dim1D ? shadow1DCoord(c) : shadowCoord(c);
        return f.gradient() ? shadowGrad(c, d, coord) : shadowLookup(c, d, coord, false);
    }
    if (f.gradient()) return gradLookup(c, d);
    if (f.compares()) return c.fn(textureName(c, legacy), {c.arg(0), c.lanes(1, positionLanes(c))});
    return textureLookup(c, legacy);
}

// ---------------------------------------------------------------- arrays, buffers, MS
// Array textures (1.30+; sampler2DArray also ES 3.00; samplerCubeArray 4.00): GLSL takes the
// layer as the coordinate's last component, as Cg does, so most forms pass the coordinate
// through. GLSL has no projective array lookups: the coordinates (and the compare value) are
// divided by q, the layer is not.
Expr div(Call& c, const char* lanes, const char* q) {
    return binaryExpr(c.lanes(1, lanes), "/", c.lanes(1, q), kMultiplicative);
}

// A lookup that may compare: texture*(s, args...), smeared when the sampler is a shadow one.
R maybeShadow(Call& c, const std::string& fn, const std::vector<Expr>& args) {
    Expr r = c.fn(fn, args);
    return isShadow(c) ? c.fn("vec4", {r}) : r;
}

// tex1DARRAY / tex2DARRAY(s, t[, dx, dy]): the coordinate (layer, compare value) as it is.
R arrayLookup(Call& c) {
    const TextureForm& f = c.form();
    if (f.gradient())
        return maybeShadow(c, "textureGrad",
                           {c.arg(0), c.arg(1), c.arg(size_t(f.ddx)), c.arg(size_t(f.ddy))});
    return maybeShadow(c, "texture", {c.arg(0), c.arg(1)});
}

// tex*ARRAYproj: the coordinates (and compare value) divided by q, the layer as it is.
R arrayProjLookup(Call& c) {
    const TextureForm& f = c.form();
    Expr sampler = c.arg(0);
    std::vector<int> coords(f.position.begin(), f.position.begin() + f.coordCount);
    const std::string q = swizzleOf(f.divisorLane);
    std::vector<Expr> parts{div(c, swizzleOf(coords).c_str(), q.c_str()),
                            c.lanes(1, swizzleOf(f.layerLane))};
    if (f.compares()) parts.push_back(div(c, swizzleOf(f.depthRefLane).c_str(), q.c_str()));
    Expr coord = c.fn("vec" + std::to_string(f.coordCount + int(parts.size()) - 1), parts);
    if (f.compares()) return maybeShadow(c, "texture", {sampler, coord});
    return c.fn("texture", {sampler, coord});
}

// tex*ARRAYlod / bias / cmplod / cmpbias: the position (and compare value) lanes, then the
// level or bias lane as textureLod's level or texture's bias.
R arrayLevelLookup(Call& c, const char* fn) {
    const TextureForm& f = c.form();
    std::string coord = positionLanes(c);
    if (f.compares()) coord += swizzleOf(f.depthRefLane);
    int extra = f.explicitLevel() ? f.levelLane : f.biasLane;
    std::vector<Expr> args{c.arg(0), c.lanes(1, coord), c.lanes(1, swizzleOf(extra))};
    if (f.compares()) return maybeShadow(c, fn, args);
    return c.fn(fn, args);
}

// texelFetch(s, t.<position>, t.<level>) for arrays; size queries padded to ivec3.
R arrayFetch(Call& c) {
    Expr t = c.cheap(1);
    return c.fn("texelFetch", {c.arg(0), swizzled(t, c.form().position, 4),
                               swizzled(t, {c.form().levelLane}, 4)});
}

R paddedSize(Call& c, Expr size, int dims) {
    if (dims == 3) return size;
    std::vector<Expr> parts{size};
    for (int i = dims; i < 3; ++i) parts.push_back(Expr("0", kPostfix, true));
    return c.fn("ivec3", parts);
}

constexpr Lowering kLowerings[] = {
    {BuiltinFn::Abs, [](Call& c) -> R { return intAware(c, "abs"); }},
    {BuiltinFn::Acos, [](Call& c) -> R { return direct(c, "acos"); }},
    {BuiltinFn::All, [](Call& c) -> R { return allAny(c, "all"); }},
    {BuiltinFn::Any_, [](Call& c) -> R { return allAny(c, "any"); }},
    {BuiltinFn::Asin, [](Call& c) -> R { return direct(c, "asin"); }},
    {BuiltinFn::Atan, [](Call& c) -> R { return direct(c, "atan"); }},
    {BuiltinFn::Atan2, [](Call& c) -> R { return direct(c, "atan"); }},
    {BuiltinFn::Ceil, [](Call& c) -> R { return direct(c, "ceil"); }},
    {BuiltinFn::Clamp, [](Call& c) -> R { return intAware(c, "clamp"); }},
    {BuiltinFn::Cos, [](Call& c) -> R { return direct(c, "cos"); }},
    {BuiltinFn::Cosh, [](Call& c) -> R { return direct(c, "cosh"); }},
    {BuiltinFn::Degrees, [](Call& c) -> R { return direct(c, "degrees"); }},
    {BuiltinFn::Determinant,
     [](Call& c) -> R {
         if (c.type(0)->rows() == 1) return c.fn("float", {c.arg(0)});
         return direct(c, "determinant");
     }},
    {BuiltinFn::Exp, [](Call& c) -> R { return direct(c, "exp"); }},
    {BuiltinFn::Exp2, [](Call& c) -> R { return direct(c, "exp2"); }},
    {BuiltinFn::Floor, [](Call& c) -> R { return direct(c, "floor"); }},
    {BuiltinFn::Fmod, polyfilled},
    {BuiltinFn::Frac, [](Call& c) -> R { return direct(c, "fract"); }},
    {BuiltinFn::Frexp,
     [](Call& c) -> R {
         std::string name = requireFrexp(c.ctx, c.type(0));
         Expr x = c.arg(0);
         Expr e = c.out(1);
         return c.withWrites(c.fn(name, {x, e}));
     }},
    {BuiltinFn::IsFinite, polyfilled},
    {BuiltinFn::IsInf,
     [](Call& c) -> R {
         if (c.t.nanInfFns()) return direct(c, "isinf");
         return infTest(c);
     }},
    {BuiltinFn::IsNan, [](Call& c) -> R { return direct(c, "isnan"); }},
    {BuiltinFn::Ldexp, polyfilled},
    {BuiltinFn::Lerp, [](Call& c) -> R { return direct(c, "mix"); }},
    {BuiltinFn::Lit, polyfilled},
    {BuiltinFn::Log, [](Call& c) -> R { return direct(c, "log"); }},
    {BuiltinFn::Log2, [](Call& c) -> R { return direct(c, "log2"); }},
    {BuiltinFn::Log10, polyfilled},
    {BuiltinFn::Max, [](Call& c) -> R { return intAware(c, "max"); }},
    {BuiltinFn::Min, [](Call& c) -> R { return intAware(c, "min"); }},
    {BuiltinFn::Modf,
     [](Call& c) -> R {
         Expr x = c.arg(0);
         Expr i = c.out(1);
         return c.withWrites(c.fn("modf", {x, i}));
     }},
    {BuiltinFn::GlslMod, [](Call& c) -> R { return direct(c, "mod"); }},
    {BuiltinFn::Mul,
     [](Call& c) -> R {
         // Cg M (RxC) is GLSL m = M^T: mul(M, v) = v * m, mul(v, M) = m * v, mul(A, B) = b * a.
         Expr a = c.arg(0), b = c.arg(1);
         return binaryExpr(b, "*", a, kMultiplicative);
     }},
    {BuiltinFn::Pow, [](Call& c) -> R { return direct(c, "pow"); }},
    {BuiltinFn::Radians, [](Call& c) -> R { return direct(c, "radians"); }},
    {BuiltinFn::Round,
     [](Call& c) -> R {
         if (c.t.truncRoundFns()) return direct(c, "roundEven");
         return c.fn("floor", {binaryExpr(c.arg(0), "+", c.lit(0.5), kAdditive)});
     }},
    {BuiltinFn::Rsqrt, [](Call& c) -> R { return direct(c, "inversesqrt"); }},
    {BuiltinFn::Saturate,
     [](Call& c) -> R {
         return c.fn("clamp", {c.arg(0), c.lit(0.0), c.lit(1.0)});
     }},
    {BuiltinFn::Sign, [](Call& c) -> R { return intAware(c, "sign"); }},
    {BuiltinFn::Sin, [](Call& c) -> R { return direct(c, "sin"); }},
    {BuiltinFn::Sincos, polyfilled},
    {BuiltinFn::Sinh, [](Call& c) -> R { return direct(c, "sinh"); }},
    {BuiltinFn::Smoothstep, polyfilled},
    {BuiltinFn::Sqrt, [](Call& c) -> R { return direct(c, "sqrt"); }},
    {BuiltinFn::Step, [](Call& c) -> R { return direct(c, "step"); }},
    {BuiltinFn::Tan, [](Call& c) -> R { return direct(c, "tan"); }},
    {BuiltinFn::Tanh, [](Call& c) -> R { return direct(c, "tanh"); }},
    {BuiltinFn::Transpose, [](Call& c) -> R { return direct(c, "transpose"); }},
    {BuiltinFn::Trunc, [](Call& c) -> R { return direct(c, "trunc"); }},
    {BuiltinFn::Cross, [](Call& c) -> R { return direct(c, "cross"); }},
    {BuiltinFn::Distance, [](Call& c) -> R { return direct(c, "distance"); }},
    {BuiltinFn::Dot,
     [](Call& c) -> R {
         if (!c.isInt(0)) return direct(c, "dot");
         if (c.type(0)->isScalar()) return binaryExpr(c.arg(0), "*", c.arg(1), kMultiplicative);
         return c.all(requireDot(c.ctx, c.type(0)));
     }},
    {BuiltinFn::Faceforward, [](Call& c) -> R { return direct(c, "faceforward"); }},
    {BuiltinFn::Length, [](Call& c) -> R { return direct(c, "length"); }},
    {BuiltinFn::Normalize, [](Call& c) -> R { return direct(c, "normalize"); }},
    {BuiltinFn::Reflect, [](Call& c) -> R { return direct(c, "reflect"); }},
    {BuiltinFn::Refract, [](Call& c) -> R { return direct(c, "refract"); }},
    {BuiltinFn::BitCount, [](Call& c) -> R { return direct(c, "bitCount"); }},
    {BuiltinFn::BitfieldExtract, [](Call& c) -> R { return direct(c, "bitfieldExtract"); }},
    {BuiltinFn::BitfieldInsert, [](Call& c) -> R { return direct(c, "bitfieldInsert"); }},
    {BuiltinFn::BitfieldReverse, [](Call& c) -> R { return direct(c, "bitfieldReverse"); }},
    {BuiltinFn::FindLSB, [](Call& c) -> R { return direct(c, "findLSB"); }},
    {BuiltinFn::FindMSB, [](Call& c) -> R { return direct(c, "findMSB"); }},
    {BuiltinFn::FloatToIntBits, polyfilled},
    {BuiltinFn::FloatToRawIntBits, [](Call& c) -> R { return direct(c, "floatBitsToInt"); }},
    {BuiltinFn::IntBitsToFloat, [](Call& c) -> R { return direct(c, "intBitsToFloat"); }},
    {BuiltinFn::Inverse, polyfilled},
    {BuiltinFn::Pack2Half,
     [](Call& c) -> R {
         if (auto e = emulatedPack(c)) return e;
         return c.fn("uintBitsToFloat", {c.fn("packHalf2x16", {c.arg(0)})});
     }},
    {BuiltinFn::Unpack2Half,
     [](Call& c) -> R {
         if (auto e = emulatedPack(c)) return e;
         return c.fn("unpackHalf2x16", {c.fn("floatBitsToUint", {c.arg(0)})});
     }},
    {BuiltinFn::Pack2Ushort, emulatedPackOrPolyfilled},
    {BuiltinFn::Unpack2Ushort, emulatedPackOrPolyfilled},
    {BuiltinFn::Pack4Byte, emulatedPackOrPolyfilled},
    {BuiltinFn::Unpack4Byte, emulatedPackOrPolyfilled},
    {BuiltinFn::Pack4Ubyte, emulatedPackOrPolyfilled},
    {BuiltinFn::Unpack4Ubyte, emulatedPackOrPolyfilled},
    {BuiltinFn::Tex1D, [](Call& c) -> R { return sampledLookup(c, k1D, "texture1D"); }},
    {BuiltinFn::Tex1DProj,
     [](Call& c) -> R {
         if (isShadow(c) && c.form().compares())
             return shadowLookup(c, k1D, shadow1DCoord(c), true);
         std::string n = textureName(c, "texture1DProj", "textureProj");
         if (c.form().compares()) return c.fn(n, {c.arg(0), c.lanes(1, projLanes(c))});
         return c.fn(n, {c.arg(0), c.arg(1)});
     }},
    {BuiltinFn::Tex2D, [](Call& c) -> R { return sampledLookup(c, k2D, "texture2D"); }},
    {BuiltinFn::Tex2DProj,
     [](Call& c) -> R {
         if (isShadow(c)) return shadowLookup(c, k2D, c.arg(1), true);
         return textureLookup(c, "texture2DProj", "textureProj");
     }},
    {BuiltinFn::Tex2DLod, [](Call& c) -> R { return lodLookup(c, k2D); }},
    {BuiltinFn::Tex2DBias, [](Call& c) -> R { return biasLookup(c, k2D); }},
    {BuiltinFn::Tex3D, [](Call& c) -> R { return sampledLookup(c, k3D, "texture3D"); }},
    {BuiltinFn::Tex3DProj,
     [](Call& c) -> R { return textureLookup(c, "texture3DProj", "textureProj"); }},
    {BuiltinFn::TexCUBE, [](Call& c) -> R { return sampledLookup(c, kCube, "textureCube"); }},
    {BuiltinFn::TexCUBEProj,
     [](Call& c) -> R {
         Expr dir = binaryExpr(c.lanes(1, "xyz"), "/", c.lanes(1, "w"), kMultiplicative);
         return c.fn(textureName(c, "textureCube"), {c.arg(0), dir});
     }},
    {BuiltinFn::TexRECT, [](Call& c) -> R { return sampledLookup(c, kRect, "texture2DRect"); }},
    {BuiltinFn::TexRECTProj,
     [](Call& c) -> R {
         if (isShadow(c)) return shadowLookup(c, kRect, c.arg(1), true);
         return textureLookup(c, "texture2DRectProj", "textureProj");
     }},
    {BuiltinFn::Tex1DLod, [](Call& c) -> R { return lodLookup(c, k1D); }},
    {BuiltinFn::Tex1DBias, [](Call& c) -> R { return biasLookup(c, k1D); }},
    {BuiltinFn::Tex3DLod, [](Call& c) -> R { return lodLookup(c, k3D); }},
    {BuiltinFn::Tex3DBias, [](Call& c) -> R { return biasLookup(c, k3D); }},
    {BuiltinFn::TexCUBELod, [](Call& c) -> R { return lodLookup(c, kCube); }},
    {BuiltinFn::TexCUBEBias, [](Call& c) -> R { return biasLookup(c, kCube); }},
    {BuiltinFn::TexRECTLod, [](Call& c) -> R { return lodLookup(c, kRect); }},
    {BuiltinFn::TexRECTBias, [](Call& c) -> R { return biasLookup(c, kRect); }},
    {BuiltinFn::Tex1DCmpBias, [](Call& c) -> R { return shadowBias(c, k1D, shadow1DCoord(c)); }},
    {BuiltinFn::Tex1DCmpLod, [](Call& c) -> R { return shadowLod(c, k1D, shadow1DCoord(c)); }},
    {BuiltinFn::Tex2DCmpBias, [](Call& c) -> R { return shadowBias(c, k2D, shadowCoord(c)); }},
    {BuiltinFn::Tex2DCmpLod, [](Call& c) -> R { return shadowLod(c, k2D, shadowCoord(c)); }},
    {BuiltinFn::Tex1DFetch, [](Call& c) -> R { return fetchLookup(c, k1D); }},
    {BuiltinFn::Tex2DFetch, [](Call& c) -> R { return fetchLookup(c, k2D); }},
    {BuiltinFn::Tex3DFetch, [](Call& c) -> R { return fetchLookup(c, k3D); }},
    {BuiltinFn::TexRECTFetch, [](Call& c) -> R { return fetchLookup(c, kRect); }},
    {BuiltinFn::Tex1DSize, [](Call& c) -> R { return sizeQuery(c, k1D); }},
    {BuiltinFn::Tex2DSize, [](Call& c) -> R { return sizeQuery(c, k2D); }},
    {BuiltinFn::Tex3DSize, [](Call& c) -> R { return sizeQuery(c, k3D); }},
    {BuiltinFn::TexCUBESize, [](Call& c) -> R { return sizeQuery(c, kCube); }},
    {BuiltinFn::TexRECTSize, [](Call& c) -> R { return sizeQuery(c, kRect); }},
    {BuiltinFn::Tex1DArray, [](Call& c) -> R { return arrayLookup(c); }},
    {BuiltinFn::Tex1DArrayProj, [](Call& c) -> R { return arrayProjLookup(c); }},
    {BuiltinFn::Tex1DArrayLod, [](Call& c) -> R { return arrayLevelLookup(c, "textureLod"); }},
    {BuiltinFn::Tex1DArrayBias, [](Call& c) -> R { return arrayLevelLookup(c, "texture"); }},
    {BuiltinFn::Tex1DArrayCmpBias, [](Call& c) -> R { return arrayLevelLookup(c, "texture"); }},
    {BuiltinFn::Tex1DArrayCmpLod, [](Call& c) -> R { return arrayLevelLookup(c, "textureLod"); }},
    {BuiltinFn::Tex1DArrayFetch, [](Call& c) -> R { return arrayFetch(c); }},
    {BuiltinFn::Tex1DArraySize,
     [](Call& c) -> R { return paddedSize(c, c.fn("textureSize", {c.arg(0), c.arg(1)}), 2); }},
    {BuiltinFn::Tex2DArray, [](Call& c) -> R { return arrayLookup(c); }},
    {BuiltinFn::Tex2DArrayProj, [](Call& c) -> R { return arrayProjLookup(c); }},
    {BuiltinFn::Tex2DArrayLod, [](Call& c) -> R { return arrayLevelLookup(c, "textureLod"); }},
    {BuiltinFn::Tex2DArrayBias, [](Call& c) -> R { return arrayLevelLookup(c, "texture"); }},
    {BuiltinFn::Tex2DArrayFetch, [](Call& c) -> R { return arrayFetch(c); }},
    {BuiltinFn::Tex2DArraySize,
     [](Call& c) -> R { return paddedSize(c, c.fn("textureSize", {c.arg(0), c.arg(1)}), 3); }},
    {BuiltinFn::TexCUBEArray,
     [](Call& c) -> R {
         const TextureForm& f = c.form();
         if (f.compares())
             return maybeShadow(c, "texture", {c.arg(0), c.arg(1), c.arg(size_t(f.depthRef))});
         return c.all(f.gradient() ? "textureGrad" : "texture");
     }},
    {BuiltinFn::TexCUBEArrayLod, [](Call& c) -> R { return c.all("textureLod"); }},
    {BuiltinFn::TexCUBEArrayBias, [](Call& c) -> R { return c.all("texture"); }},
    {BuiltinFn::TexCUBEArraySize,
     [](Call& c) -> R { return paddedSize(c, c.fn("textureSize", {c.arg(0), c.arg(1)}), 3); }},
    {BuiltinFn::TexBUF, [](Call& c) -> R { return c.all("texelFetch"); }},
    {BuiltinFn::TexBUFSize,
     [](Call& c) -> R { return paddedSize(c, c.fn("textureSize", {c.arg(0)}), 1); }},
    {BuiltinFn::Tex2DMSFetch, [](Call& c) -> R { return c.all("texelFetch"); }},
    {BuiltinFn::Tex2DMSSize,
     [](Call& c) -> R { return paddedSize(c, c.fn("textureSize", {c.arg(0)}), 2); }},
    {BuiltinFn::Tex2DMSArrayFetch, [](Call& c) -> R { return c.all("texelFetch"); }},
    {BuiltinFn::Tex2DMSArraySize,
     [](Call& c) -> R { return paddedSize(c, c.fn("textureSize", {c.arg(0)}), 3); }},
    {BuiltinFn::TexRBUF, [](Call& c) -> R { return c.all("texelFetch"); }},
    {BuiltinFn::TexRBUFSize, [](Call& c) -> R { return c.fn("textureSize", {c.arg(0)}); }},
    {BuiltinFn::Ddx,
     [](Call& c) -> R {
         if (c.t.derivativesNeedExtension()) c.ctx.requireExtension("GL_OES_standard_derivatives");
         return direct(c, "dFdx");
     }},
    {BuiltinFn::Ddy,
     [](Call& c) -> R {
         if (c.t.derivativesNeedExtension()) c.ctx.requireExtension("GL_OES_standard_derivatives");
         return direct(c, "dFdy");
     }},
    {BuiltinFn::Fwidth,
     [](Call& c) -> R {
         if (c.t.derivativesNeedExtension()) c.ctx.requireExtension("GL_OES_standard_derivatives");
         return direct(c, "fwidth");
     }},
    {BuiltinFn::Clip,
     [](Call& c) -> R {
         const Type* ty = c.type(0);
         Expr x = c.arg(0);
         std::string test;
         if (ty->isScalar())
             test = binaryExpr(x, "<", c.lit(0.0), kRelational).text;
         else
             test = "any(lessThan(" + x.text + ", " + c.floatTn(ty) + "(0.0)))";
         Stmt s;
         s.kind = Stmt::Kind::If;
         s.lines.push_back("if (" + test + ") discard;");
         c.fp.emit(std::move(s));
         return std::nullopt;
     }},
    {BuiltinFn::Debug, [](Call&) -> R { return std::nullopt; }},
};

constexpr size_t kLoweringCount = std::size(kLowerings);
static_assert(kLoweringCount == static_cast<size_t>(BuiltinFn::Count),
              "every BuiltinFn in builtins.def needs exactly one GLSL lowering");

constexpr bool loweringsInOrder() {
    for (size_t i = 0; i < kLoweringCount; ++i)
        if (kLowerings[i].id != static_cast<BuiltinFn>(i)) return false;
    return true;
}
static_assert(loweringsInOrder(), "kLowerings must list the builtins in builtins.def order");

} // namespace

passes::BuiltinPolyfillConfig polyfillsFor(const Target& t) {
    passes::BuiltinPolyfillConfig c;
    c.lit = c.smoothstep = c.log10 = c.ldexp = c.isfinite = c.sincos = true;
    c.floatToIntBits = c.inverse = c.fmod = true;
    c.trunc = c.modf = !t.truncRoundFns();
    c.hyperbolic = !t.hyperbolicFns();
    c.isnan = !t.nanInfFns();
    c.determinant = !t.determinantFn();
    c.transpose = !t.transposeFn();
    c.bitfieldOps = !nativeBitFns(t);
    c.packUnpack = t.bitsToFloat(); // before: glsl_pack_emulation.h
    return c;
}

std::optional<Expr> lowerBuiltin(FunctionPrinter& fp, const Instruction& inst) {
    auto index = static_cast<size_t>(inst.builtin());
    if (index >= kLoweringCount) return Expr("0 /* unknown builtin */", kPostfix, true);
    Call c(fp, inst);
    R r = kLowerings[index].lower(c);
    c.consumeRest();
    return r;
}

} // namespace cgc::glsl
