#version 330

struct vfconn {
    vec4 HPos;
    vec4 Col0;
    vec3 Tex0;
    vec3 T;
    vec3 L;
    vec3 V;
};

uniform sampler2D furNoise;
uniform sampler2D furColor;
uniform vec3 lightColor;
uniform float specExponent = 48.0;
in vec4 cg_v_COLOR0;
in vec4 cg_v_TEXCOORD0;
in vec4 cg_v_TEXCOORD1;
in vec4 cg_v_TEXCOORD2;
in vec4 cg_v_TEXCOORD3;
layout(location = 0) out vec4 cg_out_COLOR0;

vec2 strand_lighting(vec3 T, vec3 L, vec3 V, float exponent) {
    float TdotL = dot(T, L);
    float TdotV = dot(T, V);
    float sinTL = sqrt(1.0 - TdotL * TdotL);
    float sinTV = sqrt(1.0 - TdotV * TdotV);
    float diffuse = sinTL;
    float spec = pow(clamp(TdotL * TdotV + sinTL * sinTV, 0.0, 1.0), exponent);
    return vec2(diffuse, spec);
}

vec4 fur_ps(vfconn IN) {
    vec4 noise = texture(furNoise, IN.Tex0.xy);
    float h = IN.Tex0.z;
    if (h > 0.0 && noise.w < h) {
        discard;
    }
    vec3 base = texture(furColor, IN.Tex0.xy * 0.125).xyz;
    vec2 ds = strand_lighting(normalize(IN.T), normalize(IN.L), normalize(IN.V), specExponent);
    vec3 c = base * IN.Col0.xyz * (0.25 + 0.75 * ds.x) * lightColor + ds.y * 0.3 * h;
    float alpha = (h == 0.0) ? 1.0 : clamp((noise.w - h) * 4.0, 0.0, 1.0);
    return vec4(c, alpha);
}

void main() {
    cg_out_COLOR0 = fur_ps(vfconn(gl_FragCoord, cg_v_COLOR0, cg_v_TEXCOORD0.xyz, cg_v_TEXCOORD1.xyz, cg_v_TEXCOORD2.xyz, cg_v_TEXCOORD3.xyz));
}
