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

float cg_determinant(mat3 m) {
    return m[0].x * (m[1].y * m[2].z - m[1].z * m[2].y) - m[0].y * (m[1].x * m[2].z - m[1].z * m[2].x) + m[0].z * (m[1].x * m[2].y - m[1].y * m[2].x);
}

NmOut nm_vs(vec4 position, vec3 normal, vec2 uv) {
    NmOut OUT;
    vec4 ep = position * modelView;
    OUT.eyePos = ep.xyz;
    OUT.hpos = ep * projection;
    OUT.clip = OUT.hpos;
    mat3 mv3 = mat3(modelView[0].xyz, modelView[1].xyz, modelView[2].xyz);
    float _t1 = pow(abs(cg_determinant(mv3)), 1.0 / 3.0);
    mat3 nmat = mv3 / _t1;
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
