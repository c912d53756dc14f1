#version 150

layout(triangles) in;
layout(line_strip, max_vertices = 6) out;

uniform mat4 modelViewProj;
uniform float length_ = 0.1;
in vec4 cg_v_TEXCOORD1[3];
out vec4 cg_g_COLOR0;

void gs_normals(vec4 position[3], vec3 normal[3]) {
    for (int i = 0; i < 3; i++) {
        gl_Position = position[i];
        cg_g_COLOR0 = vec4(1.0, 1.0, 0.0, 1.0);
        EmitVertex();
        vec4 tip = position[i] + vec4(normal[i] * length_, 0.0) * modelViewProj;
        gl_Position = tip;
        cg_g_COLOR0 = vec4(1.0, 0.0, 0.0, 1.0);
        EmitVertex();
        EndPrimitive();
    }
}

void main() {
    gs_normals(vec4[3](gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position), vec3[3](cg_v_TEXCOORD1[0].xyz, cg_v_TEXCOORD1[1].xyz, cg_v_TEXCOORD1[2].xyz));
}
