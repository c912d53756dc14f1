// Ids and parsed signatures of the Cg standard library (data in builtins.def).
#pragma once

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

// One parameter or return type pattern of a signature, parsed from the .def text.
struct TypePattern {
    enum class Base : uint8_t { Float, Int, Bool, Void, Sampler, UInt } base = Base::Float;
    // Shape: 0 dims = scalar; 1 = vector; 2 = matrix. Each dim is a fixed size (1-4) or
    // a generic letter ('N', 'R', 'C', 'K') shared across the signature.
    int dims = 0;
    char dim[2] = {0, 0};
    std::string sampler; // "1D", "2D", "3D", "CUBE", "RECT"
    bool isOut = false;
    // A texel offset (prefix `k`, builtins.def): a scalar int or an int vector of this
    // pattern's size, a compile-time constant in kMinTexelOffset..kMaxTexelOffset.
    bool texelOffset = false;
    // Float only: the result of a texture lookup, int or uint for an integer sampler
    // (builtins.def `t`).
    bool texel = false;
    // Float only: 0 = any float kind (instantiated at the arguments' promoted kind),
    // 'F' = float, 'h' = half.
    char floatKind = 0;
};

struct BuiltinSignature {
    TypePattern result;
    std::vector<TypePattern> params;
    // An overload ending in a texel offset: the index of its twin without the offset (the
    // same result and leading parameters); -1 for any other overload.
    int texelOffsetBase = -1;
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
// For an overload ending in a texel offset: its offset-less twin (lowerings are written for
// those and add the offset); any other overload: itself.
int withoutTexelOffset(BuiltinFn fn, int overload);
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
