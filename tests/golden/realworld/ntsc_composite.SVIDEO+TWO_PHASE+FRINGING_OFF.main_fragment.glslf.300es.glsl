#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;

struct input_ {
    vec2 video_size;
    vec2 texture_size;
    vec2 output_size;
    float frame_count;
    float frame_direction;
    float frame_rotation;
};

struct data {
    vec2 tex;
    vec2 pix_no;
    float phase;
};

struct out_vertex {
    vec4 position;
    data d;
};

uniform sampler2D decal;
uniform input_ IN;
in vec4 cg_v_TEXCOORD0;
in vec4 cg_v_TEXCOORD1;
in vec4 cg_v_TEXCOORD2;
layout(location = 0) out vec4 cg_out_COLOR0;
float PI = 3.1415927;
mat3 yiq_mat = mat3(0.2989, 0.587, 0.114, 0.5959, -0.2744, -0.3216, 0.2115, -0.5229, 0.3114);
mat3 yiq2rgb_mat = mat3(1.0, 0.956, 0.621, 1.0, -0.272, -0.6474, 1.0, -1.106, 1.7046);

float cg_fmod(float x, float y) {
    return x - y * trunc(x / y);
}

vec3 rgb2yiq(vec3 col) {
    return col * yiq_mat;
}

vec3 yiq2rgb(vec3 yiq) {
    return yiq * yiq2rgb_mat;
}

vec4 main_fragment(out_vertex VAR) {
    vec3 col = texture(decal, VAR.d.tex).xyz;
    vec3 yiq = rgb2yiq(col);
    float chroma_phase = PI * (cg_fmod(VAR.d.pix_no.y, 2.0) + VAR.d.phase);
    float mod_phase = chroma_phase + VAR.d.pix_no.x * (4.0 * PI / 15.0) + 0.0;
    float i_mod;
    float q_mod = sin(mod_phase);
    i_mod = cos(mod_phase);
    yiq.yz *= vec2(i_mod, q_mod);
    mat3 mix_mat = mat3(vec3(1.0, 0.0, 0.0), vec3(0.0, 2.0 * 1.0, 0.0), vec3(0.0, 0.0, 2.0 * 1.0));
    yiq = yiq * mix_mat;
    yiq.yz *= vec2(i_mod, q_mod);
    return vec4(clamp(yiq2rgb(yiq), 0.0, 1.0), 1.0);
}

void main() {
    cg_out_COLOR0 = main_fragment(out_vertex(gl_FragCoord, data(cg_v_TEXCOORD0.xy, cg_v_TEXCOORD1.xy, cg_v_TEXCOORD2.x)));
}
