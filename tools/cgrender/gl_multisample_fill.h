// Multisample textures on the GL path (sampler2DMS, sampler2DMSARRAY, samplerRBUF): the
// counterpart of multisample_fill.h for OpenGL.
//
// Design note: GL cannot upload texels into a multisample texture either, so, as on Vulkan,
// each sample is drawn: the texels go to an ordinary 2D array texture (layer l * S + s holds
// sample s of layer l), and one full-screen triangle per (layer, sample) with
// glSampleMaski(1 << s) copies that layer into sample s of the multisample texture. A
// fragment covers every sample of its pixel, and the mask leaves all but one untouched.
#pragma once

#include "core/spirv_layout.h"
#include "core/textures.h"
#include "gl_context.h"

namespace cgrender {

// A GL_TEXTURE_2D_MULTISAMPLE (or _ARRAY when data.arrayed) holding data's samples; `texels`
// is data.texels, or its integer words for an isampler / usampler (`texel` Int / UInt).
// Throws std::runtime_error when the driver refuses the sample count or format. Leaves the
// framebuffer binding at 0 and the program unbound.
GLuint createGlMultisampleTexture(const TextureData& data, ScalarKind texel, const void* texels);

} // namespace cgrender
