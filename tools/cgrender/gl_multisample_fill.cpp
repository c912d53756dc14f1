// Multisample textures on the GL path (gl_multisample_fill.h).
#include "gl_multisample_fill.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace cgrender {

namespace {

const char* kFillVertex = R"(#version 330 core
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

// SAMPLER and RESULT: sampler2DArray / vec4, isampler2DArray / ivec4, usampler2DArray / uvec4.
std::string fillFragment(const char* sampler, const char* result) {
    return std::string("#version 330 core\nuniform ") + sampler + " src;\nuniform int layer;\n" +
           "out " + result + " color;\n" +
           "void main() { color = texelFetch(src, ivec3(gl_FragCoord.xy, layer), 0); }\n";
}

GLuint compile(GLenum stage, const std::string& source) {
    GLuint s = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) throw std::runtime_error("the multisample fill shader does not compile");
    return s;
}

} // namespace

GLuint createGlMultisampleTexture(const TextureData& data, ScalarKind texel, const void* texels) {
    const int w = data.width, h = data.height, samples = data.samples;
    const int layers = data.arrayed ? data.depth : 1;
    GLenum internal = GL_RGBA32F, format = GL_RGBA, type = GL_FLOAT;
    const char *sampler = "sampler2DArray", *result = "vec4";
    if (texel == ScalarKind::Int)
        internal = GL_RGBA32I, format = GL_RGBA_INTEGER, type = GL_INT, sampler = "isampler2DArray",
        result = "ivec4";
    if (texel == ScalarKind::UInt)
        internal = GL_RGBA32UI, format = GL_RGBA_INTEGER, type = GL_UNSIGNED_INT,
        sampler = "usampler2DArray", result = "uvec4";

    // The source: layer l * S + s is sample s of layer l (data: sample index fastest).
    std::vector<uint32_t> words(size_t(w) * size_t(h) * size_t(layers * samples) * 4);
    const auto* in = static_cast<const uint32_t*>(texels);
    for (int l = 0; l < layers; ++l)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int s = 0; s < samples; ++s) {
                    size_t from = ((size_t(l * h + y) * size_t(w) + size_t(x)) * size_t(samples) +
                                   size_t(s)) *
                                  4;
                    size_t to = ((size_t(l * samples + s) * size_t(h) + size_t(y)) * size_t(w) +
                                 size_t(x)) *
                                4;
                    for (int c = 0; c < 4; ++c) words[to + size_t(c)] = in[from + size_t(c)];
                }
    GLuint source = 0;
    glGenTextures(1, &source);
    glBindTexture(GL_TEXTURE_2D_ARRAY, source);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GLint(internal), w, h, layers * samples, 0, format, type,
                 words.data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);

    GLenum target = data.arrayed ? GL_TEXTURE_2D_MULTISAMPLE_ARRAY : GL_TEXTURE_2D_MULTISAMPLE;
    GLuint ms = 0;
    glGenTextures(1, &ms);
    glBindTexture(target, ms);
    if (data.arrayed)
        glTexImage3DMultisample(target, samples, internal, w, h, layers, GL_TRUE);
    else
        glTexImage2DMultisample(target, samples, internal, w, h, GL_TRUE);
    if (glGetError() != GL_NO_ERROR) {
        glDeleteTextures(1, &source);
        glDeleteTextures(1, &ms);
        throw std::runtime_error("the OpenGL driver has no " + std::to_string(samples) +
                                 "-sample " + result + " textures");
    }

    GLuint program = glCreateProgram();
    GLuint vs = compile(GL_VERTEX_SHADER, kFillVertex);
    GLuint fs = compile(GL_FRAGMENT_SHADER, fillFragment(sampler, result));
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLuint vao = 0, framebuffer = 0;
    glGenVertexArrays(1, &vao);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glUseProgram(program);
    glBindVertexArray(vao);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, source);
    glUniform1i(glGetUniformLocation(program, "src"), 0);
    GLint layerLocation = glGetUniformLocation(program, "layer");
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_MASK);
    for (int l = 0; l < layers; ++l) {
        if (data.arrayed)
            glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, ms, 0, l);
        else
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, target, ms, 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("a multisample texture cannot be drawn into");
        for (int s = 0; s < samples; ++s) {
            glSampleMaski(0, 1u << s);
            glUniform1i(layerLocation, l * samples + s);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
    }
    glDisable(GL_SAMPLE_MASK);
    glSampleMaski(0, ~0u);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
    glUseProgram(0);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
    glDeleteTextures(1, &source);
    checkGl("filling a multisample texture");
    return ms;
}

} // namespace cgrender
