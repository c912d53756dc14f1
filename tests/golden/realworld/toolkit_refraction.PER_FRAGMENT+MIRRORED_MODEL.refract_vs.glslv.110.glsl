#version 110

struct VOut {
    vec4 oPosition;
    float reflectionFactor;
    vec3 R;
    vec3 TRed;
    vec3 TGreen;
    vec3 TBlue;
    vec3 N;
    vec3 I;
};

uniform vec3 fresnelParams;
uniform vec3 etaRatio;
uniform vec3 eyePositionW;
uniform mat4 modelViewProj;
uniform mat4 modelToWorld;

float cg_determinant(mat3 m) {
    return m[0].x * (m[1].y * m[2].z - m[1].z * m[2].y) - m[0].y * (m[1].x * m[2].z - m[1].z * m[2].x) + m[0].z * (m[1].x * m[2].y - m[1].y * m[2].x);
}

mat3 inverse_transpose(mat3 m) {
    float det = cg_determinant(m);
    mat3 cof;
    cof[0] = cross(m[1], m[2]);
    cof[1] = cross(m[2], m[0]);
    cof[2] = cross(m[0], m[1]);
    return cof / det;
}

VOut refract_vs(vec4 position, vec3 normal) {
    VOut OUT;
    OUT.oPosition = position * modelViewProj;
    vec3 positionW = (position * modelToWorld).xyz;
    mat3 nm = inverse_transpose(mat3(modelToWorld[0].xyz, modelToWorld[1].xyz, modelToWorld[2].xyz));
    vec3 N = normalize(normal * nm);
    vec3 I = normalize(positionW - eyePositionW);
    OUT.R = reflect(I, N);
    OUT.TRed = refract(I, N, etaRatio.x);
    OUT.TGreen = refract(I, N, etaRatio.y);
    OUT.TBlue = refract(I, N, etaRatio.z);
    OUT.reflectionFactor = fresnelParams.x + fresnelParams.y * pow(1.0 + dot(I, N), fresnelParams.z);
    OUT.N = N;
    OUT.I = I;
    return OUT;
}

void main() {
    VOut _t1 = refract_vs(gl_Vertex, gl_Normal);
    gl_Position = _t1.oPosition;
    gl_FrontColor = vec4(_t1.reflectionFactor, 0.0, 0.0, 1.0);
    gl_TexCoord[0] = vec4(_t1.R, 1.0);
    gl_TexCoord[1] = vec4(_t1.TRed, 1.0);
    gl_TexCoord[2] = vec4(_t1.TGreen, 1.0);
    gl_TexCoord[3] = vec4(_t1.TBlue, 1.0);
    gl_TexCoord[4] = vec4(_t1.N, 1.0);
    gl_TexCoord[5] = vec4(_t1.I, 1.0);
}
