// EGL surfaceless contexts (gl_context.h).
#include "gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <stdexcept>

namespace cgrender {

namespace {

std::string eglErrorText(const char* what) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " (EGL error 0x%04x)", unsigned(eglGetError()));
    return std::string(what) + buf;
}

} // namespace

GlContext::GlContext(bool es) : es_(es) {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay)
        throw std::runtime_error("--path gl: EGL has no eglGetPlatformDisplayEXT");
    EGLDisplay display =
        getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    // Drivers without Mesa's surfaceless platform (NVIDIA's) offer a headless default display.
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
        display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        if (display != EGL_NO_DISPLAY && !eglInitialize(display, &major, &minor))
            display = EGL_NO_DISPLAY;
    }
    if (display == EGL_NO_DISPLAY)
        throw std::runtime_error(
            eglErrorText("--path gl: no EGL surfaceless display (Mesa's libegl-mesa0 and "
                         "libgl1-mesa-dri provide one)"));
    display_ = display;
    if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API))
        throw std::runtime_error(eglErrorText("--path gl: eglBindAPI failed"));
    EGLint desktop[] = {EGL_CONTEXT_MAJOR_VERSION,
                        4,
                        EGL_CONTEXT_MINOR_VERSION,
                        5,
                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                        EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                        EGL_NONE};
    EGLint mobile[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2, EGL_NONE};
    EGLContext context =
        eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, es ? mobile : desktop);
    if (context == EGL_NO_CONTEXT)
        throw std::runtime_error(eglErrorText(es ? "--path gl: no OpenGL ES 3.2 context"
                                                 : "--path gl: no OpenGL 4.5 compatibility "
                                                   "context"));
    context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        throw std::runtime_error(eglErrorText("--path gl: eglMakeCurrent failed"));
    auto text = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    description_ = text(GL_VERSION) + ", " + text(GL_RENDERER);
}

GlContext::~GlContext() {
    EGLDisplay display = display_;
    if (!display) return;
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display, static_cast<EGLContext>(context_));
    eglTerminate(display);
}

bool GlContext::clipDepthZeroToOne() {
    using ClipControl = void (*)(GLenum, GLenum);
    auto fn = reinterpret_cast<ClipControl>(
        eglGetProcAddress(es_ ? "glClipControlEXT" : "glClipControl"));
    if (!fn) return false;
    if (es_) {
        const GLubyte* ext = nullptr;
        GLint n = 0;
        glGetIntegerv(GL_NUM_EXTENSIONS, &n);
        bool found = false;
        for (GLint i = 0; i < n && !found; ++i) {
            ext = glGetStringi(GL_EXTENSIONS, GLuint(i));
            found = ext && std::string(reinterpret_cast<const char*>(ext)) == "GL_EXT_clip_control";
        }
        if (!found) return false;
    }
    fn(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    return glGetError() == GL_NO_ERROR;
}

void checkGl(const char* what) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    char buf[64];
    std::snprintf(buf, sizeof buf, ": OpenGL error 0x%04x", unsigned(e));
    throw std::runtime_error(std::string(what) + buf);
}

} // namespace cgrender
