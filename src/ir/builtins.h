// Ids and parsed signatures of the Cg standard library (data in builtins.def).
#pragma once

#include "types.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cgc::ir {

enum class BuiltinFn : uint16_t {
#define CG_BUILTIN(id, name, stages, sigs) id,
#include "builtins.def"
#undef CG_BUILTIN
    Count
};

enum class BuiltinStages : uint8_t { Any, Vertex, Fragment };

// What a texture function's parameter means (builtins.def `:role`; Tint's parameter names).
// Coords: the parameter carries the coordinates, lane by lane (TypePattern::lanes).
enum class TextureRole : uint8_t {
    None, // not a texture parameter (the sampler, or a non-texture function)
    Coords,
    DepthRef,
    Ddx,
    Ddy,
    Level,
    Bias,
    Offset,
    Sample,
};

// What one lane of a Coords parameter carries (builtins.def lane letters, the Cg Users Manual's
// names: s coordinate, z compare value, q projective divisor).
enum class LaneRole : uint8_t {
    Unused,           // `_`
    Coord,            // `s`: a texture coordinate (integer texel coordinate in fetches)
    ArrayIndex,       // `a`: the layer of an array texture
    DepthRef,         // `z`: the shadow-compare value
    DepthRefIfShadow, // `Z`: the compare value, read only when the sampler is a depth one
    Divisor,          // `q`: the projective divisor
    Level,            // `l`: the level of detail
    Bias,             // `b`: the level-of-detail bias
};

// One parameter or return type pattern of a signature, parsed from the .def text.
struct TypePattern {
    enum class Base : uint8_t { Float, Int, Bool, Void, Sampler, UInt } base = Base::Float;
    // Shape: 0 dims = scalar; 1 = vector; 2 = matrix. Each dim is a fixed size (1-4) or
    // a generic letter ('N', 'R', 'C', 'K') shared across the signature.
    int dims = 0;
    char dim[2] = {0, 0};
    std::string sampler; // "1D", "2D", "3D", "CUBE", "RECT"
    bool isOut = false;
    // A texel offset (role `offset`, builtins.def): a scalar int or an int vector of this
    // pattern's size, a compile-time constant in kMinTexelOffset..kMaxTexelOffset.
    bool texelOffset = false;
    // Texture parameters: the role, and for Coords one LaneRole per lane (a scalar: one).
    // Overload resolution ignores both.
    TextureRole role = TextureRole::None;
    std::vector<LaneRole> lanes;
    // Float only: the result of a texture lookup, int or uint for an integer sampler
    // (builtins.def `t`).
    bool texel = false;
    // Float only: 0 = any float kind (instantiated at the arguments' promoted kind),
    // 'F' = float, 'h' = half.
    char floatKind = 0;
};

// A texture function overload's shape, derived once from its parameters' roles: what the
// backends and IR passes read instead of overload numbers. Parameter indices count the
// sampler (0); lane indices are lanes of the coordinate parameter; -1 = absent.
struct TextureForm {
    SamplerDim dim = SamplerDim::Generic;
    int coords = -1;               // the Coords parameter (absent: size queries)
    std::vector<int> position;     // the coordinate lanes, then the layer lane (arrays)
    int coordCount = 0;            // coordinate lanes (s) among them
    int layerLane = -1;            // the array layer
    int depthRefLane = -1;         // the compare value (also where DepthRefIfShadow)
    bool depthRefIfShadow = false; // it compares only on a depth sampler (tex2Dproj(s, float4))
    int divisorLane = -1;          // projective lookups
    int levelLane = -1, biasLane = -1;
    int depthRef = -1, level = -1, bias = -1; // the same as separate parameters
    int ddx = -1, ddy = -1;                   // explicit derivatives
    int offset = -1;                          // a texel offset
    int sample = -1;                          // a multisample index
    bool fetch = false;     // integer texel coordinates (tex*fetch, texBUF, multisample)
    bool sizeQuery = false; // no coordinates: tex*size

    bool compares() const { return depthRefLane >= 0 || depthRef >= 0; }
    bool projective() const { return divisorLane >= 0; }
    bool gradient() const { return ddx >= 0; }
    bool arrayed() const { return layerLane >= 0; }
    bool explicitLevel() const { return levelLane >= 0 || level >= 0; }
    bool biased() const { return biasLane >= 0 || bias >= 0; }
};

struct BuiltinSignature {
    TypePattern result;
    std::vector<TypePattern> params;
    // An overload ending in a texel offset: the index of its twin without the offset (the
    // same result and leading parameters); -1 for any other overload.
    int texelOffsetBase = -1;
    // Overloads taking a sampler: their TextureForm.
    std::optional<TextureForm> texture;
};

// The portable texel offset range (GLSL's minimum MIN/MAX_PROGRAM_TEXEL_OFFSET, Vulkan's
// minimum minTexelOffset/maxTexelOffset).
constexpr int kMinTexelOffset = -8;
constexpr int kMaxTexelOffset = 7;

struct BuiltinInfo {
    BuiltinFn id;
    const char* name;
    BuiltinStages stages;
    std::vector<BuiltinSignature> overloads;
};

const BuiltinInfo& builtinInfo(BuiltinFn fn);
// All functions named `name` (one BuiltinInfo per Cg name); null if none.
const BuiltinInfo* findBuiltin(std::string_view name);
const char* builtinName(BuiltinFn fn);
// The TextureForm of an overload taking a sampler; null for any other (or out of range).
const TextureForm* textureForm(BuiltinFn fn, int overload);
// The overload of texture function fn that compares (or not), has explicit derivatives (or
// not) and a texel offset (or not); -1 when fn has none such. For passes that rewrite one
// texture function as another.
int findTextureOverload(BuiltinFn fn, bool compares, bool gradient, bool offset = false);
// The operand index of the texel offset of a builtin call of this overload, or -1.
int texelOffsetOperand(BuiltinFn fn, int overload);
class Instruction;
// Why a builtin call's texel offset cannot be emitted (not an IR constant, or outside
// kMinTexelOffset..kMaxTexelOffset), or empty. Lowering reports such offsets first (C1073);
// the backends check again for modules built through the IR API.
std::string texelOffsetProblem(const Instruction& builtinCall);

// The prefixed texture functions of the fp30/fp40-era profiles (Cg Users Manual: "versions of
// the texture functions prefixed with h4, such as h4tex2D(), that return half4 values and
// prefixed with x4 ... that return fixed4 values"; and the f1..f4 / h1..h3 / x1..x3 forms of
// those libraries, e.g. f2texRECT): <kind><lanes><texture function>, meaning the texture
// function's float4 result, its first `lanes` components, as float (f), half (h) or fixed (x).
// `base` is null when `name` is no such alias.
struct BuiltinAlias {
    const BuiltinInfo* base = nullptr;
    char kind = 'f'; // 'f', 'h', 'x'
    int lanes = 4;   // 1-4
};
BuiltinAlias findBuiltinAlias(std::string_view name);

} // namespace cgc::ir
