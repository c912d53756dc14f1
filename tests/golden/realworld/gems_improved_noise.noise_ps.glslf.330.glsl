#version 330

struct NoiseOut {
    vec4 hpos;
    vec3 objPos;
    float disp;
};

uniform sampler2D permTexture;
uniform sampler1D gradTexture;
uniform float lacunarity = 2.0;
uniform float gain = 0.5;
in vec4 cg_v_TEXCOORD0;
in vec4 cg_v_TEXCOORD1;
layout(location = 0) out vec4 cg_out_COLOR0;

vec3 cg_fmod(vec3 x, vec3 y) {
    return x - y * trunc(x / y);
}

vec3 fade(vec3 t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

vec4 perm2d(sampler2D permTexture_1, vec2 p) {
    return texture(permTexture_1, p);
}

float gradperm(sampler1D gradTexture_1, float x, vec3 p) {
    return dot(texture(gradTexture_1, x).xyz * 2.0 - 1.0, p);
}

float inoise(vec3 p, sampler2D permTexture_1, sampler1D gradTexture_1) {
    vec3 P = cg_fmod(floor(p), vec3(256.0));
    p -= floor(p);
    vec3 f = fade(p);
    P /= 256.0;
    float one = 1.0 / 256.0;
    vec4 AA = perm2d(permTexture_1, P.xy) + P.z;
    return mix(mix(mix(gradperm(gradTexture_1, AA.x, p), gradperm(gradTexture_1, AA.z, p + vec3(-1.0, 0.0, 0.0)), f.x), mix(gradperm(gradTexture_1, AA.y, p + vec3(0.0, -1.0, 0.0)), gradperm(gradTexture_1, AA.w, p + vec3(-1.0, -1.0, 0.0)), f.x), f.y), mix(mix(gradperm(gradTexture_1, AA.x + one, p + vec3(0.0, 0.0, -1.0)), gradperm(gradTexture_1, AA.z + one, p + vec3(-1.0, 0.0, -1.0)), f.x), mix(gradperm(gradTexture_1, AA.y + one, p + vec3(0.0, -1.0, -1.0)), gradperm(gradTexture_1, AA.w + one, p + -1.0), f.x), f.y), f.z);
}

vec4 noise_ps(NoiseOut IN) {
    float freq = 1.0;
    float amp = 0.5;
    float sum = 0.0;
    for (int i = 0; i < 4; i++) {
        float n = inoise(IN.objPos * freq, permTexture, gradTexture);
        sum += n * amp;
        freq *= lacunarity;
        amp *= gain;
    }
    vec3 marble = mix(vec3(0.2, 0.1, 0.05), vec3(0.9, 0.85, 0.7), 0.5 + 0.5 * sin(IN.objPos.x * 4.0 + sum * 8.0));
    return vec4(marble + IN.disp, 1.0);
}

void main() {
    cg_out_COLOR0 = noise_ps(NoiseOut(gl_FragCoord, cg_v_TEXCOORD0.xyz, cg_v_TEXCOORD1.x));
}
