#pragma once
// The EGL backend of OffscreenContext (private to the render library): Mesa's surfaceless
// platform, a GL core context without a window surface, drawing into a framebuffer object.
#include <memory>

#include "render/offscreen_context.hpp"

namespace gp::render::detail {

// Throws RenderError naming the EGL step that failed (no surfaceless platform, no core
// context, incomplete framebuffer).
std::unique_ptr<OffscreenContext> create_egl_context(int width, int height);

}  // namespace gp::render::detail
