// Filling a multisample texture (TextureKind::Tex2DMS) with chosen per-sample colours.
//
// Design note: a multisample image cannot be the destination of vkCmdCopyBufferToImage, so it
// is rendered into: a tiny built-in pipeline draws a full-screen triangle into each layer once
// per sample s with VkPipelineMultisampleStateCreateInfo::pSampleMask = 1 << s and the colour
// as a push constant. A sample mask needs no device feature, where writing every sample in
// one draw from gl_SampleID needs sampleRateShading (and a per-sample colour table); and the
// mask writes exactly the masked sample whatever the sample positions are. Where a layer's
// sample differs between texels, the draw is repeated per texel, the fragment shader
// discarding every other pixel (by gl_FragCoord). Not a 1x1 scissor: on lavapipe that also
// wrote the samples at offsets above 0.5 (4x: samples 1, 2, 3) of the pixel left of or above
// the rectangle, as if the scissor were tested against sample positions, not pixels.
#pragma once

#include "core/spirv_layout.h"
#include "core/textures.h"
#include "vulkan_context.h"

namespace cgrender {

// Creates the R32G32B32A32_SFLOAT multisample image for `data` (kind Tex2DMS), fills it and
// leaves it in SHADER_READ_ONLY_OPTIMAL; its view is 2D (2D_ARRAY when data.arrayed). `texel`
// Int / UInt (an isampler2DMS / usampler2DMS): an R32G32B32A32_SINT / _UINT image of the
// colours rounded to integers (integerTexels), drawn by an integer fragment output. Throws
// std::runtime_error naming `spec` when the device cannot have that sample count, or a colour
// is no integer of the texel kind.
GpuImage& createMultisampleTexture(VulkanContext& vk, const TextureData& data,
                                   const std::string& spec, ScalarKind texel = ScalarKind::Float);

} // namespace cgrender
