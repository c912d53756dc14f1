#version 110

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

uniform float NTSC_HUE;
uniform float NTSC_SATURATION;
uniform float NTSC_BRIGHTNESS;
uniform float NTSC_ARTIFACTING;
uniform float NTSC_FRINGING;
uniform sampler2D decal;
uniform input_ IN;
float PI = 3.1415927;
mat3 yiq_mat = mat3(0.2989, 0.587, 0.114, 0.5959, -0.2744, -0.3216, 0.2115, -0.5229, 0.3114);
mat3 yiq2rgb_mat = mat3(1.0, 0.956, 0.621, 1.0, -0.272, -0.6474, 1.0, -1.106, 1.7046);

float cg_trunc(float x) {
    return sign(x) * floor(abs(x));
}

float cg_fmod(float x, float y) {
    return x - y * cg_trunc(x / y);
}

vec3 rgb2yiq(vec3 col) {
    return col * yiq_mat;
}

vec3 yiq2rgb(vec3 yiq) {
    return yiq * yiq2rgb_mat;
}

vec4 main_fragment(out_vertex VAR) {
    vec3 col = texture2D(decal, VAR.d.tex).xyz;
    vec3 yiq = rgb2yiq(col);
    float chroma_phase = PI * (cg_fmod(VAR.d.pix_no.y, 2.0) + VAR.d.phase);
    float mod_phase = chroma_phase + VAR.d.pix_no.x * (4.0 * PI / 15.0) + NTSC_HUE;
    float i_mod;
    float q_mod = sin(mod_phase);
    i_mod = cos(mod_phase);
    yiq.yz *= vec2(i_mod, q_mod);
    mat3 mix_mat = mat3(vec3(NTSC_BRIGHTNESS, NTSC_FRINGING, NTSC_FRINGING), vec3(NTSC_ARTIFACTING, 2.0 * NTSC_SATURATION, 0.0), vec3(NTSC_ARTIFACTING, 0.0, 2.0 * NTSC_SATURATION));
    yiq = yiq * mix_mat;
    yiq.yz *= vec2(i_mod, q_mod);
    return vec4(clamp(yiq2rgb(yiq), 0.0, 1.0), 1.0);
}

void main() {
    gl_FragColor = main_fragment(out_vertex(gl_FragCoord, data(gl_TexCoord[0].xy, gl_TexCoord[1].xy, gl_TexCoord[2].x)));
}
