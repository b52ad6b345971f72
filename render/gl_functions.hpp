// One table of OpenGL 3.3 core (+ the few 4.x calls Dear ImGui probes) function pointers, filled
// from whichever provider made the context: OSMesaGetProcAddress or glfwGetProcAddress. Only the
// types and constants of GL/glcorearb.h are used (no prototypes), so no system libGL symbol is
// ever called by accident.
#pragma once

#include <GL/glcorearb.h>

#include <string_view>

namespace riemlab::render {

// X(type, name): the function `gl##name` of type `type`.
#define RIEMLAB_GL_FUNCTIONS(X)                                  \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                       \
  X(PFNGLATTACHSHADERPROC, AttachShader)                         \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                             \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                   \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                 \
  X(PFNGLBINDSAMPLERPROC, BindSampler)                           \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                           \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                   \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation)                       \
  X(PFNGLBLENDEQUATIONSEPARATEPROC, BlendEquationSeparate)       \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                               \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)               \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                   \
  X(PFNGLBUFFERDATAPROC, BufferData)                             \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                       \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)     \
  X(PFNGLCLEARPROC, Clear)                                       \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                       \
  X(PFNGLCLEARCOLORPROC, ClearColor)                             \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                             \
  X(PFNGLCLIPCONTROLPROC, ClipControl)                           \
  X(PFNGLCOLORMASKPROC, ColorMask)                               \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                       \
  X(PFNGLCREATESHADERPROC, CreateShader)                         \
  X(PFNGLCULLFACEPROC, CullFace)                                 \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)             \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                       \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)           \
  X(PFNGLDELETESHADERPROC, DeleteShader)                         \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)             \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                               \
  X(PFNGLDEPTHMASKPROC, DepthMask)                               \
  X(PFNGLDETACHSHADERPROC, DetachShader)                         \
  X(PFNGLDISABLEPROC, Disable)                                   \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                             \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                           \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                         \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex)     \
  X(PFNGLENABLEPROC, Enable)                                     \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)   \
  X(PFNGLFINISHPROC, Finish)                                     \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)   \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)         \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                             \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                   \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                 \
  X(PFNGLGENTEXTURESPROC, GenTextures)                           \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                   \
  X(PFNGLGETATTRIBLOCATIONPROC, GetAttribLocation)               \
  X(PFNGLGETERRORPROC, GetError)                                 \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                           \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)               \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                 \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                           \
  X(PFNGLGETSTRINGPROC, GetString)                               \
  X(PFNGLGETSTRINGIPROC, GetStringi)                             \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)             \
  X(PFNGLISENABLEDPROC, IsEnabled)                               \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                           \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                           \
  X(PFNGLPOLYGONMODEPROC, PolygonMode)                           \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                             \
  X(PFNGLREADPIXELSPROC, ReadPixels)                             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLSCISSORPROC, Scissor)                                   \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                         \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                             \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                       \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                               \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                             \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                               \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                               \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                               \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                               \
  X(PFNGLUNIFORMMATRIX2FVPROC, UniformMatrix2fv)                 \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                 \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                 \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                             \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)           \
  X(PFNGLVIEWPORTPROC, Viewport)

// The table: member `Clear` is glClear, and so on.
struct GlFunctions {
#define RIEMLAB_GL_MEMBER(type, name) type name = nullptr;
  RIEMLAB_GL_FUNCTIONS(RIEMLAB_GL_MEMBER)
#undef RIEMLAB_GL_MEMBER
};

// Looks a GL function up by its full name ("glClear"); returns null if unknown.
using GlProcLoader = void* (*)(const char* name);

// Fills a table from `loader`. Throws std::runtime_error naming the first function (other than
// the optional glClipControl) that the provider does not have; `provider` names it in the message.
GlFunctions load_gl_functions(GlProcLoader loader, std::string_view provider);

// Dear ImGui's OpenGL3 backend is compiled with IMGUI_IMPL_OPENGL_LOADER_CUSTOM and calls GL
// through this pointer (see imgui_gl_loader.h); the ImGui overlay sets it before each use.
extern const GlFunctions* imgui_gl;

}  // namespace riemlab::render
