#version 330

struct ParticleIn {
    vec4 position;
    vec4 velocity;
    vec2 params;
    vec2 corner;
    vec4 color;
};

struct ParticleOut {
    vec4 hpos;
    float size;
    vec4 color;
    vec4 glow;
    vec4 atlas;
    vec2 rotation;
    float viewZ;
    vec2 spriteUV;
};

uniform mat4 viewProj;
uniform mat4 view;
uniform float time;
uniform vec3 gravity;
uniform vec2 viewportScale;
uniform vec4 colorStart = vec4(1.0, 0.9, 0.5, 1.0);
uniform vec4 colorEnd = vec4(0.6, 0.1, 0.0, 0.0);
layout(location = 0) in vec4 cg_in_POSITION;
layout(location = 3) in vec4 cg_in_COLOR0;
layout(location = 8) in vec4 cg_in_TEXCOORD0;
layout(location = 9) in vec2 cg_in_TEXCOORD1;
layout(location = 10) in vec2 cg_in_TEXCOORD2;
out vec4 cg_v_COLOR0;
out vec4 cg_v_COLOR1;
out vec4 cg_v_TEXCOORD0;
out vec4 cg_v_TEXCOORD1;
out vec4 cg_v_TEXCOORD2;
out vec4 cg_v_TEXCOORD3;

float cg_fmod(float x, float y) {
    return x - y * trunc(x / y);
}

ParticleOut particle_vs(ParticleIn IN) {
    ParticleOut OUT;
    float age = time - IN.position.w;
    float life = clamp(age / IN.velocity.w, 0.0, 1.0);
    vec3 p = IN.position.xyz + IN.velocity.xyz * age + 0.5 * gravity * age * age;
    vec4 hp = vec4(p, 1.0) * viewProj;
    OUT.hpos = hp;
    vec4 vp = vec4(p, 1.0) * view;
    OUT.viewZ = -vp.z;
    float size = IN.params.x * (1.0 + life * 2.0);
    OUT.size = (life >= 1.0) ? 0.0 : size * viewportScale.x / max(hp.w, 0.001);
    OUT.color = mix(colorStart, colorEnd, life) * IN.color;
    OUT.glow = vec4(OUT.color.xyz * (1.0 - life) * 0.5, 0.0);
    float frame = floor(life * 4.0 * 4.0);
    float col = cg_fmod(frame, 4.0);
    float row = floor(frame / 4.0);
    OUT.atlas = vec4(col / 4.0, row / 4.0, 1.0 / 4.0, 1.0 / 4.0);
    float s;
    float c;
    float _t1 = age * IN.params.y;
    s = sin(_t1);
    c = cos(_t1);
    OUT.rotation = vec2(s, c);
    OUT.spriteUV = IN.corner;
    return OUT;
}

void main() {
    ParticleOut _t1 = particle_vs(ParticleIn(cg_in_POSITION, cg_in_TEXCOORD0, cg_in_TEXCOORD1, cg_in_TEXCOORD2, cg_in_COLOR0));
    gl_Position = _t1.hpos;
    gl_PointSize = _t1.size;
    cg_v_COLOR0 = _t1.color;
    cg_v_COLOR1 = _t1.glow;
    cg_v_TEXCOORD0 = _t1.atlas;
    cg_v_TEXCOORD1 = vec4(_t1.rotation, 0.0, 1.0);
    cg_v_TEXCOORD2 = vec4(_t1.viewZ, 0.0, 0.0, 1.0);
    cg_v_TEXCOORD3 = vec4(_t1.spriteUV, 0.0, 1.0);
}
