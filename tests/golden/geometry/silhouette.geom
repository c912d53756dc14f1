#version 150

layout(triangles_adjacency) in;
layout(triangle_strip, max_vertices = 15) out;

uniform vec3 lightPosition;
uniform mat4 viewProj;
uniform float extrude = 100.0;

float facing(vec4 a, vec4 b, vec4 c, vec3 light) {
    vec3 n = cross(b.xyz - a.xyz, c.xyz - a.xyz);
    return dot(n, light - a.xyz);
}

void gs_extrude(vec4 position[6]) {
    if (facing(position[0], position[2], position[4], lightPosition) <= 0.0) {
        return;
    }
    for (int e = 0; e < 3; e++) {
        vec4 a = position[e * 2];
        vec4 far = position[e * 2 + 1];
        vec4 b = position[(e * 2 + 2) % 6];
        if (facing(a, far, b, lightPosition) < 0.0) {
            vec3 da = normalize(a.xyz - lightPosition) * extrude;
            vec3 db = normalize(b.xyz - lightPosition) * extrude;
            gl_Position = a * viewProj;
            EmitVertex();
            gl_Position = vec4(a.xyz + da, 1.0) * viewProj;
            EmitVertex();
            gl_Position = b * viewProj;
            EmitVertex();
            gl_Position = vec4(b.xyz + db, 1.0) * viewProj;
            EmitVertex();
            EndPrimitive();
        }
    }
    for (int i = 0; i < 6; i += 2) {
        gl_Position = position[i] * viewProj;
        EmitVertex();
    }
    EndPrimitive();
}

void main() {
    gs_extrude(vec4[6](gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position, gl_in[3].gl_Position, gl_in[4].gl_Position, gl_in[5].gl_Position));
}
