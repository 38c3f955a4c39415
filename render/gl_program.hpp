#pragma once
// Compiling and linking a GLSL program from source strings, with the driver's log in the
// RenderError when it fails (requires a current context).
#include "render/gl_functions.hpp"

namespace gp::render {

GLuint link_program(const GlFunctions& gl, const char* vertex_source, const char* fragment_source);

}  // namespace gp::render
