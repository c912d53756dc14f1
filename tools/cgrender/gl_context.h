// An OpenGL context without a window: EGL on the surfaceless platform (Mesa), either OpenGL
// 4.5 compatibility (desktop GLSL 1.10 ... 4.60) or OpenGL ES 3.2 (GLSL ES 1.00, 3.00).
//
// Design note: the compatibility profile, not core, because cgc's GLSL 1.10/1.20 reads the
// fixed-function inputs (gl_Vertex, gl_MultiTexCoord0 ...) and writes gl_FragColor, which only
// a compatibility context feeds. Rendering goes to framebuffer objects, so no EGL surface is
// ever made.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace cgrender {

class GlContext {
public:
    // Throws std::runtime_error when EGL or the context cannot be had.
    explicit GlContext(bool es);
    ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    bool es() const { return es_; }
    const std::string& description() const { return description_; }
    // glClipControl (GL 4.5) or glClipControlEXT (ES): depth 0..w as in Vulkan. False when
    // the context has neither.
    bool clipDepthZeroToOne();

private:
    bool es_;
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string description_;
};

// Throws std::runtime_error naming `what` when glGetError reports an error.
void checkGl(const char* what);

} // namespace cgrender
