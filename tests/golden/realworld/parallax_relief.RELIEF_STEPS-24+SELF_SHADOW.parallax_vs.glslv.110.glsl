#version 110

struct VsIn {
    vec4 pos;
    vec3 normal;
    vec3 tangent;
    vec3 binormal;
    vec2 uv;
};

struct VsOut {
    vec4 hpos;
    vec2 uv;
    vec3 viewTS;
    vec3 lightTS;
};

uniform mat4 mvp;
uniform vec3 objEye;
uniform vec3 objLight;
attribute vec3 cg_in_TANGENT;
attribute vec3 cg_in_BINORMAL;

mat3 cg_transpose(mat3 m) {
    return mat3(vec3(m[0].x, m[1].x, m[2].x), vec3(m[0].y, m[1].y, m[2].y), vec3(m[0].z, m[1].z, m[2].z));
}

VsOut parallax_vs(VsIn IN) {
    VsOut OUT;
    OUT.hpos = IN.pos * mvp;
    OUT.uv = IN.uv;
    mat3 tbn = mat3(IN.tangent, IN.binormal, IN.normal);
    OUT.viewTS = (objEye - IN.pos.xyz) * tbn;
    OUT.lightTS = (objLight - IN.pos.xyz) * cg_transpose(cg_transpose(tbn));
    return OUT;
}

void main() {
    VsOut _t1 = parallax_vs(VsIn(gl_Vertex, gl_Normal, cg_in_TANGENT, cg_in_BINORMAL, gl_MultiTexCoord0.xy));
    gl_Position = _t1.hpos;
    gl_TexCoord[0] = vec4(_t1.uv, 0.0, 1.0);
    gl_TexCoord[1] = vec4(_t1.viewTS, 1.0);
    gl_TexCoord[2] = vec4(_t1.lightTS, 1.0);
}
