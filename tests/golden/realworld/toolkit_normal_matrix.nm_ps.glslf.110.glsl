#version 110

struct NmOut {
    vec4 hpos;
    vec3 normal;
    vec3 eyePos;
    vec2 uv;
    vec4 clip;
};

uniform mat4 projection;
uniform sampler2D detail;
uniform mat2 uvTransform;
uniform vec3 lightEye;

mat4 cg_inverse(mat4 m) {
    float c00 = m[1].y * (m[2].z * m[3].w - m[2].w * m[3].z) - m[1].z * (m[2].y * m[3].w - m[2].w * m[3].y) + m[1].w * (m[2].y * m[3].z - m[2].z * m[3].y);
    float c01 = -(m[1].x * (m[2].z * m[3].w - m[2].w * m[3].z) - m[1].z * (m[2].x * m[3].w - m[2].w * m[3].x) + m[1].w * (m[2].x * m[3].z - m[2].z * m[3].x));
    float c02 = m[1].x * (m[2].y * m[3].w - m[2].w * m[3].y) - m[1].y * (m[2].x * m[3].w - m[2].w * m[3].x) + m[1].w * (m[2].x * m[3].y - m[2].y * m[3].x);
    float c03 = -(m[1].x * (m[2].y * m[3].z - m[2].z * m[3].y) - m[1].y * (m[2].x * m[3].z - m[2].z * m[3].x) + m[1].z * (m[2].x * m[3].y - m[2].y * m[3].x));
    float c10 = -(m[0].y * (m[2].z * m[3].w - m[2].w * m[3].z) - m[0].z * (m[2].y * m[3].w - m[2].w * m[3].y) + m[0].w * (m[2].y * m[3].z - m[2].z * m[3].y));
    float c11 = m[0].x * (m[2].z * m[3].w - m[2].w * m[3].z) - m[0].z * (m[2].x * m[3].w - m[2].w * m[3].x) + m[0].w * (m[2].x * m[3].z - m[2].z * m[3].x);
    float c12 = -(m[0].x * (m[2].y * m[3].w - m[2].w * m[3].y) - m[0].y * (m[2].x * m[3].w - m[2].w * m[3].x) + m[0].w * (m[2].x * m[3].y - m[2].y * m[3].x));
    float c13 = m[0].x * (m[2].y * m[3].z - m[2].z * m[3].y) - m[0].y * (m[2].x * m[3].z - m[2].z * m[3].x) + m[0].z * (m[2].x * m[3].y - m[2].y * m[3].x);
    float c20 = m[0].y * (m[1].z * m[3].w - m[1].w * m[3].z) - m[0].z * (m[1].y * m[3].w - m[1].w * m[3].y) + m[0].w * (m[1].y * m[3].z - m[1].z * m[3].y);
    float c21 = -(m[0].x * (m[1].z * m[3].w - m[1].w * m[3].z) - m[0].z * (m[1].x * m[3].w - m[1].w * m[3].x) + m[0].w * (m[1].x * m[3].z - m[1].z * m[3].x));
    float c22 = m[0].x * (m[1].y * m[3].w - m[1].w * m[3].y) - m[0].y * (m[1].x * m[3].w - m[1].w * m[3].x) + m[0].w * (m[1].x * m[3].y - m[1].y * m[3].x);
    float c23 = -(m[0].x * (m[1].y * m[3].z - m[1].z * m[3].y) - m[0].y * (m[1].x * m[3].z - m[1].z * m[3].x) + m[0].z * (m[1].x * m[3].y - m[1].y * m[3].x));
    float c30 = -(m[0].y * (m[1].z * m[2].w - m[1].w * m[2].z) - m[0].z * (m[1].y * m[2].w - m[1].w * m[2].y) + m[0].w * (m[1].y * m[2].z - m[1].z * m[2].y));
    float c31 = m[0].x * (m[1].z * m[2].w - m[1].w * m[2].z) - m[0].z * (m[1].x * m[2].w - m[1].w * m[2].x) + m[0].w * (m[1].x * m[2].z - m[1].z * m[2].x);
    float c32 = -(m[0].x * (m[1].y * m[2].w - m[1].w * m[2].y) - m[0].y * (m[1].x * m[2].w - m[1].w * m[2].x) + m[0].w * (m[1].x * m[2].y - m[1].y * m[2].x));
    float c33 = m[0].x * (m[1].y * m[2].z - m[1].z * m[2].y) - m[0].y * (m[1].x * m[2].z - m[1].z * m[2].x) + m[0].z * (m[1].x * m[2].y - m[1].y * m[2].x);
    float det = m[0].x * c00 + m[0].y * c01 + m[0].z * c02 + m[0].w * c03;
    vec4 _t1 = vec4(det);
    return mat4(vec4(c00, c10, c20, c30) / _t1, vec4(c01, c11, c21, c31) / _t1, vec4(c02, c12, c22, c32) / _t1, vec4(c03, c13, c23, c33) / _t1);
}

mat2 cg_inverse(mat2 m) {
    float c00 = m[1].y;
    float c01 = -m[1].x;
    float c10 = -m[0].y;
    float c11 = m[0].x;
    float det = m[0].x * c00 + m[0].y * c01;
    vec2 _t1 = vec2(det);
    return mat2(vec2(c00, c10) / _t1, vec2(c01, c11) / _t1);
}

vec4 nm_ps(NmOut IN) {
    mat4 invProj = cg_inverse(projection);
    vec4 ndc = vec4(IN.clip.xyz / IN.clip.w, 1.0);
    vec4 rec = ndc * invProj;
    vec3 P = rec.xyz / rec.w;
    float err = length(P - IN.eyePos);
    vec2 uv = IN.uv * cg_inverse(uvTransform);
    vec3 N = normalize(IN.normal);
    vec3 L = normalize(lightEye - P);
    vec3 c = texture2D(detail, uv).xyz * clamp(dot(N, L), 0.0, 1.0);
    return vec4(c, clamp(1.0 - err, 0.0, 1.0));
}

void main() {
    gl_FragColor = nm_ps(NmOut(gl_FragCoord, gl_TexCoord[0].xyz, gl_TexCoord[1].xyz, gl_TexCoord[2].xy, gl_TexCoord[3]));
}
