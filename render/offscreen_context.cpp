#include "render/offscreen_context.hpp"

#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include "render/render_error.hpp"
#if GREENPACK_HAVE_OSMESA
#include "render/osmesa_context.hpp"
#endif
#if GREENPACK_HAVE_EGL
#include "render/egl_context.hpp"
#endif

namespace gp::render {
namespace {

std::once_flag g_thread_cap_once;
std::string g_thread_cap;

// setenv is not thread-safe against concurrent getenv, hence call_once, done before any
// backend call can start llvmpipe's threads.
void apply_thread_cap(unsigned thread_budget) {
  std::call_once(g_thread_cap_once, [thread_budget] {
    const char* existing = std::getenv("LP_NUM_THREADS");
    if (thread_budget == 0 && existing != nullptr) {
      g_thread_cap = existing;
      return;
    }
    unsigned threads = thread_budget;
    if (threads == 0) threads = std::thread::hardware_concurrency();
    if (threads == 0) threads = 1;  // hardware_concurrency may not know
    g_thread_cap = std::to_string(threads);
    setenv("LP_NUM_THREADS", g_thread_cap.c_str(), 1);
  });
}

}  // namespace

std::string to_string(GlBackend backend) { return backend == GlBackend::osmesa ? "osmesa" : "egl"; }

GlBackend default_gl_backend() {
  return std::string(GREENPACK_DEFAULT_GL_BACKEND) == "egl" ? GlBackend::egl : GlBackend::osmesa;
}

std::vector<GlBackend> built_gl_backends() {
  std::vector<GlBackend> out{default_gl_backend()};
  const GlBackend other = out.front() == GlBackend::osmesa ? GlBackend::egl : GlBackend::osmesa;
  const bool other_built = other == GlBackend::osmesa ? GREENPACK_HAVE_OSMESA : GREENPACK_HAVE_EGL;
  if (other_built) out.push_back(other);
  return out;
}

std::unique_ptr<OffscreenContext> create_offscreen_context(int width, int height, unsigned thread_budget) {
  return create_offscreen_context(default_gl_backend(), width, height, thread_budget);
}

std::unique_ptr<OffscreenContext> create_offscreen_context(GlBackend backend, int width, int height,
                                                           unsigned thread_budget) {
  if (width <= 0 || height <= 0) {
    throw RenderError("create_offscreen_context: size must be positive, got " +
                      std::to_string(width) + " x " + std::to_string(height));
  }
  apply_thread_cap(thread_budget);
#if GREENPACK_HAVE_OSMESA
  if (backend == GlBackend::osmesa) return detail::create_osmesa_context(width, height);
#endif
#if GREENPACK_HAVE_EGL
  if (backend == GlBackend::egl) return detail::create_egl_context(width, height);
#endif
  throw RenderError("create_offscreen_context: this build has no " + to_string(backend) +
                    " backend (configure found its library missing; see docs/rendering.md)");
}

const char* rasteriser_thread_cap() { return g_thread_cap.c_str(); }

}  // namespace gp::render
