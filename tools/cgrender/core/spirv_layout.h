// What a host needs to bind a SPIR-V module's resources, read from the module itself.
//
// Design note: cgrender runs two compile paths (cgc's SPIR-V, and cgc's GLSL compiled by
// glslang), whose modules lay out and name uniforms differently (cgc_Uniforms std140 vs
// glslang's default uniform block). Reading the layout back from the SPIR-V -- OpName,
// OpMemberName, Offset, ArrayStride, MatrixStride, RowMajor, DescriptorSet, Binding -- is
// exact for both by construction, so the renderer never recomputes a layout rule.
//
// Every uniform block is flattened into leaves: one per scalar, vector or matrix, named by
// its emitted path ("light.col[1]", "M"). Matrix leaves are described in **Cg terms**:
// both cgc backends store a Cg RxC matrix as R SPIR-V columns of C components (column i =
// Cg row i), so a SPIR-V matrix of N columns of M-vectors is a Cg N x M matrix here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cgrender {

enum class ScalarKind { Float, Int, UInt, Bool };

struct UniformLeaf {
    std::string path; // emitted names, dotted/indexed: "light.pos", "arr[2]", "M"
    uint32_t offset = 0;
    ScalarKind kind = ScalarKind::Float;
    int rows = 1, columns = 1;  // Cg shape: scalar 1x1, floatN 1xN, floatRxC R x C
    uint32_t matrixStride = 16; // bytes between SPIR-V columns (Cg rows) or rows if rowMajor
    bool rowMajor = false;      // SPIR-V RowMajor decoration (not emitted by cgc)
    // Byte offset of Cg element (r, c) of this leaf.
    uint32_t elementOffset(int r, int c) const;
};

struct UniformBlock {
    uint32_t set = 0, binding = 0;
    uint32_t size = 0; // bytes the block needs (end of its last leaf, rounded up to 16)
    std::vector<UniformLeaf> leaves;
};

// Buffer: a samplerBUF -- a Dim Buffer image with Sampled = 1 (cgc's SPIR-V declares the
// variable as the image itself; glslang's samplerBuffer may wrap it in a sampled image type):
// bound as a uniform texel buffer (VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER), not a combined
// image sampler.
enum class SamplerDim { Dim1D, Dim2D, Dim3D, Cube, Rect, Buffer, Other };

struct SamplerBinding {
    std::string name; // emitted name of the sampler variable
    uint32_t set = 0, binding = 0;
    SamplerDim dim = SamplerDim::Dim2D;
    bool depth = false;        // image Depth = 1: a depth-compare (shadow) lookup
    bool arrayed = false;      // image Arrayed = 1 (sampler1DArray, sampler2DArray, ...)
    bool multisampled = false; // image MS = 1
    // The image's sampled type: Float, or Int / UInt for an isampler / usampler (bound to an
    // R32G32B32A32_SINT / _UINT image).
    ScalarKind texel = ScalarKind::Float;
    // Descriptors in the binding: 1 for a sampler, the length for an array of samplers
    // (`sampler2D layers[2]`: element k is array element k of the binding).
    uint32_t count = 1;
    bool isArray = false; // declared as an array (count may still be 1)
    // A uniform texel buffer (dim == Buffer) rather than a combined image sampler.
    bool texelBuffer() const { return dim == SamplerDim::Buffer; }
};

struct ModuleLayout {
    std::vector<UniformBlock> blocks;
    std::vector<SamplerBinding> samplers;
};

// Parses the module; throws std::runtime_error on a malformed module (bad header, truncated
// instruction). Arrays are expanded element by element up to 4096 leaves per block.
ModuleLayout readModuleLayout(const std::vector<uint32_t>& words);

} // namespace cgrender
