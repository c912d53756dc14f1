#version 330

uniform vec3 globalAmbient;
uniform vec3 lightColor = vec3(1.0);
uniform vec3 lightPosition;
uniform vec3 eyePosition;
uniform vec3 Ke;
uniform vec3 Ka;
uniform vec3 Kd;
uniform vec3 Ks;
uniform float shininess = 32.0;
in vec4 cg_v_TEXCOORD0;
in vec4 cg_v_TEXCOORD1;
layout(location = 0) out vec4 cg_out_COLOR0;

void C5E3f_style(vec4 position, vec3 normal, out vec4 color) {
    vec3 P = position.xyz;
    vec3 N = normalize(normal);
    vec3 emissive = Ke;
    vec3 ambient = Ka * globalAmbient;
    vec3 L = normalize(lightPosition - P);
    float diffuseLight = max(dot(N, L), 0.0);
    vec3 diffuse = Kd * lightColor * diffuseLight;
    vec3 V = normalize(eyePosition - P);
    vec3 H = normalize(L + V);
    float specularLight = pow(max(dot(N, H), 0.0), shininess);
    if (diffuseLight <= 0.0) {
        specularLight = 0.0;
    }
    vec3 specular = Ks * lightColor * specularLight;
    color.xyz = emissive + ambient + diffuse + specular;
    color.w = 1.0;
}

void main() {
    vec4 color;
    C5E3f_style(cg_v_TEXCOORD0, cg_v_TEXCOORD1.xyz, color);
    cg_out_COLOR0 = color;
}
