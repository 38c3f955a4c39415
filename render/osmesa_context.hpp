#pragma once
// The OSMesa backend of OffscreenContext (private to the render library): Mesa renders into
// client memory that the context owns.
#include <memory>

#include "render/offscreen_context.hpp"

namespace gp::render::detail {

// Throws RenderError when OSMesa gives neither a 4.5 nor a 3.3 core context.
std::unique_ptr<OffscreenContext> create_osmesa_context(int width, int height);

}  // namespace gp::render::detail
