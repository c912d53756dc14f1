#version 110

struct SkinVertex {
    vec4 position;
    vec3 normal;
    vec4 tangent;
    vec4 weights;
    vec4 indices;
    vec2 uv;
};

struct SkinOut {
    vec4 hpos;
    vec4 diffuse;
    vec4 specular;
    vec2 uv;
    vec3 normal;
    vec3 tangent;
    vec3 bitangent;
    vec3 viewDir;
};

struct DirLight {
    vec3 direction;
    vec3 color;
};

uniform mat4 viewProj;
uniform vec3 eyePos;
uniform DirLight sun;
uniform vec3 bones[96];
attribute vec4 cg_in_BLENDWEIGHT;
attribute vec4 cg_in_BLENDINDICES;
attribute vec4 cg_in_TANGENT;

SkinOut skin_vs(SkinVertex IN) {
    SkinOut OUT;
    vec4 w = vec4(IN.weights.x, 1.0 - IN.weights.x, 0.0, 0.0);
    vec3 blendPalette_result[4];
    ivec4 idx = ivec4(IN.indices);
    int _t1 = idx.x * 4;
    vec3 m[4];
    m[0] = bones[_t1] * w.x;
    m[1] = bones[_t1 + 1] * w.x;
    m[2] = bones[_t1 + 2] * w.x;
    m[3] = bones[_t1 + 3] * w.x;
    int _t2 = idx.y * 4;
    m[0] = m[0] + bones[_t2] * w.y;
    m[1] = m[1] + bones[_t2 + 1] * w.y;
    m[2] = m[2] + bones[_t2 + 2] * w.y;
    m[3] = m[3] + bones[_t2 + 3] * w.y;
    blendPalette_result[0] = m[0];
    blendPalette_result[1] = m[1];
    blendPalette_result[2] = m[2];
    blendPalette_result[3] = m[3];
    vec3 skin[4];
    skin[0] = blendPalette_result[0];
    skin[1] = blendPalette_result[1];
    skin[2] = blendPalette_result[2];
    skin[3] = blendPalette_result[3];
    vec3 worldPos = skin[0] * IN.position.x + skin[1] * IN.position.y + skin[2] * IN.position.z + skin[3] * IN.position.w;
    mat3 rot = mat3(skin[0], skin[1], skin[2]);
    vec3 N = normalize(rot * IN.normal);
    vec3 T = normalize(rot * IN.tangent.xyz);
    OUT.hpos = vec4(worldPos, 1.0) * viewProj;
    OUT.uv = IN.uv;
    OUT.normal = N;
    OUT.tangent = T;
    OUT.bitangent = cross(N, T) * IN.tangent.w;
    OUT.viewDir = eyePos - worldPos;
    float ndl = clamp(dot(N, -sun.direction), 0.0, 1.0);
    OUT.diffuse = vec4(sun.color * ndl, 1.0);
    vec3 H = normalize(normalize(OUT.viewDir) - sun.direction);
    OUT.specular = vec4(sun.color * pow(clamp(dot(N, H), 0.0, 1.0), 32.0) * ((ndl > 0.0) ? 1.0 : 0.0), 0.0);
    return OUT;
}

void main() {
    SkinOut _t1 = skin_vs(SkinVertex(gl_Vertex, gl_Normal, cg_in_TANGENT, cg_in_BLENDWEIGHT, cg_in_BLENDINDICES, gl_MultiTexCoord0.xy));
    gl_Position = _t1.hpos;
    gl_FrontColor = _t1.diffuse;
    gl_FrontSecondaryColor = _t1.specular;
    gl_TexCoord[0] = vec4(_t1.uv, 0.0, 1.0);
    gl_TexCoord[1] = vec4(_t1.normal, 1.0);
    gl_TexCoord[2] = vec4(_t1.tangent, 1.0);
    gl_TexCoord[3] = vec4(_t1.bitangent, 1.0);
    gl_TexCoord[4] = vec4(_t1.viewDir, 1.0);
}
