// Shared declarations of the emulator-style filters in this folder (written for the cgc
// real-world corpus in the style of libretro Cg shaders; not copied from any of them).
#ifndef RW_COMPAT_INC
#define RW_COMPAT_INC

#include "common/color.inc"

struct input
{
    float2 video_size;
    float2 texture_size;
    float2 output_size;
    float frame_count;
    float frame_direction;
    float frame_rotation;
};

#define COMPAT_IN_VERTEX float4 position : POSITION, float4 color : COLOR, \
    float2 texCoord : TEXCOORD0, uniform float4x4 modelViewProj, uniform input IN
#define COMPAT_IN_FRAGMENT uniform sampler2D decal : TEXUNIT0, uniform input IN
#define COMPAT_TEXTURE(s, c) tex2D(s, c)

#endif
