#version 150

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

struct G2F {
    vec4 pos;
    vec4 color;
};

in vec4 cg_v_COLOR0[3];
out vec4 cg_g_COLOR0;

void emitAll(vec4 p[3], vec4 c) {
    for (int i = 0; i < 3; i++) {
        G2F o;
        o.pos = p[i];
        o.color = c;
        gl_Position = o.pos;
        cg_g_COLOR0 = o.color;
        EmitVertex();
    }
}

void gs(vec4 p[3], vec4 c[3]) {
    emitAll(p, c[0]);
    EndPrimitive();
}

void main() {
    gs(vec4[3](gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position), vec4[3](cg_v_COLOR0[0], cg_v_COLOR0[1], cg_v_COLOR0[2]));
}
