#version 330

struct fragout {
    vec4 col;
    float depth;
};

struct v2g {
    vec4 position;
    vec4 color;
    vec2 uv;
    vec3 normal;
};

uniform sampler2D decal;
uniform float exposure = 1.5;
in vec4 cg_v_COLOR0;
in vec4 cg_v_TEXCOORD0;
in vec4 cg_v_TEXCOORD1;
layout(location = 0) out vec4 cg_out_COLOR0;

vec3 toneMap(vec3 c) {
    return c / (1.0 + c);
}

fragout shrinky_fs(v2g IN) {
    fragout OUT;
    vec4 texel = texture(decal, IN.uv);
    vec3 lit = toneMap(texel.xyz * IN.color.xyz * exposure);
    lit *= 0.75 + 0.25 * abs(normalize(IN.normal));
    OUT.col = vec4(lit, texel.w * IN.color.w);
    OUT.depth = 0.5;
    return OUT;
}

void main() {
    fragout _t1 = shrinky_fs(v2g(gl_FragCoord, cg_v_COLOR0, cg_v_TEXCOORD0.xy, cg_v_TEXCOORD1.xyz));
    cg_out_COLOR0 = _t1.col;
    gl_FragDepth = _t1.depth;
}
