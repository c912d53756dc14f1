#version 150

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

uniform float shrinkFactor = 0.5;
in vec4 cg_v_COLOR0[3];
in vec4 cg_v_TEXCOORD0[3];
out vec4 cg_g_COLOR0;
out vec4 cg_g_TEXCOORD0;

void gs_shrinky(vec4 position[3], vec4 color[3], vec2 uv[3]) {
    vec4 centroid_ = (position[0] + position[1] + position[2]) / 3.0;
    for (int i = 0; i < 3; i++) {
        gl_Position = mix(position[i], centroid_, shrinkFactor);
        cg_g_COLOR0 = color[i];
        cg_g_TEXCOORD0 = vec4(uv[i], 0.0, 1.0);
        EmitVertex();
    }
    EndPrimitive();
}

void main() {
    gs_shrinky(vec4[3](gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position), vec4[3](cg_v_COLOR0[0], cg_v_COLOR0[1], cg_v_COLOR0[2]), vec2[3](cg_v_TEXCOORD0[0].xy, cg_v_TEXCOORD0[1].xy, cg_v_TEXCOORD0[2].xy));
}
