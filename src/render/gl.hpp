#pragma once
// The one way render/ sees OpenGL: the 4.5 core-profile types and constants of <GL/glcorearb.h>
// (without its prototypes) and the entry points rotviz calls, as pointers filled from libOSMesa
// when the first Context is created (render/context.cpp). Nothing GL is linked, so a command
// that never renders (convert, list, describe, ...) never maps libOSMesa and the libLLVM it
// links: ~430,000 relocations and ~70 shared libraries, ~0.08 s of start-up.
#include <GL/glcorearb.h>

#include <string>
#include <vector>

// Every GL function render/ calls, as X(name, pointer type from glcorearb.h). A call to a
// function missing here does not compile (no prototypes are declared).
#define ROTVIZ_GL_FUNCTIONS(X)                                                 \
  X(glActiveTexture, PFNGLACTIVETEXTUREPROC)                                   \
  X(glAttachShader, PFNGLATTACHSHADERPROC)                                     \
  X(glBindBuffer, PFNGLBINDBUFFERPROC)                                         \
  X(glBindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                               \
  X(glBindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                             \
  X(glBindTexture, PFNGLBINDTEXTUREPROC)                                       \
  X(glBindVertexArray, PFNGLBINDVERTEXARRAYPROC)                               \
  X(glBlendFunc, PFNGLBLENDFUNCPROC)                                           \
  X(glBlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC)                           \
  X(glBlitFramebuffer, PFNGLBLITFRAMEBUFFERPROC)                               \
  X(glBufferData, PFNGLBUFFERDATAPROC)                                         \
  X(glCheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)                 \
  X(glClear, PFNGLCLEARPROC)                                                   \
  X(glClearColor, PFNGLCLEARCOLORPROC)                                         \
  X(glColorMask, PFNGLCOLORMASKPROC)                                           \
  X(glCompileShader, PFNGLCOMPILESHADERPROC)                                   \
  X(glCreateProgram, PFNGLCREATEPROGRAMPROC)                                   \
  X(glCreateShader, PFNGLCREATESHADERPROC)                                     \
  X(glDeleteBuffers, PFNGLDELETEBUFFERSPROC)                                   \
  X(glDeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                         \
  X(glDeleteProgram, PFNGLDELETEPROGRAMPROC)                                   \
  X(glDeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)                       \
  X(glDeleteShader, PFNGLDELETESHADERPROC)                                     \
  X(glDeleteTextures, PFNGLDELETETEXTURESPROC)                                 \
  X(glDeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)                         \
  X(glDepthFunc, PFNGLDEPTHFUNCPROC)                                           \
  X(glDepthMask, PFNGLDEPTHMASKPROC)                                           \
  X(glDetachShader, PFNGLDETACHSHADERPROC)                                     \
  X(glDisable, PFNGLDISABLEPROC)                                               \
  X(glDrawElements, PFNGLDRAWELEMENTSPROC)                                     \
  X(glDrawElementsBaseVertex, PFNGLDRAWELEMENTSBASEVERTEXPROC)                 \
  X(glEnable, PFNGLENABLEPROC)                                                 \
  X(glEnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC)               \
  X(glFinish, PFNGLFINISHPROC)                                                 \
  X(glFramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)               \
  X(glGenBuffers, PFNGLGENBUFFERSPROC)                                         \
  X(glGenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                               \
  X(glGenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                             \
  X(glGenTextures, PFNGLGENTEXTURESPROC)                                       \
  X(glGenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                               \
  X(glGetIntegerv, PFNGLGETINTEGERVPROC)                                       \
  X(glGetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                           \
  X(glGetProgramiv, PFNGLGETPROGRAMIVPROC)                                     \
  X(glGetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                             \
  X(glGetShaderiv, PFNGLGETSHADERIVPROC)                                       \
  X(glGetString, PFNGLGETSTRINGPROC)                                           \
  X(glGetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)                         \
  X(glLinkProgram, PFNGLLINKPROGRAMPROC)                                       \
  X(glPixelStorei, PFNGLPIXELSTOREIPROC)                                       \
  X(glReadPixels, PFNGLREADPIXELSPROC)                                         \
  X(glRenderbufferStorageMultisample, PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC) \
  X(glScissor, PFNGLSCISSORPROC)                                               \
  X(glShaderSource, PFNGLSHADERSOURCEPROC)                                     \
  X(glTexImage2D, PFNGLTEXIMAGE2DPROC)                                         \
  X(glTexParameteri, PFNGLTEXPARAMETERIPROC)                                   \
  X(glUniform1f, PFNGLUNIFORM1FPROC)                                           \
  X(glUniform1i, PFNGLUNIFORM1IPROC)                                           \
  X(glUniform2f, PFNGLUNIFORM2FPROC)                                           \
  X(glUniform3f, PFNGLUNIFORM3FPROC)                                           \
  X(glUniformMatrix3fv, PFNGLUNIFORMMATRIX3FVPROC)                             \
  X(glUniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                             \
  X(glUseProgram, PFNGLUSEPROGRAMPROC)                                         \
  X(glVertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)                       \
  X(glViewport, PFNGLVIEWPORTPROC)

namespace rotviz {

// The process-wide table of GL entry points, under the GL API's own names so that every call
// site reads as plain GL. A global by nature: the library is loaded once per process and its
// entry points are the same for every context (each is a dispatch stub that calls into the
// context current on the calling thread). Written once, by load_gl_functions under the
// first Context's one-time initialisation, and only read after that.
#define ROTVIZ_GL_DECLARE(name, type) extern type name;
ROTVIZ_GL_FUNCTIONS(ROTVIZ_GL_DECLARE)
#undef ROTVIZ_GL_DECLARE

/// A GL entry point of unknown type, as a library's get-proc-address returns it.
using GlProc = void (*)();

/// Sets every pointer above to `lookup(name)`, where `lookup` is the library's
/// get-proc-address. Returns the names it gave no function for (empty when all loaded).
std::vector<std::string> load_gl_functions(GlProc (*lookup)(const char* name));

}  // namespace rotviz
