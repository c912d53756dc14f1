// Which builtin calls a GLSL target cannot express, and why (the text of the diagnostic the
// backend's CanGenerate reports). Split from builtins.cpp: this is the question asked before
// printing, answered from the target's version alone, while builtins.cpp does the printing.
#include "builtins.h"

namespace cgc::glsl {

using namespace cgc::ir;

std::string builtinUnsupported(const Target& t, const Instruction& inst, bool shadow) {
    const BuiltinInfo& info = builtinInfo(inst.builtin());
    if (info.stages == BuiltinStages::Fragment && !t.fragment())
        return "it is only available in fragment programs";
    if (info.stages == BuiltinStages::Vertex && !t.vertex)
        return "it is only available in vertex programs";
    int offset = texelOffsetOperand(inst.builtin(), inst.overload());
    if (offset >= 0) {
        if (t.legacy()) return "texel offsets (textureOffset & co) need GLSL 1.30 or GLSL ES 3.00";
        std::string bad = texelOffsetProblem(inst);
        if (!bad.empty()) return bad;
    }
    // Texture calls: explicit derivatives or not (builtins.def roles).
    const TextureForm* form = textureForm(inst.builtin(), inst.overload());
    bool grad = form && form->gradient();
    switch (inst.builtin()) {
    case BuiltinFn::BitCount:
    case BuiltinFn::BitfieldExtract:
    case BuiltinFn::BitfieldInsert:
    case BuiltinFn::BitfieldReverse:
    case BuiltinFn::FindLSB:
    case BuiltinFn::FindMSB:
        if (!t.integerOps()) return "bit operations need GLSL 1.30 or GLSL ES 3.00";
        break;
    case BuiltinFn::FloatToIntBits:
    case BuiltinFn::FloatToRawIntBits:
    case BuiltinFn::IntBitsToFloat:
        if (!t.bitsToFloat())
            return "floatBitsToInt and intBitsToFloat need GLSL 3.30 or GLSL ES 3.00";
        break;
    // pack_* / unpack_*: emulated where the target lacks them (glsl_pack_emulation.h).
    default:
        break;
    }
    if (shadow) {
        BuiltinFn fn = inst.builtin();
        bool cube = fn == BuiltinFn::TexCUBE;
        if (cube && t.legacy())
            return "shadow-compare lookups of cube textures need GLSL 1.30 or GLSL ES 3.00";
        // On ES tex1D(s, float2) / tex1Dproj(s, float3) are these 2D forms (Sampler1DAs2D).
        bool plain2D = ((fn == BuiltinFn::Tex2D || fn == BuiltinFn::Tex1D) && !grad) ||
                       fn == BuiltinFn::Tex2DProj || fn == BuiltinFn::Tex1DProj;
        if (t.es && t.legacy() && !plain2D)
            return "GLSL ES 1.00 (GL_EXT_shadow_samplers) has only shadow2DEXT and "
                   "shadow2DProjEXT; this shadow-compare form needs GLSL ES 3.00";
    }
    // (On ES a tex1DARRAY or tex1DARRAYproj compare is this 2D array one: Sampler1DAs2D.)
    if (offset >= 0 && shadow && !grad && !t.desktopAtLeast(430) &&
        (inst.builtin() == BuiltinFn::Tex2DArray ||
         (!t.sampler1D() && (inst.builtin() == BuiltinFn::Tex1DArray ||
                             inst.builtin() == BuiltinFn::Tex1DArrayProj))))
        return "textureOffset on sampler2DArrayShadow needs GLSL 4.30 (GLSL ES has none)";
    bool fetchOrSize = false;
    switch (inst.builtin()) {
    case BuiltinFn::Tex1DFetch:
    case BuiltinFn::Tex2DFetch:
    case BuiltinFn::Tex3DFetch:
    case BuiltinFn::TexRECTFetch:
    case BuiltinFn::Tex1DSize:
    case BuiltinFn::Tex2DSize:
    case BuiltinFn::Tex3DSize:
    case BuiltinFn::TexCUBESize:
    case BuiltinFn::TexRECTSize:
        fetchOrSize = true;
        break;
    default:
        break;
    }
    if (fetchOrSize && t.legacy())
        return "texel fetches and size queries need GLSL 1.30 or GLSL ES 3.00";
    if ((inst.builtin() == BuiltinFn::TexRECTFetch || inst.builtin() == BuiltinFn::TexRECTSize) &&
        !t.desktopAtLeast(140))
        return "texelFetch and textureSize on rectangle textures need GLSL 1.40";
    switch (inst.builtin()) {
    case BuiltinFn::Tex1D:
    case BuiltinFn::Tex1DProj:
    case BuiltinFn::Tex1DLod:
    case BuiltinFn::Tex1DBias:
    case BuiltinFn::Tex1DFetch:
    case BuiltinFn::Tex1DSize:
        // ES: 2D lookups of a texture of height 1 (ir/passes/sampler1d_as_2d.h), judged as the
        // 2D forms below (fetches and size queries above).
        if (!t.sampler1D() && inst.builtin() == BuiltinFn::Tex1D && grad && !t.gradFns() &&
            t.vertex)
            return "explicit-gradient lookups in vertex programs need GLSL ES 3.00";
        break;
    case BuiltinFn::Tex1DArrayCmpBias:
    case BuiltinFn::Tex1DArrayCmpLod:
        // ES 3.00: a sampler2DArrayShadow (ir/passes/sampler1d_as_2d.h), which takes no bias or
        // level.
        if (t.es && t.modern())
            return "GLSL ES 3.00 has no bias or level-of-detail shadow-compare lookups of array "
                   "textures";
        break;
    case BuiltinFn::TexRECT:
    case BuiltinFn::TexRECTProj:
    case BuiltinFn::TexRECTLod:
    case BuiltinFn::TexRECTBias:
    case BuiltinFn::TexRECTFetch:
    case BuiltinFn::TexRECTSize:
        if (!t.samplerRect()) return "GLSL ES has no rectangle textures";
        if (grad && !t.desktopAtLeast(140))
            return "explicit-gradient lookups of rectangle textures need GLSL 1.40";
        break;
    case BuiltinFn::Tex2D:
    case BuiltinFn::TexCUBE:
        if (grad && t.es && !t.gradFns() && t.vertex)
            return "explicit-gradient lookups in vertex programs need GLSL ES 3.00";
        break;
    case BuiltinFn::Tex3D:
        if (grad && t.es && !t.gradFns())
            return "explicit-gradient lookups of 3D textures need GLSL ES 3.00";
        break;
    case BuiltinFn::Tex3DLod:
        if (t.es && !t.gradFns() && !t.vertex)
            return "explicit-level lookups of 3D textures in fragment programs need GLSL ES 3.00";
        break;
    default:
        break;
    }
    return {};
}

} // namespace cgc::glsl
