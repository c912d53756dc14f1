#version 330

struct input_ {
    vec2 video_size;
    vec2 texture_size;
    vec2 output_size;
    float frame_count;
    float frame_direction;
    float frame_rotation;
};

struct orig_tex {
    sampler2D texture_;
    vec2 tex_coord_scale;
};

struct out_vertex {
    vec4 position;
    vec2 texCoord;
    vec2 origCoord;
    vec2 prevCoord;
    float flicker;
};

uniform sampler2D decal;
uniform input_ IN;
uniform input_ ORIG;
uniform input_ PREV;
uniform orig_tex ORIG_TEX;
uniform sampler2D PREV_texture;
uniform sampler2D PASS1_texture;
uniform float trail_decay = 0.75;
in vec4 cg_v_TEXCOORD0;
in vec4 cg_v_TEXCOORD1;
in vec4 cg_v_TEXCOORD2;
in vec4 cg_v_TEXCOORD3;
layout(location = 0) out vec4 cg_out_COLOR0;

vec4 main_fragment(out_vertex VAR) {
    vec3 current = texture(decal, VAR.texCoord).xyz;
    vec3 orig = texture(ORIG_TEX.texture_, VAR.origCoord * ORIG_TEX.tex_coord_scale).xyz;
    vec3 res = mix(current, orig, 0.2);
    return vec4(res * VAR.flicker, (IN.frame_direction > 0.0) ? 1.0 : 0.5);
}

void main() {
    cg_out_COLOR0 = main_fragment(out_vertex(gl_FragCoord, cg_v_TEXCOORD0.xy, cg_v_TEXCOORD1.xy, cg_v_TEXCOORD2.xy, cg_v_TEXCOORD3.x));
}
