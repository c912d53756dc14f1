#version 110

struct NmOut {
    vec4 hpos;
    vec3 normal;
    vec3 eyePos;
    vec2 uv;
    vec4 clip;
};

uniform mat4 modelView;
uniform mat4 projection;

mat3 cg_inverse(mat3 m) {
    float c00 = m[1].y * m[2].z - m[1].z * m[2].y;
    float c01 = -(m[1].x * m[2].z - m[1].z * m[2].x);
    float c02 = m[1].x * m[2].y - m[1].y * m[2].x;
    float c10 = -(m[0].y * m[2].z - m[0].z * m[2].y);
    float c11 = m[0].x * m[2].z - m[0].z * m[2].x;
    float c12 = -(m[0].x * m[2].y - m[0].y * m[2].x);
    float c20 = m[0].y * m[1].z - m[0].z * m[1].y;
    float c21 = -(m[0].x * m[1].z - m[0].z * m[1].x);
    float c22 = m[0].x * m[1].y - m[0].y * m[1].x;
    float det = m[0].x * c00 + m[0].y * c01 + m[0].z * c02;
    vec3 _t1 = vec3(det);
    return mat3(vec3(c00, c10, c20) / _t1, vec3(c01, c11, c21) / _t1, vec3(c02, c12, c22) / _t1);
}

mat3 cg_transpose(mat3 m) {
    return mat3(vec3(m[0].x, m[1].x, m[2].x), vec3(m[0].y, m[1].y, m[2].y), vec3(m[0].z, m[1].z, m[2].z));
}

NmOut nm_vs(vec4 position, vec3 normal, vec2 uv) {
    NmOut OUT;
    vec4 ep = position * modelView;
    OUT.eyePos = ep.xyz;
    OUT.hpos = ep * projection;
    OUT.clip = OUT.hpos;
    mat3 mv3 = mat3(modelView[0].xyz, modelView[1].xyz, modelView[2].xyz);
    mat3 nmat = cg_transpose(cg_inverse(mv3));
    OUT.normal = normal * nmat;
    OUT.uv = uv;
    return OUT;
}

void main() {
    NmOut _t1 = nm_vs(gl_Vertex, gl_Normal, gl_MultiTexCoord0.xy);
    gl_Position = _t1.hpos;
    gl_TexCoord[0] = vec4(_t1.normal, 1.0);
    gl_TexCoord[1] = vec4(_t1.eyePos, 1.0);
    gl_TexCoord[2] = vec4(_t1.uv, 0.0, 1.0);
    gl_TexCoord[3] = _t1.clip;
}
