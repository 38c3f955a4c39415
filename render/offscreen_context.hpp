#pragma once
// A GL 3.3+ core-profile context with its own off-screen framebuffer, needing no display
// (DISPLAY may be unset). The scene code only sees this interface. Two backends, both Mesa's
// llvmpipe software rasteriser: OSMesa (Debian 12; removed upstream in Mesa 25.1) and EGL on
// the surfaceless platform (EGL_MESA_platform_surfaceless) with a framebuffer object.
// Configure option GREENPACK_GL_BACKEND picks the default; every backend whose library the
// build found is compiled in (docs/rendering.md).
//
// Contract of every backend: after make_current(), the bound draw framebuffer is
// width x height, RGBA 8 bits per channel with a depth buffer of at least 24 bits, and GL is
// called through gl(), the functions of this context's own GL.
#include <memory>
#include <string>
#include <vector>

#include "render/gl_functions.hpp"
#include "render/image.hpp"

namespace gp::render {

enum class GlBackend { osmesa, egl };

std::string to_string(GlBackend backend);  // "osmesa", "egl"
// The backends compiled into this build, default first.
std::vector<GlBackend> built_gl_backends();
GlBackend default_gl_backend();  // GREENPACK_GL_BACKEND at configure time

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual GlBackend backend() const = 0;
  // Binds the context and its framebuffer to the calling thread.
  virtual void make_current() = 0;
  // This context's GL functions (valid while it is current).
  virtual const GlFunctions& gl() const = 0;
  // Waits for GL to finish and returns the framebuffer, top row first (PNG order).
  virtual ImageRGBA read_pixels() = 0;
};

// Creates a context of the default backend (GL 4.5 core, else 3.3 core).
// thread_budget caps the software rasteriser's (llvmpipe's) worker threads through
// LP_NUM_THREADS; 0 means: LP_NUM_THREADS if the environment already sets it, else
// std::thread::hardware_concurrency(). llvmpipe reads the variable when the first context is
// made, so only the first call's budget takes effect.
// Throws RenderError for a non-positive size or when no context can be created.
std::unique_ptr<OffscreenContext> create_offscreen_context(int width, int height,
                                                           unsigned thread_budget = 0);
// The same with a chosen backend; RenderError if this build does not have it.
std::unique_ptr<OffscreenContext> create_offscreen_context(GlBackend backend, int width, int height,
                                                           unsigned thread_budget = 0);

// The LP_NUM_THREADS value in force for this process after the first context ("" before).
const char* rasteriser_thread_cap();

}  // namespace gp::render
