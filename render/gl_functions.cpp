#include "render/gl_functions.hpp"

#include <string>

#include "render/render_error.hpp"

namespace gp::render {

GlFunctions load_gl_functions(GlProcLookup lookup, const char* backend) {
  GlFunctions gl;
#define GP_RENDER_GL_LOAD(type, name)                                                           \
  gl.name = reinterpret_cast<type>(lookup("gl" #name));                                          \
  if (gl.name == nullptr) {                                                                       \
    throw RenderError(std::string("create_offscreen_context: the ") + backend +                  \
                      " loader does not provide gl" #name);                                       \
  }
  GP_RENDER_GL_FUNCTIONS(GP_RENDER_GL_LOAD)
#undef GP_RENDER_GL_LOAD
  return gl;
}

}  // namespace gp::render
