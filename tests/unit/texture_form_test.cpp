// The roles of builtins.def's texture parameters and the TextureForm derived from them: the
// backends and IR passes read these instead of overload numbers, so a wrong role is a wrong
// lookup. One check per role, over every texture overload of the table (the table is data;
// these are its rules), plus the consumers that derive behaviour from a form.
#include "ir/builtins.h"
#include "ir/passes/shadow_samplers.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace {

using cgc::ir::BuiltinFn;
using cgc::ir::BuiltinInfo;
using cgc::ir::builtinInfo;
using cgc::ir::BuiltinSignature;
using cgc::ir::LaneRole;
using cgc::ir::SamplerDim;
using cgc::ir::TextureForm;
using cgc::ir::TextureRole;
using cgc::ir::TypePattern;

// Calls `check(info, overload index, signature, form)` for every overload taking a sampler.
void forEachTextureOverload(
    const std::function<void(const BuiltinInfo&, int, const BuiltinSignature&, const TextureForm&)>&
        check) {
    for (size_t i = 0; i < static_cast<size_t>(BuiltinFn::Count); ++i) {
        const BuiltinInfo& info = builtinInfo(static_cast<BuiltinFn>(i));
        for (size_t o = 0; o < info.overloads.size(); ++o) {
            const BuiltinSignature& sig = info.overloads[o];
            if (!sig.texture) continue;
            check(info, static_cast<int>(o), sig, *sig.texture);
        }
    }
}

std::string where(const BuiltinInfo& info, int overload) {
    return std::string(info.name) + "#" + std::to_string(overload);
}

int vectorSize(const TypePattern& p) {
    if (p.dims == 0) return 1;
    return p.dims == 1 && p.dim[0] >= '1' && p.dim[0] <= '4' ? p.dim[0] - '0' : 0;
}

// How many coordinates a texture of this dimension is addressed with (the layer apart).
int coordinatesOf(SamplerDim d) {
    switch (d) {
    case SamplerDim::Dim1D:
    case SamplerDim::Dim1DArray:
    case SamplerDim::Buffer:
        return 1;
    case SamplerDim::Dim2D:
    case SamplerDim::Rect:
    case SamplerDim::Dim2DArray:
    case SamplerDim::Dim2DMS:
    case SamplerDim::Dim2DMSArray:
        return 2;
    case SamplerDim::Dim3D:
    case SamplerDim::Cube:
    case SamplerDim::CubeArray:
        return 3;
    case SamplerDim::Generic:
        break;
    }
    return 0;
}

bool arrayedDim(SamplerDim d) {
    return d == SamplerDim::Dim1DArray || d == SamplerDim::Dim2DArray ||
           d == SamplerDim::CubeArray || d == SamplerDim::Dim2DMSArray;
}

TEST(TextureForm, EverySamplerOverloadHasAFormAndEveryOtherParameterARole) {
    int forms = 0;
    for (size_t i = 0; i < static_cast<size_t>(BuiltinFn::Count); ++i) {
        const BuiltinInfo& info = builtinInfo(static_cast<BuiltinFn>(i));
        for (size_t o = 0; o < info.overloads.size(); ++o) {
            const BuiltinSignature& sig = info.overloads[o];
            bool sampler = !sig.params.empty() && sig.params[0].base == TypePattern::Base::Sampler;
            EXPECT_EQ(sampler, sig.texture.has_value()) << where(info, int(o));
            for (size_t p = 0; p < sig.params.size(); ++p) {
                bool needsRole = sampler && p > 0;
                EXPECT_EQ(needsRole, sig.params[p].role != TextureRole::None)
                    << where(info, int(o)) << " parameter " << p;
            }
            if (sampler) {
                ++forms;
                EXPECT_NE(sig.texture->dim, SamplerDim::Generic) << where(info, int(o));
            }
        }
    }
    EXPECT_GE(forms, 130); // the texture section of builtins.def
}

// coords: the leading lanes are the coordinates, as many as the dimension has; the layer (only
// for array textures) follows them, then a compare value; a projective divisor is the last.
TEST(TextureForm, CoordsLanesFollowTheDimension) {
    forEachTextureOverload(
        [](const BuiltinInfo& info, int o, const BuiltinSignature& sig, const TextureForm& f) {
            std::string at = where(info, o);
            if (f.sizeQuery) {
                EXPECT_EQ(f.coords, -1) << at;
                EXPECT_EQ(sig.result.base, TypePattern::Base::Int) << at;
                return;
            }
            ASSERT_EQ(f.coords, 1) << at; // right after the sampler
            const TypePattern& c = sig.params[size_t(f.coords)];
            EXPECT_EQ(int(c.lanes.size()), vectorSize(c)) << at;
            EXPECT_EQ(f.coordCount, coordinatesOf(f.dim)) << at;
            for (int l = 0; l < f.coordCount; ++l) EXPECT_EQ(f.position[size_t(l)], l) << at;
            EXPECT_EQ(f.arrayed(), arrayedDim(f.dim)) << at;
            if (f.arrayed()) {
                EXPECT_EQ(f.layerLane, f.coordCount) << at;
                EXPECT_EQ(f.position.size(), size_t(f.coordCount + 1)) << at;
            } else {
                EXPECT_EQ(f.position.size(), size_t(f.coordCount)) << at;
            }
            if (f.projective()) {
                EXPECT_EQ(f.divisorLane, int(c.lanes.size()) - 1) << at;
            }
        });
}

// depth_ref: a compare value sits right after the position, and only float-result overloads
// (builtins.def `f`, not `t`) compare: an integer texture has no depth.
TEST(TextureForm, DepthRefIsPresentOnlyForFloatResultOverloads) {
    int compares = 0;
    forEachTextureOverload(
        [&](const BuiltinInfo& info, int o, const BuiltinSignature& sig, const TextureForm& f) {
            std::string at = where(info, o);
            if (f.sizeQuery) {
                EXPECT_FALSE(f.compares()) << at;
                return;
            }
            EXPECT_EQ(f.compares(), !sig.result.texel) << at;
            if (f.depthRefLane >= 0) {
                ++compares;
                EXPECT_EQ(f.depthRefLane, int(f.position.size())) << at;
                EXPECT_FALSE(f.fetch) << at;
            }
            // Z (compare only on a depth sampler): tex2Dproj / texRECTproj(s, float4) alone.
            if (f.depthRefIfShadow) {
                EXPECT_TRUE(f.projective()) << at;
                EXPECT_TRUE(f.dim == SamplerDim::Dim2D || f.dim == SamplerDim::Rect) << at;
            }
        });
    EXPECT_GT(compares, 30);
}

// depth_ref as its own parameter: a float scalar after the coordinates, where the coordinate
// has no lane left for it (texCUBEARRAY(s, float4, float compare): xyz direction, w cube).
TEST(TextureForm, SeparateDepthRefIsAFloatForFullCoordinates) {
    int separate = 0;
    forEachTextureOverload(
        [&](const BuiltinInfo& info, int o, const BuiltinSignature& sig, const TextureForm& f) {
            if (f.depthRef < 0) return;
            ++separate;
            std::string at = where(info, o);
            const TypePattern& p = sig.params[size_t(f.depthRef)];
            EXPECT_EQ(p.base, TypePattern::Base::Float) << at;
            EXPECT_EQ(p.dims, 0) << at;
            EXPECT_EQ(f.depthRefLane, -1) << at;
            EXPECT_EQ(f.position.size(), sig.params[size_t(f.coords)].lanes.size()) << at;
            EXPECT_FALSE(sig.result.texel) << at;
        });
    EXPECT_EQ(separate, 1); // texCUBEARRAY's compare form
    int o = cgc::ir::findTextureOverload(BuiltinFn::TexCUBEArray, true, false);
    ASSERT_GE(o, 0);
    EXPECT_EQ(cgc::ir::passes::builtinSamplerUse(BuiltinFn::TexCUBEArray, o),
              cgc::ir::passes::SamplerUse::Compare);
}

// ddx / ddy: both or neither, float vectors of the coordinates' size, never with a level or
// bias.
TEST(TextureForm, DdxDdyMatchTheCoordinateDimension) {
    int gradients = 0;
    forEachTextureOverload(
        [&](const BuiltinInfo& info, int o, const BuiltinSignature& sig, const TextureForm& f) {
            std::string at = where(info, o);
            EXPECT_EQ(f.ddx >= 0, f.ddy >= 0) << at;
            if (!f.gradient()) return;
            ++gradients;
            EXPECT_EQ(f.ddy, f.ddx + 1) << at;
            for (int p : {f.ddx, f.ddy}) {
                const TypePattern& d = sig.params[size_t(p)];
                EXPECT_EQ(d.base, TypePattern::Base::Float) << at;
                EXPECT_EQ(vectorSize(d), f.coordCount) << at;
            }
            EXPECT_FALSE(f.explicitLevel() || f.biased() || f.projective() || f.fetch) << at;
        });
    EXPECT_GE(gradients, 20);
}

// level / bias: packed in .w of a 4-lane coordinate (Cg's tex*lod / tex*bias / fetches), or a
// separate float (cube arrays, whose .w is the layer) or int (size queries) parameter.
TEST(TextureForm, LevelAndBiasLanesAreW) {
    forEachTextureOverload(
        [](const BuiltinInfo& info, int o, const BuiltinSignature& sig, const TextureForm& f) {
            std::string at = where(info, o);
            for (int lane : {f.levelLane, f.biasLane}) {
                if (lane < 0) continue;
                EXPECT_EQ(lane, 3) << at;
                EXPECT_EQ(vectorSize(sig.params[size_t(f.coords)]), 4) << at;
            }
            EXPECT_FALSE(f.levelLane >= 0 && f.biasLane >= 0) << at;
            if (f.level >= 0 && !f.sizeQuery) {
                EXPECT_EQ(f.dim, SamplerDim::CubeArray) << at;
                EXPECT_EQ(sig.params[size_t(f.level)].base, TypePattern::Base::Float) << at;
            }
            if (f.sizeQuery && f.level >= 0) {
                EXPECT_EQ(sig.params[size_t(f.level)].base, TypePattern::Base::Int) << at;
            }
            if (f.bias >= 0) {
                EXPECT_EQ(f.dim, SamplerDim::CubeArray) << at;
            }
            // A bias needs implicit derivatives: fragment programs only.
            if (f.biased()) {
                EXPECT_EQ(info.stages, cgc::ir::BuiltinStages::Fragment) << at;
            }
        });
}

// offset: the last parameter, an int (vector) of the coordinates' size, and the overload is
// its offset-less twin plus the offset (the same form otherwise).
TEST(TextureForm, OffsetEndsInAnIntVectorOfTheCoordinateDimension) {
    int offsets = 0;
    forEachTextureOverload(
        [&](const BuiltinInfo& info, int o, const BuiltinSignature& sig, const TextureForm& f) {
            std::string at = where(info, o);
            if (f.offset < 0) {
                EXPECT_EQ(sig.texelOffsetBase, -1) << at;
                return;
            }
            ++offsets;
            EXPECT_EQ(f.offset, int(sig.params.size()) - 1) << at;
            const TypePattern& p = sig.params[size_t(f.offset)];
            EXPECT_EQ(p.base, TypePattern::Base::Int) << at;
            EXPECT_TRUE(p.texelOffset) << at;
            EXPECT_EQ(vectorSize(p), f.coordCount) << at;
            EXPECT_NE(f.dim, SamplerDim::Cube) << at; // GLSL and SPIR-V have no cube offsets
            EXPECT_EQ(cgc::ir::texelOffsetOperand(info.id, o), f.offset) << at;
            ASSERT_GE(sig.texelOffsetBase, 0) << at;
            const TextureForm& twin = *info.overloads[size_t(sig.texelOffsetBase)].texture;
            EXPECT_EQ(twin.offset, -1) << at;
            EXPECT_EQ(twin.position, f.position) << at;
            EXPECT_EQ(twin.depthRefLane, f.depthRefLane) << at;
            EXPECT_EQ(twin.gradient(), f.gradient()) << at;
        });
    EXPECT_GE(offsets, 50);
}

// fetch / sample: integer coordinates are unfiltered fetches; a level lane except for buffers
// and multisample textures, which take a sample index instead (or nothing).
TEST(TextureForm, FetchesHaveIntegerCoordinatesAndALevelOrASample) {
    forEachTextureOverload(
        [](const BuiltinInfo& info, int o, const BuiltinSignature& sig, const TextureForm& f) {
            std::string at = where(info, o);
            if (f.sizeQuery || !f.fetch) {
                EXPECT_EQ(f.sample, -1) << at;
                return;
            }
            EXPECT_EQ(sig.params[size_t(f.coords)].base, TypePattern::Base::Int) << at;
            bool multisample = f.dim == SamplerDim::Dim2DMS || f.dim == SamplerDim::Dim2DMSArray;
            EXPECT_EQ(f.sample >= 0, multisample) << at;
            EXPECT_EQ(f.levelLane, multisample || f.dim == SamplerDim::Buffer ? -1 : 3) << at;
            EXPECT_FALSE(f.compares() || f.gradient() || f.projective() || f.biased()) << at;
        });
}

// ShadowSamplers classifies a lookup from its form alone.
TEST(TextureForm, SamplerUseFollowsTheDepthRefRole) {
    using cgc::ir::passes::builtinSamplerUse;
    using cgc::ir::passes::SamplerUse;
    forEachTextureOverload(
        [](const BuiltinInfo& info, int o, const BuiltinSignature&, const TextureForm& f) {
            SamplerUse u = builtinSamplerUse(info.id, o);
            SamplerUse want = f.sizeQuery          ? SamplerUse::Size
                              : f.depthRefIfShadow ? SamplerUse::Either
                              : f.compares()       ? SamplerUse::Compare
                                                   : SamplerUse::Plain;
            EXPECT_EQ(u, want) << where(info, o);
        });
    EXPECT_EQ(builtinSamplerUse(BuiltinFn::Abs, 0), SamplerUse::None);
    // tex2D(s, float3) compares, tex2D(s, float2) does not, tex2Dproj(s, float4) may.
    EXPECT_EQ(builtinSamplerUse(BuiltinFn::Tex2D, 1), SamplerUse::Compare);
    EXPECT_EQ(builtinSamplerUse(BuiltinFn::Tex2D, 0), SamplerUse::Plain);
    EXPECT_EQ(builtinSamplerUse(BuiltinFn::Tex2DProj, 1), SamplerUse::Either);
}

// findTextureOverload (passes rewriting one function as another) finds the overload by shape.
TEST(TextureForm, FindTextureOverloadFindsTheOverloadOfAShape) {
    for (bool compares : {false, true})
        for (bool gradient : {false, true})
            for (bool offset : {false, true}) {
                int o = cgc::ir::findTextureOverload(BuiltinFn::Tex2D, compares, gradient, offset);
                ASSERT_GE(o, 0);
                const TextureForm& f = *cgc::ir::textureForm(BuiltinFn::Tex2D, o);
                EXPECT_EQ(f.compares(), compares);
                EXPECT_EQ(f.gradient(), gradient);
                EXPECT_EQ(f.offset >= 0, offset);
            }
    // texCUBE has no offset forms; tex2Dlod no compare one.
    EXPECT_EQ(cgc::ir::findTextureOverload(BuiltinFn::TexCUBE, false, false, true), -1);
    EXPECT_EQ(cgc::ir::findTextureOverload(BuiltinFn::Tex2DLod, true, false), -1);
    EXPECT_EQ(cgc::ir::textureForm(BuiltinFn::Abs, 0), nullptr);
    EXPECT_EQ(cgc::ir::textureForm(BuiltinFn::Tex2D, 99), nullptr);
}

// The lane letters read as documented: tex1DARRAYcmplod(s, float4) is (x, layer, compare,
// level), tex2Dproj(s, float4) (x, y, compare on a depth sampler, q).
TEST(TextureForm, LaneLettersSpellTheCgPackings) {
    const TypePattern& cmplod = builtinInfo(BuiltinFn::Tex1DArrayCmpLod).overloads[0].params[1];
    EXPECT_EQ(cmplod.role, TextureRole::Coords);
    EXPECT_EQ(cmplod.lanes, (std::vector<LaneRole>{LaneRole::Coord, LaneRole::ArrayIndex,
                                                   LaneRole::DepthRef, LaneRole::Level}));
    const TypePattern& proj = builtinInfo(BuiltinFn::Tex2DProj).overloads[1].params[1];
    EXPECT_EQ(proj.lanes, (std::vector<LaneRole>{LaneRole::Coord, LaneRole::Coord,
                                                 LaneRole::DepthRefIfShadow, LaneRole::Divisor}));
    const TextureForm& lod = *builtinInfo(BuiltinFn::TexCUBEArrayLod).overloads[0].texture;
    EXPECT_EQ(lod.level, 2);
    EXPECT_EQ(lod.layerLane, 3);
    EXPECT_EQ(builtinInfo(BuiltinFn::Tex2DMSFetch).overloads[0].texture->sample, 2);
}

} // namespace
