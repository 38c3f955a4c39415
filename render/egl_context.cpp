#include "render/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "render/render_error.hpp"

namespace gp::render::detail {
namespace {

std::string egl_error(const char* step) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("create_offscreen_context: EGL ") + step + " failed (error " + code + ")";
}

void* egl_lookup(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

// The surfaceless display, initialised once per process. It is never terminated: EGL keeps one
// display per platform, and eglTerminate would invalidate every other context made on it.
EGLDisplay surfaceless_display() {
  static const EGLDisplay display = [] {
    const EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) throw RenderError(egl_error("eglGetPlatformDisplay(SURFACELESS_MESA)"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) throw RenderError(egl_error("eglInitialize"));
    return d;
  }();
  return display;
}

EGLConfig choose_config(EGLDisplay display) {
  // EGL_SURFACE_TYPE 0: any config; the default (EGL_WINDOW_BIT) matches none on a surfaceless
  // display, which has no windows. The context draws into its own framebuffer object.
  const EGLint attribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                            EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, attribs, &config, 1, &count) || count < 1)
    throw RenderError(egl_error("eglChooseConfig (RGBA8, desktop GL)"));
  return config;
}

EGLContext create_core_context(EGLDisplay display, EGLConfig config, int major, int minor) {
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, major, EGL_CONTEXT_MINOR_VERSION, minor,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  return eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
}

// A core context without a surface (EGL_KHR_surfaceless_context) drawing into its own
// framebuffer object: RGBA8 colour and 24-bit depth renderbuffers.
class EglContext final : public OffscreenContext {
 public:
  EglContext(int width, int height) : width_(width), height_(height), display_(surfaceless_display()) {
    if (!eglBindAPI(EGL_OPENGL_API)) throw RenderError(egl_error("eglBindAPI(OPENGL)"));
    const EGLConfig config = choose_config(display_);
    context_ = create_core_context(display_, config, 4, 5);
    if (context_ == EGL_NO_CONTEXT) context_ = create_core_context(display_, config, 3, 3);
    if (context_ == EGL_NO_CONTEXT) throw RenderError(egl_error("eglCreateContext (GL 4.5 or 3.3 core)"));
    try {
      bind();
      gl_ = load_gl_functions(egl_lookup, "EGL");
      gl_.GenFramebuffers(1, &framebuffer_);
      gl_.GenRenderbuffers(2, renderbuffers_);
      gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
      gl_.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
      gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
      gl_.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
      gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
      if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw RenderError("create_offscreen_context: EGL framebuffer of " + std::to_string(width_) + " x " +
                          std::to_string(height_) + " is incomplete (larger than GL_MAX_RENDERBUFFER_SIZE?)");
      }
    } catch (...) {
      release();
      throw;
    }
  }
  ~EglContext() override { release(); }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  GlBackend backend() const override { return GlBackend::egl; }
  const GlFunctions& gl() const override { return gl_; }

  void make_current() override {
    bind();
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  }

  ImageRGBA read_pixels() override {
    make_current();
    gl_.Finish();
    std::vector<unsigned char> buffer(static_cast<std::size_t>(width_) * height_ * 4);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, buffer.data());
    if (gl_.GetError() != GL_NO_ERROR) throw RenderError("read_pixels: EGL backend's glReadPixels failed");
    // GL's row 0 is the bottom row; PNG order is top row first.
    ImageRGBA image(width_, height_);
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y) {
      std::copy_n(buffer.data() + (height_ - 1 - y) * row, row, image.pixels.data() + y * row);
    }
    return image;
  }

 private:
  void bind() {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw RenderError(egl_error("eglMakeCurrent (surfaceless)"));
  }

  void release() {
    if (context_ == EGL_NO_CONTEXT) return;
    if (framebuffer_ != 0 && eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      gl_.DeleteFramebuffers(1, &framebuffer_);
      gl_.DeleteRenderbuffers(2, renderbuffers_);
    }
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    context_ = EGL_NO_CONTEXT;
  }

  int width_;
  int height_;
  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
  GlFunctions gl_;
  GLuint framebuffer_ = 0;
  GLuint renderbuffers_[2] = {0, 0};
};

}  // namespace

std::unique_ptr<OffscreenContext> create_egl_context(int width, int height) {
  return std::make_unique<EglContext>(width, height);
}

}  // namespace gp::render::detail
