#pragma once
// The GL entry points the renderer uses, as a table of function pointers resolved through the
// backend's own loader (OSMesaGetProcAddress, eglGetProcAddress). Calling through the table
// rather than through linked gl* symbols is what lets the OSMesa and the EGL backends live in
// one binary: each context hands out the functions of its own GL, whatever libraries export a
// symbol of the same name.
#include <GL/glcorearb.h>

namespace gp::render {

// X(type, name): the GL function gl<name> of pointer type <type> (from <GL/glcorearb.h>).
#define GP_RENDER_GL_FUNCTIONS(X)                                   \
  X(PFNGLATTACHSHADERPROC, AttachShader)                            \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                      \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                    \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                      \
  X(PFNGLBUFFERDATAPROC, BufferData)                                \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)        \
  X(PFNGLCLEARPROC, Clear)                                          \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                          \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                          \
  X(PFNGLCREATESHADERPROC, CreateShader)                            \
  X(PFNGLCULLFACEPROC, CullFace)                                    \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                          \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                          \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)              \
  X(PFNGLDELETESHADERPROC, DeleteShader)                            \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                  \
  X(PFNGLDISABLEPROC, Disable)                                      \
  X(PFNGLDRAWELEMENTSINSTANCEDPROC, DrawElementsInstanced)          \
  X(PFNGLENABLEPROC, Enable)                                        \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)      \
  X(PFNGLFINISHPROC, Finish)                                        \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)      \
  X(PFNGLFRONTFACEPROC, FrontFace)                                  \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                      \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                    \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                      \
  X(PFNGLGETERRORPROC, GetError)                                    \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                  \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                            \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                    \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                              \
  X(PFNGLGETSTRINGPROC, GetString)                                  \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                              \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                              \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)              \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                            \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                  \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                    \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)              \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)              \
  X(PFNGLVIEWPORTPROC, Viewport)

struct GlFunctions {
#define GP_RENDER_GL_MEMBER(type, name) type name = nullptr;
  GP_RENDER_GL_FUNCTIONS(GP_RENDER_GL_MEMBER)
#undef GP_RENDER_GL_MEMBER
};

// Resolves every entry of the table with `lookup("gl<name>")`; `backend` names the loader in
// the error. Throws RenderError naming the first function the loader does not know.
using GlProcLookup = void* (*)(const char* name);
GlFunctions load_gl_functions(GlProcLookup lookup, const char* backend);

}  // namespace gp::render
