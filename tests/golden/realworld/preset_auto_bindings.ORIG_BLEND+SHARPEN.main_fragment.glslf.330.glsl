#version 330

struct input_ {
    vec2 video_size;
    vec2 texture_size;
    vec2 output_size;
    float frame_count;
    float frame_direction;
    float frame_rotation;
};

struct out_vertex {
    vec4 position;
    vec2 texCoord;
    vec2 texel;
    vec4 lum_weights;
    bool odd_frame;
};

uniform sampler2D decal;
uniform input_ IN;
uniform float SHARPNESS = 0.5;
uniform float ORIG_MIX = 0.25;
uniform vec2 ORIG_video_size;
uniform vec2 ORIG_texture_size;
uniform sampler2D ORIG_texture;
in vec4 cg_v_TEXCOORD2;
in vec2 cg_var_texCoord;
in vec2 cg_var_texel;
in vec4 cg_var_lum_weights;
in float cg_var_odd_frame;
layout(location = 0) out vec4 cg_out_COLOR0;

float luma(vec3 c, vec4 w) {
    return dot(c, w.xyz);
}

vec4 main_fragment(out_vertex VAR, vec2 ORIG_tex_coord) {
    vec3 c = texture(decal, VAR.texCoord).xyz;
    vec3 l = texture(decal, VAR.texCoord - vec2(VAR.texel.x, 0.0)).xyz;
    vec3 r = texture(decal, VAR.texCoord + vec2(VAR.texel.x, 0.0)).xyz;
    float edge = luma(c, VAR.lum_weights) - 0.5 * (luma(l, VAR.lum_weights) + luma(r, VAR.lum_weights));
    c += SHARPNESS * edge;
    vec2 uv = ORIG_tex_coord * (ORIG_video_size / ORIG_texture_size) * (IN.texture_size / IN.video_size);
    c = mix(c, texture(ORIG_texture, uv).xyz, ORIG_MIX);
    float dim = VAR.odd_frame ? 0.98 : 1.0;
    return vec4(clamp(c * dim * (1.0 - 0.2 * VAR.lum_weights.w), 0.0, 1.0), 1.0);
}

void main() {
    cg_out_COLOR0 = main_fragment(out_vertex(gl_FragCoord, cg_var_texCoord, cg_var_texel, cg_var_lum_weights, bool(cg_var_odd_frame)), cg_v_TEXCOORD2.xy);
}
